#include "bifa/shapes/correspondence.h"

#include "shape_fixtures.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace bifa;
using namespace bifa::shapes;
using bifa::test::arc;
using bifa::test::straight;

namespace {

constexpr double kPi = std::numbers::pi;

// Down `down` then right `right` from the origin (y down), `step` apart.
Polyline ell(double down, double right, double step = 1.0) {
  Polyline l = straight({0, 0}, {0, down}, int(down / step));
  const Polyline r = straight({0, down}, {right, down}, int(right / step));
  l.insert(l.end(), r.begin() + 1, r.end());
  return l;
}

}  // namespace

struct LowerSampleCase {
  const char* name;
  Polyline curve;
  std::vector<int> kept;
};

TEST(Correspondence, LowerSamplingKeepsAPointEveryQuarterPiOfTurning) {
  Polyline jitter;
  for (int i = 0; i <= 50; ++i) jitter.push_back({double(i), i % 2 ? 0.2 : -0.2});
  const std::vector<LowerSampleCase> cases{
      {"straight line", straight({0, 0}, {49, 0}, 49), {0, 49}},
      // 1° per vertex: every 45th vertex reaches π/4.
      {"half circle", arc({0, 0}, 100, 0, kPi, 181), {0, 45, 90, 135, 180}},
      // ±22° of jitter per vertex cancels instead of adding up.
      {"jittered line", jitter, {0, 50}},
      {"right-angle corner", ell(10, 10), {0, 10, 20}},
      {"two points", {{0, 0}, {1, 1}}, {0, 1}},
  };
  for (const auto& c : cases) EXPECT_EQ(lowerSample(c.curve), c.kept) << c.name;
}

TEST(Correspondence, CornerMergingJoinsAButtCorner) {
  // Down 50, a 45° chamfer of about 2.8 units, then right 50: lower sampling
  // keeps both ends of the chamfer, merging makes them one corner.
  const Polyline butt{{0, 0}, {0, 25}, {0, 50}, {2, 52}, {27, 52}, {52, 52}};
  EXPECT_EQ(lowerSample(butt), (std::vector<int>{0, 2, 3, 5}));
  const std::vector<int> merged = mergeCorners(butt, lowerSample(butt));
  ASSERT_EQ(merged.size(), 3u);
  EXPECT_TRUE(merged[1] == 2 || merged[1] == 3);
  // Turning the opposite ways (a step, not a corner), or far apart, they stay.
  const Polyline step{{0, 0}, {0, 25}, {0, 50}, {2, 52}, {2, 77}, {2, 102}};
  EXPECT_EQ(simplify(step).size(), 4u);
  EXPECT_EQ(mergeCorners(butt, lowerSample(butt), 0.0).size(), 4u);
}

TEST(Correspondence, MatchCostIsTheSeedsWeightedSum) {
  const Feature a{0, 0.2, 0.1, 1.0}, b{0, 0.5, -0.3, -2.0};
  EXPECT_NEAR(matchCost(a, b), 5 * 0.3 + 0.4 + 3.0, 1e-12);
  // Angles wrap: -179° and 179° are 2° apart.
  const Feature c{0, 0, kPi * 179 / 180, 0}, d{0, 0, -kPi * 179 / 180, 0};
  EXPECT_NEAR(matchCost(c, d), kPi * 2 / 180, 1e-12);
}

struct PairsCase {
  const char* name;
  std::vector<Feature> a, b;
  std::vector<MatchPair> pairs;
};

TEST(Correspondence, OnlyMutualPairsAreKept) {
  const std::vector<PairsCase> cases{
      {"same corners",
       {{0, 0.0, 1.57, 0}, {1, 0.5, 0.0, -3.1}, {2, 1.0, 0.0, 0}},
       {{0, 0.0, 1.57, 0}, {1, 0.4, 0.0, -3.1}, {2, 1.0, 0.0, 0}},
       {{0, 0}, {1, 1}, {2, 2}}},
      // B has an extra bump at l = 0.2: nobody's best partner, left unmatched.
      {"extra bump in b",
       {{0, 0.0, 1.57, 0}, {1, 0.5, 0.0, -3.1}, {2, 1.0, 0.0, 0}},
       {{0, 0.0, 1.57, 0}, {1, 0.2, 0.8, 4.0}, {2, 0.5, 0.0, -3.1}, {3, 1.0, 0.0, 0}},
       {{0, 0}, {1, 2}, {2, 3}}},
      // Two points of A both prefer B's one corner: only the mutual one pairs.
      {"two want one",
       {{0, 0.0, 0, 0}, {1, 0.45, 0, -3}, {2, 0.55, 0, -3.2}, {3, 1.0, 0, 0}},
       {{0, 0.0, 0, 0}, {1, 0.56, 0, -3.2}, {2, 1.0, 0, 0}},
       {{0, 0}, {2, 1}, {3, 2}}},
  };
  for (const auto& c : cases) EXPECT_EQ(mutualPairs(c.a, c.b), c.pairs) << c.name;
}

TEST(Correspondence, CornersOfTwoLsCorrespondWhereNaiveResamplingMissesThem) {
  // Seed 001 §3.5, Figure 26: naive resampling pairs points by path length
  // alone, so two L's with arms in different proportions get their corners
  // at different indices; the correspondence puts both corners on one index.
  const Polyline a = ell(100, 100), b = ell(40, 160);
  const Correspondence c = correspond(a, b);
  ASSERT_TRUE(c.ok());
  ASSERT_EQ(c.a.size(), 64u);
  ASSERT_EQ(c.b.size(), 64u);
  ASSERT_EQ(c.anchors.size(), 3u);
  EXPECT_EQ(c.anchors.front(), 0);
  EXPECT_EQ(c.anchors.back(), 63);
  const int k = c.anchors[1];
  EXPECT_NEAR(glm::distance(c.a[std::size_t(k)], Point{0, 100}), 0, 1e-9);
  EXPECT_NEAR(glm::distance(c.b[std::size_t(k)], Point{0, 40}), 0, 1e-9);
  EXPECT_EQ(c.pairs.size(), 3u);
  const Correspondence naive = correspondNaive(a, b);
  ASSERT_TRUE(naive.ok());
  // The corner index sits at about 0.35 of the points (the mean of the two
  // corners' 0.5 and 0.2 of their lengths); naively that point of B is
  // about 30 units along B's second arm.
  EXPECT_NEAR(naive.b[std::size_t(k)].y, 40, 1e-9);
  EXPECT_GT(glm::distance(naive.b[std::size_t(k)], Point{0, 40}), 25);
}

TEST(Correspondence, UnmatchedCornersOfEitherCurveStaySamplePoints) {
  // A straight axis against an L: the L's corner has no partner, but the
  // resampling still cuts at it, so it is not chamfered away.
  const Correspondence c = correspond(straight({0, 0}, {190, 0}, 2), ell(100, 100, 5.0));
  ASSERT_TRUE(c.ok());
  EXPECT_EQ(c.anchors.size(), 2u);
  double nearest = 1e9;
  for (const Point& p : c.b) nearest = std::min(nearest, glm::distance(p, Point{0, 100}));
  EXPECT_LT(nearest, 1e-9);
}

TEST(Correspondence, ResamplingIsDeterministicAndOrdered) {
  const Polyline a = arc({0, 0}, 50, 0, 3, 40), b = arc({10, 0}, 80, 0.5, 2.5, 90);
  const Correspondence c1 = correspond(a, b), c2 = correspond(a, b);
  ASSERT_TRUE(c1.ok());
  EXPECT_EQ(c1.a, c2.a);
  EXPECT_EQ(c1.b, c2.b);
  EXPECT_EQ(c1.a.front(), a.front());
  EXPECT_EQ(c1.a.back(), a.back());
  EXPECT_EQ(c1.b.back(), b.back());
  for (std::size_t k = 1; k < c1.anchors.size(); ++k) EXPECT_LT(c1.anchors[k - 1], c1.anchors[k]);
  // Arc length along the resampled curves never runs backwards.
  for (std::size_t k = 1; k < c1.a.size(); ++k)
    EXPECT_GE(geometry::projectArcLength(c1.a[k], a) + 1e-9, geometry::projectArcLength(c1.a[k - 1], a));
  CorrespondenceOptions few;
  few.samples = 2;  // raised to one more than the number of pieces
  EXPECT_GE(correspond(a, b, few).a.size(), 2u);
}

TEST(Correspondence, LongAndShortCurvesAndBadInput) {
  // 10,000 points against 2: both come out at the stated sample count.
  Polyline wave;
  for (int i = 0; i < 10000; ++i) wave.push_back({i * 0.04, 20 * std::sin(i * 0.002)});
  const Correspondence big = correspond(wave, {{0, 0}, {300, 0}});
  ASSERT_TRUE(big.ok());
  EXPECT_EQ(big.a.size(), 64u);
  EXPECT_EQ(big.b.size(), 64u);

  const std::vector<std::pair<Polyline, const char*>> bad{
      {{}, "shapes.degenerate-curve"},
      {{{1, 1}}, "shapes.degenerate-curve"},
      {{{1, 1}, {1, 1}}, "shapes.degenerate-curve"},
      {{{0, 0}, {std::nan(""), 1}}, "shapes.non-finite"}};
  for (const auto& [curve, code] : bad) {
    const Correspondence c = correspond(curve, wave);
    EXPECT_FALSE(c.ok()) << code;
    ASSERT_FALSE(c.diagnostics.empty());
    EXPECT_EQ(c.diagnostics[0].code, code);
    EXPECT_TRUE(c.a.empty());
  }
}
