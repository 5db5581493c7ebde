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

namespace {

// The ring resampled to n points by arc length, counter-clockwise, starting
// at its vertex furthest along `back` from `origin`.
Polyline alignRing(Polyline ring, Point origin, Point back, int n) {
  if (signedArea(ring) < 0) std::reverse(ring.begin(), ring.end());
  std::size_t start = 0;
  for (std::size_t i = 1; i < ring.size(); ++i)
    if (glm::dot(ring[i] - origin, back) > glm::dot(ring[start] - origin, back)) start = i;
  std::rotate(ring.begin(), ring.begin() + std::ptrdiff_t(start), ring.end());
  ring.push_back(ring.front());  // walk the closing edge too
  Polyline out = geometry::resample(ring, n + 1);
  out.pop_back();  // the repeated start
  return out;
}

}  // namespace

StrokeInterpolation interpolateStrokes(const SampleStroke& a, const SampleStroke& b, double t, int outlinePoints,
                                       const TransferOptions& options) {
  StrokeInterpolation r;
  const Interpolation axis = interpolateCurves(a.axis, b.axis, t, options.correspondence);
  r.diagnostics = axis.diagnostics;
  if (!axis.ok()) return r;
  r.axis = axis.curve;
  // Seed 001 §6.4, Figure 40: the in-between stroke is deformed onto the
  // in-between curve. Both samples go onto it, and their shapes are blended.
  const Transfer ta = transferStroke(a, r.axis, options), tb = transferStroke(b, r.axis, options);
  r.diagnostics.insert(r.diagnostics.end(), ta.diagnostics.begin(), ta.diagnostics.end());
  r.diagnostics.insert(r.diagnostics.end(), tb.diagnostics.begin(), tb.diagnostics.end());
  if (!ta.ok() || !tb.ok()) return r;
  const int n = std::clamp(outlinePoints, 16, 100000);
  // The direction the axis leaves its start in (its first distinct point).
  Point dir{1, 0};
  for (const Point& p : r.axis)
    if (glm::distance(p, r.axis.front()) > 1e-9) {
      dir = glm::normalize(p - r.axis.front());
      break;
    }
  const Point back = -dir;
  const Polyline ra = alignRing(ta.outline, r.axis.front(), back, n);
  const Polyline rb = alignRing(tb.outline, r.axis.front(), back, n);
  r.outline.resize(std::size_t(n));
  for (std::size_t k = 0; k < r.outline.size(); ++k) r.outline[k] = (1.0 - t) * ra[k] + t * rb[k];
  return r;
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
