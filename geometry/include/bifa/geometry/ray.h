#pragma once
// Ray casts against polygon outlines, in the caller's frame and units.
#include "bifa/geometry/polyline.h"

#include <vector>

namespace bifa::geometry {

// Distance along the ray p + t * dir (t > 0) to the first edge of the
// polygons it meets, in units of |dir| (the frame's units for a unit dir);
// +infinity when it meets none. Each polygon is closed (its last point
// joins its first). An edge a -> b counts from a inclusive to b exclusive,
// so a ray through a shared vertex meets it once; edges parallel to the
// ray (|dir x (b - a)| < 1e-12) are never met. A ray starting on an edge
// (t = 0) does not meet that edge.
[[nodiscard]] double rayHit(Point p, Point dir, const std::vector<Polyline>& polygons);

}  // namespace bifa::geometry
