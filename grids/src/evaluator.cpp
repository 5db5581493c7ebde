// Reference evaluator (issue 3: "a plain C++ interpreter of the grid's
// semantics"). Deliberately naive: every row is tried for every segment, so
// it is obviously right and can judge the compiled CLIPS rules.
#include "bifa/grids/evaluator.h"

#include "bifa/engine/clips_contract.h"

#include <algorithm>
#include <cmath>

namespace bifa::grids {

namespace {

using engine::Attr;
using engine::AttrType;

using engine::isNumeric;

bool cellHolds(const Cell& cell, Attr a, const engine::SegmentAttributes& s) {
  return cell.valid && holds(cell.condition, a, s);
}

std::string valueText(Attr a, const engine::SegmentAttributes& s) {
  return isNumeric(a) ? engine::shortestNumber(s.number(a)) : s.symbol(a);
}

std::string trimmed(const std::string& text) {
  const auto b = text.find_first_not_of(" \t");
  if (b == std::string::npos) return {};
  const auto e = text.find_last_not_of(" \t");
  return text.substr(b, e - b + 1);
}

CellExplanation explainCell(const Row& row, Attr a, const engine::SegmentAttributes& s) {
  const Cell& cell = row.cell(a);
  CellExplanation out;
  out.attribute = a;
  out.condition = trimmed(cell.text);
  out.dontCare = cell.valid && cell.condition.isDontCare();
  out.value = valueText(a, s);
  out.holds = cellHolds(cell, a, s);
  // Relational operands, each named once, in order of appearance.
  std::vector<Attr> seen;
  for (const Conjunction& c : cell.condition.alternatives)
    for (const Atom& atom : c.atoms)
      if (const auto* cmp = std::get_if<Comparison>(&atom.term); cmp && cmp->attribute &&
          std::find(seen.begin(), seen.end(), *cmp->attribute) == seen.end()) {
        seen.push_back(*cmp->attribute);
        if (!out.related.empty()) out.related += ' ';
        out.related += std::string(engine::spec(*cmp->attribute).name) + "=" + valueText(*cmp->attribute, s);
      }
  return out;
}

// Distance from v to { x : x op rhs }.
double atomDistance(double v, CompareOp op, double rhs) {
  if (compare(v, op, rhs)) return 0;
  // Failing strict bounds and `!=` sit on the boundary: distance 0 means
  // "any step in the right direction fixes it".
  return op == CompareOp::NotEqual ? 0 : std::fabs(v - rhs);
}

}  // namespace

bool rowMatches(const Row& row, const engine::SegmentAttributes& segment) {
  for (int c = 0; c < engine::kAttributeCount; ++c)
    if (!cellHolds(row.cells[std::size_t(c)], Attr(c), segment)) return false;
  return true;
}

std::vector<SegmentMatch> evaluate(const Grid& grid, const std::vector<engine::SegmentAttributes>& segments) {
  std::vector<SegmentMatch> out(segments.size());
  for (std::size_t i = 0; i < segments.size(); ++i) {
    SegmentMatch& m = out[i];
    for (std::size_t r = 0; r < grid.rows.size(); ++r) {
      const Row& row = grid.rows[r];
      if (!rowMatches(row, segments[i])) continue;
      m.rows.push_back(int(r));
      m.ruleIds.push_back(row.id);
      if (std::find(m.styles.begin(), m.styles.end(), row.style) == m.styles.end()) m.styles.push_back(row.style);
    }
  }
  return out;
}

RowExplanation explain(const Row& row, const engine::SegmentAttributes& segment) {
  RowExplanation out;
  out.ruleId = row.id;
  out.style = row.style;
  out.matches = rowMatches(row, segment);
  for (int c = 0; c < engine::kAttributeCount; ++c) {
    CellExplanation e = explainCell(row, Attr(c), segment);
    if (!e.dontCare) out.cells.push_back(std::move(e));
  }
  return out;
}

std::optional<double> numericDistance(const Condition& condition, engine::Attr column,
                                      const engine::SegmentAttributes& segment) {
  if (!isNumeric(column)) return std::nullopt;
  if (condition.isDontCare()) return 0.0;
  const double v = segment.number(column);
  std::optional<double> best;
  for (const Conjunction& conj : condition.alternatives) {
    double worst = 0;
    for (const Atom& atom : conj.atoms) {
      const auto* cmp = std::get_if<Comparison>(&atom.term);
      if (!cmp) return std::nullopt;
      const double rhs = cmp->attribute ? segment.number(*cmp->attribute) : cmp->number;
      worst = std::max(worst, atomDistance(v, cmp->op, rhs));
    }
    best = best ? std::min(*best, worst) : worst;
  }
  return best;
}

std::vector<NearMiss> whyNot(const Grid& grid, const engine::SegmentAttributes& segment) {
  std::vector<NearMiss> out;
  for (std::size_t r = 0; r < grid.rows.size(); ++r) {
    const Row& row = grid.rows[r];
    if (!cellHolds(row.cell(Attr::INPUT), Attr::INPUT, segment)) continue;
    NearMiss miss;
    bool first = true;
    for (int c = 1; c < engine::kAttributeCount; ++c) {
      const Attr a = Attr(c);
      const Cell& cell = row.cell(a);
      if (cellHolds(cell, a, segment)) continue;
      ++miss.failingCells;
      if (first) {
        first = false;
        miss.firstFailure = explainCell(row, a, segment);
        miss.distance = cell.valid ? numericDistance(cell.condition, a, segment) : std::nullopt;
      }
    }
    if (miss.failingCells == 0) continue;  // it matches
    miss.row = int(r);
    miss.ruleId = row.id;
    miss.style = row.style;
    out.push_back(std::move(miss));
  }
  return out;
}

}  // namespace bifa::grids
