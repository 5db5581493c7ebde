#pragma once
// Curve interpolation (seed 001 §6.4): the in-between curves of two curves,
// point by point along their correspondence (§3.5), against the naive
// path-length interpolation of common vector software (Raphael, Figure 39).
// Curves are open polylines in writing order, in any plane frame.
#include "bifa/geometry/diagnostic.h"
#include "bifa/shapes/correspondence.h"
#include "bifa/shapes/transfer.h"

namespace bifa::shapes {

struct Interpolation {
  Polyline curve;  // empty on errors
  Diagnostics diagnostics;
  [[nodiscard]] bool ok() const { return !hasErrors(diagnostics); }
};

// (1 - t)·a[k] + t·b[k] over a correspondence's two resampled curves.
// Precondition: c.a.size() == c.b.size() (every Correspondence this module
// returns holds it). t = 0 gives c.a, t = 1 gives c.b.
[[nodiscard]] Polyline blend(const Correspondence& c, double t);

// The curve at t in [0, 1] between a and b, by correspondence. Errors: those
// of correspond(), shapes.bad-option (t not in [0, 1]).
[[nodiscard]] Interpolation interpolateCurves(const Polyline& a, const Polyline& b, double t,
                                              const CorrespondenceOptions& options = {});
// The same by naive path-length correspondence (correspondNaive).
[[nodiscard]] Interpolation interpolateCurvesNaive(const Polyline& a, const Polyline& b, double t, int samples = 64);

// Stroke interpolation (seed 001 §6.4, Figure 40: "combining curve
// interpolation and stroke deformation"). The axis at t is
// interpolateCurves(a.axis, b.axis, t); both samples are transferred onto
// it, so both outlines hug one backbone; each is then resampled to
// `outlinePoints` points by arc length, counter-clockwise (positive signed
// area), from its point furthest behind the axis's start (the tip of the
// starting cap), and the two are blended point by point. Errors: those of
// interpolateCurves and transferStroke. outlinePoints is clamped to
// [16, 100000].
struct StrokeInterpolation {
  Polyline outline;  // closed, the closing edge implied; empty on errors
  Polyline axis;     // the interpolated axis
  Diagnostics diagnostics;
  [[nodiscard]] bool ok() const { return !hasErrors(diagnostics); }
};
[[nodiscard]] StrokeInterpolation interpolateStrokes(const SampleStroke& a, const SampleStroke& b, double t,
                                                     int outlinePoints = 256, const TransferOptions& options = {});

struct Turn {
  double angle = 0.0;  // radians, [0, π]: how far the direction turns across the window
  double at = 0.0;     // arc length of the window's middle
};
// The sharpest turn of a curve: the largest angle between the chord over the
// `window` of arc length before a point and the chord over the window after
// it, the point stepping by window / 4. A corner turns fully within one
// window; a rounded corner spread over more than two windows turns less.
// This is the measure of issue 17's corner test (a halfway frame keeps a
// corner when its sharpest turn is within 10° of the two ends' mean).
// Precondition: window > 0. A curve shorter than two windows gives {0, 0}.
[[nodiscard]] Turn sharpestTurn(const Polyline& curve, double window);

}  // namespace bifa::shapes
