// Seeded random input for the whole chain: star-shaped and crossing
// outlines, axes inside, across and outside them, trajectories with
// repeated points, hairpins and huge coordinates. Nothing may throw or
// crash (the ASan build runs this too), an accepted transfer gives finite
// points, and a refused one says why.
#include "bifa/shapes/interpolate.h"
#include "bifa/shapes/transfer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <algorithm>
#include <random>

using namespace bifa;
using namespace bifa::shapes;

namespace {

struct Generator {
  std::mt19937 rng;
  explicit Generator(unsigned seed) : rng(seed) {}
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
  int count(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); }

  // A star-shaped ring about (200, 200); with `jumble` its points are
  // shuffled, which usually makes it cross itself.
  Polyline outline(bool jumble) {
    const int n = count(3, 80);
    Polyline ring;
    for (int i = 0; i < n; ++i) {
      const double a = 2 * 3.14159265358979 * i / n;
      const double r = uniform(5, 120);
      ring.push_back({200 + r * std::cos(a), 200 + r * std::sin(a)});
    }
    if (jumble) std::shuffle(ring.begin(), ring.end(), rng);
    return ring;
  }
  Polyline curve(double scale) {
    const int n = count(1, 40);
    Polyline c;
    for (int i = 0; i < n; ++i) {
      if (!c.empty() && count(0, 5) == 0) c.push_back(c.back());  // a repeated point
      else c.push_back({uniform(-1, 1) * scale + 200, uniform(-1, 1) * scale + 200});
    }
    return c;
  }
};

bool allFinite(const Polyline& l) {
  for (const Point& p : l)
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) return false;
  return true;
}

}  // namespace

TEST(TransferRandom, NeverCrashesAndAlwaysExplains) {
  Generator g(17);
  int accepted = 0, refused = 0;
  for (int k = 0; k < 400; ++k) {
    SampleStroke s{g.outline(k % 5 == 4), {}};
    // Mostly a short axis near the centre; sometimes anywhere.
    s.axis = k % 3 == 0 ? g.curve(300) : g.curve(30);
    const double scale = k % 7 == 0 ? 1e7 : 150;
    const Polyline trajectory = g.curve(scale);
    TransferOptions o;
    o.thicknessScale = k % 11 == 0 ? 3.0 : 1.0;
    const Transfer t = transferStroke(s, trajectory, o);
    if (t.ok()) {
      ++accepted;
      EXPECT_FALSE(t.outline.empty()) << k;
      EXPECT_TRUE(allFinite(t.outline)) << k;
    } else {
      ++refused;
      EXPECT_TRUE(t.outline.empty()) << k;
      EXPECT_TRUE(hasErrors(t.diagnostics)) << k;
    }
    const Interpolation in = interpolateCurves(s.axis, trajectory, 0.5);
    if (in.ok()) {
      EXPECT_TRUE(allFinite(in.curve)) << k;
    }
  }
  // Both kinds occur, so the test exercises both paths.
  std::printf("accepted %d, refused %d\n", accepted, refused);
  EXPECT_GT(accepted, 50);
  EXPECT_GT(refused, 50);
}
