#include "bifa/shapes/transfer.h"

#include "shape_fixtures.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>

using namespace bifa;
using namespace bifa::shapes;
using bifa::test::arc;
using bifa::test::barOutline;
using bifa::test::rasterise;
using bifa::test::ringArea;
using bifa::test::ringSelfIntersects;
using bifa::test::straight;

namespace {

// The bar sample: [0, length] x [-5, 5], its axis from x = 5 to length - 5,
// so each cap reaches 5 past its axis end.
SampleStroke barSample(double length = 100) {
  return {barOutline(length, 5), straight({5, 0}, {length - 5, 0}, 4)};
}

geometry::Box boxOf(const Polyline& l) { return geometry::bounds(l); }

}  // namespace

TEST(TransferSynthetic, ABarOnALongerStraightLineIsALongerBarOfTheSameWidth) {
  // Axis 90 long onto a trajectory 180 long: the result is the rectangle
  // [0, 190] x [-5, 5], caps kept, length doubled, width kept.
  for (int points : {2, 7, 50}) {
    const Transfer t = transferStroke(barSample(), straight({5, 0}, {185, 0}, points - 1));
    ASSERT_TRUE(t.ok()) << points;
    EXPECT_TRUE(t.diagnostics.empty()) << format(t.diagnostics.at(0));
    const geometry::Box b = boxOf(t.outline);
    EXPECT_NEAR(b.min.x, 0, 1e-9);
    EXPECT_NEAR(b.max.x, 190, 1e-9);
    EXPECT_NEAR(b.min.y, -5, 1e-9);
    EXPECT_NEAR(b.max.y, 5, 1e-9);
    for (const Point& p : t.outline) EXPECT_TRUE(std::abs(std::abs(p.y) - 5) < 1e-9 || p.x < 5 || p.x > 185) << p.x;
    EXPECT_NEAR(ringArea(t.outline), 190 * 10, 1e-6);
    EXPECT_FALSE(ringSelfIntersects(t.outline));
  }
}

TEST(TransferSynthetic, ABarOnAnArcFollowsTheArcAtItsWidth) {
  // A quarter circle of radius 100 about the origin, turning from +x towards
  // +y: the sides of the bar land on the circles of radius 95 (its +y side,
  // the left of the axis) and 105.
  const Polyline target = arc({0, 0}, 100, 0, std::numbers::pi / 2, 40);
  const Transfer t = transferStroke(barSample(), target);
  ASSERT_TRUE(t.ok());
  int sides = 0;
  double worst = 0;
  for (std::size_t x = 0; x < t.outline.size(); ++x) {
    const Point s = t.skeleton.outline[x];
    if (s.x < 6 || s.x > 94) continue;  // the caps
    ++sides;
    const double r = glm::length(t.outline[x]);
    worst = std::max(worst, std::abs(r - (s.y > 0 ? 95 : 105)));
  }
  EXPECT_GT(sides, 150);
  EXPECT_LT(worst, 0.1);
  EXPECT_FALSE(ringSelfIntersects(t.outline));
  // Area: the annular sector (π/4 · (105² - 95²) = 500π) plus the two 5x10 caps.
  EXPECT_NEAR(std::abs(ringArea(t.outline)), 500 * std::numbers::pi + 100, 5.0);
}

TEST(TransferSynthetic, ABarOnAnLKeepsTheCornerAndRectifiesTheInside) {
  // Down 100 then right 100 (y down). The expected stroke is the L of width
  // 10 with the caps reaching 5 past the ends; the outer corner is rounded
  // by the fan (radius 5, about 5.4 px² of 2,100).
  const Polyline target{{0, 0}, {0, 100}, {100, 100}};
  const Transfer t = transferStroke(barSample(200), target);
  ASSERT_TRUE(t.ok());
  EXPECT_GT(t.loopsCut, 0);  // the inner side folded over and was cut
  EXPECT_FALSE(ringSelfIntersects(t.outline));
  const Polyline expected{{-5, -5}, {5, -5}, {5, 95}, {105, 95}, {105, 105}, {-5, 105}};
  const auto got = rasterise({t.outline}, 240, 240, 2.0, {15, 15});
  const auto want = rasterise({expected}, 240, 240, 2.0, {15, 15});
  EXPECT_GT(geometry::iou(got, want), 0.98);
  // Without rectify the contour crosses itself at the inner corner.
  TransferOptions raw;
  raw.deform.rectify = false;
  EXPECT_TRUE(ringSelfIntersects(transferStroke(barSample(200), target, raw).outline));
}

TEST(TransferSynthetic, ThicknessScaleSetsTheWidthAndTheLengthFollowsTheTrajectory) {
  // Scaled by 2 about the axis's midpoint, the bar is 20 wide with caps of 10;
  // the trajectory still fixes where the axis runs.
  TransferOptions o;
  o.thicknessScale = 2.0;
  const Transfer t = transferStroke(barSample(), straight({5, 0}, {185, 0}, 1), o);
  ASSERT_TRUE(t.ok());
  const geometry::Box b = boxOf(t.outline);
  EXPECT_NEAR(b.min.x, -5, 1e-9);
  EXPECT_NEAR(b.max.x, 195, 1e-9);
  EXPECT_NEAR(b.min.y, -10, 1e-9);
  EXPECT_NEAR(b.max.y, 10, 1e-9);
}

TEST(TransferSynthetic, TheResultIsTranslationAndRotationInvariant) {
  // Seed 001 §3.7: moving the trajectory rigidly moves the result rigidly.
  // Up to ties: a contour point equally far from two axis points (the bar's
  // points at x = 10, 20, ... here) binds to either as rounding falls, which
  // moves it by a fraction of the axis spacing (1.4 units).
  const Polyline target = arc({0, 0}, 60, 0.2, 1.9, 25);
  const Transfer base = transferStroke(barSample(), target);
  ASSERT_TRUE(base.ok());
  const double a = 0.7;
  const Point shift{40, -25};
  auto move = [&](Point p) { return Point{std::cos(a) * p.x - std::sin(a) * p.y, std::sin(a) * p.x + std::cos(a) * p.y} + shift; };
  Polyline movedTarget;
  for (const Point& p : target) movedTarget.push_back(move(p));
  // The sample moves with it, so the pair is congruent.
  SampleStroke movedSample = barSample();
  for (Point& p : movedSample.outline) p = move(p);
  for (Point& p : movedSample.axis) p = move(p);
  const Transfer moved = transferStroke(movedSample, movedTarget);
  ASSERT_TRUE(moved.ok());
  ASSERT_EQ(moved.outline.size(), base.outline.size());
  for (std::size_t i = 0; i < base.outline.size(); ++i) EXPECT_LT(glm::distance(moved.outline[i], move(base.outline[i])), 0.25) << i;
}

TEST(TransferSynthetic, ATenThousandPointTrajectoryIsResampled) {
  Polyline wave;
  for (int i = 0; i < 10000; ++i) wave.push_back({i * 0.03, 30 * std::sin(i * 0.0004)});
  const auto start = std::chrono::steady_clock::now();
  const Transfer t = transferStroke(barSample(), wave);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  ASSERT_TRUE(t.ok());
  EXPECT_EQ(t.correspondence.b.size(), 64u);
  EXPECT_FALSE(t.outline.empty());
  EXPECT_LT(ms, 2000.0);  // linear in the trajectory; about a millisecond on the 2-core build machine
  // The caps turn with the wave's ends: dy/dx is 0.4 at the start and
  // 0.4·cos(4) at the end, so the square caps reach 5·(cos a + |sin a|) out.
  const double a0 = std::atan(0.4), a1 = std::atan(0.4 * std::cos(9999 * 0.0004));
  const geometry::Box b = boxOf(t.outline);
  EXPECT_NEAR(b.min.x, -5 * (std::cos(a0) + std::sin(a0)), 0.2);
  EXPECT_NEAR(b.max.x, 9999 * 0.03 + 5 * (std::cos(a1) + std::abs(std::sin(a1))), 0.2);
}

struct BadTransferCase {
  const char* name;
  SampleStroke sample;
  Polyline trajectory;
  double scale;
  const char* code;
};

TEST(TransferSynthetic, BadInputGivesAClearErrorAndNoOutline) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Polyline line = straight({5, 0}, {185, 0}, 1);
  const SampleStroke bar = barSample();
  const std::vector<BadTransferCase> cases{
      {"one-point trajectory", bar, {{3, 3}}, 1, "shapes.degenerate-trajectory"},
      {"zero-length trajectory", bar, {{3, 3}, {3, 3}, {3, 3}}, 1, "shapes.degenerate-trajectory"},
      {"empty trajectory", bar, {}, 1, "shapes.degenerate-trajectory"},
      {"NaN trajectory", bar, {{0, 0}, {nan, 1}}, 1, "shapes.non-finite"},
      {"degenerate axis", {bar.outline, {{50, 0}, {50, 0}}}, line, 1, "shapes.degenerate-axis"},
      {"axis outside its outline", {bar.outline, {{5, 40}, {95, 40}}}, line, 1, "shapes.axis-outside-outline"},
      {"self-intersecting outline", {{{0, -5}, {100, 5}, {100, -5}, {0, 10}}, {{5, 0}, {95, 0}}}, line, 1,
       "shapes.self-intersecting-outline"},
      {"two-point outline", {{{0, 0}, {100, 0}}, {{5, 0}, {95, 0}}}, line, 1, "shapes.outline-too-small"},
      {"zero thickness", bar, line, 0.0, "shapes.bad-option"},
      {"NaN thickness", bar, line, nan, "shapes.bad-option"},
  };
  for (const auto& c : cases) {
    TransferOptions o;
    o.thicknessScale = c.scale;
    const Transfer t = transferStroke(c.sample, c.trajectory, o);
    EXPECT_FALSE(t.ok()) << c.name;
    EXPECT_TRUE(t.outline.empty()) << c.name;
    bool found = false;
    for (const auto& d : t.diagnostics) found |= d.code == c.code && d.severity == Severity::Error;
    EXPECT_TRUE(found) << c.name << ": expected " << c.code;
  }
}

TEST(TransferSynthetic, AnAxisThatPokesOutALittleIsAWarningOnly) {
  // The median of a corpus stroke often ends just past its outline.
  const SampleStroke poke{barOutline(100, 5), straight({-3, 0}, {95, 0}, 4)};
  const Diagnostics d = checkSample(poke);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].code, "shapes.axis-leaves-outline");
  EXPECT_EQ(d[0].severity, Severity::Warning);
  EXPECT_TRUE(transferStroke(poke, straight({0, 0}, {150, 30}, 1)).ok());
}
