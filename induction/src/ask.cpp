// Active learning (issue 19, "--ask"): pick the unlabelled segments whose
// label would most change the proposal. Uncertainty sampling on the tree's
// own structure (Settles, "Active Learning Literature Survey", 2009, §3.1),
// with a share of exploration picks so that a region with no example of a
// style yet can still be found (a tree only asks about boundaries it has).
#include "tree_p.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

namespace bifa::induction {
namespace {

// A quarter of each round explores the rows with the most pool segments per
// labelled example; the rest refines the boundaries and fills the gaps.
// Measured on the TRAIN holdout (`bifa eval induce --split holdout`, --ask
// agreement at 1,000 labels): share 0.1 97.21%, 0.25 98.38%, 0.5 98.16%.
// Ranking slacks by how many pool segments they hold instead of by width
// gave 97.60% at 1,000 and 97.81% at 2,000 (width: 98.45%, 99.24%).
constexpr double kExploreShare = 0.25;

std::uint64_t mix(std::uint64_t x) {  // splitmix64's finaliser: a seeded, portable shuffle key
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

enum class Why : std::uint8_t { Gap, Unseen, Slack, Explore };

struct Candidate {
  double score = 0;   // higher first
  double tie = 0;     // lower first (distance to the slack's middle, or a seeded key)
  std::size_t index = 0;
  Why why = Why::Explore;
  int tree = -1, node = -1;
};

bool better(const Candidate& a, const Candidate& b) {
  return std::tie(b.score, a.tie, a.index) < std::tie(a.score, b.tie, b.index);
}

std::string reasonOf(const Induction& in, const std::vector<engine::SegmentAttributes>& pool, const Candidate& c) {
  const engine::SegmentAttributes& s = pool[c.index];
  if (c.why == Why::Gap) return "no row has INPUT " + std::string(engine::name(s.input)) + " (a gap)";
  const DecisionTree& t = in.trees[std::size_t(c.tree)];
  const TreeNode& n = t.nodes[std::size_t(c.node)];
  if (c.why == Why::Explore)
    return "row " + in.grid.rows[std::size_t(n.row)].id + " covers many segments per labelled example (explore)";
  const engine::Attr a = detail::featureAttr(n.feature);
  const std::string name(engine::spec(a).name);
  if (c.why == Why::Unseen && n.feature == detail::kLastFeature)
    return std::string(s.nth == s.strkn ? "the last segment" : "a segment before the last") + ": no labelled " +
           std::string(engine::name(t.input)) + " there was, so its side of the split is a guess";
  if (c.why == Why::Unseen)
    return name + " " + s.symbol(a) + ": no labelled " + std::string(engine::name(t.input)) +
           " there had this value, so its side of the split is a guess";
  char buf[160];
  std::snprintf(buf, sizeof buf, "%s %g inside the slack (%g, %g] of the split %s <%g", name.c_str(), s.number(a), n.below,
                n.above, name.c_str(), n.threshold);
  return buf;
}

// The candidates of one pool segment: its best boundary reason (gap, unseen
// value, slack) and its exploration entry, keyed so that a round asks once
// per key.
void score(const Induction& in, const std::vector<int>& treeOf, const engine::SegmentAttributes& s, std::size_t i,
           std::uint64_t seed, std::map<std::pair<int, int>, Candidate>& boundary,
           std::map<int, Candidate>& explore, Candidate& own) {
  const int t = treeOf[std::size_t(s.input)];
  const double shuffle = double(mix(seed ^ mix(i)) >> 11) / double(std::uint64_t(1) << 53);
  own = Candidate{0, shuffle, i, Why::Explore, -1, -1};
  auto offer = [&own](auto& map, const auto& key, const Candidate& c) {
    auto [it, fresh] = map.try_emplace(key, c);
    if (!fresh && better(c, it->second)) it->second = c;
    if (own.tree < 0 || better(c, own)) own = c;
  };
  if (t < 0) {
    offer(boundary, std::pair{-1, int(s.input)}, Candidate{3, shuffle, i, Why::Gap, -1, -1});
    return;
  }
  const DecisionTree& tree = in.trees[std::size_t(t)];
  const detail::FeatureVector x = detail::featuresOf(s);
  int id = 0;
  while (tree.nodes[std::size_t(id)].feature >= 0) {
    const TreeNode& n = tree.nodes[std::size_t(id)];
    const double v = x[std::size_t(n.feature)];
    if (!detail::featureIsNumeric(n.feature) && !(n.seen >> int(v) & 1)) {
      offer(boundary, std::pair{t, id}, Candidate{2, shuffle, i, Why::Unseen, t, id});
    } else if (detail::featureIsNumeric(n.feature) && v > n.below && v < n.above) {
      const double width = n.above - n.below, range = detail::featureRange(n.feature);
      const double mid = n.below + width / 2;
      offer(boundary, std::pair{t, id}, Candidate{1 + width / range, std::abs(v - mid) / width, i, Why::Slack, t, id});
    }
    const bool left = detail::featureIsNumeric(n.feature) ? v < n.threshold : (n.leftSet >> int(v) & 1) != 0;
    id = left ? n.left : n.right;
  }
  const double ratio = 1.0 / double(tree.nodes[std::size_t(id)].examples + 1);  // counted per pool member below
  offer(explore, tree.nodes[std::size_t(id)].row, Candidate{ratio, shuffle, i, Why::Explore, t, id});
}

}  // namespace

std::vector<AskPick> ask(const Induction& in, const std::vector<engine::SegmentAttributes>& pool, std::size_t n,
                         std::uint64_t seed) {
  std::vector<int> treeOf(engine::kSegmentCodeCount, -1);
  for (std::size_t t = 0; t < in.trees.size(); ++t) treeOf[std::size_t(in.trees[t].input)] = int(t);
  std::map<std::pair<int, int>, Candidate> boundary;
  std::map<int, Candidate> explore;
  std::map<int, double> poolPerRow;
  std::vector<Candidate> own(pool.size());  // each member's best reason, for filling up
  for (std::size_t i = 0; i < pool.size(); ++i) score(in, treeOf, pool[i], i, seed, boundary, explore, own[i]);
  for (const auto& s : pool) {
    const int t = treeOf[std::size_t(s.input)];
    if (t >= 0) poolPerRow[in.trees[std::size_t(t)].nodes[std::size_t(in.trees[std::size_t(t)].leafOf(s))].row] += 1;
  }
  std::vector<Candidate> b, e;
  for (const auto& [key, c] : boundary) b.push_back(c);
  for (auto [row, c] : explore) {
    c.score *= poolPerRow[row];  // pool segments per labelled example (+1) in the row
    e.push_back(c);
  }
  std::sort(b.begin(), b.end(), better);
  std::sort(e.begin(), e.end(), better);
  const std::size_t exploreWanted = std::min(e.size(), std::size_t(std::ceil(double(n) * kExploreShare)));
  std::vector<Candidate> chosen;
  std::vector<bool> taken(pool.size(), false);
  auto take = [&](const Candidate& c) {
    if (chosen.size() < n && !taken[c.index]) taken[c.index] = true, chosen.push_back(c);
  };
  for (std::size_t k = 0; k < e.size() && k < exploreWanted; ++k) take(e[k]);
  for (const Candidate& c : b) take(c);
  for (const Candidate& c : e) take(c);
  if (chosen.size() < n) {  // more asked than there are keys: each member by its own best reason
    std::sort(own.begin(), own.end(), better);
    for (const Candidate& c : own) take(c);
  }
  std::sort(chosen.begin(), chosen.end(), better);
  std::vector<AskPick> out;
  for (const Candidate& c : chosen) out.push_back({c.index, c.score, reasonOf(in, pool, c)});
  return out;
}

}  // namespace bifa::induction
