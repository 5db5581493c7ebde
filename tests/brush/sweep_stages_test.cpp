// White-box tests of the sweep's internal stages (brush/src/sweep_stages_p.h):
// the hulls that cover bad intervals against the plain hull of each
// interval's footprint polygons.
#include "sweep_stages_p.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace bifa::brush::detail {
namespace {

using geometry::Point;
using geometry::Polyline;

Polyline ellipsePolygonForTest(const Ellipse& e, double flat) {
  Footprint f;
  f.centre = e.c;
  f.major = std::sqrt(e.a2);
  f.minor = std::sqrt(e.b2);
  f.angle = e.phi;
  return footprintPolygon(f, flat);
}

// How far p lies outside the convex, positively oriented polygon `poly`
// (0 or less: inside): the largest outward offset over its edges.
double outside(const Polyline& poly, Point p) {
  double worst = -1e300;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Point a = poly[i], b = poly[(i + 1) % poly.size()];
    const Point d = b - a;
    const double len = std::hypot(d.x, d.y);
    if (len < 1e-12) continue;
    worst = std::max(worst, (d.y * (p.x - a.x) - d.x * (p.y - a.y)) / len);
  }
  return worst;
}

double signedArea(const Polyline& poly) {
  double a = 0.0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Point p = poly[i], q = poly[(i + 1) % poly.size()];
    a += p.x * q.y - p.y * q.x;
  }
  return 0.5 * a;
}

Footprint randomFootprint(std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Footprint f;
  f.centre = {200.0 + 50.0 * unit(rng), 200.0 + 50.0 * unit(rng)};
  f.angle = 6.3 * unit(rng);
  f.major = 0.35 + 20.0 * unit(rng);
  f.minor = 0.35 + f.major * unit(rng);
  return f;
}

TEST(SupportHull, MatchesThePlainHullOfFootprintPairsWithinTwiceTheFlatness) {
  // Footprint pairs as stage 3 meets them on bad intervals: nested, nearly
  // nested, touching, apart, thin and round, at all angles, at the flatness
  // of 400 px and of finer outputs. Both polygons are inscribed in the same
  // hull: the plain one's chords within the flatness of it, the support
  // hull within twice that (sweep_stages_p.h).
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int nonTrivial = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const Footprint f0 = randomFootprint(rng);
    Footprint f1 = f0;
    const double reach = trial % 3 == 0 ? 0.2 : trial % 3 == 1 ? 3.0 : 30.0;
    f1.centre += Point{reach * (unit(rng) - 0.5), reach * (unit(rng) - 0.5)};
    f1.angle += (trial % 2 ? 0.05 : 2.0) * (unit(rng) - 0.5);
    f1.major = std::max(0.35, f1.major * (0.5 + unit(rng)));
    f1.minor = std::max(0.35, f1.minor * (0.5 + unit(rng)));
    const double flat = trial % 4 == 0 ? 0.025 : 0.1;
    const std::vector<Ellipse> es{Ellipse(f0), Ellipse(f1)};
    const Polyline fast = supportHull(es, 0, 1, runDirections(es, 0, 1, flat));
    Polyline both = footprintPolygon(f0, flat);
    const Polyline b = footprintPolygon(f1, flat);
    both.insert(both.end(), b.begin(), b.end());
    const Polyline plain = convexHull(both);
    ASSERT_GT(signedArea(fast), 0.0) << "trial " << trial;
    for (const Point& p : fast) ASSERT_LE(outside(plain, p), flat + 1e-9) << "trial " << trial;
    for (const Point& p : plain) ASSERT_LE(outside(fast, p), 2.0 * flat + 1e-9) << "trial " << trial;
    const std::size_t owners = std::count_if(plain.begin(), plain.end(), [&](const Point& p) {
      return std::find(b.begin(), b.end(), p) != b.end();
    });
    nonTrivial += owners > 0 && owners < plain.size();  // both footprints on the hull
  }
  EXPECT_GT(nonTrivial, 1500);
}

// Runs of footprints like those stage 3 meets, one kind per case.
std::vector<Ellipse> runOf(int kind, int n) {
  std::vector<Ellipse> es;
  for (int i = 0; i < n; ++i) {
    const double t = double(i) / double(n - 1);
    Footprint f;
    switch (kind) {
      case 0:  // kai-ref's thin footprint turning as it moves along itself
        f.centre = {100.0 - 8.0 * t, 50.0};
        f.major = 13.0;
        f.minor = 0.35 + 1.5 * std::fabs(t - 0.5);
        f.angle = 3.1 + 0.3 * t;
        break;
      case 1:  // pressing down in place
        f.centre = {50.0 + 0.2 * t, 50.0};
        f.major = 2.0 + 10.0 * t;
        f.minor = 1.0 + 6.0 * t;
        f.angle = 0.4;
        break;
      case 2:  // a round footprint on a tight arc: pockets inside the bend
        f.centre = {50.0 + 20.0 * std::cos(3.0 * t), 50.0 + 20.0 * std::sin(3.0 * t)};
        f.major = f.minor = 3.0;
        break;
      default:  // a sharp V, its notch between the arms
        f.centre = t < 0.5 ? Point{50.0 + 40.0 * t, 50.0 + 80.0 * t} : Point{70.0 + 40.0 * (t - 0.5), 90.0 - 80.0 * (t - 0.5)};
        f.major = 4.0;
        f.minor = 2.0;
        f.angle = t < 0.5 ? 1.1 : -1.1;
        break;
    }
    es.emplace_back(f);
  }
  return es;
}

TEST(EmitBadRun, CoversThePairHullsAndReachesNoFurtherThanTheTolerance) {
  const double flat = 0.1, tol = 0.05;
  for (int kind = 0; kind < 4; ++kind)
    for (const int n : {2, 3, 9, 40, 120}) {
      SCOPED_TRACE("kind " + std::to_string(kind) + ", " + std::to_string(n) + " footprints");
      const std::vector<Ellipse> es = runOf(kind, n);
      std::vector<Polyline> groups;
      const geometry::Affine identity;
      PieceSink sink(identity, groups);
      emitBadRun(es, 0, es.size() - 2, flat, tol, sink);
      ASSERT_FALSE(groups.empty());
      ASSERT_LE(groups.size(), es.size() - 1);
      // The plain reference: one hull per interval.
      std::vector<Polyline> pairs;
      for (std::size_t r = 0; r + 1 < es.size(); ++r) {
        Polyline both = ellipsePolygonForTest(es[r], flat);
        const Polyline b = ellipsePolygonForTest(es[r + 1], flat);
        both.insert(both.end(), b.begin(), b.end());
        pairs.push_back(convexHull(both));
      }
      const auto distanceToPairs = [&](Point p) {
        double d = 1e300;
        for (const Polyline& h : pairs) d = std::min(d, std::max(0.0, outside(h, p)));
        return d;
      };
      // Covered: every pair hull's vertex lies in a group (within twice the
      // flatness, as supportHull's polygons keep).
      for (const Polyline& h : pairs)
        for (const Point& p : h) {
          double d = 1e300;
          for (const Polyline& g : groups) d = std::min(d, std::max(0.0, outside(g, p)));
          ASSERT_LE(d, 2.0 * flat + 1e-9);
        }
      // No further: every point along every group's edges lies within the
      // tolerance (plus the flatness both polygons cut) of some pair hull.
      for (const Polyline& g : groups) {
        ASSERT_GT(signedArea(g), 0.0);
        for (std::size_t i = 0; i < g.size(); ++i)
          for (int k = 0; k <= 8; ++k) {
            const Point p = g[i] + (g[(i + 1) % g.size()] - g[i]) * (double(k) / 8.0);
            ASSERT_LE(distanceToPairs(p), tol + flat + 1e-9) << "edge " << i << " at " << k << "/8";
          }
      }
      if (n == 120) {
        if (kind < 2) EXPECT_LE(groups.size(), 119u / 8) << "a smooth run shares hulls";
        else EXPECT_GT(groups.size(), 119u / 48 + 1) << "a bend splits the run";
      }
    }
}

}  // namespace
}  // namespace bifa::brush::detail
