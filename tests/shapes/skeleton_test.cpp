#include "bifa/shapes/skeleton.h"

#include "shape_fixtures.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace bifa;
using namespace bifa::shapes;
using bifa::test::barOutline;
using bifa::test::straight;

TEST(Skeleton, EveryContourPointIsBoundAndRebuiltFromItsLocalFrame) {
  const Polyline outline = barOutline(100, 5);
  const Polyline axis = straight({5, 0}, {95, 0}, 18);  // a point every 5 units
  const SkeletonBuild b = buildSkeleton(outline, axis);
  ASSERT_TRUE(b.ok());
  EXPECT_TRUE(b.diagnostics.empty());
  const Skeleton& sk = b.skeleton;
  ASSERT_EQ(sk.bindings.size(), outline.size());
  std::size_t bound = 0;
  for (std::size_t i = 0; i < sk.bones.size(); ++i) {
    bound += sk.bones[i].size();
    for (int x : sk.bones[i]) EXPECT_EQ(sk.bindings[std::size_t(x)].axisIndex, int(i));
  }
  EXPECT_EQ(bound, outline.size());
  for (std::size_t x = 0; x < outline.size(); ++x) {
    const Binding& bd = sk.bindings[x];
    EXPECT_TRUE(bd.visible);
    const Point t = axisTangent(sk.axis, bd.axisIndex);
    const Point rebuilt = sk.axis[std::size_t(bd.axisIndex)] + bd.along * t + bd.across * Point{-t.y, t.x};
    EXPECT_NEAR(rebuilt.x, outline[x].x, 1e-9);
    EXPECT_NEAR(rebuilt.y, outline[x].y, 1e-9);
    // On a straight bar the closest axis point is the one nearest in x.
    const double ax = std::clamp(5.0 * std::round(outline[x].x / 5.0), 5.0, 95.0);
    EXPECT_NEAR(sk.axis[std::size_t(bd.axisIndex)].x, ax, 2.5 + 1e-9) << x;
  }
}

TEST(Skeleton, AnOccludedAxisPointIsPassedOverForAVisibleOne) {
  // A U: a wide left arm x in [0,30], a thin right arm x in [32,36], joined
  // by a bottom bar y in [60,70]. The axis runs down the left arm's middle
  // (x = 15), across the bottom and up the right arm (x = 34). The left
  // arm's inner edge at (30, 10) is 4 from the right arm's axis but the gap
  // lies between them: it must bind to the left arm's axis instead.
  const Polyline outline{{0, 0}, {30, 0}, {30, 10}, {30, 60}, {32, 60}, {32, 0}, {36, 0}, {36, 70}, {0, 70}};
  Polyline axis = straight({15, 0}, {15, 65}, 13);
  const Polyline across = straight({15, 65}, {34, 65}, 19);
  const Polyline up = straight({34, 65}, {34, 0}, 13);
  axis.insert(axis.end(), across.begin() + 1, across.end());
  axis.insert(axis.end(), up.begin() + 1, up.end());
  const SkeletonBuild b = buildSkeleton(outline, axis);
  ASSERT_TRUE(b.ok());
  EXPECT_FALSE(visibleFrom(outline, 2, {34, 10}));
  EXPECT_TRUE(visibleFrom(outline, 2, {15, 10}));
  const Binding& inner = b.skeleton.bindings[2];
  EXPECT_TRUE(inner.visible);
  EXPECT_DOUBLE_EQ(b.skeleton.axis[std::size_t(inner.axisIndex)].x, 15.0);
  EXPECT_DOUBLE_EQ(b.skeleton.axis[std::size_t(inner.axisIndex)].y, 10.0);
}

TEST(Skeleton, AnAxisThatSeesNothingFallsBackToTheNearestPointWithAWarning) {
  // The axis runs outside a square, behind the square's own far side.
  const Polyline outline{{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  const Polyline axis{{20, 2}, {20, 8}};
  const SkeletonBuild b = buildSkeleton(outline, axis);
  ASSERT_TRUE(b.ok());
  ASSERT_EQ(b.diagnostics.size(), 1u);
  EXPECT_EQ(b.diagnostics[0].code, "shapes.occluded-contour");
  EXPECT_EQ(b.diagnostics[0].severity, Severity::Warning);
  EXPECT_FALSE(b.skeleton.bindings[0].visible);  // (0,0) sees the axis only through the square
  EXPECT_EQ(b.skeleton.bindings[0].axisIndex, 0);
  EXPECT_TRUE(b.skeleton.bindings[1].visible);  // (10,0) is on the near side
}

TEST(Skeleton, CleansRepeatedPoints) {
  Polyline outline = barOutline(20, 2, 5);
  outline.insert(outline.begin() + 2, outline[2]);
  outline.push_back(outline.front());
  const SkeletonBuild b = buildSkeleton(outline, {{2, 0}, {2, 0}, {18, 0}});
  ASSERT_TRUE(b.ok());
  EXPECT_EQ(b.skeleton.outline.size(), barOutline(20, 2, 5).size());
  EXPECT_EQ(b.skeleton.axis.size(), 2u);
}

struct BadSkeletonCase {
  const char* name;
  Polyline outline;
  Polyline axis;
  const char* code;
};

TEST(Skeleton, BadInputGivesAClearError) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<BadSkeletonCase> cases{
      {"two-point outline", {{0, 0}, {1, 0}}, {{0, 0}, {1, 0}}, "shapes.outline-too-small"},
      {"flat outline", {{0, 0}, {1, 0}, {2, 0}, {1, 0}}, {{0, 0}, {1, 0}}, "shapes.degenerate-outline"},
      {"one-point axis", barOutline(10, 1), {{5, 0}}, "shapes.degenerate-axis"},
      {"repeated-point axis", barOutline(10, 1), {{5, 0}, {5, 0}}, "shapes.degenerate-axis"},
      {"NaN", barOutline(10, 1), {{nan, 0}, {5, 0}}, "shapes.non-finite"},
  };
  for (const auto& c : cases) {
    const SkeletonBuild b = buildSkeleton(c.outline, c.axis);
    EXPECT_FALSE(b.ok()) << c.name;
    ASSERT_FALSE(b.diagnostics.empty()) << c.name;
    EXPECT_EQ(b.diagnostics[0].code, c.code) << c.name;
    EXPECT_TRUE(b.skeleton.outline.empty()) << c.name;
  }
}
