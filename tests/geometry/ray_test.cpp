#include "bifa/geometry/ray.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace bifa::geometry;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Two 10 x 10 squares side by side, positively oriented (numeric x -> y).
const std::vector<Polyline> kSquares = {
    {{0, 0}, {10, 0}, {10, 10}, {0, 10}},
    {{20, 0}, {30, 0}, {30, 10}, {20, 10}},
};

}  // namespace

TEST(Ray, TableOfCases) {
  struct Case {
    const char* name;
    Point p, dir;
    double want;  // kInf: no hit
  } cases[] = {
      {"inside, +x", {5, 5}, {1, 0}, 5},
      {"inside, -x", {5, 5}, {-1, 0}, 5},
      {"inside, +y", {5, 2}, {0, 1}, 8},
      {"inside, -y", {5, 2}, {0, -1}, 2},
      {"inside, diagonal", {5, 5}, {M_SQRT1_2, M_SQRT1_2}, 5 * M_SQRT2},
      {"t is in units of |dir|", {5, 5}, {2, 0}, 2.5},
      {"outside, towards the first square", {-5, 5}, {1, 0}, 5},
      {"between the squares, the second is nearer", {15, 5}, {1, 0}, 5},
      {"between the squares, back to the first", {15, 5}, {-1, 0}, 5},
      {"outside, pointing away", {-5, 5}, {-1, 0}, kInf},
      {"passes above both", {-5, 20}, {1, 0}, kInf},
      {"on an edge: that edge is not met (t > 0)", {0, 5}, {1, 0}, 10},
      // Along the bottom edge: it is parallel (never met); the corner at
      // (0, 0) is the end of the left edge (exclusive), the corner at
      // (10, 0) the start of the right edge (inclusive).
      {"along an edge", {-5, 0}, {1, 0}, 15},
      {"through a vertex", {-5, -5}, {M_SQRT1_2, M_SQRT1_2}, 5 * M_SQRT2},
      {"zero direction", {5, 5}, {0, 0}, kInf},
  };
  for (const Case& c : cases) {
    const double got = rayHit(c.p, c.dir, kSquares);
    if (std::isinf(c.want)) EXPECT_TRUE(std::isinf(got) && got > 0) << c.name << ": " << got;
    else EXPECT_NEAR(got, c.want, 1e-12) << c.name;
  }
}

TEST(Ray, NoPolygonsOrDegenerateOnes) {
  EXPECT_EQ(rayHit({0, 0}, {1, 0}, {}), kInf);
  // A one-point polygon has a single zero-length edge: never met.
  EXPECT_EQ(rayHit({0, 0}, {1, 0}, {Polyline{Point{5, 0}}}), kInf);
  // An open two-point "polygon" is closed back on itself: both edges count.
  EXPECT_NEAR(rayHit({0, 0}, {1, 0}, {Polyline{{5, -1}, {5, 1}}}), 5.0, 1e-12);
}
