#pragma once
// Skeletal stroke representation (seed 001 §3.4): every point of a stroke's
// contour is bound to its closest *visible* point of the stroke's central
// axis, and stored in that axis point's local frame.
//
// Frame: any plane frame; Bifa's copybook frame is 400x400, y down (seed 000
// §3.1). All lengths are in the frame's units. Nothing here knows which
// character a stroke came from.
#include "bifa/geometry/diagnostic.h"
#include "bifa/geometry/polyline.h"

#include <vector>

namespace bifa::shapes {

using geometry::Point;
using geometry::Polyline;

// One contour point's tie to the axis.
struct Binding {
  int axisIndex = -1;   // index into Skeleton::axis
  double along = 0.0;   // offset along the axis tangent at axisIndex
  double across = 0.0;  // offset along the tangent turned +90° (from +x towards +y)
  // False when no axis point was visible from the contour point (for
  // example an axis end that pokes out of the outline): the point is then
  // bound to the nearest axis point regardless (the documented fallback).
  bool visible = true;
};

// S, AX and SK of seed 001 §3.4. A value type; the default is empty.
struct Skeleton {
  Polyline outline;                     // S: a closed contour, the closing edge implied (last != first)
  Polyline axis;                        // AX: >= 2 distinct consecutive points
  std::vector<Binding> bindings;        // one per outline point
  std::vector<std::vector<int>> bones;  // SK: bones[i] lists, ascending, the outline points bound to axis[i]
};

struct SkeletonBuild {
  Skeleton skeleton;  // empty when there are errors
  Diagnostics diagnostics;
  [[nodiscard]] bool ok() const { return !hasErrors(diagnostics); }
};

// Unit tangent of the axis at point i: the direction of axis[i+1] - axis[i-1]
// (one-sided at the ends). Precondition: axis has >= 2 distinct points.
[[nodiscard]] Point axisTangent(const Polyline& axis, int i);

// Builds the representation. The outline is cleaned first: consecutive
// duplicates and a repeated closing point are dropped (Skeleton::outline is
// the cleaned contour, and the bindings index it); the axis drops its
// consecutive duplicates the same way.
// Errors: shapes.non-finite (a NaN or infinite coordinate),
// shapes.outline-too-small (fewer than 3 distinct points),
// shapes.degenerate-outline (zero area), shapes.degenerate-axis (fewer than
// 2 distinct points). Warning: shapes.occluded-contour (some contour points
// see no axis point and fall back to the nearest one; the message counts them).
// Cost: O(T·K·k + T·T·k) for T contour points, K axis points and k the
// axis points tried before a visible one is found (usually 1).
[[nodiscard]] SkeletonBuild buildSkeleton(const Polyline& outline, const Polyline& axis);

// True when the segment from contour point `index` to `target` crosses no
// edge of the closed outline other than the two edges at `index` (seed 001
// §3.4: "without occlusion").
[[nodiscard]] bool visibleFrom(const Polyline& outline, int index, Point target);

// Removes consecutive duplicates closer than eps and, for a closed contour,
// a last point equal to the first. Used on every input of this module.
[[nodiscard]] Polyline cleanContour(const Polyline& contour, double eps = 1e-9);

}  // namespace bifa::shapes
