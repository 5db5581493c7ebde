// Grid validation: findings per INPUT group (issue 5), corpus ranking and
// boundary sensitivity. Seed 000 §2.3: "we set the rules used in Chinese
// calligraphy mutually exclusive. Therefore, the same attribute state will
// not go to different conclusions" (overlaps) and "With complete rules, all
// situations can be inferred" (gaps).
#include "grid_table_p.h"

#include "bifa/grids/evaluator.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <tuple>

namespace bifa::validation {

using engine::Attr;
using engine::SegmentCode;
using namespace detail;

std::string_view toString(FindingKind k) {
  switch (k) {
    case FindingKind::Overlap: return "overlap";
    case FindingKind::Gap: return "gap";
    case FindingKind::Subsumption: return "subsumption";
    case FindingKind::AlwaysFalse: return "always-false";
    case FindingKind::AlwaysTrue: return "always-true";
    case FindingKind::Approximation: return "approximated";
    case FindingKind::InvalidRow: return "invalid-row";
  }
  return "?";
}

std::size_t ValidationReport::count(Severity s) const {
  return std::size_t(std::count_if(findings.begin(), findings.end(), [s](const Finding& f) { return f.severity == s; }));
}
std::size_t ValidationReport::count(FindingKind k) const {
  return std::size_t(std::count_if(findings.begin(), findings.end(), [k](const Finding& f) { return f.kind == k; }));
}

namespace {

std::vector<std::string> distinctStyles(const grids::Grid& g, const std::vector<int>& rows) {
  std::vector<std::string> out;
  for (int r : rows)
    if (std::find(out.begin(), out.end(), g.rows[std::size_t(r)].style) == out.end()) out.push_back(g.rows[std::size_t(r)].style);
  return out;
}

std::string joinIds(const std::vector<std::string>& ids) {
  std::string out;
  for (const std::string& id : ids) out += (out.empty() ? "" : ", ") + id;
  return out;
}

Box fullBox() { return Box{std::vector<CellSet>(15)}; }
Box ruleBox(const TableRule& r) { return Box{r.cells}; }

int severityRank(Severity s) { return s == Severity::Error ? 0 : s == Severity::Warning ? 1 : 2; }

}  // namespace

ValidationReport validateGrid(const grids::Grid& grid, const ValidationOptions& options) {
  ValidationReport report;
  report.gridName = grid.name;
  for (int gi = 0; gi < engine::kSegmentCodeCount; ++gi) {
    const SegmentCode group = SegmentCode(gi);
    std::vector<int> rowIndex, approx;
    const Table table = groupTable(grid, group, options, rowIndex, &approx);
    if (table.rules.empty()) continue;
    ++report.groups;
    const TableAnalysis a = analyzeTable(table, options.analysis);
    report.truncated = report.truncated || a.truncated;
    auto make = [&](FindingKind kind, Severity sev, std::string code, std::vector<int> localRules) {
      Finding f;
      f.kind = kind, f.severity = sev, f.code = std::move(code), f.group = group;
      for (int r : localRules) {
        f.rows.push_back(rowIndex[std::size_t(r)]);
        f.ruleIds.push_back(grid.rows[std::size_t(rowIndex[std::size_t(r)])].id);
      }
      f.styles = distinctStyles(grid, f.rows);
      return f;
    };
    for (int r : approx) {
      Finding f = make(FindingKind::Approximation, Severity::Info, "validation.approximated", {});
      f.rows = {r};
      f.ruleIds = {grid.rows[std::size_t(r)].id};
      f.styles = {grid.rows[std::size_t(r)].style};
      f.region = fullBox();
      f.message = "row " + f.ruleIds[0] + " compares a Real attribute with another attribute; that comparison is read "
                  "as true, so its overlaps are over- and its gaps under-reported";
      report.findings.push_back(std::move(f));
    }
    for (const OverlapSet& o : a.overlaps) {
      Finding f = make(FindingKind::Overlap, o.conflict ? Severity::Error : Severity::Warning,
                       o.conflict ? "validation.overlap.conflict" : "validation.overlap.same-style", o.rules);
      f.region = o.shared;
      f.regionText = regionText(o.shared, options);
      f.witness = toSegment(group, o.witness);
      f.message = std::string(engine::name(group)) + ": rows " + joinIds(f.ruleIds) + " all apply in " + f.regionText +
                  (o.conflict ? " with different styles" : " with the same style");
      report.findings.push_back(std::move(f));
    }
    for (const GapBox& g : a.gaps) {
      Finding f = make(FindingKind::Gap, Severity::Error, "validation.gap", {});
      f.region = g.box;
      f.regionText = regionText(g.box, options);
      f.witness = toSegment(group, g.witness);
      f.message = std::string(engine::name(group)) + ": no row applies in " + f.regionText;
      report.findings.push_back(std::move(f));
    }
    for (const Subsumption& s : a.subsumptions) {
      const TableRule& inner = table.rules[std::size_t(s.inner)];
      const TableRule& outer = table.rules[std::size_t(s.outer)];
      const bool same = inner.conclusion == outer.conclusion;
      Finding f = make(FindingKind::Subsumption, same ? Severity::Warning : Severity::Info,
                       s.equal ? "validation.equal-region" : (same ? "validation.redundant" : "validation.subsumed"),
                       {s.inner, s.outer});
      f.region = ruleBox(inner);
      f.regionText = regionText(f.region, options);
      f.message = s.equal ? "rows " + inner.id + " and " + outer.id + " have the same region"
                          : "row " + inner.id + "'s region lies inside row " + outer.id + "'s" +
                                (same ? " (same style: " + inner.id + " is redundant)" : " (" + outer.id + " is an exception's default)");
      report.findings.push_back(std::move(f));
    }
    for (int r : a.emptyRules) {
      const bool invalid = std::any_of(grid.rows[std::size_t(rowIndex[std::size_t(r)])].cells.begin(),
                                       grid.rows[std::size_t(rowIndex[std::size_t(r)])].cells.end(),
                                       [](const grids::Cell& c) { return !c.valid; });
      Finding f = make(invalid ? FindingKind::InvalidRow : FindingKind::AlwaysFalse, Severity::Warning,
                       invalid ? "validation.invalid-row" : "validation.always-false", {r});
      f.message = "row " + f.ruleIds[0] + (invalid ? " has a cell that does not parse; it never applies"
                                                   : "'s condition can never hold: the row never applies");
      report.findings.push_back(std::move(f));
    }
    for (int r : a.fullRules) {
      Finding f = make(FindingKind::AlwaysTrue, Severity::Info, "validation.always-true", {r});
      f.region = fullBox();
      f.regionText = "(everything)";
      f.message = "row " + f.ruleIds[0] + " applies to every " + std::string(engine::name(group)) +
                  (table.rules.size() > 1 ? ": every other row of the group overlaps it" : "");
      report.findings.push_back(std::move(f));
    }
  }
  std::stable_sort(report.findings.begin(), report.findings.end(), [](const Finding& x, const Finding& y) {
    return std::tuple(severityRank(x.severity), int(x.group), int(x.kind), x.rows) <
           std::tuple(severityRank(y.severity), int(y.group), int(y.kind), y.rows);
  });
  placeWitnesses(report, grid, nullptr, options);
  return report;
}

namespace {

// The typical value of a column without data: the middle of the set's first
// interval (a free coordinate sits at 200, not at 0), NULL for touches and
// neighbours, STRKN 12 / NTH 6 or the nearest admissible pair.
std::optional<double> defaultValue(const Column& col, const CellSet& set, int c) {
  if (col.kind == ColumnKind::Real) {
    if (set.any || set.intervals.empty()) return (col.min + col.max) / 2;
    const Interval& iv = set.intervals.front();
    const double lo = std::max(iv.lo, col.min), hi = std::min(iv.hi, col.max);
    const double mid = (lo + hi) / 2, r = std::round(mid);
    return contains(col, set, r) ? r : mid;
  }
  if (c == kPairColumn) {
    std::optional<double> best;
    int bestCost = 1 << 30;
    for (int strkn = 1; strkn <= kPairSide; ++strkn)
      for (int nth = 1; nth <= kPairSide; ++nth) {
        const int v = (strkn - 1) * kPairSide + nth - 1;
        const bool admissible = col.admissible.empty() || (col.admissible[std::size_t(v / 64)] >> (v % 64) & 1u);
        if (!admissible || !contains(col, set, v)) continue;
        const int cost = std::abs(strkn - 12) * 4 + std::abs(nth - 6);
        if (cost < bestCost) bestCost = cost, best = double(v);
      }
    return best;
  }
  const double null = double(col.size - 1);
  if (contains(col, set, null)) return null;
  return std::nullopt;
}

}  // namespace

void placeWitnesses(ValidationReport& report, const grids::Grid& grid, const std::vector<LabeledVector>* vectors,
                    const ValidationOptions& options) {
  const std::vector<Column> cols = gridColumns(options);
  Table shape;
  shape.columns = cols;
  std::vector<Point> points;
  if (vectors) {
    points.reserve(vectors->size());
    for (const LabeledVector& v : *vectors) points.push_back(toPoint(v.attributes));
  }
  for (Finding& f : report.findings) {
    if ((f.kind != FindingKind::Gap && f.kind != FindingKind::Overlap) || !f.witness ||
        f.region.columns.size() != cols.size())
      continue;
    // Rows of the group, and the rows the witness must meet exactly.
    std::vector<int> groupRows;
    for (std::size_t r = 0; r < grid.rows.size(); ++r) {
      const grids::Cell& in = grid.rows[r].cell(Attr::INPUT);
      engine::SegmentAttributes probe;
      probe.input = f.group;
      if (in.valid && grids::holds(in.condition, Attr::INPUT, probe)) groupRows.push_back(int(r));
    }
    std::vector<int> expected = f.kind == FindingKind::Gap ? std::vector<int>{} : f.rows;
    std::sort(expected.begin(), expected.end());
    auto exact = [&](const Point& p) {
      if (!contains(shape, f.region.columns, p)) return false;
      const engine::SegmentAttributes s = toSegment(f.group, p);
      std::vector<int> got;
      for (int r : groupRows)
        if (grids::rowMatches(grid.rows[std::size_t(r)], s)) got.push_back(r);
      return got == expected;
    };
    // The vectors of the group inside the region (their medians are typical).
    std::vector<const Point*> inside;
    for (std::size_t i = 0; i < points.size(); ++i)
      if ((*vectors)[i].attributes.input == f.group && contains(shape, f.region.columns, points[i])) inside.push_back(&points[i]);
    Point w = toPoint(*f.witness);
    if (!exact(w)) continue;  // keep a witness we cannot improve safely
    for (std::size_t c = 0; c < cols.size(); ++c) {
      std::vector<double> candidates;
      if (!inside.empty()) {
        std::vector<double> v;
        v.reserve(inside.size());
        for (const Point* p : inside) v.push_back((*p)[c]);
        std::sort(v.begin(), v.end());
        if (cols[c].kind == ColumnKind::Real) {
          candidates.push_back(v[(v.size() - 1) / 2]);  // lower median: a real value
        } else {
          // Most frequent value; ties go to the smaller value (deterministic).
          double mode = v.front();
          std::size_t best = 0;
          for (std::size_t i = 0; i < v.size();) {
            std::size_t j = i;
            while (j < v.size() && v[j] == v[i]) ++j;
            if (j - i > best) best = j - i, mode = v[i];
            i = j;
          }
          candidates.push_back(mode);
        }
      }
      if (const auto d = defaultValue(cols[c], f.region.columns[c], int(c))) candidates.push_back(*d);
      for (double value : candidates) {
        const double old = w[c];
        w[c] = value;
        if (exact(w)) break;
        w[c] = old;
      }
    }
    f.witness = toSegment(f.group, w);
  }
}

void rankByCorpus(ValidationReport& report, const std::vector<LabeledVector>& vectors, std::size_t maxExamples) {
  const std::vector<Column> cols = gridColumns();
  Table shape;
  shape.columns = cols;
  std::vector<Point> points;
  points.reserve(vectors.size());
  for (const LabeledVector& v : vectors) points.push_back(toPoint(v.attributes));
  for (Finding& f : report.findings) {
    f.corpus = {};
    if (f.region.columns.size() != cols.size() || f.kind == FindingKind::Approximation) continue;
    for (std::size_t i = 0; i < vectors.size(); ++i) {
      if (vectors[i].attributes.input != f.group || !contains(shape, f.region.columns, points[i])) continue;
      ++f.corpus.count;
      if (f.corpus.examples.size() < maxExamples) f.corpus.examples.push_back(vectors[i].label);
    }
  }
  std::stable_sort(report.findings.begin(), report.findings.end(),
                   [](const Finding& x, const Finding& y) {
                     return std::pair(severityRank(x.severity), -double(x.corpus.count)) <
                            std::pair(severityRank(y.severity), -double(y.corpus.count));
                   });
  report.ranked = true;
}

std::vector<SensitiveVector> boundarySensitivity(const grids::Grid& grid, const std::vector<LabeledVector>& vectors,
                                                 double epsilon) {
  // Rows per INPUT group, so each probe tries only the rows that can match.
  std::map<int, std::vector<const grids::Row*>> byGroup;
  for (int g = 0; g < engine::kSegmentCodeCount; ++g) {
    engine::SegmentAttributes probe;
    probe.input = SegmentCode(g);
    for (const grids::Row& r : grid.rows)
      if (r.cell(Attr::INPUT).valid && grids::holds(r.cell(Attr::INPUT).condition, Attr::INPUT, probe)) byGroup[g].push_back(&r);
  }
  auto styles = [&](const engine::SegmentAttributes& s) {
    std::vector<std::string> out;
    for (const grids::Row* r : byGroup[int(s.input)])
      if (grids::rowMatches(*r, s) && std::find(out.begin(), out.end(), r->style) == out.end()) out.push_back(r->style);
    std::sort(out.begin(), out.end());
    return out;
  };
  std::vector<SensitiveVector> out;
  for (const LabeledVector& v : vectors) {
    const auto before = styles(v.attributes);
    for (int c = 0; c < 8; ++c) {
      const Attr a = kColumnAttr[std::size_t(c)];
      for (double d : {epsilon, -epsilon}) {
        engine::SegmentAttributes moved = v.attributes;
        setNumber(moved, a, std::clamp(v.attributes.number(a) + d, 0.0, 400.0));
        auto after = styles(moved);
        if (after != before) {
          out.push_back({v.label, a, d, before, std::move(after)});
          break;
        }
      }
    }
  }
  return out;
}

std::string formatReport(const ValidationReport& r) {
  std::string out = "grid " + r.gridName + ": " + std::to_string(r.groups) + " INPUT groups, " +
                    std::to_string(r.count(Severity::Error)) + " errors, " + std::to_string(r.count(Severity::Warning)) +
                    " warnings, " + std::to_string(r.count(Severity::Info)) + " infos (" +
                    std::to_string(r.count(FindingKind::Overlap)) + " overlap sets, " +
                    std::to_string(r.count(FindingKind::Gap)) + " gap boxes)" + (r.truncated ? " [TRUNCATED]" : "") + "\n";
  for (const Finding& f : r.findings) {
    out += std::string(severityName(f.severity)) + " " + f.code + " [" + std::string(engine::name(f.group)) + "]";
    if (!f.ruleIds.empty()) out += " " + joinIds(f.ruleIds);
    if (!f.styles.empty() && f.kind != FindingKind::Approximation) {
      std::string st;
      for (const std::string& s : f.styles) st += (st.empty() ? "" : "/") + s;
      out += " -> " + st;
    }
    out += "\n  " + f.message + "\n";
    if (f.witness) out += "  witness: " + segmentText(*f.witness) + "\n";
    if (r.ranked && f.kind != FindingKind::Approximation && f.kind != FindingKind::AlwaysFalse &&
        f.kind != FindingKind::InvalidRow) {
      out += "  corpus: " + std::to_string(f.corpus.count) + " segments";
      if (!f.corpus.examples.empty()) {
        out += ", e.g.";
        for (const std::string& e : f.corpus.examples) out += " " + e;
      }
      out += "\n";
    }
  }
  return out;
}

}  // namespace bifa::validation
