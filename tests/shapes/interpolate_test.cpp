#include "bifa/shapes/interpolate.h"

#include "bifa/corpus/corpus.h"
#include "shape_fixtures.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

using namespace bifa;
using namespace bifa::shapes;
using bifa::test::straight;

namespace {

constexpr double kDegree = std::numbers::pi / 180;

Polyline ell(double down, double right) {
  Polyline l = straight({0, 0}, {0, down}, 4);
  const Polyline r = straight({0, down}, {right, down}, 4);
  l.insert(l.end(), r.begin() + 1, r.end());
  return l;
}

}  // namespace

TEST(Interpolate, TheEndsAreTheCurvesAndTheMiddleKeepsACorner) {
  // Two L's whose corners sit at 0.5 and 0.2 of their length. By
  // correspondence the corners share an index, so every in-between curve
  // has one 90° corner; naively (Raphael's way) the halfway curve's turn is
  // split between two places 60 units apart and no single window sees 90°.
  const Polyline a = ell(100, 100), b = ell(40, 160);
  const Interpolation start = interpolateCurves(a, b, 0.0), end = interpolateCurves(a, b, 1.0);
  ASSERT_TRUE(start.ok() && end.ok());
  for (const Point& p : start.curve) EXPECT_LT(geometry::distanceToPolyline(p, a), 1e-9);
  for (const Point& p : end.curve) EXPECT_LT(geometry::distanceToPolyline(p, b), 1e-9);
  const double window = 10;
  EXPECT_NEAR(sharpestTurn(a, window).angle, 90 * kDegree, 1e-9);
  for (double t : {0.25, 0.5, 0.75}) {
    const Interpolation mid = interpolateCurves(a, b, t);
    ASSERT_TRUE(mid.ok());
    EXPECT_NEAR(sharpestTurn(mid.curve, window).angle, 90 * kDegree, 1 * kDegree) << t;
  }
  const Interpolation naive = interpolateCurvesNaive(a, b, 0.5);
  ASSERT_TRUE(naive.ok());
  EXPECT_LT(sharpestTurn(naive.curve, window).angle, 70 * kDegree);
}

TEST(Interpolate, SharpestTurnFindsTheCornerAndIgnoresStraightRuns) {
  const Turn corner = sharpestTurn(ell(50, 50), 5);
  EXPECT_NEAR(corner.angle, 90 * kDegree, 1e-9);
  EXPECT_NEAR(corner.at, 50, 1.25);
  EXPECT_NEAR(sharpestTurn(straight({0, 0}, {100, 30}, 9), 5).angle, 0, 1e-9);
  EXPECT_EQ(sharpestTurn(straight({0, 0}, {4, 0}, 1), 5).angle, 0);  // shorter than two windows
}

TEST(Interpolate, HalfwayBetweenAThinAndAThickBarIsTheMeanBar) {
  // [0,100] x [-5,5] and [-5,105] x [-10,10], both with the axis (5,0)-(95,0):
  // halfway is [-2.5,102.5] x [-7.5,7.5].
  const SampleStroke thin{test::barOutline(100, 5), {{5, 0}, {95, 0}}};
  SampleStroke thick{test::barOutline(110, 10), {{5, 0}, {95, 0}}};
  for (Point& p : thick.outline) p.x -= 5;
  const StrokeInterpolation mid = interpolateStrokes(thin, thick, 0.5);
  ASSERT_TRUE(mid.ok());
  ASSERT_EQ(mid.outline.size(), 256u);
  const geometry::Box b = geometry::bounds(mid.outline);
  EXPECT_NEAR(b.min.x, -2.5, 0.5);
  EXPECT_NEAR(b.max.x, 102.5, 0.5);
  EXPECT_NEAR(b.min.y, -7.5, 0.5);
  EXPECT_NEAR(b.max.y, 7.5, 0.5);
  EXPECT_NEAR(test::ringArea(mid.outline), 105 * 15, 0.02 * 105 * 15);
  // At t = 0 the stroke is the first sample again.
  const StrokeInterpolation start = interpolateStrokes(thin, thick, 0.0);
  ASSERT_TRUE(start.ok());
  const auto got = test::rasterise({start.outline}, 240, 60, 2.0, {10, 30});
  const auto want = test::rasterise({thin.outline}, 240, 60, 2.0, {10, 30});
  EXPECT_GT(geometry::iou(got, want), 0.99);
}

TEST(Interpolate, BadInputGivesAClearError) {
  const Polyline a = ell(10, 10);
  EXPECT_EQ(interpolateCurves(a, a, 1.5).diagnostics.at(0).code, "shapes.bad-option");
  EXPECT_EQ(interpolateCurves(a, a, std::nan("")).diagnostics.at(0).code, "shapes.bad-option");
  EXPECT_EQ(interpolateCurves(a, {{1, 1}}, 0.5).diagnostics.at(0).code, "shapes.degenerate-curve");
  EXPECT_TRUE(interpolateCurves(a, {{1, 1}}, 0.5).curve.empty());
  EXPECT_EQ(interpolateCurvesNaive({}, a, 0.5).diagnostics.at(0).code, "shapes.degenerate-curve");
  const SampleStroke bar{test::barOutline(100, 5), {{5, 0}, {95, 0}}};
  const SampleStroke flat{{{0, 0}, {100, 0}}, {{5, 0}, {95, 0}}};
  const StrokeInterpolation bad = interpolateStrokes(bar, flat, 0.5);
  EXPECT_FALSE(bad.ok());
  EXPECT_TRUE(bad.outline.empty());
  EXPECT_EQ(interpolateStrokes(bar, bar, 2.0).diagnostics.at(0).code, "shapes.bad-option");
}

// Issue 17's measurement, on TRAIN medians of the types with one corner:
// the halfway frame keeps the corner when its sharpest turn is within 10° of
// the mean of the two ends' sharpest turns (window: 5% of the pair's mean
// length). Printed per type. Measured (100 pairs per type, stroke k and
// k+1 in code-point order): kept 84% of 400 by correspondence (横折 73%,
// 撇折 95%, 竖提 99%, 横撇|横钩 71%), 29% naively; mean |error| 5.6° against
// 18.3°. The floors sit below.
TEST(Interpolate, HalfwayFramesOfTrainStrokesKeepTheirCorners) {
  corpus::CorpusOptions o;
  o.split = corpus::Split::Train;
  const corpus::CorpusLoad load = corpus::loadCorpus(BIFA_DATA_DIR, o);
  ASSERT_TRUE(load.ok());
  using engine::StrokeClass;
  constexpr int kPairs = 100;
  int kept = 0, keptNaive = 0, total = 0;
  std::printf("%-12s %5s %14s %14s %12s %12s\n", "type", "pairs", "corr kept", "naive kept", "corr |err|", "naive |err|");
  for (StrokeClass type : {StrokeClass::HengZhe, StrokeClass::PieZhe, StrokeClass::ShuTi, StrokeClass::HengPieHengGou}) {
    std::vector<Polyline> medians;
    for (const auto& ch : load.characters)
      for (const auto& s : ch.strokes)
        if (s.type == type && int(medians.size()) <= kPairs) medians.push_back(s.median);
    ASSERT_EQ(int(medians.size()), kPairs + 1);
    int k1 = 0, k2 = 0;
    double e1 = 0, e2 = 0;
    for (int k = 0; k < kPairs; ++k) {
      const Polyline& a = medians[std::size_t(k)];
      const Polyline& b = medians[std::size_t(k + 1)];
      const double window = 0.05 * 0.5 * (geometry::length(a) + geometry::length(b));
      const double ends = 0.5 * (sharpestTurn(a, window).angle + sharpestTurn(b, window).angle);
      const Interpolation mid = interpolateCurves(a, b, 0.5);
      const Interpolation naive = interpolateCurvesNaive(a, b, 0.5);
      ASSERT_TRUE(mid.ok() && naive.ok());
      const double d1 = std::abs(sharpestTurn(mid.curve, window).angle - ends);
      const double d2 = std::abs(sharpestTurn(naive.curve, window).angle - ends);
      k1 += d1 <= 10 * kDegree;
      k2 += d2 <= 10 * kDegree;
      e1 += d1;
      e2 += d2;
    }
    std::printf("%-12s %5d %13.0f%% %13.0f%% %11.1f° %11.1f°\n", std::string(engine::name(type)).c_str(), kPairs,
                100.0 * k1 / kPairs, 100.0 * k2 / kPairs, e1 / kPairs / kDegree, e2 / kPairs / kDegree);
    kept += k1;
    keptNaive += k2;
    total += kPairs;
  }
  std::printf("%-12s %5d %13.0f%% %13.0f%%\n", "all", total, 100.0 * kept / total, 100.0 * keptNaive / total);
  EXPECT_GE(100 * kept, 75 * total);
  EXPECT_GE(100 * (kept - keptNaive), 40 * total);
}
