// bifa::shapes centralAxis: contour-pair thinning (seed 001 §3.3).
#include "bifa/shapes/decompose.h"
#include "bifa/shapes/thin.h"
#include "bifa/shapes/vectorize.h"
#include "trace_images.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace {

using bifa::shapes::centralAxis;
using bifa::test::drawRectangles;
using bifa::test::rectangle;

bifa::shapes::Shape onlyShape(const bifa::geometry::GreyImage& image) {
  const auto v = bifa::shapes::vectorize(image);
  EXPECT_EQ(v.shapes.size(), 1u);
  return v.shapes.empty() ? bifa::shapes::Shape{} : v.shapes.front();
}

TEST(TraceThin, BarAxisIsItsCentreLine) {
  const auto axis = centralAxis(onlyShape(drawRectangles(120, 40, {rectangle(10, 14, 110, 26)})));
  ASSERT_TRUE(axis.ok());
  ASSERT_GE(axis.axis.size(), 10u);
  double xmin = 1e9, xmax = -1e9;
  for (const auto& p : axis.axis) {
    EXPECT_NEAR(p.y, 20.0, 1.0) << p.x;
    xmin = std::min(xmin, p.x);
    xmax = std::max(xmax, p.x);
  }
  // From end to end, within about half a thickness of each end.
  EXPECT_LT(xmin, 17.0);
  EXPECT_GT(xmax, 103.0);
  ASSERT_EQ(axis.widths.size(), axis.axis.size());
  ASSERT_GE(axis.firstPair, 0);
  EXPECT_NEAR(axis.widths[axis.widths.size() / 2], 12.0, 1.0);
  // The axis runs one way: x is monotonic along it.
  const bool increasing = axis.axis.back().x > axis.axis.front().x;
  for (std::size_t i = 1; i < axis.axis.size(); ++i)
    EXPECT_EQ(axis.axis[i].x >= axis.axis[i - 1].x - 1e-6, increasing) << i;
}

TEST(TraceThin, VerticalAndSlantedBars) {
  const auto vertical = centralAxis(onlyShape(drawRectangles(40, 120, {rectangle(15, 10, 25, 110)})));
  ASSERT_TRUE(vertical.ok());
  for (const auto& p : vertical.axis) EXPECT_NEAR(p.x, 20.0, 1.0);
  // A bar slanted at 30 degrees, 10 px thick.
  const double c = std::cos(0.5236), s = std::sin(0.5236);
  const bifa::geometry::Point o{60, 60}, u{c, s}, n{-s, c};
  bifa::geometry::GreyImage image(120, 120);
  bifa::geometry::fillPolygons(image, {{o - 45.0 * u - 5.0 * n, o + 45.0 * u - 5.0 * n, o + 45.0 * u + 5.0 * n,
                                        o - 45.0 * u + 5.0 * n}});
  const auto slanted = centralAxis(onlyShape(image));
  ASSERT_TRUE(slanted.ok());
  for (const auto& p : slanted.axis) EXPECT_LT(std::abs(glm::dot(p - o, n)), 1.0);
}

TEST(TraceThin, ArcAxisFollowsTheMiddleRadius) {
  // The upper half of a ring of radii 30 and 42: the axis stays near 36.
  bifa::geometry::GreyImage ring = bifa::test::drawRing(120, 120, 60, 70, 30, 42);
  for (int y = 70; y < 120; ++y)
    for (int x = 0; x < 120; ++x) ring.at(x, y) = 0;
  const auto axis = centralAxis(onlyShape(ring));
  ASSERT_TRUE(axis.ok());
  ASSERT_GE(axis.axis.size(), 20u);
  for (std::size_t i = 1; i + 1 < axis.axis.size(); ++i)
    EXPECT_NEAR(glm::length(axis.axis[i] - bifa::geometry::Point{60, 70}), 36.0, 1.5) << i;
}

TEST(TraceThin, LShapeAxisTurnsTheCorner) {
  const auto axis = centralAxis(onlyShape(drawRectangles(100, 100, {rectangle(20, 10, 32, 80), rectangle(20, 68, 85, 80)})));
  ASSERT_TRUE(axis.ok());
  // Both arms are covered: the axis reaches near both ends.
  double top = 1e9, right = -1e9;
  for (const auto& p : axis.axis) {
    top = std::min(top, p.y);
    right = std::max(right, p.x);
  }
  EXPECT_LT(top, 20.0);
  EXPECT_GT(right, 75.0);
}

TEST(TraceThinBadInput, DegenerateAndBadOptions) {
  EXPECT_TRUE(centralAxis(bifa::shapes::Shape{}).diagnostics.size() == 1u);
  EXPECT_EQ(centralAxis(bifa::shapes::Shape{}).diagnostics[0].code, "thin.degenerate");
  bifa::shapes::ThinOptions bad;
  bad.reach = 0.0;
  const auto r = centralAxis(onlyShape(drawRectangles(40, 40, {rectangle(5, 5, 30, 15)})), bad);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.diagnostics[0].code, "thin.bad-option");
}

TEST(TraceThinBadInput, RoundBlobGivesAShortAxisOrItsCentre) {
  // A disc has no sides; whatever the pairing finds stays near the centre.
  const auto axis = centralAxis(onlyShape(bifa::test::drawRing(60, 60, 30, 30, 0, 12)));
  ASSERT_FALSE(axis.axis.empty());
  for (const auto& p : axis.axis) EXPECT_LT(glm::length(p - bifa::geometry::Point{30, 30}), 13.0);
}

}  // namespace
