#pragma once
// Small plane helpers shared by the shapes sources (internal). Angles are in
// radians, measured from +x towards +y in whatever frame the caller uses.
#include "bifa/geometry/polyline.h"

#include <glm/geometric.hpp>

#include <cmath>
#include <numbers>

namespace bifa::shapes::detail {

using geometry::Point;
using geometry::Polyline;

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kTwoPi = 2.0 * std::numbers::pi;

inline double cross(Point a, Point b) { return a.x * b.y - a.y * b.x; }
inline double angleOf(Point v) { return std::atan2(v.y, v.x); }
// Wraps an angle to (-π, π].
inline double wrapAngle(double a) {
  a = std::remainder(a, kTwoPi);
  return a <= -kPi ? a + kTwoPi : a;
}
// Counter-clockwise sweep from angle `from` to angle `to`, in [0, 2π).
inline double sweep(double from, double to) {
  double s = std::fmod(to - from, kTwoPi);
  if (s < 0) s += kTwoPi;
  return s;
}
// v rotated by +90° (from +x towards +y).
inline Point perp(Point v) { return {-v.y, v.x}; }
inline Point rotated(Point v, double a) {
  const double c = std::cos(a), s = std::sin(a);
  return {c * v.x - s * v.y, s * v.x + c * v.y};
}
inline bool finite(Point p) { return std::isfinite(p.x) && std::isfinite(p.y); }

// Proper crossing of segments [a,b] and [c,d]: they meet at one point inside
// both (touching end points and collinear overlaps do not count).
inline bool segmentsCross(Point a, Point b, Point c, Point d) {
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
  const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}
// The crossing point of two segments known to cross.
inline Point crossingPoint(Point a, Point b, Point c, Point d) {
  const double t = cross(c - a, d - c) / cross(b - a, d - c);
  return a + t * (b - a);
}

// Signed area of a closed polygon (the closing edge implied); positive when
// the vertices turn from +x towards +y.
inline double signedArea(const Polyline& ring) {
  double a = 0;
  for (std::size_t i = 0, n = ring.size(); i < n; ++i) a += cross(ring[i], ring[(i + 1) % n]);
  return 0.5 * a;
}

// Cumulative arc length at every vertex (0 at the first).
inline std::vector<double> arcLengths(const Polyline& line) {
  std::vector<double> s(line.size(), 0.0);
  for (std::size_t i = 1; i < line.size(); ++i) s[i] = s[i - 1] + glm::distance(line[i - 1], line[i]);
  return s;
}

}  // namespace bifa::shapes::detail
