// White-box tests of the sweep's internal stages (brush/src/sweep_stages_p.h):
// the fast hull of two footprint polygons against the plain one.
#include "sweep_stages_p.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace bifa::brush::detail {
namespace {

using geometry::Point;
using geometry::Polyline;

TEST(SortRunsByXY, SortsAsStdSortDoes) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coord(-5.0, 5.0);
  std::uniform_int_distribution<int> size(0, 60), pattern(0, 3);
  for (int trial = 0; trial < 2000; ++trial) {
    Polyline pts(std::size_t(size(rng)));
    const int kind = pattern(rng);
    for (std::size_t i = 0; i < pts.size(); ++i) {
      if (kind == 0) pts[i] = {coord(rng), coord(rng)};                            // no order
      if (kind == 1) pts[i] = {std::round(coord(rng)), std::round(coord(rng))};    // many ties
      if (kind == 2) pts[i] = {std::cos(0.3 * double(i)), std::sin(0.3 * double(i))};  // up and down
      if (kind == 3) pts[i] = {double(i % 7), double(trial % 3)};                  // runs with equal points
    }
    Polyline fast = pts, plain = pts;
    sortRunsByXY(fast);
    std::sort(plain.begin(), plain.end(), lessXY);
    ASSERT_EQ(fast, plain) << "trial " << trial;
  }
}

TEST(HullOfPolygons, SameAsThePlainHullOfFootprintPairs) {
  // Footprint pairs as stage 3 meets them on bad intervals: nested, nearly
  // nested, touching, apart, thin and round, at all angles, at the flatness
  // of 400 px and of finer outputs.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int nonTrivial = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    Footprint f0, f1;
    f0.centre = {200.0 + 50.0 * unit(rng), 200.0 + 50.0 * unit(rng)};
    f0.angle = 6.3 * unit(rng);
    f0.major = 0.35 + 20.0 * unit(rng);
    f0.minor = 0.35 + f0.major * unit(rng);
    f1 = f0;
    const double reach = trial % 3 == 0 ? 0.2 : trial % 3 == 1 ? 3.0 : 30.0;
    f1.centre += Point{reach * (unit(rng) - 0.5), reach * (unit(rng) - 0.5)};
    f1.angle += (trial % 2 ? 0.05 : 2.0) * (unit(rng) - 0.5);
    f1.major = std::max(0.35, f1.major * (0.5 + unit(rng)));
    f1.minor = std::max(0.35, f1.minor * (0.5 + unit(rng)));
    const double flat = trial % 4 == 0 ? 0.025 : 0.1;
    const Polyline a = footprintPolygon(f0, flat), b = footprintPolygon(f1, flat);
    Polyline both = a;
    both.insert(both.end(), b.begin(), b.end());
    const Polyline fast = hullOfPolygons(a, b), plain = convexHull(both);
    ASSERT_EQ(fast, plain) << "trial " << trial;
    nonTrivial += fast.size() > std::max(a.size(), b.size()) / 2;
  }
  EXPECT_GT(nonTrivial, 2000);
}

}  // namespace
}  // namespace bifa::brush::detail
