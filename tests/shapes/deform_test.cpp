#include "bifa/shapes/deform.h"

#include "shape_fixtures.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace bifa;
using namespace bifa::shapes;
using bifa::test::barOutline;
using bifa::test::straight;

namespace {

// A bar [0,100] x [-5,5] bound to a 19-point axis from (5,0) to (95,0).
Skeleton bar() {
  SkeletonBuild b = buildSkeleton(barOutline(100, 5), straight({5, 0}, {95, 0}, 18));
  EXPECT_TRUE(b.ok());
  return b.skeleton;
}

Point rotate(Point p, double a) { return {std::cos(a) * p.x - std::sin(a) * p.y, std::sin(a) * p.x + std::cos(a) * p.y}; }

void expectSame(const Polyline& got, const Polyline& want, double tol, const char* what) {
  ASSERT_EQ(got.size(), want.size()) << what;
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_NEAR(got[i].x, want[i].x, tol) << what << " point " << i;
    EXPECT_NEAR(got[i].y, want[i].y, tol) << what << " point " << i;
  }
}

}  // namespace

TEST(Deform, AnUnmovedBackboneLeavesTheStrokeAsItIs) {
  const Skeleton sk = bar();
  expectSame(rigidDeform(sk, sk.axis), sk.outline, 1e-12, "rigid");
  expectSame(fanJoints(sk, sk.axis, sk.outline), sk.outline, 1e-9, "fan");
  expectSame(stretchLength(sk, sk.axis, sk.outline, 1.0), sk.outline, 1e-9, "stretch");
  const Deformation d = deform(sk, sk.axis);
  ASSERT_TRUE(d.ok());
  expectSame(d.outline, sk.outline, 1e-9, "deform");
  EXPECT_EQ(d.loopsCut, 0);
}

TEST(Deform, RigidDeformMovesEachBoneAsOneBody) {
  // Any new backbone: within one bone every distance is kept, because all
  // its points move by the same displacement.
  const Skeleton sk = bar();
  Polyline nx = sk.axis;
  for (std::size_t i = 0; i < nx.size(); ++i) nx[i] += Point{0.7 * double(i * i) - 3.0, 4.0 * std::sin(double(i))};
  const Polyline n = rigidDeform(sk, nx);
  for (std::size_t i = 0; i < sk.bones.size(); ++i)
    for (int x : sk.bones[i]) {
      const Point moved = n[std::size_t(x)] - nx[i];
      const Point was = sk.outline[std::size_t(x)] - sk.axis[i];
      EXPECT_NEAR(moved.x, was.x, 1e-12);
      EXPECT_NEAR(moved.y, was.y, 1e-12);
    }
}

struct RigidMotion {
  const char* name;
  double angle;
  Point shift;
};

TEST(Deform, ARigidMotionOfTheBackboneMovesTheWholeStrokeRigidly) {
  // Seed 001 §3.7: the deformation is translation and rotation invariant.
  const Skeleton sk = bar();
  const std::vector<RigidMotion> motions{
      {"shift", 0.0, {30, -12}}, {"quarter turn", std::numbers::pi / 2, {0, 0}},
      {"turn and shift", 2.5, {-40, 7}}, {"half turn", std::numbers::pi, {100, 0}}};
  for (const auto& m : motions) {
    Polyline nx, want;
    for (const Point& p : sk.axis) nx.push_back(rotate(p, m.angle) + m.shift);
    for (const Point& p : sk.outline) want.push_back(rotate(p, m.angle) + m.shift);
    const Deformation d = deform(sk, nx);
    ASSERT_TRUE(d.ok()) << m.name;
    expectSame(d.outline, want, 1e-9, m.name);
  }
}

TEST(Deform, LengthStretchScalesArcLengthAlongTheAxisAndKeepsTheWidth) {
  // The backbone is stretched to twice its length along x. With blend 1 each
  // side point that projects onto the axis lands exactly where the stretch
  // maps it (x -> 5 + 2(x - 5)) at the same height; the seed's blend 0.5
  // lands halfway between that and the rigid result.
  const Skeleton sk = bar();
  Polyline nx;
  for (const Point& p : sk.axis) nx.push_back({5 + 2 * (p.x - 5), 0});
  const Polyline rigid = rigidDeform(sk, nx);
  const Polyline full = stretchLength(sk, nx, rigid, 1.0);
  const Polyline half = stretchLength(sk, nx, rigid, 0.5);
  double sideBefore = 0, sideAfter = 0;
  Point previous{};
  bool havePrevious = false;
  for (std::size_t x = 0; x < sk.outline.size(); ++x) {
    const Point s = sk.outline[x];
    if (s.x < 5 || s.x > 95) continue;  // the caps project off the axis
    EXPECT_NEAR(full[x].x, 5 + 2 * (s.x - 5), 1e-9);
    EXPECT_NEAR(full[x].y, s.y, 1e-12);
    EXPECT_NEAR(half[x].x, 0.5 * (rigid[x].x + full[x].x), 1e-9);
    if (s.y < 0) {  // the lower side, points in order of x
      if (havePrevious) {
        sideBefore += s.x - previous.x;
        sideAfter += full[x].x - (5 + 2 * (previous.x - 5));
      }
      previous = s;
      havePrevious = true;
    }
  }
  EXPECT_GT(sideBefore, 80);
  EXPECT_NEAR(sideAfter, 2 * sideBefore, 1e-9);
}

TEST(Deform, JointFanningTurnsLeavesAboutTheJointAndKeepsTheirSide) {
  // The backbone bends by 90° at its middle joint: the joint's leaves keep
  // their distance to the joint, stay on their side of the backbone, and
  // the fan's angles are stretched linearly (a leaf square to the old axis
  // ends up on the new fan's bisector).
  const Skeleton sk = bar();
  const std::size_t j = 9;  // the joint at (50, 0)
  Polyline nx = sk.axis;
  for (std::size_t i = j + 1; i < nx.size(); ++i) nx[i] = {50, sk.axis[i].x - 50};  // down +y after the joint
  const Polyline fanned = fanJoints(sk, nx, rigidDeform(sk, nx));
  ASSERT_FALSE(sk.bones[j].empty());
  for (int x : sk.bones[j]) {
    const Point was = sk.outline[std::size_t(x)] - sk.axis[j];
    const Point now = fanned[std::size_t(x)] - nx[j];
    EXPECT_NEAR(glm::length(now), glm::length(was), 1e-9);
    if (std::abs(was.x) < 1e-9) {
      // (50, ±5): square to the old axis, so on the bisector of the new fan.
      // The inner fan (between -x and +y) has its bisector at 135°, the outer at -45°.
      const double a = std::atan2(now.y, now.x);
      EXPECT_NEAR(a, was.y > 0 ? 3 * std::numbers::pi / 4 : -std::numbers::pi / 4, 1e-9);
    }
  }
}

TEST(Deform, RectifyCutsTheSmallLoopOfCrossedLeaves) {
  // A square whose top edge folds over itself in a small loop.
  const Polyline looped{{0, 0}, {10, 0}, {10, 10}, {6, 10}, {3, 12}, {3, 8}, {5, 11}, {0, 10}};
  ASSERT_TRUE(bifa::test::ringSelfIntersects(looped));
  const Rectified r = rectify(looped);
  EXPECT_EQ(r.loopsCut, 1);
  EXPECT_FALSE(bifa::test::ringSelfIntersects(r.outline));
  EXPECT_LT(r.outline.size(), looped.size());
  // Two loops, one of them on the first edge and one across the ring's seam
  // (the last edges and the first): both are cut.
  const Polyline twice{{0, 0}, {4, 0}, {3, -2}, {2, 1}, {10, 0}, {10, 10}, {0, 10}, {2, -1}};
  ASSERT_TRUE(bifa::test::ringSelfIntersects(twice));
  const Rectified r2 = rectify(twice);
  EXPECT_EQ(r2.loopsCut, 2);
  EXPECT_FALSE(bifa::test::ringSelfIntersects(r2.outline));
  // A simple contour comes back unchanged.
  const Polyline square = barOutline(10, 5);
  const Rectified same = rectify(square);
  EXPECT_EQ(same.loopsCut, 0);
  expectSame(same.outline, square, 0, "square");
}

TEST(Deform, BadInputGivesAClearError) {
  const Skeleton sk = bar();
  const Deformation wrongSize = deform(sk, straight({0, 0}, {10, 0}, 3));
  EXPECT_FALSE(wrongSize.ok());
  EXPECT_EQ(wrongSize.diagnostics.at(0).code, "shapes.axis-size-mismatch");
  EXPECT_TRUE(wrongSize.outline.empty());
  Polyline nan = sk.axis;
  nan[3].y = std::nan("");
  EXPECT_EQ(deform(sk, nan).diagnostics.at(0).code, "shapes.non-finite");
  EXPECT_EQ(deform(Skeleton{}, {}).diagnostics.at(0).code, "shapes.empty-skeleton");
}
