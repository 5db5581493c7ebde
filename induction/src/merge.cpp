// Merging induced rows into an expert's grid (issue 19, "Merge with an
// existing grid"). The expert's rows are the knowledge; induction only
// proposes where the labels show that knowledge wrong or silent, and the
// validator shows how each proposal meets the expert's rows.
#include "tree_p.h"

#include "bifa/grids/evaluator.h"

#include <algorithm>
#include <set>

namespace bifa::induction {

MergeResult mergeWithGrid(const grids::Grid& expert, const std::vector<Example>& examples, const InductionOptions& options) {
  MergeResult out;
  std::vector<engine::SegmentAttributes> segments;
  segments.reserve(examples.size());
  for (const Example& e : examples) segments.push_back(e.attributes);
  const std::vector<grids::SegmentMatch> matches = grids::evaluate(expert, segments);
  std::set<engine::SegmentCode> groups;
  std::vector<bool> toFix(examples.size(), false);
  for (std::size_t i = 0; i < examples.size(); ++i) {
    if (options.input && *options.input != examples[i].attributes.input) continue;
    const std::optional<std::string> style = matches[i].style();
    if (style && *style == examples[i].style) continue;
    (style ? out.wrong : out.uncovered).push_back(i);
    toFix[i] = true;
    groups.insert(examples[i].attributes.input);
  }
  out.grid = expert;
  out.grid.rows.clear();
  for (const grids::Row& r : expert.rows) out.grid.rows.push_back(r);
  // Induce over every example of the groups to fix, with the examples the
  // expert grid already gets right relabelled kExpertKept: the tree then
  // learns where the expert's rows hold and what to propose elsewhere, so
  // a proposal covers the wrong or silent region rather than a whole
  // region that happens to hold one of its examples. kExpertKept rows are
  // never proposed.
  std::vector<Example> relevant;
  std::vector<std::size_t> original;
  for (std::size_t i = 0; i < examples.size(); ++i)
    if (groups.count(examples[i].attributes.input)) {
      relevant.push_back(examples[i]), original.push_back(i);
      if (!toFix[i]) relevant.back().style = std::string(kExpertKept);
    }
  if (relevant.empty()) return out;
  out.induction = induce(relevant, options);
  // Report in the caller's example numbering.
  for (RowReport& rep : out.induction.rows) {
    for (std::size_t& k : rep.covered) k = original[k];
    if (rep.nearestCounter) rep.nearestCounter = original[*rep.nearestCounter];
  }
  for (std::size_t& k : out.induction.suspicious) k = original[k];
  for (std::size_t r = 0; r < out.induction.grid.rows.size(); ++r) {
    const grids::Row& row = out.induction.grid.rows[r];
    const RowReport& rep = out.induction.rows[r];
    const bool fixes = std::any_of(rep.covered.begin(), rep.covered.end(), [&](std::size_t k) {
      return toFix[k] && examples[k].style == row.style;
    });
    if (!fixes || row.style == kExpertKept) continue;
    out.proposed.push_back(int(out.grid.rows.size()));
    out.grid.rows.push_back(row);
  }
  for (std::size_t r = 0; r < out.grid.rows.size(); ++r) out.grid.rows[r].id = grids::rowIdFor(int(r) + 1);
  const validation::ValidationReport report = validation::validateGrid(out.grid);
  for (const validation::Finding& f : report.findings) {
    const bool involves = std::any_of(f.rows.begin(), f.rows.end(), [&](int r) {
      return std::find(out.proposed.begin(), out.proposed.end(), r) != out.proposed.end();
    });
    if (involves) out.findings.push_back(f);
  }
  return out;
}

}  // namespace bifa::induction
