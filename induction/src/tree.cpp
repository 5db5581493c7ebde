// CART for one INPUT code (Breiman, Friedman, Olshen, Stone 1984): grow to
// purity by the Gini criterion, then cost-complexity prune. The seed's grid
// rows are conjunctions of per-attribute intervals and sets (seed 000 §2.3,
// Appendix); a tree's root-to-leaf paths are exactly such conjunctions, and
// its leaves tile the domain, which is why the rows come out exclusive and
// complete.
#include "tree_p.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

namespace bifa::induction::detail {
namespace {

struct Split {
  int feature = -1;
  double score = 0;  // sum over children of (sum of squared class counts / count); higher is purer
  double threshold = 0, below = 0, above = 0;
  std::uint64_t leftSet = 0, seen = 0;
};

double childScore(const std::vector<double>& counts, double n) {
  if (n <= 0) return 0;
  double sq = 0;
  for (double c : counts) sq += c * c;
  return sq / n;
}

// Best `< t` split of one numeric feature. Gini impurity of a child is
// n - sum(c^2)/n, so minimising the children's total is maximising
// sum(c_left^2)/n_left + sum(c_right^2)/n_right, updated in O(1) a step.
void bestNumeric(const GroupData& g, const std::vector<int>& idx, int f, Split& best,
                 std::vector<std::pair<double, int>>& sorted) {
  sorted.clear();
  for (int i : idx) sorted.push_back({g.x[std::size_t(i)][std::size_t(f)], g.y[std::size_t(i)]});
  std::sort(sorted.begin(), sorted.end());
  if (sorted.front().first == sorted.back().first) return;
  const std::size_t k = g.classes.size();
  std::vector<double> left(k, 0), right(k, 0);
  for (const auto& [v, c] : sorted) right[std::size_t(c)] += 1;
  double leftSq = 0, rightSq = 0;
  for (double c : right) rightSq += c * c;
  const double n = double(sorted.size());
  for (std::size_t i = 1; i < sorted.size(); ++i) {
    const std::size_t c = std::size_t(sorted[i - 1].second);
    leftSq += 2 * left[c] + 1, left[c] += 1;
    rightSq -= 2 * right[c] - 1, right[c] -= 1;
    if (sorted[i].first == sorted[i - 1].first) continue;
    const double nl = double(i), score = leftSq / nl + rightSq / (n - nl);
    if (score > best.score + 1e-9) {
      best = Split{f, score, 0, sorted[i - 1].first, sorted[i].first, 0, 0};
    }
  }
}

// Best set split of one symbol feature: for each class, order the values by
// that class's share and try every prefix (Breiman's ordering trick, exact
// for two classes, a good heuristic for more). The explicit set is the
// smaller side of the values seen; unseen values go with the other side.
void bestSymbol(const GroupData& g, const std::vector<int>& idx, int f, Split& best) {
  const int values = featureValues(f);
  const std::size_t k = g.classes.size();
  std::vector<std::vector<double>> counts(std::size_t(values), std::vector<double>(k, 0));
  std::vector<double> total(std::size_t(values), 0), all(k, 0);
  for (int i : idx) {
    const std::size_t v = std::size_t(g.x[std::size_t(i)][std::size_t(f)]), c = std::size_t(g.y[std::size_t(i)]);
    counts[v][c] += 1, total[v] += 1, all[c] += 1;
  }
  std::vector<int> seen;
  std::uint64_t seenBits = 0;
  for (int v = 0; v < values; ++v)
    if (total[std::size_t(v)] > 0) seen.push_back(v), seenBits |= std::uint64_t(1) << v;
  if (seen.size() < 2) return;
  const double n = double(idx.size());
  // Every single value against the rest ("HEAD A1T" / "!A1T", the Appendix's
  // most common symbol cells), then the per-class orderings.
  for (int v : seen) {
    const std::vector<double>& left = counts[std::size_t(v)];
    std::vector<double> right(k, 0);
    for (std::size_t j = 0; j < k; ++j) right[j] = all[j] - left[j];
    const double score = childScore(left, total[std::size_t(v)]) + childScore(right, n - total[std::size_t(v)]);
    if (score > best.score + 1e-9) best = Split{f, score, 0, 0, 0, std::uint64_t(1) << v, seenBits};
  }
  for (std::size_t c = 0; c < k; ++c) {
    if (all[c] == 0) continue;
    std::vector<int> order = seen;
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
      return counts[std::size_t(a)][c] / total[std::size_t(a)] > counts[std::size_t(b)][c] / total[std::size_t(b)];
    });
    std::vector<double> left(k, 0), right = all;
    double nl = 0;
    std::uint64_t prefix = 0;
    for (std::size_t p = 0; p + 1 < order.size(); ++p) {
      const std::size_t v = std::size_t(order[p]);
      for (std::size_t j = 0; j < k; ++j) left[j] += counts[v][j], right[j] -= counts[v][j];
      nl += total[v];
      prefix |= std::uint64_t(1) << v;
      const double score = childScore(left, nl) + childScore(right, n - nl);
      if (score > best.score + 1e-9) {
        const bool small = 2 * (p + 1) <= order.size();
        best = Split{f, score, 0, 0, 0, small ? prefix : seenBits & ~prefix, seenBits};
      }
    }
  }
}

struct Grower {
  const GroupData& g;
  const InductionOptions& o;
  double leafCost = 0;  // o.leafCost, scaled (InductionOptions::fullPruningAt)
  DecisionTree tree;
  std::vector<std::pair<double, int>> scratch;

  void label(TreeNode& node, const std::vector<int>& idx) const {
    std::vector<int> counts(g.classes.size(), 0);
    for (int i : idx) ++counts[std::size_t(g.y[std::size_t(i)])];
    const auto top = std::max_element(counts.begin(), counts.end());  // first maximum: code order
    node.style = g.classes[std::size_t(top - counts.begin())];
    node.examples = int(idx.size());
    node.errors = node.examples - *top;
  }

  int grow(const std::vector<int>& idx, int depth) {
    const int id = int(tree.nodes.size());
    tree.nodes.emplace_back();
    label(tree.nodes[std::size_t(id)], idx);
    if (tree.nodes[std::size_t(id)].errors == 0 || depth >= o.maxDepth) return id;
    std::vector<double> all(g.classes.size(), 0);
    for (int i : idx) all[std::size_t(g.y[std::size_t(i)])] += 1;
    Split best;
    best.score = childScore(all, double(idx.size()));
    for (int f = 0; f < kFeatureCount; ++f) {
      if (featureIsNumeric(f)) bestNumeric(g, idx, f, best, scratch);
      else bestSymbol(g, idx, f, best);
    }
    if (best.feature < 0) return id;  // no split separates anything: contradictory examples
    std::vector<int> left, right;
    for (int i : idx) {
      const double v = g.x[std::size_t(i)][std::size_t(best.feature)];
      const bool goesLeft = featureIsNumeric(best.feature) ? v <= best.below : (best.leftSet >> int(v) & 1) != 0;
      (goesLeft ? left : right).push_back(i);
    }
    TreeNode& node = tree.nodes[std::size_t(id)];
    node.feature = best.feature;
    if (featureIsNumeric(best.feature)) {
      node.below = best.below, node.above = best.above;
      node.threshold = chooseThreshold(best.below, best.above, o.snapThresholds);
    } else {
      node.leftSet = best.leftSet, node.seen = best.seen;
    }
    const int l = grow(left, depth + 1);
    const int r = grow(right, depth + 1);
    tree.nodes[std::size_t(id)].left = l, tree.nodes[std::size_t(id)].right = r;
    return id;
  }

  // Post-order: collapse a subtree into a leaf when it saves at most
  // leafCost errors per extra leaf. Returns {errors, leaves} after pruning.
  std::pair<int, int> prune(int id) {
    TreeNode& n = tree.nodes[std::size_t(id)];
    if (n.feature < 0) return {n.errors, 1};
    const auto [le, ll] = prune(n.left);
    const auto [re, rl] = prune(n.right);
    TreeNode& m = tree.nodes[std::size_t(id)];
    const int errors = le + re, leaves = ll + rl;
    if (double(m.errors - errors) <= leafCost * double(leaves - 1)) {
      m.feature = -1, m.left = m.right = -1;
      return {m.errors, 1};
    }
    return {errors, leaves};
  }
};

// Copies the reachable nodes in pre-order (the pruned ones are dropped).
void compact(const DecisionTree& from, int id, DecisionTree& to) {
  const int at = int(to.nodes.size());
  to.nodes.push_back(from.nodes[std::size_t(id)]);
  if (from.nodes[std::size_t(id)].feature < 0) return;
  const int l = int(to.nodes.size());
  compact(from, from.nodes[std::size_t(id)].left, to);
  const int r = int(to.nodes.size());
  compact(from, from.nodes[std::size_t(id)].right, to);
  to.nodes[std::size_t(at)].left = l, to.nodes[std::size_t(at)].right = r;
}

}  // namespace

std::vector<GroupData> groupExamples(const std::vector<Example>& examples, const InductionOptions& options) {
  std::array<GroupData, engine::kSegmentCodeCount> groups;
  for (std::size_t i = 0; i < examples.size(); ++i) {
    const engine::SegmentCode c = examples[i].attributes.input;
    if (options.input && *options.input != c) continue;
    GroupData& g = groups[std::size_t(c)];
    g.input = c;
    g.x.push_back(featuresOf(examples[i].attributes));
    g.exampleIndex.push_back(i);
    g.classes.push_back(examples[i].style);
  }
  std::vector<GroupData> out;
  for (GroupData& g : groups) {
    if (g.x.empty()) continue;
    std::vector<std::string> styles = g.classes;  // one per example, for now
    std::sort(g.classes.begin(), g.classes.end());
    g.classes.erase(std::unique(g.classes.begin(), g.classes.end()), g.classes.end());
    for (const std::string& s : styles)
      g.y.push_back(int(std::lower_bound(g.classes.begin(), g.classes.end(), s) - g.classes.begin()));
    out.push_back(std::move(g));
  }
  return out;
}

DecisionTree growTree(const GroupData& group, const InductionOptions& options, std::size_t totalExamples) {
  const double scale = options.fullPruningAt == 0 ? 1.0 : std::min(1.0, double(totalExamples) / double(options.fullPruningAt));
  Grower grower{group, options, options.leafCost * scale, {}, {}};
  grower.tree.input = group.input;
  std::vector<int> all(group.x.size());
  std::iota(all.begin(), all.end(), 0);
  grower.grow(all, 0);
  grower.prune(0);
  DecisionTree out;
  out.input = group.input;
  compact(grower.tree, 0, out);
  return out;
}

int walk(const DecisionTree& tree, const FeatureVector& x) {
  int id = 0;
  while (tree.nodes[std::size_t(id)].feature >= 0) {
    const TreeNode& n = tree.nodes[std::size_t(id)];
    const double v = x[std::size_t(n.feature)];
    const bool left = featureIsNumeric(n.feature) ? v < n.threshold : (n.leftSet >> int(v) & 1) != 0;
    id = left ? n.left : n.right;
  }
  return id;
}

double chooseThreshold(double a, double b, bool snap) {
  const double mid = a + (b - a) / 2;
  if (!snap) return mid;
  // Steps from coarse to fine; a step s > 1 is an integer, a step 1/d is
  // written as k / d so that 0.3 is 3 / 10, not 3 * 0.1 = 0.30000000000000004.
  constexpr std::array<double, 4> kCoarse = {100, 50, 10, 5};
  constexpr std::array<double, 7> kFineDivisors = {1, 2, 10, 20, 100, 200, 1000};
  for (double s : kCoarse) {
    const double lo = std::floor(a / s) + 1, hi = std::floor(b / s);
    if (lo <= hi) return std::clamp(std::round(mid / s), lo, hi) * s;
  }
  for (double d : kFineDivisors) {
    const double lo = std::floor(a * d) + 1, hi = std::floor(b * d);
    if (lo <= hi) {
      const double t = std::clamp(std::round(mid * d), lo, hi) / d;
      if (t > a && t <= b) return t;
    }
  }
  return mid > a ? mid : b;
}

}  // namespace bifa::induction::detail
