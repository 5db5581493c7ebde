// The regions where two grids conclude differently (issue 15: `bifa pack
// diff` for an expert reviewing a colleague's change). Seed 000 §2.3 wants
// one conclusion per attribute state; a change to a grid moves which states
// reach which conclusion, and the reviewer needs those states, not the text
// of the rows. The exact engine is the validator's kd-tree (table.h): old
// and new rows share one table, so every cell it leaves has one old rule set
// and one new rule set.
#include "bifa/validation/conclusion_diff.h"

#include "grid_table_p.h"

#include "bifa/grids/evaluator.h"

#include <algorithm>
#include <map>
#include <tuple>
#include <utility>

namespace bifa::validation {

namespace {

std::vector<std::string> sortedStyles(const std::vector<std::string>& styles) {
  std::vector<std::string> out = styles;
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

// A typical point of the box for the reader: the middle of each Real
// column's first interval (200 for a free one) and NULL where a touch or
// neighbour column admits it, the other columns as the partition's witness
// has them. The caller keeps it only when both grids confirm it.
Point typicalPoint(const Table& table, const Box& box, Point witness) {
  for (std::size_t c = 0; c < table.columns.size() && c < box.columns.size(); ++c) {
    const Column& col = table.columns[c];
    const CellSet& set = box.columns[c];
    if (col.kind == ColumnKind::Real) {
      if (set.any) witness[c] = (col.min + col.max) / 2;
      else if (!set.intervals.empty()) witness[c] = (set.intervals[0].lo + set.intervals[0].hi) / 2;
    } else if (c > std::size_t(detail::kPairColumn)) {  // HEAD, TAIL, BEFORE1 ... NEXT2: the last value is NULL
      const double null = c < 11 ? detail::kTouchValues - 1 : detail::kNeighbourValues - 1;
      if (contains(col, set, null)) witness[c] = null;
    }
    if (!contains(col, set, witness[c])) return {};
  }
  return witness;
}

}  // namespace

std::string conclusionText(const std::vector<std::string>& styles) {
  if (styles.empty()) return "(none)";
  std::string out;
  for (const std::string& s : styles) out += (out.empty() ? "" : "|") + s;
  return out;
}

ConclusionDiff diffConclusions(const grids::Grid& before, const grids::Grid& after, const DiffOptions& options) {
  ConclusionDiff out;
  bool approximatedBefore = false, approximatedAfter = false;
  for (int gi = 0; gi < engine::kSegmentCodeCount; ++gi) {
    const engine::SegmentCode group = engine::SegmentCode(gi);
    std::vector<int> rowsBefore, rowsAfter, approxBefore, approxAfter;
    const Table a = groupTable(before, group, options.validation, rowsBefore, &approxBefore);
    const Table b = groupTable(after, group, options.validation, rowsAfter, &approxAfter);
    if (a.rules.empty() && b.rules.empty()) continue;  // a gap in both
    approximatedBefore = approximatedBefore || !approxBefore.empty();
    approximatedAfter = approximatedAfter || !approxAfter.empty();
    Table both;
    both.columns = a.columns;
    both.rules = a.rules;
    both.rules.insert(both.rules.end(), b.rules.begin(), b.rules.end());
    const int split = int(a.rules.size());

    // A leaf's class is its (old styles, new styles) pair; unchanged is -1.
    std::map<std::pair<std::vector<std::string>, std::vector<std::string>>, int> classes;
    std::vector<const std::pair<const std::pair<std::vector<std::string>, std::vector<std::string>>, int>*> byClass;
    const auto classOf = [&](const std::vector<int>& rules) {
      std::vector<std::string> x, y;
      for (int r : rules) (r < split ? x : y).push_back(both.rules[std::size_t(r)].conclusion);
      x = sortedStyles(x), y = sortedStyles(y);
      if (x == y) return -1;
      auto [it, inserted] = classes.try_emplace({std::move(x), std::move(y)}, int(classes.size()));
      if (inserted) byClass.push_back(&*it);
      return it->second;
    };
    const Partition part = partitionTable(both, classOf, options.maxRegions);
    out.truncated = out.truncated || part.truncated;

    for (const Region& region : part.regions) {
      ConclusionChange c;
      c.group = group;
      c.before = byClass[std::size_t(region.cls)]->first.first;
      c.after = byClass[std::size_t(region.cls)]->first.second;
      c.region = region.box;
      c.regionText = regionText(region.box, options.validation);
      c.witness = toSegment(group, region.witness);
      const Point typical = typicalPoint(both, region.box, region.witness);
      if (!typical.empty()) {
        const engine::SegmentAttributes t = toSegment(group, typical);
        if (sortedStyles(grids::evaluate(before, {t}).front().styles) == c.before &&
            sortedStyles(grids::evaluate(after, {t}).front().styles) == c.after)
          c.witness = t;
      }
      for (int r : region.rules) {
        const bool old = r < split;
        const int row = old ? rowsBefore[std::size_t(r)] : rowsAfter[std::size_t(r - split)];
        (old ? c.beforeRows : c.afterRows).push_back((old ? before : after).rows[std::size_t(row)].id);
        const std::vector<int>& approx = old ? approxBefore : approxAfter;
        c.approximate = c.approximate || std::find(approx.begin(), approx.end(), row) != approx.end();
      }
      const grids::SegmentMatch mb = grids::evaluate(before, {c.witness}).front();
      const grids::SegmentMatch ma = grids::evaluate(after, {c.witness}).front();
      c.unconfirmed = sortedStyles(mb.styles) != c.before || sortedStyles(ma.styles) != c.after;
      out.changes.push_back(std::move(c));
    }
  }
  std::stable_sort(out.changes.begin(), out.changes.end(), [](const ConclusionChange& x, const ConclusionChange& y) {
    return std::tie(x.group, x.before, x.after) < std::tie(y.group, y.before, y.after);
  });
  if (approximatedBefore || approximatedAfter)
    out.diagnostics.push_back({Severity::Info, "validation.approximated",
                               std::string("relational atoms on coordinates (e.g. HEADX <TAILX) are read as true in the ") +
                                   (approximatedBefore && approximatedAfter ? "old and new grids"
                                    : approximatedBefore                    ? "old grid"
                                                                            : "new grid") +
                                   ": changes in rows that use them are marked approximate",
                               {}});
  if (out.truncated)
    out.diagnostics.push_back({Severity::Warning, "validation.diff-truncated",
                               "more than " + std::to_string(options.maxRegions) +
                                   " changed regions in a group: the list is incomplete",
                               {}});
  return out;
}

CorpusDiff diffOnCorpus(const grids::Grid& before, const grids::Grid& after, const std::vector<LabeledVector>& vectors) {
  CorpusDiff out;
  out.segments = vectors.size();
  std::vector<engine::SegmentAttributes> segments;
  segments.reserve(vectors.size());
  for (const LabeledVector& v : vectors) segments.push_back(v.attributes);
  const std::vector<grids::SegmentMatch> mb = grids::evaluate(before, segments);
  const std::vector<grids::SegmentMatch> ma = grids::evaluate(after, segments);
  std::map<std::pair<std::string, std::string>, std::size_t> counts;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const std::vector<std::string> x = sortedStyles(mb[i].styles), y = sortedStyles(ma[i].styles);
    if (x == y) continue;
    out.changed.push_back(i);
    out.before.push_back(conclusionText(x));
    out.after.push_back(conclusionText(y));
    ++counts[{out.before.back(), out.after.back()}];
  }
  for (const auto& [pair, n] : counts) out.pairs.push_back({pair.first, pair.second, n});
  std::stable_sort(out.pairs.begin(), out.pairs.end(),
                   [](const CorpusChange& a, const CorpusChange& b) { return a.segments > b.segments; });
  return out;
}

}  // namespace bifa::validation
