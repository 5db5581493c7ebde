#pragma once
// Polylines in a 2-D frame. Units and orientation are the caller's; Bifa's
// copybook frame is 400x400 pixels, y down, origin top-left (seed 000 §3.1).
#include <glm/vec2.hpp>

#include <vector>

namespace bifa::geometry {

using Point = glm::dvec2;
using Polyline = std::vector<Point>;

struct Box {
  Point min{0.0, 0.0};
  Point max{0.0, 0.0};
  [[nodiscard]] double width() const { return max.x - min.x; }
  double height() const { return max.y - min.y; }
};

// Sum of segment lengths; 0 for fewer than two points.
[[nodiscard]] double length(const Polyline& line);
// Bounding box; the default Box for an empty line.
Box bounds(const Polyline& line);
// Euclidean distance from p to segment [a,b] (a point segment when a == b).
[[nodiscard]] double distanceToSegment(Point p, Point a, Point b);
// Distance from p to the nearest point of the polyline (p itself if it has one point).
[[nodiscard]] double distanceToPolyline(Point p, const Polyline& line);
// Closest arc-length parameter on the polyline to p, in [0, length(line)].
[[nodiscard]] double projectArcLength(Point p, const Polyline& line);

// Resample to exactly n >= 2 points equally spaced by arc length. The first
// and last points are kept. A line of zero length yields n copies of its point.
// Precondition: line has at least one point.
Polyline resample(const Polyline& line, int n);
// n >= 2 points equally spaced by arc length over [s0, s1] (clamped to the
// line), in one forward walk. resample(line, n) == resampleRange(line, 0, length, n)
// up to rounding. Precondition: line has at least one point, s0 <= s1.
Polyline resampleRange(const Polyline& line, double s0, double s1, int n);
// Point at arc length s (clamped to [0, length]).
Point pointAt(const Polyline& line, double s);
// Removes consecutive duplicate points (closer than eps).
Polyline dedupe(const Polyline& line, double eps = 1e-9);
// Largest distance of any vertex from the chord first->last.
[[nodiscard]] double maxChordDeviation(const Polyline& line);

}  // namespace bifa::geometry
