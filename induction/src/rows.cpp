// Trees -> grid rows, explanations, and induce() itself (issue 19,
// "Induction" and "Explain each proposed row").
#include "tree_p.h"

#include "bifa/grids/evaluator.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <cstdio>
#include <sstream>

namespace bifa::induction {
namespace {

using detail::featureIsNumeric;
using detail::FeatureVector;
using detail::kFeatureCount;

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string number(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// A leaf's region: per numeric feature [lo, hi) (-inf / +inf = no bound),
// per symbol feature a value set; the slack of the bounds that made it.
struct Region {
  std::array<double, kFeatureCount> lo{}, hi{};
  std::array<std::uint64_t, kFeatureCount> set{};
  std::array<std::optional<Slack>, kFeatureCount> loSlack, hiSlack;
  Region() {
    for (int f = 0; f < kFeatureCount; ++f) {
      lo[std::size_t(f)] = -kInf, hi[std::size_t(f)] = kInf;
      set[std::size_t(f)] = featureIsNumeric(f) ? 0 : detail::fullSet(f);
    }
  }
  // Range-normalised numeric distance plus one per symbol cell that fails.
  [[nodiscard]] double distance(const FeatureVector& x) const {
    double d = 0;
    for (std::size_t f = 0; f < std::size_t(kFeatureCount); ++f) {
      if (!featureIsNumeric(int(f))) d += (set[f] >> int(x[f]) & 1) ? 0 : 1;
      else if (x[f] < lo[f]) d += (lo[f] - x[f]) / detail::featureRange(int(f));
      else if (x[f] >= hi[f]) d += (x[f] - hi[f]) / detail::featureRange(int(f));
    }
    return d;
  }
};

// A row in the making: a region, its style, and the tree leaves it unites.
struct Leaf {
  std::vector<int> nodes;
  Region region;
  std::string style;
};

void collectLeaves(const DecisionTree& t, int id, Region r, std::vector<Leaf>& out) {
  const TreeNode& n = t.nodes[std::size_t(id)];
  if (n.feature < 0) {
    out.push_back({{id}, std::move(r), n.style});
    return;
  }
  const std::size_t f = std::size_t(n.feature);
  Region left = r, right = std::move(r);
  if (featureIsNumeric(n.feature)) {
    const Slack s{detail::featureAttr(n.feature), true, n.threshold, n.below, n.above};
    left.hi[f] = std::min(left.hi[f], n.threshold), left.hiSlack[f] = s;
    right.lo[f] = std::max(right.lo[f], n.threshold), right.loSlack[f] = Slack{s.attribute, false, s.threshold, s.below, s.above};
  } else {
    left.set[f] &= n.leftSet;
    right.set[f] &= ~n.leftSet;
  }
  collectLeaves(t, n.left, std::move(left), out);
  collectLeaves(t, n.right, std::move(right), out);
}

grids::Row rowOf(engine::SegmentCode input, const Region& r, const std::string& style, int n, Diagnostics& diags) {
  grids::Row row;
  row.id = grids::rowIdFor(n);
  row.style = style;
  const grids::CellPosition at{n, 1, row.id};
  row.cell(engine::Attr::INPUT) = grids::makeCell(std::string(engine::name(input)), engine::Attr::INPUT, at, diags);
  for (int f = 0; f < detail::kSchemaFeatures; ++f) {
    const std::size_t k = std::size_t(f);
    std::string text;
    if (featureIsNumeric(f)) {
      if (r.lo[k] > detail::featureMin(f)) text = ">=" + number(r.lo[k]);
      if (r.hi[k] <= detail::featureMax(f)) text += (text.empty() ? "<" : " <") + number(r.hi[k]);
    } else {
      text = detail::symbolSetText(f, r.set[k]);
    }
    if (detail::featureAttr(f) == engine::Attr::NTH) {  // NTH: its interval, then "=STRKN" / "!=STRKN"
      const std::string last = detail::symbolSetText(detail::kLastFeature, r.set[std::size_t(detail::kLastFeature)]);
      if (!last.empty()) text += (text.empty() ? "" : " ") + last;
    }
    const engine::Attr a = detail::featureAttr(f);
    row.cell(a) = grids::makeCell(text, a, {n, int(a) + 1, row.id}, diags);
  }
  return row;
}

// The nearest example of another style outside the row, per row: the
// example that says how far the row could grow before it is wrong.
void nearestCounters(const detail::GroupData& g, const std::vector<Leaf>& leaves,
                     const std::vector<int>& leafOfExample, std::vector<RowReport>& reports, std::size_t firstRow) {
  for (std::size_t l = 0; l < leaves.size(); ++l) {
    RowReport& rep = reports[firstRow + l];
    const std::string& style = leaves[l].style;
    double best = kInf;
    for (std::size_t i = 0; i < g.x.size(); ++i) {
      if (leafOfExample[i] == int(l) || g.classes[std::size_t(g.y[i])] == style) continue;
      const double d = leaves[l].region.distance(g.x[i]);
      if (d < best) best = d, rep.nearestCounter = g.exampleIndex[i];
    }
    rep.counterDistance = rep.nearestCounter ? best : 0;
  }
}

// The one column where two regions differ, if their union is again a box
// (intervals that touch, or any two sets); -1 otherwise.
int mergeColumn(const Region& a, const Region& b) {
  int column = -1;
  for (int f = 0; f < kFeatureCount; ++f) {
    const std::size_t k = std::size_t(f);
    const bool same = featureIsNumeric(f) ? a.lo[k] == b.lo[k] && a.hi[k] == b.hi[k] : a.set[k] == b.set[k];
    if (same) continue;
    if (column >= 0) return -1;
    if (featureIsNumeric(f) && a.hi[k] != b.lo[k] && b.hi[k] != a.lo[k]) return -1;
    column = f;
  }
  return column;
}

Slack tighter(const Slack& a, const Slack& b) { return {a.attribute, a.upper, a.threshold, std::max(a.below, b.below), std::min(a.above, b.above)}; }

// Unites `b` into `a` along column f (see mergeColumn). The other columns
// are equal; their slack is the tighter of the two.
void unite(Leaf& a, const Leaf& b, int f) {
  const std::size_t k = std::size_t(f);
  for (std::size_t c = 0; c < std::size_t(kFeatureCount); ++c) {
    if (c == k) continue;
    if (a.region.loSlack[c] && b.region.loSlack[c]) a.region.loSlack[c] = tighter(*a.region.loSlack[c], *b.region.loSlack[c]);
    if (a.region.hiSlack[c] && b.region.hiSlack[c]) a.region.hiSlack[c] = tighter(*a.region.hiSlack[c], *b.region.hiSlack[c]);
  }
  if (featureIsNumeric(f)) {
    const bool bBelow = b.region.hi[k] == a.region.lo[k];
    if (bBelow) a.region.lo[k] = b.region.lo[k], a.region.loSlack[k] = b.region.loSlack[k];
    else a.region.hi[k] = b.region.hi[k], a.region.hiSlack[k] = b.region.hiSlack[k];
  } else {
    a.region.set[k] |= b.region.set[k];
  }
  a.nodes.insert(a.nodes.end(), b.nodes.begin(), b.nodes.end());
}

// Tree leaves of one style that differ in one column only are one row: the
// tree had to split elsewhere first and cut that row in two. Uniting them
// is exact (the same points, the same style), so exclusivity and coverage
// stay as they were. Repeats until no pair unites; pairs in leaf order.
void uniteLeaves(std::vector<Leaf>& leaves) {
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t i = 0; i < leaves.size() && !changed; ++i)
      for (std::size_t j = i + 1; j < leaves.size() && !changed; ++j) {
        if (leaves[i].style != leaves[j].style) continue;
        const int f = mergeColumn(leaves[i].region, leaves[j].region);
        if (f < 0) continue;
        unite(leaves[i], leaves[j], f);
        leaves.erase(leaves.begin() + std::ptrdiff_t(j));
        changed = true;
      }
  }
}

// One group's rows, appended to `out`.
void addGroupRows(const detail::GroupData& g, const InductionOptions& o, std::size_t total, Induction& out) {
  DecisionTree tree = detail::growTree(g, o, total);
  std::vector<Leaf> leaves;
  collectLeaves(tree, 0, Region{}, leaves);
  uniteLeaves(leaves);
  const std::size_t first = out.grid.rows.size();
  std::vector<int> leafIndexOfNode(tree.nodes.size(), -1);
  for (std::size_t l = 0; l < leaves.size(); ++l) {
    for (int node : leaves[l].nodes) {
      tree.nodes[std::size_t(node)].row = int(first + l);
      leafIndexOfNode[std::size_t(node)] = int(l);
    }
    out.grid.rows.push_back(rowOf(g.input, leaves[l].region, leaves[l].style, int(first + l) + 1, out.diagnostics));
    RowReport rep;
    for (std::size_t f = 0; f < std::size_t(kFeatureCount); ++f) {
      if (leaves[l].region.loSlack[f]) rep.slack.push_back(*leaves[l].region.loSlack[f]);
      if (leaves[l].region.hiSlack[f]) rep.slack.push_back(*leaves[l].region.hiSlack[f]);
    }
    out.rows.push_back(std::move(rep));
  }
  std::vector<int> leafOfExample(g.x.size());
  for (std::size_t i = 0; i < g.x.size(); ++i) {
    const int l = leafIndexOfNode[std::size_t(detail::walk(tree, g.x[i]))];
    leafOfExample[i] = l;
    RowReport& rep = out.rows[first + std::size_t(l)];
    rep.covered.push_back(g.exampleIndex[i]);
    if (g.classes[std::size_t(g.y[i])] == out.grid.rows[first + std::size_t(l)].style) ++rep.agreeing;
    else out.suspicious.push_back(g.exampleIndex[i]);
  }
  if (o.explain) nearestCounters(g, leaves, leafOfExample, out.rows, first);
  out.trees.push_back(std::move(tree));
}

Diagnostic note(Severity s, std::string code, std::string message) { return Diagnostic{s, std::move(code), std::move(message), {}}; }

}  // namespace

int DecisionTree::leafOf(const engine::SegmentAttributes& segment) const {
  return nodes.empty() ? -1 : detail::walk(*this, detail::featuresOf(segment));
}

std::optional<std::string> Induction::predict(const engine::SegmentAttributes& segment) const {
  for (const DecisionTree& t : trees)
    if (t.input == segment.input) return t.nodes[std::size_t(t.leafOf(segment))].style;
  return std::nullopt;
}

Induction induce(const std::vector<Example>& examples, const InductionOptions& options) {
  Induction out;
  out.grid.name = options.gridName;
  for (const Contradiction& c : findContradictions(examples)) {
    std::string which;
    for (std::size_t i : c.examples) which += (which.empty() ? "" : ", ") + (examples[i].label.empty() ? "#" + std::to_string(i) : examples[i].label) + " " + examples[i].style;
    out.diagnostics.push_back(note(Severity::Error, "induction.contradiction", "identical attributes, different styles: " + which));
  }
  const std::vector<detail::GroupData> groups = detail::groupExamples(examples, options);
  if (groups.empty()) {
    out.diagnostics.push_back(note(Severity::Error, "induction.no-examples", "no labelled examples to induce from"));
    return out;
  }
  std::size_t total = 0;
  for (const detail::GroupData& g : groups) total += g.x.size();
  for (const detail::GroupData& g : groups) addGroupRows(g, options, total, out);
  std::sort(out.suspicious.begin(), out.suspicious.end());
  out.validation = validation::validateGrid(out.grid);
  const std::size_t broken = out.validation.count(validation::FindingKind::Overlap) + out.validation.count(validation::FindingKind::Gap);
  if (broken > 0)
    out.diagnostics.push_back(note(Severity::Error, "induction.validation",
                                   "the validator found " + std::to_string(broken) + " overlaps or gaps in the induced grid"));
  if (!out.suspicious.empty())
    out.diagnostics.push_back(note(Severity::Info, "induction.suspicious",
                                   std::to_string(out.suspicious.size()) + " labels disagree with the proposed rows"));
  return out;
}

std::size_t cellCount(const grids::Grid& grid) {
  std::size_t n = 0;
  for (const grids::Row& r : grid.rows)
    for (const grids::Cell& c : r.cells) n += c.condition.isDontCare() ? 0 : 1;
  return n;
}

namespace {

// Six significant digits: enough to place a value beside a round threshold.
std::string shortNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string exampleName(const std::vector<Example>& examples, std::size_t i) {
  const Example& e = examples[i];
  std::string s = e.label.empty() ? "#" + std::to_string(i + 1) : e.label;
  if (e.line > 0) s += " (line " + std::to_string(e.line) + ")";
  return s;
}

std::string conditionsOf(const grids::Row& row) {
  std::string s;
  for (int a = 0; a < engine::kAttributeCount; ++a) {
    const grids::Cell& c = row.cells[std::size_t(a)];
    if (!c.text.empty()) s += (s.empty() ? "" : ", ") + std::string(engine::kAttributeSchema[std::size_t(a)].name) + " " + c.text;
  }
  return s;
}

}  // namespace

std::string formatExplanation(const Induction& in, const std::vector<Example>& examples, std::size_t maxRows) {
  std::ostringstream os;
  for (std::size_t r = 0; r < in.grid.rows.size() && (maxRows == 0 || r < maxRows); ++r) {
    const grids::Row& row = in.grid.rows[r];
    const RowReport& rep = in.rows[r];
    os << row.id << " -> " << row.style << ": " << conditionsOf(row) << "\n";
    os << "  covers " << rep.covered.size() << " examples, " << rep.agreeing << " labelled " << row.style;
    if (rep.agreeing < rep.covered.size()) {
      os << "; suspicious:";
      int shown = 0;
      for (std::size_t i : rep.covered)
        if (examples[i].style != row.style && shown++ < 5) os << " " << exampleName(examples, i) << "=" << examples[i].style;
    }
    os << "\n";
    if (rep.nearestCounter) {
      const std::size_t i = *rep.nearestCounter;
      os << "  nearest counter-example: " << exampleName(examples, i) << " " << examples[i].style << ", distance "
         << shortNumber(rep.counterDistance) << ", outside on";
      for (const grids::CellExplanation& c : grids::explain(row, examples[i].attributes).cells)
        if (!c.holds) os << " " << engine::spec(c.attribute).name << "=" << c.value << " (row: " << c.condition << ")";
      os << "\n";
    }
    for (const Slack& s : rep.slack)
      os << "  " << engine::spec(s.attribute).name << (s.upper ? " <" : " >=") << number(s.threshold)
         << " can move within (" << shortNumber(s.below) << ", " << shortNumber(s.above)
         << "] before an example crosses it\n";
  }
  return os.str();
}

}  // namespace bifa::induction
