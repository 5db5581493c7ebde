// A repertory grid as one decision table per INPUT group (seed 000 §2.3,
// Appendix). Cell sets are computed by evaluating the cell with
// grids::holds at one representative point of every atom of its column, so
// the validator shares the evaluator's semantics instead of re-implementing
// the condition language.
#include "grid_table_p.h"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace bifa::validation {

using engine::Attr;
using engine::SegmentCode;
using namespace detail;

namespace detail {

std::string number(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

void setNumber(engine::SegmentAttributes& s, Attr a, double v) {
  switch (a) {
    case Attr::HEADX: s.headX = v; break;
    case Attr::HEADY: s.headY = v; break;
    case Attr::TAILX: s.tailX = v; break;
    case Attr::TAILY: s.tailY = v; break;
    case Attr::STRKN: s.strkn = int(v); break;
    case Attr::MAXX: s.maxX = v; break;
    case Attr::MAXY: s.maxY = v; break;
    case Attr::NTH: s.nth = int(v); break;
    case Attr::LENGX: s.lengX = v; break;
    case Attr::LENGY: s.lengY = v; break;
    default: break;
  }
}

namespace {

bool bit(const std::vector<std::uint64_t>& w, int v) { return std::size_t(v / 64) < w.size() && (w[std::size_t(v / 64)] >> (v % 64) & 1); }
int pairIndex(int s, int n) { return (s - 1) * kPairSide + (n - 1); }

std::string touchName(int v) {
  if (v == kTouchValues - 1) return "NULL";
  return std::string(engine::name(SegmentCode(v / 3))) + engine::kPartLetters[std::size_t(v % 3)];
}
std::string neighbourName(int v) {
  return v == kNeighbourValues - 1 ? "NULL" : std::string(engine::name(SegmentCode(v)));
}

// Members of a symbolic set as names; a code with all three parts as its
// bare name (a bare code in a Touch column matches any part).
std::vector<std::string> members(int column, const std::vector<std::uint64_t>& bits, bool complement) {
  std::vector<std::string> out;
  const bool touch = column == 9 || column == 10;
  const int size = touch ? kTouchValues : kNeighbourValues;
  auto in = [&](int v) { return bit(bits, v) != complement; };
  for (int v = 0; v < size; ++v) {
    if (touch && v < size - 1 && v % 3 == 0 && in(v) && in(v + 1) && in(v + 2)) {
      out.push_back(std::string(engine::name(SegmentCode(v / 3))));
      v += 2;
      continue;
    }
    if (in(v)) out.push_back(touch ? touchName(v) : neighbourName(v));
  }
  return out;
}

std::string rangeText(int lo, int hi) {
  if (lo == hi) return std::to_string(lo);
  return "[" + std::to_string(lo) + ".." + std::to_string(hi) + "]";
}

}  // namespace

std::vector<PairPiece> pairPieces(const CellSet& set, const ValidationOptions& options) {
  auto admissible = [&](int s, int n) { return !options.nthAtMostStrkn || n <= s; };
  auto inSet = [&](int s, int n) { return admissible(s, n) && (set.any || bit(set.bits, pairIndex(s, n))); };
  // Greedy rectangle cover; cells outside the domain are free to include.
  auto cover = [&](auto allowed, auto mustCover, PairPiece::Relation rel) {
    std::vector<PairPiece> out;
    std::vector<char> done(std::size_t(kPairSide * kPairSide), 0);
    for (int s = 1; s <= kPairSide; ++s)
      for (int n = 1; n <= kPairSide; ++n) {
        if (!mustCover(s, n) || done[std::size_t(pairIndex(s, n))]) continue;
        int n2 = n;
        while (n2 < kPairSide && allowed(s, n2 + 1)) ++n2;
        int s2 = s;
        for (;;) {
          if (s2 == kPairSide) break;
          bool ok = true;
          for (int k = n; k <= n2 && ok; ++k) ok = allowed(s2 + 1, k);
          if (!ok) break;
          ++s2;
        }
        for (int a = s; a <= s2; ++a)
          for (int b = n; b <= n2; ++b) done[std::size_t(pairIndex(a, b))] = 1;
        PairPiece p{s, s2, n, n2, rel};
        if (rel == PairPiece::Relation::NotEqual && (n2 < s || n > s2)) p.relation = PairPiece::Relation::None;
        out.push_back(p);
      }
    return out;
  };
  // (a) plain rectangles inside set u outside-domain.
  std::vector<PairPiece> plain =
      cover([&](int s, int n) { return inSet(s, n) || !admissible(s, n); }, inSet, PairPiece::Relation::None);
  // (b) NTH = STRKN runs, plus NTH != STRKN rectangles for the rest.
  std::vector<PairPiece> rel;
  for (int s = 1; s <= kPairSide; ++s) {
    if (!inSet(s, s)) continue;
    int e = s;
    while (e < kPairSide && inSet(e + 1, e + 1)) ++e;
    rel.push_back({s, e, 1, kPairSide, PairPiece::Relation::Equal});
    s = e;
  }
  const auto off = cover([&](int s, int n) { return inSet(s, n) || !admissible(s, n) || s == n; },
                         [&](int s, int n) { return s != n && inSet(s, n); }, PairPiece::Relation::NotEqual);
  rel.insert(rel.end(), off.begin(), off.end());
  return rel.size() < plain.size() ? rel : plain;
}

std::string pieceText(const PairPiece& p) {
  std::string out;
  if (p.sLo != 1 || p.sHi != kPairSide) out += "STRKN " + rangeText(p.sLo, p.sHi);
  if (p.relation == PairPiece::Relation::Equal) return out + (out.empty() ? "" : " ") + "NTH=STRKN";
  if (p.nLo != 1 || p.nHi != kPairSide) out += (out.empty() ? "" : " ") + std::string("NTH ") + rangeText(p.nLo, p.nHi);
  if (p.relation == PairPiece::Relation::NotEqual) out += (out.empty() ? "" : " ") + std::string("NTH!=STRKN");
  return out.empty() ? "any" : out;
}

namespace {
std::string intCell(int lo, int hi) {
  if (lo == hi) return "=" + std::to_string(lo);
  std::string out;
  if (lo != 1) out += ">=" + std::to_string(lo);
  if (hi != kPairSide) out += std::string(out.empty() ? "" : " ") + "<=" + std::to_string(hi);
  return out;
}
}  // namespace

std::string strknCellText(const PairPiece& p) { return intCell(p.sLo, p.sHi); }
std::string nthCellText(const PairPiece& p) {
  if (p.relation == PairPiece::Relation::Equal) return "=STRKN";
  std::string out = intCell(p.nLo, p.nHi);
  if (p.relation == PairPiece::Relation::NotEqual) out += std::string(out.empty() ? "" : " ") + "!=STRKN";
  return out;
}

std::string cellText(int column, const CellSet& set, const ValidationOptions&) {
  if (set.any) return "";
  if (column < 8) {
    std::string out;
    for (const Interval& iv : set.intervals) {
      if (!out.empty()) out += " or ";
      if (iv.lo == iv.hi) {
        out += "=" + number(iv.lo);
        continue;
      }
      std::string alt;
      if (iv.lo != 0 || iv.loOpen) alt += (iv.loOpen ? ">" : ">=") + number(iv.lo);
      if (iv.hi != 400 || iv.hiOpen) alt += std::string(alt.empty() ? "" : " ") + (iv.hiOpen ? "<" : "<=") + number(iv.hi);
      out += alt.empty() ? ">=0" : alt;
    }
    return out;
  }
  const auto in = members(column, set.bits, false), out = members(column, set.bits, true);
  std::string text;
  if (in.size() <= out.size() || out.empty()) {
    for (const std::string& m : in) text += (text.empty() ? "" : " or ") + m;
  } else {
    for (const std::string& m : out) text += (text.empty() ? "!" : " !") + m;
  }
  return text;
}

}  // namespace detail

std::vector<Column> gridColumns(const ValidationOptions& options) {
  std::vector<Column> cols;
  for (int c = 0; c < 8; ++c) {
    const engine::AttributeSpec& s = engine::spec(kColumnAttr[std::size_t(c)]);
    cols.push_back({std::string(s.name), ColumnKind::Real, s.min, s.max, 0, {}});
  }
  Column pair{"STRKN*NTH", ColumnKind::Discrete, 0, 0, kPairSide * kPairSide, {}};
  if (options.nthAtMostStrkn) {
    pair.admissible.assign(std::size_t(kPairSide * kPairSide / 64), 0);
    for (int s = 1; s <= kPairSide; ++s)
      for (int n = 1; n <= s; ++n) pair.admissible[std::size_t(pairIndex(s, n) / 64)] |= std::uint64_t(1) << (pairIndex(s, n) % 64);
  }
  cols.push_back(pair);
  for (int c = 9; c < 15; ++c)
    cols.push_back({std::string(engine::spec(kColumnAttr[std::size_t(c)]).name), ColumnKind::Discrete, 0, 0,
                    c < 11 ? kTouchValues : kNeighbourValues, {}});
  return cols;
}

Point toPoint(const engine::SegmentAttributes& s) {
  Point p(15, 0);
  for (int c = 0; c < 8; ++c) p[std::size_t(c)] = std::clamp(s.number(kColumnAttr[std::size_t(c)]), 0.0, 400.0);
  p[kPairColumn] = pairIndex(std::clamp(s.strkn, 1, kPairSide), std::clamp(s.nth, 1, kPairSide));
  for (int c = 9; c < 11; ++c) {
    const engine::Touch& t = s.touch(kColumnAttr[std::size_t(c)]);
    p[std::size_t(c)] = t.touches ? int(t.code) * 3 + int(t.part) : kTouchValues - 1;
  }
  for (int c = 11; c < 15; ++c) {
    const auto n = s.neighbour(kColumnAttr[std::size_t(c)]);
    p[std::size_t(c)] = n ? int(*n) : kNeighbourValues - 1;
  }
  return p;
}

engine::SegmentAttributes toSegment(SegmentCode group, const Point& p) {
  engine::SegmentAttributes s;
  s.input = group;
  for (int c = 0; c < 8; ++c) setNumber(s, kColumnAttr[std::size_t(c)], p[std::size_t(c)]);
  const int pair = int(p[kPairColumn]);
  s.strkn = pair / kPairSide + 1;
  s.nth = pair % kPairSide + 1;
  for (int c = 9; c < 11; ++c) {
    const int v = int(p[std::size_t(c)]);
    engine::Touch t;
    if (v < kTouchValues - 1) t = {true, SegmentCode(v / 3), engine::Part(v % 3), -1};
    (c == 9 ? s.head : s.tail) = t;
  }
  std::optional<SegmentCode>* nb[4] = {&s.before1, &s.next1, &s.before2, &s.next2};
  for (int c = 11; c < 15; ++c) {
    const int v = int(p[std::size_t(c)]);
    *nb[c - 11] = v < kNeighbourValues - 1 ? std::optional<SegmentCode>(SegmentCode(v)) : std::nullopt;
  }
  return s;
}

namespace {

bool isReal(Attr a) { return engine::spec(a).type == engine::AttrType::Real; }
bool isInteger(Attr a) { return engine::spec(a).type == engine::AttrType::Integer; }

// The cell's condition with the atoms we cannot treat exactly removed (read
// as true): relational comparisons that involve a Real attribute.
grids::Condition exactPart(const grids::Cell& cell, Attr column, bool& approximated) {
  grids::Condition c = cell.condition;
  for (grids::Conjunction& conj : c.alternatives) {
    auto& atoms = conj.atoms;
    atoms.erase(std::remove_if(atoms.begin(), atoms.end(),
                               [&](const grids::Atom& a) {
                                 const auto* cmp = std::get_if<grids::Comparison>(&a.term);
                                 const bool drop = cmp && cmp->attribute &&
                                                   (isReal(column) || !isInteger(*cmp->attribute));
                                 approximated = approximated || drop;
                                 return drop;
                               }),
                atoms.end());
  }
  return c;
}

}  // namespace

Table groupTable(const grids::Grid& grid, SegmentCode group, const ValidationOptions& options,
                 std::vector<int>& rowIndex, std::vector<int>* approximatedRows) {
  Table t;
  t.columns = gridColumns(options);
  rowIndex.clear();
  engine::SegmentAttributes probe;
  probe.input = group;
  std::vector<const grids::Row*> rows;
  for (std::size_t r = 0; r < grid.rows.size(); ++r) {
    const grids::Cell& in = grid.rows[r].cell(Attr::INPUT);
    if (in.valid && grids::holds(in.condition, Attr::INPUT, probe)) {
      rows.push_back(&grid.rows[r]);
      rowIndex.push_back(int(r));
    }
  }
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const grids::Row& row = *rows[i];
    TableRule rule;
    rule.id = row.id;
    rule.conclusion = row.style;
    rule.cells.resize(t.columns.size());
    bool approx = false, invalid = false;
    for (const grids::Cell& cell : row.cells) invalid = invalid || !cell.valid;
    if (invalid) {  // a cell that failed to parse never holds (evaluator.h)
      for (std::size_t c = 0; c < t.columns.size(); ++c) {
        rule.cells[c].any = false;
        if (t.columns[c].kind == ColumnKind::Discrete)
          rule.cells[c].bits.assign(std::size_t((t.columns[c].size + 63) / 64), 0);
      }
      t.rules.push_back(std::move(rule));
      continue;
    }
    // Real columns: atoms from this group's constants in that column.
    for (int c = 0; c < 8; ++c) {
      const Attr a = kColumnAttr[std::size_t(c)];
      const grids::Cell& cell = row.cell(a);
      if (cell.condition.isDontCare()) continue;
      const grids::Condition cond = exactPart(cell, a, approx);
      std::vector<double> k = {0, 400};
      for (const grids::Row* other : rows)
        for (const grids::Conjunction& conj : other->cell(a).condition.alternatives)
          for (const grids::Atom& atom : conj.atoms)
            if (const auto* cmp = std::get_if<grids::Comparison>(&atom.term); cmp && !cmp->attribute &&
                cmp->number > 0 && cmp->number < 400)
              k.push_back(cmp->number);
      std::sort(k.begin(), k.end());
      k.erase(std::unique(k.begin(), k.end()), k.end());
      const int atoms = int(k.size()) * 2 - 1;
      auto value = [&](int atom) { return atom % 2 == 0 ? k[std::size_t(atom / 2)] : (k[std::size_t(atom / 2)] + k[std::size_t(atom / 2 + 1)]) / 2; };
      CellSet set;
      set.any = false;
      engine::SegmentAttributes s = probe;
      int runStart = -1;
      for (int atom = 0; atom <= atoms; ++atom) {
        bool h = false;
        if (atom < atoms) {
          setNumber(s, a, value(atom));
          h = grids::holds(cond, a, s);
        }
        if (h && runStart < 0) runStart = atom;
        if (!h && runStart >= 0) {
          const int lo = runStart, hi = atom - 1;
          set.intervals.push_back({k[std::size_t(lo / 2)], k[std::size_t((hi + 1) / 2)], lo % 2 == 1, hi % 2 == 1});
          runStart = -1;
        }
      }
      if (set.intervals.size() == 1 && set.intervals[0] == Interval{0, 400, false, false}) set = CellSet{};
      rule.cells[std::size_t(c)] = std::move(set);
    }
    // STRKN x NTH, enumerated exactly (64 x 64 points).
    {
      const grids::Cell& sc = row.cell(Attr::STRKN);
      const grids::Cell& nc = row.cell(Attr::NTH);
      if (!sc.condition.isDontCare() || !nc.condition.isDontCare()) {
        const grids::Condition scond = exactPart(sc, Attr::STRKN, approx);
        const grids::Condition ncond = exactPart(nc, Attr::NTH, approx);
        CellSet set;
        set.any = false;
        set.bits.assign(std::size_t(kPairSide * kPairSide / 64), 0);
        engine::SegmentAttributes s = probe;
        for (int sv = 1; sv <= kPairSide; ++sv)
          for (int nv = 1; nv <= kPairSide; ++nv) {
            s.strkn = sv, s.nth = nv;
            if (grids::holds(scond, Attr::STRKN, s) && grids::holds(ncond, Attr::NTH, s))
              set.bits[std::size_t(pairIndex(sv, nv) / 64)] |= std::uint64_t(1) << (pairIndex(sv, nv) % 64);
          }
        rule.cells[kPairColumn] = std::move(set);
      }
    }
    // Symbolic columns, enumerated.
    for (int c = 9; c < 15; ++c) {
      const Attr a = kColumnAttr[std::size_t(c)];
      const grids::Cell& cell = row.cell(a);
      if (cell.condition.isDontCare()) continue;
      const int size = t.columns[std::size_t(c)].size;
      CellSet set;
      set.any = false;
      set.bits.assign(1, 0);
      for (int v = 0; v < size; ++v) {
        Point p = toPoint(probe);
        p[std::size_t(c)] = v;
        if (grids::holds(cell.condition, a, toSegment(group, p))) set.bits[0] |= std::uint64_t(1) << v;
      }
      rule.cells[std::size_t(c)] = std::move(set);
    }
    if (approx && approximatedRows) approximatedRows->push_back(rowIndex[i]);
    t.rules.push_back(std::move(rule));
  }
  return t;
}

std::string regionText(const Box& box, const ValidationOptions& options) {
  std::string out;
  auto add = [&out](const std::string& s) { out += (out.empty() ? "" : " ") + s; };
  for (std::size_t c = 0; c < box.columns.size() && c < 15; ++c) {
    const CellSet& set = box.columns[c];
    if (set.any) continue;
    if (c < 8) {
      std::string iv;
      for (const Interval& i : set.intervals)
        iv += (iv.empty() ? "" : " or ") +
              (i.lo == i.hi ? "{" + number(i.lo) + "}"
                            : std::string(i.loOpen ? "(" : "[") + number(i.lo) + ".." + number(i.hi) + (i.hiOpen ? ")" : "]"));
      add(std::string(engine::spec(kColumnAttr[c]).name) + " " + (iv.empty() ? "{}" : iv));
    } else if (c == kPairColumn) {
      const auto pieces = pairPieces(set, options);
      if (pieces.size() == 1) add(pieceText(pieces[0]));
      else {
        std::string p;
        for (const PairPiece& x : pieces) p += (p.empty() ? "" : " | ") + pieceText(x);
        add("{" + p + "}");
      }
    } else {
      const auto in = members(int(c), set.bits, false), outm = members(int(c), set.bits, true);
      std::string list;
      const bool neg = outm.size() < in.size() && !outm.empty();
      for (const std::string& m : neg ? outm : in) list += (list.empty() ? "" : ", ") + m;
      add(std::string(engine::spec(kColumnAttr[c]).name) + (neg ? " not {" : " {") + list + "}");
    }
  }
  return out.empty() ? "(everything)" : out;
}

std::string segmentText(const engine::SegmentAttributes& s) {
  std::string out;
  for (const engine::AttributeSpec& a : engine::kAttributeSchema) {
    if (!out.empty()) out += ' ';
    out += std::string(a.name) + "=";
    out += (a.type == engine::AttrType::Real || a.type == engine::AttrType::Integer) ? number(s.number(a.id)) : s.symbol(a.id);
  }
  return out;
}

}  // namespace bifa::validation
