// The scorers of `bifa eval trace` (shapes/trace_eval.h) on synthetic cases
// whose answers are known by hand.
#include "bifa/shapes/trace_eval.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using bifa::geometry::GreyImage;
using bifa::geometry::Point;
using bifa::geometry::Polyline;
namespace shapes = bifa::shapes;

Polyline rect(double x0, double y0, double x1, double y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }

shapes::TracedStroke stroke(Polyline axis, Polyline outline) {
  shapes::TracedStroke s;
  s.axis = std::move(axis);
  s.outline.outer = std::move(outline);
  return s;
}

TEST(TraceEval, AssignmentIsTheCheapest) {
  EXPECT_EQ(shapes::minCostAssignment({{4, 1, 3}, {2, 0, 5}, {3, 2, 2}}), (std::vector<int>{1, 0, 2}));
  EXPECT_EQ(shapes::minCostAssignment({{9, 1, 9, 9}, {9, 9, 9, 2}}), (std::vector<int>{1, 3}));
  // More rows than columns: the cheapest rows get the columns, the rest -1.
  EXPECT_EQ(shapes::minCostAssignment({{9, 9}, {1, 9}, {9, 2}}), (std::vector<int>{-1, 0, 1}));
  EXPECT_TRUE(shapes::minCostAssignment({}).empty());
}

TEST(TraceEval, ChamferOfParallelSegmentsIsTheirGap) {
  EXPECT_NEAR(shapes::chamferDistance({{0, 0}, {10, 0}}, {{0, 3}, {10, 3}}), 3.0, 1e-9);
  EXPECT_NEAR(shapes::chamferDistance({{0, 0}, {10, 0}}, {{10, 0}, {0, 0}}), 0.0, 1e-9);  // direction-blind
  EXPECT_EQ(shapes::chamferDistance({{0, 0}}, {{0, 3}, {10, 3}}), shapes::kNoDistance);
  EXPECT_NEAR(shapes::pointSetChamferDistance({{0, 2}, {5, 2}, {10, 2}}, {{0, 0}, {10, 0}}, 3), 2.0, 1e-9);
}

TEST(TraceEval, ZhangSuenThinsABarToACentredLine) {
  GreyImage bar(60, 30, 0);
  for (int y = 10; y < 19; ++y)  // 9 px thick, centre row 14
    for (int x = 5; x < 55; ++x) bar.at(x, y) = 255;
  const GreyImage skeleton = shapes::zhangSuenThinning(bar);
  for (int x = 12; x < 48; ++x) {  // away from the ends
    int count = 0, row = -1;
    for (int y = 0; y < 30; ++y)
      if (skeleton.at(x, y)) {
        ++count;
        row = y;
      }
    ASSERT_EQ(count, 1) << "column " << x;
    EXPECT_LE(std::abs(row - 14), 1) << "column " << x;
  }
  // Nothing outside the ink.
  for (int y = 0; y < 30; ++y)
    for (int x = 0; x < 60; ++x)
      if (skeleton.at(x, y)) {
        EXPECT_GE(bar.at(x, y), 128);
      }
}

TEST(TraceEval, ScoresAKnownTwoStrokeCase) {
  // Reference: a horizontal bar (stroke 0) and a vertical one (stroke 1).
  std::vector<shapes::ReferenceStroke> reference(2);
  reference[0].median = {{10, 20}, {50, 20}};
  reference[0].outline = {rect(10, 16, 50, 24)};
  reference[1].median = {{30, 5}, {30, 55}};
  reference[1].outline = {rect(26, 5, 34, 55)};
  // Traced in the wrong order, the vertical one shifted 2 px to the right.
  std::vector<shapes::TracedStroke> traced{stroke({{32, 5}, {32, 55}}, rect(28, 5, 36, 55)),
                                           stroke({{10, 20}, {50, 20}}, rect(10, 16, 50, 24))};
  const shapes::CharacterTraceScore s = shapes::scoreTrace(traced, reference, 64, 64);
  EXPECT_EQ(s.referenceOf, (std::vector<int>{1, 0}));
  EXPECT_NEAR(s.chamfer[0], 2.0, 1e-9);
  EXPECT_NEAR(s.chamfer[1], 0.0, 1e-9);
  EXPECT_NEAR(s.iou[0], 6.0 / 10.0, 0.02);  // overlap 6 of a union of 10 px widths
  EXPECT_NEAR(s.iou[1], 1.0, 1e-9);
  EXPECT_FALSE(s.inOrder);
  EXPECT_EQ(s.orderPairs, 1);
  EXPECT_EQ(s.orderPairsRight, 0);
  ASSERT_EQ(s.zhangSuen.size(), 2u);
  EXPECT_LT(s.zhangSuen[1], 1.5);  // the bar's skeleton lies on the median, bar ends aside
  ASSERT_EQ(s.axisPoints.size(), 2u);
  EXPECT_NEAR(s.axisPoints[0], 2.0, 0.05);  // the axis as points 1 px apart: 2 px off, as before

  shapes::TraceEvaluation e;
  e.add(s);
  EXPECT_EQ(e.equal, 1);
  EXPECT_EQ(e.pairs, 2);
  EXPECT_NEAR(e.meanChamfer(), 1.0, 1e-9);
  EXPECT_EQ(e.orderShare(), 0.0);
}

TEST(TraceEval, LeftOverStrokesAreCountedButNotScored) {
  std::vector<shapes::ReferenceStroke> reference(1);
  reference[0].median = {{10, 20}, {50, 20}};
  reference[0].outline = {rect(10, 16, 50, 24)};
  std::vector<shapes::TracedStroke> traced{stroke({{30, 5}, {30, 55}}, rect(26, 5, 34, 55)),
                                           stroke({{10, 21}, {50, 21}}, rect(10, 17, 50, 25))};
  const shapes::CharacterTraceScore s = shapes::scoreTrace(traced, reference, 64, 64);
  EXPECT_EQ(s.referenceOf, (std::vector<int>{-1, 0}));
  shapes::TraceEvaluation e;
  e.add(s);
  EXPECT_EQ(e.more, 1);
  EXPECT_EQ(e.pairs, 1);
  EXPECT_NEAR(e.meanChamfer(), 1.0, 1e-9);
  EXPECT_EQ(e.countError.at(1), 1);
}

TEST(TraceEval, DegradeIsDeterministicAndRotatesAsDegradedPointSays) {
  GreyImage dot(64, 64, 0);
  for (int y = 8; y < 14; ++y)
    for (int x = 44; x < 50; ++x) dot.at(x, y) = 255;  // centre (47, 11)
  shapes::DegradeOptions rotateOnly;
  rotateOnly.rotationDegrees = 10.0;
  rotateOnly.blurSigma = 0.0;
  rotateOnly.noiseSigma = 0.0;
  rotateOnly.jpegQuality = 0;
  const GreyImage r = shapes::degradeScan(dot, rotateOnly);
  double sx = 0, sy = 0, sw = 0;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      sx += (x + 0.5) * r.at(x, y);
      sy += (y + 0.5) * r.at(x, y);
      sw += r.at(x, y);
    }
  const Point expected = shapes::degradedPoint({47, 11}, 64, 64, rotateOnly);
  EXPECT_NEAR(sx / sw, expected.x, 0.3);
  EXPECT_NEAR(sy / sw, expected.y, 0.3);
  EXPECT_LT(expected.y, 11.0);  // anticlockwise on screen: a point right of and above the centre moves up

  const shapes::DegradeOptions all;  // the defaults: rotation, blur, noise, JPEG-like
  const GreyImage a = shapes::degradeScan(dot, all), b = shapes::degradeScan(dot, all);
  EXPECT_EQ(a.pixels, b.pixels);
  shapes::DegradeOptions other = all;
  other.seed = 2;
  EXPECT_NE(shapes::degradeScan(dot, other).pixels, a.pixels);
  // A flat grey image survives the JPEG-like step (only the DC term is non-zero).
  shapes::DegradeOptions jpegOnly = rotateOnly;
  jpegOnly.rotationDegrees = 0.0;
  jpegOnly.jpegQuality = 10;
  const GreyImage flat(20, 20, 100);
  for (std::uint8_t v : shapes::degradeScan(flat, jpegOnly).pixels) EXPECT_NEAR(int(v), 100, 4);
}

}  // namespace
