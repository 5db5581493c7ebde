#include "bifa/shapes/thin.h"

#include "shapes_common_p.h"

#include "bifa/shapes/decompose.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace bifa::shapes {
namespace {

using geometry::Point;
using geometry::Polyline;

using detail::kDeg;
using detail::kPi;

using detail::makeDiagnostic;

using detail::cross;
using detail::signedTurn;
Point unit(Point v) {
  const double l = glm::length(v);
  return l > 0.0 ? v / l : Point{0.0, 0.0};
}
int wrap(int i, int n) { return ((i % n) + n) % n; }

struct Contour {
  Polyline p;
  std::vector<Point> v;  // unit velocity (central difference)
  int n = 0;
};

constexpr int kCoarseSide = 2048;

Contour prepare(const Polyline& outer, double spacing) {
  Polyline open = outer;
  open.push_back(outer.front());
  const int n = std::max(8, int(std::lround(geometry::length(open) / spacing)));
  Contour c;
  c.p = geometry::resample(open, n + 1);
  c.p.pop_back();
  c.n = n;
  c.v.resize(n);
  // Velocity over +-2 samples: the seed's v[t] = S[t+1] - S[t] (§3.1),
  // smoothed a little so that potrace's flattening does not show.
  for (int i = 0; i < n; ++i) c.v[i] = unit(c.p[wrap(i + 2, n)] - c.p[wrap(i - 2, n)]);
  return c;
}

// The weighted criteria of seed 001 §3.3 for the pair (i, j); infinity
// when the pair is not valid (velocities not opposite, B not across the
// ink from A, or the section line too skewed).
double pairCost(const Contour& c, int i, int j, double thickness, const ThinOptions& o) {
  const Point d = c.p[j] - c.p[i];
  const double len = glm::length(d);
  if (len <= 1e-9) return std::numeric_limits<double>::infinity();
  const Point va = c.v[i], vb = c.v[j];
  // Cheap test first: the velocities must point apart (most candidates fail here).
  if (-glm::dot(va, vb) < std::cos(o.maxOpposition * kDeg)) return std::numeric_limits<double>::infinity();
  // (2): v_b against -v_a.
  const double opposition = std::acos(std::clamp(-glm::dot(va, vb), -1.0, 1.0));
  if (opposition > o.maxOpposition * kDeg) return std::numeric_limits<double>::infinity();
  // (3): with the ink on the right, B lies a right (clockwise) turn from
  // v_a, and A a right turn from v_b.
  const double skewA = std::abs(signedTurn(va, d) - kPi / 2);
  const double skewB = std::abs(signedTurn(vb, -d) - kPi / 2);
  if (skewA > o.maxSkew * kDeg || skewB > o.maxSkew * kDeg) return std::numeric_limits<double>::infinity();
  return o.lengthWeight * len / thickness + o.angleWeight * opposition + o.perpendicularWeight * (skewA + skewB);
}

// Forward contour distance from i to j, in samples.
int ahead(int i, int j, int n) { return wrap(j - i, n); }

// Walks from the pair (a, b): direction +1 advances a and retreats b,
// -1 the reverse. Appends the pairs found (not the start).
// `pairs` counts the pairs scored; the walk stops (`stopped` set) once it
// would pass o.maxPairs.
std::vector<std::pair<int, int>> walk(const Contour& c, int a, int b, int direction, double thickness,
                                      const ThinOptions& o, double& pairs, bool& stopped) {
  std::vector<std::pair<int, int>> out;
  const int n = c.n;
  for (int guard = 0; guard < n; ++guard) {
    // The contour left between A and B on the side being walked into.
    const int gap = direction > 0 ? ahead(a, b, n) : ahead(b, a, n);
    if (gap <= 2) break;
    const double len = glm::length(c.p[b] - c.p[a]);
    const int reach = std::clamp(int(std::ceil(o.reach * len / o.spacing)), 1, std::max(1, gap / 2));
    double best = std::numeric_limits<double>::infinity();
    int bestA = -1, bestB = -1, bestStep = 0;
    // Searched first within a short window (a quarter of |D|, at least 2
    // samples), where the next pair of a straight or gently curved stroke
    // lies, and over the seed's full reach only when that window has no
    // valid pair (a sharp turn, Figure 16). The full search every step made
    // thinning the slowest stage of tracing.
    const int shortReach = std::min(reach, std::max(2, int(std::ceil(0.25 * len / o.spacing))));
    for (int window : {shortReach, reach}) {
      // A window scores about window^2 / 2 pairs: a section hundreds of px
      // long (no stroke has one) would take minutes to walk.
      const double windowPairs = 0.5 * (double(window) + 1) * (double(window) + 2);
      if (pairs + windowPairs > o.maxPairs) {
        stopped = true;
        return out;
      }
      pairs += windowPairs;
      for (int da = 0; da <= window; ++da) {
        for (int db = 0; db <= window; ++db) {
          if (da == 0 && db == 0) continue;  // at least one must advance
          if (da + db >= gap) continue;      // A and B may not pass each other
          if (da + db > window) break;       // the seed's bound: at most reach x |D| of contour in all
          const int na = wrap(a + direction * da, n), nb = wrap(b - direction * db, n);
          const double cost = pairCost(c, na, nb, thickness, o);
          // Ties go to the smaller step, so that the pairs stay dense.
          if (cost < best || (cost == best && da + db < bestStep)) {
            best = cost;
            bestA = na;
            bestB = nb;
            bestStep = da + db;
          }
        }
      }
      if (bestA >= 0 || window == reach) break;
    }
    if (bestA < 0 || !std::isfinite(best)) break;
    a = bestA;
    b = bestB;
    out.emplace_back(a, b);
  }
  return out;
}

}  // namespace

CentralAxis centralAxis(const Shape& stroke, const ThinOptions& o) {
  CentralAxis result;
  if (!(o.spacing > 0.0) || o.lengthWeight < 0.0 || o.angleWeight < 0.0 || o.perpendicularWeight < 0.0 ||
      !(o.maxOpposition > 0.0) || !(o.maxSkew > 0.0) || !(o.reach > 0.0) || !(o.maxPairs >= 0.0)) {
    result.diagnostics.push_back(
        makeDiagnostic(Severity::Error, "thin.bad-option", "a thinning option is out of its range (thin.h)"));
    return result;
  }
  const double thickness = strokeThickness(Shape{stroke.outer, {}});
  if (stroke.outer.size() < 3 || !(thickness > 0.0)) {
    result.diagnostics.push_back(
        makeDiagnostic(Severity::Error, "thin.degenerate", "the stroke has under 3 points or no area"));
    return result;
  }
  // Refused before resampling: a contour this long is no stroke, and its
  // samples would not fit an int (or memory) long before the search ended.
  Polyline closed = stroke.outer;
  closed.push_back(stroke.outer.front());
  if (const double samples = geometry::length(closed) / o.spacing; !(samples <= double(kMaxThinSamples))) {
    result.diagnostics.push_back(makeDiagnostic(
        Severity::Error, "thin.too-long",
        "the stroke's contour is " + std::to_string(std::llround(std::min(samples, 1e15))) +
            " samples long; the limit is " + std::to_string(kMaxThinSamples)));
    return result;
  }
  const Contour c = prepare(stroke.outer, o.spacing);
  const int n = c.n;

  // The initial pair: the best over the whole contour (seed 001 §3.3). It
  // is searched on a coarse grid of every `step`-th sample first and then
  // refined around the best coarse pair: the plain search, every A against
  // every B, costs n^2 / 2 and was most of the tracing time of a character.
  // The grid has at most kCoarseSide points a side, so that a long thin
  // contour (whose thickness gives a step of 1) costs kCoarseSide^2 / 2
  // pairs at most; a glyph's stroke has a few hundred samples and is not
  // affected.
  const int step = std::max({1, int(std::lround(0.25 * thickness / o.spacing)), (n + kCoarseSide - 1) / kCoarseSide});
  double best = std::numeric_limits<double>::infinity();
  int a0 = -1, b0 = -1;
  for (int i = 0; i < n; i += step) {
    for (int j = i + 3; j < n; j += step) {
      const double cost = pairCost(c, i, j, thickness, o);
      if (cost < best) {
        best = cost;
        a0 = i;
        b0 = j;
      }
    }
  }
  if (a0 >= 0) {
    const int ca = a0, cb = b0;
    for (int da = -step; da <= step; ++da)
      for (int db = -step; db <= step; ++db) {
        const int i = wrap(ca + da, n), j = wrap(cb + db, n);
        if (i == j) continue;
        const double cost = pairCost(c, i, j, thickness, o);
        if (cost < best) {
          best = cost;
          a0 = i;
          b0 = j;
        }
      }
    // The walks below take a0 as the point whose advance runs towards b0.
    if (a0 > b0) std::swap(a0, b0);
  }
  if (a0 < 0) {
    Point centre{0.0, 0.0};
    for (const Point& p : c.p) centre += p / double(n);
    result.axis = {centre};
    result.widths = {0.0};
    result.diagnostics.push_back(makeDiagnostic(Severity::Warning, "thin.no-pair",
                                                "no two contour points pair up: the axis is the centroid"));
    return result;
  }
  // The pair (i, j) with i < j: the walk that advances i runs towards j.
  double pairs = 0.0;
  bool stopped = false;
  const auto forward = walk(c, a0, b0, +1, thickness, o, pairs, stopped);
  const auto backward = walk(c, a0, b0, -1, thickness, o, pairs, stopped);
  result.pairsScored = pairs;
  if (stopped)
    result.diagnostics.push_back(makeDiagnostic(Severity::Warning, "thin.work-limit",
                                                "the pairing walk stopped at the work limit (maxPairs): the axis is "
                                                "the part found before it"));

  // Consecutive equal points (a tip on the last midpoint) are kept once.
  auto push = [&](Point p, double width) {
    if (!result.axis.empty() && glm::length(p - result.axis.back()) < 1e-9) return;
    result.axis.push_back(p);
    result.widths.push_back(width);
  };
  auto addTip = [&](int a, int b, int direction) {
    // The middle of the contour between the last pair, the tip of the stroke.
    const int gap = direction > 0 ? ahead(a, b, n) : ahead(b, a, n);
    const int mid = direction > 0 ? wrap(a + gap / 2, n) : wrap(b + gap / 2, n);
    push(c.p[mid], 0.0);
  };
  auto addPair = [&](int a, int b) {
    result.sections.push_back({c.p[a], c.p[b]});
    push(0.5 * (c.p[a] + c.p[b]), glm::length(c.p[b] - c.p[a]));
  };
  {
    const auto [a, b] = backward.empty() ? std::pair<int, int>{a0, b0} : backward.back();
    addTip(a, b, -1);
  }
  for (auto it = backward.rbegin(); it != backward.rend(); ++it) addPair(it->first, it->second);
  result.firstPair = int(result.sections.size());
  addPair(a0, b0);
  for (const auto& [a, b] : forward) addPair(a, b);
  {
    const auto [a, b] = forward.empty() ? std::pair<int, int>{a0, b0} : forward.back();
    addTip(a, b, +1);
  }
  return result;
}

}  // namespace bifa::shapes
