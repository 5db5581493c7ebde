// Exact overlap / gap / subsumption analysis of a decision table (issue 5;
// seed 000 §2.3: rules "mutually exclusive" and "complete").
//
// Calvanese et al. (BPM 2016) sweep one column at a time over the interval
// end points of all rules. We do the same thing in a different order: a
// kd-tree over the domain whose cuts are rule boundaries, chosen per cell so
// that few rules straddle the cut (the decision tree that generated a table
// is recovered, roughly). A cell stops being cut when every rule that meets
// it covers it whole (all its points see the same rule set) or when no rule
// meets it (a gap). Cost ~ (number of cells) x (rules per cell): on tree-like
// tables that is close to n log n, where the all-pairs sweep is n^2.
//
// Real columns are handled in "atom" space: with the sorted constants
// c0 < ... < ck-1 of that column (all interval ends plus min and max), atom
// 2i is the point ci and atom 2i+1 the open interval (ci, ci+1). Every cell
// condition is a union of atoms, so integer ranges of atoms are exact.
#include "bifa/validation/table.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <tuple>

namespace bifa::validation {

namespace {

using Words = std::vector<std::uint64_t>;
struct Range {
  int lo = 0, hi = 0;  // inclusive atom indices
};

int wordCount(int size) { return (size + 63) / 64; }
bool anyBit(const Words& w) {
  for (std::uint64_t x : w)
    if (x) return true;
  return false;
}
int firstBit(const Words& w) {
  for (std::size_t i = 0; i < w.size(); ++i)
    if (w[i]) return int(i * 64) + __builtin_ctzll(w[i]);
  return -1;
}

struct RealColumn {
  std::vector<double> constants;  // sorted, unique, includes min and max
  int atoms() const { return int(constants.size()) * 2 - 1; }
  // Atom of a value inside [min, max].
  int atomOf(double v) const {
    const auto it = std::lower_bound(constants.begin(), constants.end(), v);
    const int i = int(it - constants.begin());
    if (it != constants.end() && *it == v) return 2 * i;
    return 2 * (i - 1) + 1;
  }
  double valueOf(int atom) const {
    if (atom % 2 == 0) return constants[std::size_t(atom / 2)];
    const double a = constants[std::size_t(atom / 2)], b = constants[std::size_t(atom / 2 + 1)];
    // Prefer a round number inside the open interval: easier to read in a witness.
    const double mid = (a + b) / 2;
    const double r = std::round(mid);
    return (r > a && r < b) ? r : mid;
  }
};

// The table with every cell in atom / bit form; empty rules removed.
struct Prepared {
  const Table* table = nullptr;
  std::vector<int> slot;          // column -> index in real or discrete arrays
  std::vector<RealColumn> real;   // per Real column
  std::vector<Words> domain;      // per Discrete column: admissible values
  std::vector<int> realColumns, discreteColumns;  // column indices
  // [rule][real column] merged ranges; [rule][discrete column] bits.
  std::vector<std::vector<std::vector<Range>>> ranges;
  std::vector<std::vector<Words>> bits;
  std::vector<int> live;  // rules with a non-empty region
};

std::vector<Range> toRanges(const RealColumn& rc, const Column& col, const CellSet& cell) {
  std::vector<Range> out;
  if (cell.any) {
    out.push_back({0, rc.atoms() - 1});
    return out;
  }
  for (const Interval& iv : cell.intervals) {
    double lo = iv.lo, hi = iv.hi;
    bool loOpen = iv.loOpen, hiOpen = iv.hiOpen;
    // Shield us from out-of-domain bounds: clip to [min, max].
    if (lo < col.min) lo = col.min, loOpen = false;
    if (hi > col.max) hi = col.max, hiOpen = false;
    if (lo > hi || std::isnan(lo) || std::isnan(hi)) continue;
    int a = rc.atomOf(lo), b = rc.atomOf(hi);
    if (loOpen) ++a;
    if (hiOpen) --b;
    if (a <= b) out.push_back({a, b});
  }
  std::sort(out.begin(), out.end(), [](const Range& x, const Range& y) { return x.lo < y.lo; });
  std::vector<Range> merged;
  for (const Range& r : out) {
    if (!merged.empty() && r.lo <= merged.back().hi + 1) merged.back().hi = std::max(merged.back().hi, r.hi);
    else merged.push_back(r);
  }
  return merged;
}

Prepared prepare(const Table& t) {
  Prepared p;
  p.table = &t;
  p.slot.assign(t.columns.size(), -1);
  for (std::size_t c = 0; c < t.columns.size(); ++c) {
    const Column& col = t.columns[c];
    if (col.kind == ColumnKind::Real) {
      p.slot[c] = int(p.real.size());
      p.realColumns.push_back(int(c));
      RealColumn rc;
      rc.constants = {col.min, col.max};
      for (const TableRule& r : t.rules)
        if (c < r.cells.size() && !r.cells[c].any)
          for (const Interval& iv : r.cells[c].intervals) {
            if (iv.lo > col.min && iv.lo < col.max) rc.constants.push_back(iv.lo);
            if (iv.hi > col.min && iv.hi < col.max) rc.constants.push_back(iv.hi);
          }
      std::sort(rc.constants.begin(), rc.constants.end());
      rc.constants.erase(std::unique(rc.constants.begin(), rc.constants.end()), rc.constants.end());
      p.real.push_back(std::move(rc));
    } else {
      p.slot[c] = int(p.domain.size());
      p.discreteColumns.push_back(int(c));
      Words d(std::size_t(wordCount(col.size)), 0);
      for (int v = 0; v < col.size; ++v) d[std::size_t(v / 64)] |= std::uint64_t(1) << (v % 64);
      if (col.admissible.size() == d.size())
        for (std::size_t i = 0; i < d.size(); ++i) d[i] &= col.admissible[i];
      p.domain.push_back(std::move(d));
    }
  }
  p.ranges.resize(t.rules.size());
  p.bits.resize(t.rules.size());
  for (std::size_t r = 0; r < t.rules.size(); ++r) {
    const TableRule& rule = t.rules[r];
    bool empty = false;
    for (std::size_t k = 0; k < p.realColumns.size(); ++k) {
      const std::size_t c = std::size_t(p.realColumns[k]);
      const CellSet any;
      const CellSet& cell = c < rule.cells.size() ? rule.cells[c] : any;
      p.ranges[r].push_back(toRanges(p.real[k], t.columns[c], cell));
      empty = empty || p.ranges[r].back().empty();
    }
    for (std::size_t k = 0; k < p.discreteColumns.size(); ++k) {
      const std::size_t c = std::size_t(p.discreteColumns[k]);
      Words w = p.domain[k];
      if (c < rule.cells.size() && !rule.cells[c].any && rule.cells[c].bits.size() == w.size())
        for (std::size_t i = 0; i < w.size(); ++i) w[i] &= rule.cells[c].bits[i];
      empty = empty || !anyBit(w);
      p.bits[r].push_back(std::move(w));
    }
    if (!empty) p.live.push_back(int(r));
  }
  return p;
}

// A kd-tree cell: per Real column an atom range, per Discrete column a bitset.
struct Cell {
  std::vector<Range> range;
  std::vector<Words> bits;
  std::vector<int> rules;  // rules meeting the cell, ascending
};

bool meetsReal(const std::vector<Range>& rs, int lo, int hi) {
  for (const Range& r : rs)
    if (r.lo <= hi && r.hi >= lo) return true;
  return false;
}
bool coversReal(const std::vector<Range>& rs, int lo, int hi) {
  for (const Range& r : rs)
    if (r.lo <= lo && r.hi >= hi) return true;
  return false;
}
bool meetsBits(const Words& r, const Words& b) {
  for (std::size_t i = 0; i < b.size(); ++i)
    if (r[i] & b[i]) return true;
  return false;
}
bool coversBits(const Words& r, const Words& b) {
  for (std::size_t i = 0; i < b.size(); ++i)
    if (b[i] & ~r[i]) return false;
  return true;
}

Point witnessOf(const Prepared& p, const Cell& cell) {
  Point w(p.table->columns.size(), 0);
  for (std::size_t k = 0; k < p.realColumns.size(); ++k)
    w[std::size_t(p.realColumns[k])] = p.real[k].valueOf(cell.range[k].lo);
  for (std::size_t k = 0; k < p.discreteColumns.size(); ++k)
    w[std::size_t(p.discreteColumns[k])] = firstBit(cell.bits[k]);
  return w;
}

// Atom range of a Real column -> an interval in value terms.
Interval intervalOf(const RealColumn& rc, const Range& r) {
  Interval iv;
  iv.lo = rc.constants[std::size_t(r.lo / 2)];
  iv.loOpen = r.lo % 2 == 1;
  iv.hi = rc.constants[std::size_t((r.hi + 1) / 2)];
  iv.hiOpen = r.hi % 2 == 1;
  return iv;
}

CellSet realSet(const RealColumn& rc, const std::vector<Range>& rs) {
  CellSet s;
  if (rs.size() == 1 && rs[0].lo == 0 && rs[0].hi == rc.atoms() - 1) return s;
  s.any = false;
  for (const Range& r : rs) s.intervals.push_back(intervalOf(rc, r));
  return s;
}
CellSet bitSet(const Words& domain, const Words& bits) {
  CellSet s;
  if (bits == domain) return s;
  s.any = false;
  s.bits = bits;
  return s;
}

std::vector<Range> intersect(const std::vector<Range>& a, const std::vector<Range>& b) {
  std::vector<Range> out;
  for (const Range& x : a)
    for (const Range& y : b) {
      const int lo = std::max(x.lo, y.lo), hi = std::min(x.hi, y.hi);
      if (lo <= hi) out.push_back({lo, hi});
    }
  std::sort(out.begin(), out.end(), [](const Range& x, const Range& y) { return x.lo < y.lo; });
  return out;
}

// A gap box in atom form, for merging.
struct AtomBox {
  std::vector<Range> range;
  std::vector<Words> bits;
};

std::string keyWithout(const AtomBox& b, int skipReal, int skipDisc) {
  std::string k;
  auto put = [&k](std::uint64_t v) { k.append(reinterpret_cast<const char*>(&v), sizeof v); };
  for (std::size_t i = 0; i < b.range.size(); ++i)
    if (int(i) != skipReal) put(std::uint64_t(b.range[i].lo) << 32 | std::uint32_t(b.range[i].hi));
  for (std::size_t i = 0; i < b.bits.size(); ++i)
    if (int(i) != skipDisc)
      for (std::uint64_t w : b.bits[i]) put(w);
  return k;
}

// Merge boxes that agree on all columns but one and are adjacent (Real) or
// arbitrary (Discrete) on that one; repeat until nothing changes. The union
// is unchanged (the boxes are disjoint kd cells), only the count drops.
std::vector<AtomBox> mergeBoxes(std::vector<AtomBox> boxes) {
  for (int pass = 0; pass < 16; ++pass) {
    bool changed = false;
    const std::size_t nr = boxes.empty() ? 0 : boxes[0].range.size();
    const std::size_t nd = boxes.empty() ? 0 : boxes[0].bits.size();
    for (std::size_t c = 0; c < nr + nd; ++c) {
      const bool isReal = c < nr;
      std::map<std::string, std::vector<std::size_t>> groups;
      for (std::size_t i = 0; i < boxes.size(); ++i)
        groups[keyWithout(boxes[i], isReal ? int(c) : -1, isReal ? -1 : int(c - nr))].push_back(i);
      std::vector<AtomBox> next;
      for (auto& [key, idx] : groups) {
        if (idx.size() == 1) {
          next.push_back(std::move(boxes[idx[0]]));
          continue;
        }
        if (isReal) {
          std::sort(idx.begin(), idx.end(),
                    [&](std::size_t a, std::size_t b) { return boxes[a].range[c].lo < boxes[b].range[c].lo; });
          AtomBox cur = boxes[idx[0]];
          for (std::size_t j = 1; j < idx.size(); ++j) {
            const AtomBox& b = boxes[idx[j]];
            if (b.range[c].lo <= cur.range[c].hi + 1) {
              cur.range[c].hi = std::max(cur.range[c].hi, b.range[c].hi);
              changed = true;
            } else {
              next.push_back(std::move(cur));
              cur = b;
            }
          }
          next.push_back(std::move(cur));
        } else {
          AtomBox cur = boxes[idx[0]];
          for (std::size_t j = 1; j < idx.size(); ++j)
            for (std::size_t w = 0; w < cur.bits[c - nr].size(); ++w) cur.bits[c - nr][w] |= boxes[idx[j]].bits[c - nr][w];
          changed = true;
          next.push_back(std::move(cur));
        }
      }
      boxes = std::move(next);
    }
    if (!changed) break;
  }
  return boxes;
}

bool rangesInside(const std::vector<Range>& inner, const std::vector<Range>& outer) {
  for (const Range& r : inner)
    if (!coversReal(outer, r.lo, r.hi)) return false;
  return true;
}

class Partitioner {
 public:
  Partitioner(const Prepared& p, const AnalysisOptions& o) : m_p(p), m_options(o) {}
  // Partition mode (partitionTable): every leaf is kept with its rule set,
  // covered leaves and gaps alike, and a cell met by one rule that does not
  // cover it is cut like any other instead of being complemented.
  Partitioner(const Prepared& p, const AnalysisOptions& o, const std::function<int(const std::vector<int>&)>& classOf,
              std::size_t maxLeaves)
      : m_p(p), m_options(o), m_classOf(&classOf), m_maxLeaves(maxLeaves) {}

  void run(TableAnalysis& out) {
    Cell root;
    for (const RealColumn& rc : m_p.real) root.range.push_back({0, rc.atoms() - 1});
    root.bits = m_p.domain;
    root.rules = m_p.live;
    // Explicit stack: the kd-tree can be deep on adversarial tables.
    std::vector<Cell> stack;
    stack.push_back(std::move(root));
    while (!stack.empty() && !m_stop) {
      Cell cell = std::move(stack.back());
      stack.pop_back();
      ++out.cells;
      visit(std::move(cell), stack);
    }
    out.truncated = out.truncated || m_stop;
  }

  std::map<std::vector<int>, Point> leafSets;
  std::vector<AtomBox> gapBoxes;
  std::map<int, std::vector<AtomBox>> classLeaves;  // partition mode: leaves by class

 private:
  void addLeaf(const Cell& c) {
    const int cls = (*m_classOf)(c.rules);
    if (cls < 0) return;
    classLeaves[cls].push_back({c.range, c.bits});
    if (++m_leaves > m_maxLeaves) m_stop = true;
  }

  void addGap(const Cell& c) {
    if (!m_options.gaps) return;
    gapBoxes.push_back({c.range, c.bits});
    if (gapBoxes.size() > m_options.maxGapBoxes * 4) m_stop = true;
  }

  void visit(Cell cell, std::vector<Cell>& stack) {
    const std::size_t nr = m_p.real.size(), nd = m_p.domain.size();
    if (cell.rules.empty()) {
      if (m_classOf) addLeaf(cell);
      else addGap(cell);
      return;
    }
    // Which rules cover the cell whole?
    bool allCover = true, someCover = false;
    for (int r : cell.rules) {
      bool covers = true;
      for (std::size_t k = 0; k < nr && covers; ++k)
        covers = coversReal(m_p.ranges[std::size_t(r)][k], cell.range[k].lo, cell.range[k].hi);
      for (std::size_t k = 0; k < nd && covers; ++k) covers = coversBits(m_p.bits[std::size_t(r)][k], cell.bits[k]);
      allCover = allCover && covers;
      someCover = someCover || covers;
    }
    if (allCover && m_classOf) {
      addLeaf(cell);
      return;
    }
    if (m_classOf) {
      // A rule that meets the cell but does not cover it has a boundary
      // inside it, so split always finds a cut.
      split(std::move(cell), stack);
      return;
    }
    if (allCover) {
      if (cell.rules.size() >= 2 && m_options.overlaps) {
        leafSets.emplace(cell.rules, witnessOf(m_p, cell));
        if (leafSets.size() > m_options.maxOverlapSets * 4) m_stop = true;
      }
      return;
    }
    if (someCover && !m_options.overlaps) return;  // covered: no gap below
    if (cell.rules.size() == 1) {
      complementGaps(cell);
      return;
    }
    split(std::move(cell), stack);
  }

  // Cell minus the one rule meeting it, as disjoint boxes (column by column).
  void complementGaps(const Cell& cell) {
    if (!m_options.gaps) return;
    complementFrom(cell, 0);
  }
  void complementFrom(const Cell& cell, std::size_t firstReal) {
    // Same as complementGaps, columns before firstReal already inside the rule.
    const int r = cell.rules[0];
    Cell prefix = cell;
    prefix.rules.clear();
    for (std::size_t k = firstReal; k < m_p.real.size(); ++k) {
      const auto& rs = m_p.ranges[std::size_t(r)][k];
      int at = cell.range[k].lo;
      for (const Range& x : rs) {
        if (x.hi < cell.range[k].lo || x.lo > cell.range[k].hi) continue;
        if (x.lo > at) {
          Cell g = prefix;
          g.range[k] = {at, x.lo - 1};
          addGap(g);
        }
        at = std::max(at, x.hi + 1);
      }
      if (at <= cell.range[k].hi) {
        Cell g = prefix;
        g.range[k] = {at, cell.range[k].hi};
        addGap(g);
      }
      const auto inside = intersect(rs, {cell.range[k]});
      if (inside.size() != 1) {
        for (const Range& x : inside) {
          Cell sub = prefix;
          sub.range[k] = x;
          sub.rules = {r};
          complementFrom(sub, k + 1);
        }
        return;
      }
      prefix.range[k] = inside[0];
    }
    complementDiscrete(prefix, r, 0);
  }
  void complementDiscrete(Cell prefix, int r, std::size_t first) {
    for (std::size_t k = first; k < m_p.domain.size(); ++k) {
      const Words& rb = m_p.bits[std::size_t(r)][k];
      Words out = prefix.bits[k], in = prefix.bits[k];
      for (std::size_t i = 0; i < out.size(); ++i) out[i] &= ~rb[i], in[i] &= rb[i];
      if (anyBit(out)) {
        Cell g = prefix;
        g.bits[k] = out;
        addGap(g);
      }
      prefix.bits[k] = in;
    }
  }

  void split(Cell cell, std::vector<Cell>& stack) {
    const std::size_t nr = m_p.real.size(), nd = m_p.domain.size();
    const std::size_t n = cell.rules.size();
    // Best cut: fewest rules on both sides counted together, plus the larger
    // side (so a balanced cut beats one that peels off a single rule).
    std::size_t bestScore = SIZE_MAX;
    int bestReal = -1, bestCut = 0, bestDisc = -1;
    Words bestSet;
    std::vector<int> starts, ends, cuts;
    for (std::size_t k = 0; k < nr; ++k) {
      const int lo = cell.range[k].lo, hi = cell.range[k].hi;
      if (lo == hi) continue;
      starts.clear(), ends.clear(), cuts.clear();
      for (int r : cell.rules) {
        const auto& rs = m_p.ranges[std::size_t(r)][k];
        int a = INT32_MAX, b = INT32_MIN;
        for (const Range& x : rs) {
          if (x.hi < lo || x.lo > hi) continue;
          const int xa = std::max(x.lo, lo), xb = std::min(x.hi, hi);
          if (xa > lo) cuts.push_back(xa);
          if (xb < hi) cuts.push_back(xb + 1);
          a = std::min(a, xa), b = std::max(b, xb);
        }
        starts.push_back(a), ends.push_back(b);
      }
      if (cuts.empty()) continue;
      std::sort(starts.begin(), starts.end());
      std::sort(ends.begin(), ends.end());
      std::sort(cuts.begin(), cuts.end());
      cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
      std::size_t si = 0, ei = 0;
      for (int x : cuts) {
        while (si < n && starts[si] < x) ++si;
        while (ei < n && ends[ei] < x) ++ei;
        const std::size_t left = si, right = n - ei;
        const std::size_t score = left + right + std::max(left, right);
        if (score < bestScore) bestScore = score, bestReal = int(k), bestCut = x, bestDisc = -1;
      }
    }
    for (std::size_t k = 0; k < nd; ++k) {
      int tried = 0;
      std::vector<Words> seen;
      for (int r : cell.rules) {
        if (tried >= 8) break;
        const Words& rb = m_p.bits[std::size_t(r)][k];
        Words s = cell.bits[k];
        for (std::size_t i = 0; i < s.size(); ++i) s[i] &= rb[i];
        if (s == cell.bits[k] || std::find(seen.begin(), seen.end(), s) != seen.end()) continue;
        seen.push_back(s);
        ++tried;
        std::size_t left = 0, right = 0;
        Words rest = cell.bits[k];
        for (std::size_t i = 0; i < rest.size(); ++i) rest[i] &= ~s[i];
        for (int q : cell.rules) {
          left += meetsBits(m_p.bits[std::size_t(q)][k], s);
          right += meetsBits(m_p.bits[std::size_t(q)][k], rest);
        }
        const std::size_t score = left + right + std::max(left, right);
        if (score < bestScore) bestScore = score, bestReal = -1, bestDisc = int(k), bestSet = s;
      }
    }
    const std::vector<int> parentRules = std::move(cell.rules);
    Cell a = cell, b = std::move(cell);
    a.rules.clear(), b.rules.clear();
    if (bestReal >= 0) {
      const std::size_t k = std::size_t(bestReal);
      a.range[k].hi = bestCut - 1;
      b.range[k].lo = bestCut;
      for (int r : parentRules) {
        const auto& rs = m_p.ranges[std::size_t(r)][k];
        if (meetsReal(rs, a.range[k].lo, a.range[k].hi)) a.rules.push_back(r);
        if (meetsReal(rs, b.range[k].lo, b.range[k].hi)) b.rules.push_back(r);
      }
    } else {
      const std::size_t k = std::size_t(bestDisc);
      for (std::size_t i = 0; i < bestSet.size(); ++i) b.bits[k][i] &= ~bestSet[i];
      a.bits[k] = bestSet;
      for (int r : parentRules) {
        if (meetsBits(m_p.bits[std::size_t(r)][k], a.bits[k])) a.rules.push_back(r);
        if (meetsBits(m_p.bits[std::size_t(r)][k], b.bits[k])) b.rules.push_back(r);
      }
    }
    stack.push_back(std::move(b));
    stack.push_back(std::move(a));
  }
 private:
  const Prepared& m_p;
  const AnalysisOptions& m_options;
  const std::function<int(const std::vector<int>&)>* m_classOf = nullptr;
  std::size_t m_maxLeaves = 0, m_leaves = 0;
  bool m_stop = false;
};

}  // namespace

TableAnalysis analyzeTable(const Table& table, const AnalysisOptions& options) {
  TableAnalysis out;
  const Prepared p = prepare(table);
  {
    std::vector<bool> live(table.rules.size(), false);
    for (int r : p.live) live[std::size_t(r)] = true;
    for (std::size_t r = 0; r < table.rules.size(); ++r) {
      if (!live[r]) {
        out.emptyRules.push_back(int(r));
        continue;
      }
      bool full = true;
      for (std::size_t k = 0; k < p.real.size() && full; ++k)
        full = coversReal(p.ranges[r][k], 0, p.real[k].atoms() - 1);
      for (std::size_t k = 0; k < p.domain.size() && full; ++k) full = coversBits(p.bits[r][k], p.domain[k]);
      if (full) out.fullRules.push_back(int(r));
    }
  }
  Partitioner part(p, options);
  part.run(out);

  // Maximal sets: a leaf set is reported unless a larger leaf set contains it.
  // Supersets are seen first (size descending), so checking against the
  // accepted ones suffices (containment is transitive).
  std::vector<std::pair<const std::vector<int>*, const Point*>> sets;
  for (const auto& [rules, w] : part.leafSets) sets.push_back({&rules, &w});
  std::stable_sort(sets.begin(), sets.end(), [](const auto& a, const auto& b) { return a.first->size() > b.first->size(); });
  std::vector<std::vector<std::size_t>> byRule(table.rules.size());
  std::vector<std::size_t> accepted;
  for (std::size_t i = 0; i < sets.size(); ++i) {
    const std::vector<int>& s = *sets[i].first;
    bool dominated = false;
    for (std::size_t j : byRule[std::size_t(s[0])]) {
      const std::vector<int>& t = *sets[j].first;
      if (t.size() > s.size() && std::includes(t.begin(), t.end(), s.begin(), s.end())) {
        dominated = true;
        break;
      }
    }
    if (dominated) continue;
    accepted.push_back(i);
    for (int r : s) byRule[std::size_t(r)].push_back(i);
  }
  std::set<std::pair<int, int>> pairs;
  for (std::size_t i : accepted) {
    if (out.overlaps.size() >= options.maxOverlapSets) {
      out.truncated = true;
      break;
    }
    OverlapSet o;
    o.rules = *sets[i].first;
    o.witness = *sets[i].second;
    for (int r : o.rules) o.conflict = o.conflict || table.rules[std::size_t(r)].conclusion != table.rules[std::size_t(o.rules[0])].conclusion;
    for (std::size_t k = 0; k < p.real.size(); ++k) {
      std::vector<Range> acc = p.ranges[std::size_t(o.rules[0])][k];
      for (std::size_t m = 1; m < o.rules.size(); ++m) acc = intersect(acc, p.ranges[std::size_t(o.rules[m])][k]);
      o.shared.columns.resize(table.columns.size());
      o.shared.columns[std::size_t(p.realColumns[k])] = realSet(p.real[k], acc);
    }
    o.shared.columns.resize(table.columns.size());
    for (std::size_t k = 0; k < p.domain.size(); ++k) {
      Words acc = p.bits[std::size_t(o.rules[0])][k];
      for (int r : o.rules)
        for (std::size_t w = 0; w < acc.size(); ++w) acc[w] &= p.bits[std::size_t(r)][k][w];
      o.shared.columns[std::size_t(p.discreteColumns[k])] = bitSet(p.domain[k], acc);
    }
    if (options.subsumption && pairs.size() < 1000000)
      for (std::size_t a = 0; a < o.rules.size(); ++a)
        for (std::size_t b = a + 1; b < o.rules.size(); ++b) pairs.insert({o.rules[a], o.rules[b]});
    out.overlaps.push_back(std::move(o));
  }
  std::sort(out.overlaps.begin(), out.overlaps.end(), [](const OverlapSet& a, const OverlapSet& b) { return a.rules < b.rules; });

  for (const auto& [a, b] : pairs) {
    auto inside = [&](int i, int o) {
      for (std::size_t k = 0; k < p.real.size(); ++k)
        if (!rangesInside(p.ranges[std::size_t(i)][k], p.ranges[std::size_t(o)][k])) return false;
      for (std::size_t k = 0; k < p.domain.size(); ++k)
        if (!coversBits(p.bits[std::size_t(o)][k], p.bits[std::size_t(i)][k])) return false;
      return true;
    };
    const bool ab = inside(a, b), ba = inside(b, a);
    if (ab && ba) out.subsumptions.push_back({a, b, true});
    else if (ab) out.subsumptions.push_back({a, b, false});
    else if (ba) out.subsumptions.push_back({b, a, false});
  }
  std::sort(out.subsumptions.begin(), out.subsumptions.end(),
            [](const Subsumption& x, const Subsumption& y) { return std::pair(x.inner, x.outer) < std::pair(y.inner, y.outer); });

  std::vector<AtomBox> gaps = options.mergeGaps ? mergeBoxes(std::move(part.gapBoxes)) : std::move(part.gapBoxes);
  for (const AtomBox& g : gaps) {
    if (out.gaps.size() >= options.maxGapBoxes) {
      out.truncated = true;
      break;
    }
    GapBox box;
    box.box.columns.resize(table.columns.size());
    Cell c{g.range, g.bits, {}};
    box.witness = witnessOf(p, c);
    for (std::size_t k = 0; k < p.real.size(); ++k)
      box.box.columns[std::size_t(p.realColumns[k])] = realSet(p.real[k], {g.range[k]});
    for (std::size_t k = 0; k < p.domain.size(); ++k)
      box.box.columns[std::size_t(p.discreteColumns[k])] = bitSet(p.domain[k], g.bits[k]);
    out.gaps.push_back(std::move(box));
  }
  std::sort(out.gaps.begin(), out.gaps.end(), [](const GapBox& a, const GapBox& b) { return a.witness < b.witness; });
  return out;
}

Partition partitionTable(const Table& table, const std::function<int(const std::vector<int>&)>& classOf,
                         std::size_t maxRegions) {
  Partition out;
  const Prepared p = prepare(table);
  const AnalysisOptions options;
  Partitioner part(p, options, classOf, maxRegions * 4);
  TableAnalysis counts;
  part.run(counts);
  out.cells = counts.cells;
  out.truncated = counts.truncated;
  // Neighbouring leaves of one class merge into boxes, as gap boxes do; a
  // merged box is still a product of per-column sets, so its witness (the
  // first atom and value of each column) lies inside it.
  for (auto& [cls, leaves] : part.classLeaves) {
    for (const AtomBox& b : mergeBoxes(std::move(leaves))) {
      if (out.regions.size() >= maxRegions) {
        out.truncated = true;
        break;
      }
      Region region;
      region.cls = cls;
      region.box.columns.resize(table.columns.size());
      const Cell c{b.range, b.bits, {}};
      region.witness = witnessOf(p, c);
      for (std::size_t k = 0; k < p.real.size(); ++k)
        region.box.columns[std::size_t(p.realColumns[k])] = realSet(p.real[k], {b.range[k]});
      for (std::size_t k = 0; k < p.domain.size(); ++k)
        region.box.columns[std::size_t(p.discreteColumns[k])] = bitSet(p.domain[k], b.bits[k]);
      for (int r : p.live) {
        bool at = true;
        for (std::size_t k = 0; k < p.real.size() && at; ++k)
          at = meetsReal(p.ranges[std::size_t(r)][k], b.range[k].lo, b.range[k].lo);
        for (std::size_t k = 0; k < p.domain.size() && at; ++k) {
          const int v = firstBit(b.bits[k]);
          at = v >= 0 && (p.bits[std::size_t(r)][k][std::size_t(v) / 64] >> (v % 64) & 1U) != 0;
        }
        if (at) region.rules.push_back(r);
      }
      out.regions.push_back(std::move(region));
    }
  }
  std::sort(out.regions.begin(), out.regions.end(),
            [](const Region& a, const Region& b) { return std::tie(a.cls, a.witness) < std::tie(b.cls, b.witness); });
  return out;
}

namespace {

// The two sets of one column in atom / bit form over a shared atom space.
struct PairForm {
  RealColumn rc;
  std::vector<Range> a, b;
  Words domain, x, y;
};
PairForm pairForm(const Column& col, const CellSet& a, const CellSet& b) {
  PairForm f;
  if (col.kind == ColumnKind::Real) {
    f.rc.constants = {col.min, col.max};
    for (const CellSet* s : {&a, &b})
      if (!s->any)
        for (const Interval& iv : s->intervals) {
          if (iv.lo > col.min && iv.lo < col.max) f.rc.constants.push_back(iv.lo);
          if (iv.hi > col.min && iv.hi < col.max) f.rc.constants.push_back(iv.hi);
        }
    std::sort(f.rc.constants.begin(), f.rc.constants.end());
    f.rc.constants.erase(std::unique(f.rc.constants.begin(), f.rc.constants.end()), f.rc.constants.end());
    f.a = toRanges(f.rc, col, a);
    f.b = toRanges(f.rc, col, b);
  } else {
    f.domain.assign(std::size_t(wordCount(col.size)), 0);
    for (int v = 0; v < col.size; ++v) f.domain[std::size_t(v / 64)] |= std::uint64_t(1) << (v % 64);
    if (col.admissible.size() == f.domain.size())
      for (std::size_t i = 0; i < f.domain.size(); ++i) f.domain[i] &= col.admissible[i];
    f.x = f.domain, f.y = f.domain;
    if (!a.any && a.bits.size() == f.x.size())
      for (std::size_t i = 0; i < f.x.size(); ++i) f.x[i] &= a.bits[i];
    if (!b.any && b.bits.size() == f.y.size())
      for (std::size_t i = 0; i < f.y.size(); ++i) f.y[i] &= b.bits[i];
  }
  return f;
}

std::vector<Range> complementRanges(const std::vector<Range>& rs, int atoms) {
  std::vector<Range> out;
  int at = 0;
  for (const Range& r : rs) {
    if (r.lo > at) out.push_back({at, r.lo - 1});
    at = std::max(at, r.hi + 1);
  }
  if (at <= atoms - 1) out.push_back({at, atoms - 1});
  return out;
}

}  // namespace

CellSet intersectCells(const Column& col, const CellSet& a, const CellSet& b) {
  PairForm f = pairForm(col, a, b);
  if (col.kind == ColumnKind::Real) return realSet(f.rc, intersect(f.a, f.b));
  for (std::size_t i = 0; i < f.x.size(); ++i) f.x[i] &= f.y[i];
  return bitSet(f.domain, f.x);
}

CellSet subtractCells(const Column& col, const CellSet& a, const CellSet& b) {
  PairForm f = pairForm(col, a, b);
  if (col.kind == ColumnKind::Real) return realSet(f.rc, intersect(f.a, complementRanges(f.b, f.rc.atoms())));
  for (std::size_t i = 0; i < f.x.size(); ++i) f.x[i] &= ~f.y[i];
  return bitSet(f.domain, f.x);
}

bool isEmpty(const Column& col, const CellSet& set) {
  const PairForm f = pairForm(col, set, set);
  return col.kind == ColumnKind::Real ? f.a.empty() : !anyBit(f.x);
}

bool isSubset(const Column& col, const CellSet& a, const CellSet& b) {
  return isEmpty(col, subtractCells(col, a, b));
}

bool contains(const Column& column, const CellSet& set, double value) {
  if (column.kind == ColumnKind::Discrete) {
    const int v = int(value);
    if (v < 0 || v >= column.size) return false;
    if (column.admissible.size() == std::size_t(wordCount(column.size)) &&
        !(column.admissible[std::size_t(v / 64)] >> (v % 64) & 1))
      return false;
    if (set.any) return true;
    return std::size_t(v / 64) < set.bits.size() && (set.bits[std::size_t(v / 64)] >> (v % 64) & 1);
  }
  if (value < column.min || value > column.max) return false;
  if (set.any) return true;
  for (const Interval& iv : set.intervals) {
    const bool lo = iv.loOpen ? value > iv.lo : value >= iv.lo;
    const bool hi = iv.hiOpen ? value < iv.hi : value <= iv.hi;
    if (lo && hi) return true;
  }
  return false;
}

bool contains(const Table& table, const std::vector<CellSet>& region, const Point& point) {
  for (std::size_t c = 0; c < table.columns.size(); ++c) {
    const CellSet any;
    if (!contains(table.columns[c], c < region.size() ? region[c] : any, c < point.size() ? point[c] : 0)) return false;
  }
  return true;
}

}  // namespace bifa::validation
