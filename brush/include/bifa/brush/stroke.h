#pragma once
// The stroke model (seed 000 §4.1): an elliptic contact footprint moved along
// a trajectory, sized and turned by a StrokeProfile; and two ways to turn it
// into ink: the envelope outline (fast, seed 001 §7.1 slope theorem) and the
// stamping reference (slow twin, the seed's glDrawPixels stamping).
//
// Frames: trajectories, footprints and profile values are in the 400x400
// copybook frame, y down. `toOutput` maps that frame to the output (pixels of
// the raster, or SVG user units); only its uniform scale sqrt(|det|) is used
// to pick sampling densities.
#include "bifa/brush/profile.h"
#include "bifa/geometry/diagnostic.h"
#include "bifa/geometry/polyline.h"
#include "bifa/geometry/raster.h"
#include "bifa/geometry/transform.h"

#include <vector>

namespace bifa::brush {

using geometry::Point;
using geometry::Polyline;

// One contact ellipse, in the copybook frame.
struct Footprint {
  Point centre{0.0, 0.0};
  double major = 1.0;  // px, semi-axis along `angle`
  double minor = 1.0;  // px, semi-axis across it
  double angle = 0.0;  // radians, absolute, from +x towards +y (y down)
};

// Sampling parameters shared by both renderers. Defaults:
//
//   field            default  meaning
//   maxStep          12.0     output px between footprints of the outline
//                             at most (plus the trajectory's corners, turns
//                             above 0.15 rad, and the profile's knots)
//   sampleStep       3.0      intervals longer than this are halved while
//                             the footprint half-way along sticks out of
//                             the hull of the two ends by more than
//                             min(0.05 output px, 1% of the minor radius);
//                             every interval is also halved (to 1/16 of it
//                             or of sampleStep) while turning footprints'
//                             tips would stick out by more than that
//   directionWindow  3.0      frame px; travel direction at s is P(s+h)-P(s-h)
//   flatness         0.1      output px; max chord error of ellipse arcs;
//                             envelope points within a quarter of it of
//                             their neighbours' chord are merged
//   maxSamples       20000    footprints per stroke at most (long strokes at
//                             big sizes get a coarser step instead)
//   stampStep        0.25     output px between stamps of the reference, and
//                             the most any footprint point moves between two
//   stampSamples     5        reference AA: stampSamples^2 samples per pixel;
//                             odd, so a 50% covered pixel edge is not biased
struct SweepParams {
  double sampleStep = 3.0;
  double maxStep = 12.0;
  double directionWindow = 3.0;
  double flatness = 0.1;
  int maxSamples = 20000;
  double stampStep = 0.25;
  int stampSamples = 5;
};

// The footprint at arc length s of the trajectory (clamped to [0, length]).
// Direction of travel: P(s+h) - P(s-h), h = directionWindow, clamped at the
// ends; (1, 0) for a zero-length trajectory. Radii below brush.minRadius are
// raised to it. Precondition: trajectory non-empty, profile valid.
Footprint footprintAt(const Polyline& trajectory, const StrokeProfile& profile, const BrushParams& brush, double s,
                      double directionWindow = 3.0);

// The footprint as a closed polygon (positive orientation, numeric x->y).
Polyline footprintPolygon(const Footprint& footprint, double flatness = 0.1);

// Checks a trajectory: Error "brush.empty-trajectory" (no points) or
// "brush.bad-trajectory" (non-finite point); Warning
// "brush.zero-length-trajectory" (drawn as a single footprint at its point,
// with the profile's 50% values). Returns false when nothing can be drawn.
[[nodiscard]] bool checkTrajectory(const Polyline& trajectory, Diagnostics& diagnostics, std::string_view path = "");

// The swept area as closed polygons in the output frame, to be filled with
// the non-zero rule (pieces overlap; all have the same orientation). Empty
// when checkTrajectory fails or the profile is invalid (diagnostics say why).
[[nodiscard]] std::vector<Polyline> sweepOutline(const Polyline& trajectory, const StrokeProfile& profile, const BrushParams& brush,
                                   const geometry::Affine& toOutput, const SweepParams& params,
                                   Diagnostics& diagnostics);

// Reference twin: stamps analytic ellipses every stampStep output px along the
// trajectory (at least 201 a stroke), and between two of them as many more
// (up to 64) as keep the move of every footprint point (centre, tips
// turning, radii) within stampStep, into a stampSamples^2 super-sampled
// mask, then adds the coverage into `image` with max() (value = coverage *
// ink). Slow; for tests and for the benchmark's ratio.
void stampReference(geometry::GreyImage& image, const Polyline& trajectory, const StrokeProfile& profile,
                    const BrushParams& brush, const geometry::Affine& toOutput, const SweepParams& params,
                    Diagnostics& diagnostics, std::uint8_t ink = 255);

// Fast fill for outlines, with exact-area anti-aliasing: a pixel's coverage
// is the mean over the pixel of |winding number| clamped to 1, and the value
// coverage * ink is combined into `image` with max(). Same pixel convention
// as geometry::fillPolygons: pixel (x, y) covers [x, x+1) x [y, y+1).
// Grouping: when all polygons have the same orientation (signed area of one
// sign, as sweepOutline's pieces), each is filled on its own and they are
// combined with max(), so a pixel where two pieces' boundaries cross gets
// the larger of their coverages (not more than their union, at most the
// lesser coverage less); otherwise (holes) all form one non-zero group.
// Within a group the coverage is exact wherever the winding number is 0 or
// +-1 inside the pixel, or non-zero all over it; where a group's boundaries
// overlap themselves within a pixel it can be darker than the non-zero
// union. Polygons may self-intersect; points outside the image are clipped;
// non-finite points are dropped.
void fillNonZero(geometry::GreyImage& image, const std::vector<Polyline>& polygons, std::uint8_t ink = 255);

}  // namespace bifa::brush
