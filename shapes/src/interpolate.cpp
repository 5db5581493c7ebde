#include "bifa/shapes/interpolate.h"

#include "plane_p.h"

#include <algorithm>
#include <cmath>

namespace bifa::shapes {

using namespace detail;

Polyline blend(const Correspondence& c, double t) {
  Polyline out(c.a.size());
  for (std::size_t k = 0; k < c.a.size(); ++k) out[k] = (1.0 - t) * c.a[k] + t * c.b[k];
  return out;
}

namespace {

Interpolation finish(const Correspondence& c, double t) {
  Interpolation r;
  r.diagnostics = c.diagnostics;
  if (!(t >= 0.0 && t <= 1.0))
    r.diagnostics.push_back({Severity::Error, "shapes.bad-option", "t must lie in [0, 1]", {}});
  if (r.ok()) r.curve = blend(c, t);
  return r;
}

}  // namespace

Interpolation interpolateCurves(const Polyline& a, const Polyline& b, double t, const CorrespondenceOptions& options) {
  // Seed 001 §6.4: the correspondence "did not disturb the curve's
  // characteristics", because matched corners share one index and so move
  // as one point.
  return finish(correspond(a, b, options), t);
}

Interpolation interpolateCurvesNaive(const Polyline& a, const Polyline& b, double t, int samples) {
  return finish(correspondNaive(a, b, samples), t);
}

Turn sharpestTurn(const Polyline& curve, double window) {
  Turn best;
  const double total = geometry::length(curve);
  if (!(window > 0.0) || total < 2.0 * window) return best;
  const double step = window / 4.0;
  for (double s = window; s <= total - window + 1e-12; s += step) {
    const Point p = geometry::pointAt(curve, s);
    const Point in = p - geometry::pointAt(curve, s - window);
    const Point out = geometry::pointAt(curve, s + window) - p;
    if (glm::length(in) < 1e-12 || glm::length(out) < 1e-12) continue;
    const double turn = std::abs(wrapAngle(angleOf(out) - angleOf(in)));
    if (turn > best.angle) best = {turn, s};
  }
  return best;
}

}  // namespace bifa::shapes
