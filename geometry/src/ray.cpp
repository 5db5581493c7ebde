#include "bifa/geometry/ray.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace bifa::geometry {

double rayHit(Point p, Point dir, const std::vector<Polyline>& polygons) {
  double best = std::numeric_limits<double>::infinity();
  for (const Polyline& poly : polygons) {
    const std::size_t n = poly.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Point a = poly[i], b = poly[(i + 1) % n];
      const Point e = b - a;
      // p + t dir = a + u e, solved by Cramer's rule.
      const double den = dir.x * e.y - dir.y * e.x;
      if (std::abs(den) < 1e-12) continue;
      const Point w = a - p;
      const double t = (w.x * e.y - w.y * e.x) / den;
      const double u = (w.x * dir.y - w.y * dir.x) / den;
      if (t > 0 && u >= 0 && u < 1) best = std::min(best, t);
    }
  }
  return best;
}

}  // namespace bifa::geometry
