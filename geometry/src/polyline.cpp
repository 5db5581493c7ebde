#include "bifa/geometry/polyline.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace bifa::geometry {

double length(const Polyline& line) {
  double total = 0.0;
  for (std::size_t i = 1; i < line.size(); ++i) total += glm::distance(line[i - 1], line[i]);
  return total;
}

Box bounds(const Polyline& line) {
  if (line.empty()) return {};
  Box box{line.front(), line.front()};
  for (const Point& p : line) {
    box.min = glm::min(box.min, p);
    box.max = glm::max(box.max, p);
  }
  return box;
}

double distanceToSegment(Point p, Point a, Point b) {
  const Point ab = b - a;
  const double len2 = glm::dot(ab, ab);
  if (len2 <= 0.0) return glm::distance(p, a);
  const double t = std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0);
  return glm::distance(p, a + t * ab);
}

double distanceToPolyline(Point p, const Polyline& line) {
  if (line.empty()) return std::numeric_limits<double>::infinity();
  if (line.size() == 1) return glm::distance(p, line.front());
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 1; i < line.size(); ++i) best = std::min(best, distanceToSegment(p, line[i - 1], line[i]));
  return best;
}

double projectArcLength(Point p, const Polyline& line) {
  double best = std::numeric_limits<double>::infinity(), bestS = 0.0, s = 0.0;
  for (std::size_t i = 1; i < line.size(); ++i) {
    const Point a = line[i - 1], ab = line[i] - a;
    const double len2 = glm::dot(ab, ab), len = std::sqrt(len2);
    const double t = len2 > 0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
    const double d = glm::distance(p, a + t * ab);
    if (d < best) { best = d; bestS = s + t * len; }
    s += len;
  }
  return bestS;
}

Point pointAt(const Polyline& line, double s) {
  assert(!line.empty());
  if (s <= 0.0 || line.size() == 1) return line.front();
  for (std::size_t i = 1; i < line.size(); ++i) {
    const double seg = glm::distance(line[i - 1], line[i]);
    if (s <= seg && seg > 0.0) return line[i - 1] + (line[i] - line[i - 1]) * (s / seg);
    s -= seg;
  }
  return line.back();
}

Polyline resample(const Polyline& line, int n) {
  assert(!line.empty() && n >= 2);
  Polyline out;
  out.reserve(std::size_t(n));
  const double total = length(line);
  if (total <= 0.0) return Polyline(std::size_t(n), line.front());
  // One forward walk instead of n calls to pointAt (O(n + m) not O(n*m)).
  const double step = total / (n - 1);
  std::size_t i = 1;
  double walked = 0.0;  // arc length at line[i-1]
  double seg = glm::distance(line[0], line[1]);
  out.push_back(line.front());
  for (int k = 1; k < n - 1; ++k) {
    const double target = step * k;
    while (walked + seg < target && i + 1 < line.size()) {
      walked += seg;
      ++i;
      seg = glm::distance(line[i - 1], line[i]);
    }
    const double t = seg > 0.0 ? std::clamp((target - walked) / seg, 0.0, 1.0) : 0.0;
    out.push_back(line[i - 1] + (line[i] - line[i - 1]) * t);
  }
  out.push_back(line.back());
  return out;
}

Polyline resampleRange(const Polyline& line, double s0, double s1, int n) {
  assert(!line.empty() && n >= 2 && s0 <= s1);
  Polyline out;
  out.reserve(std::size_t(n));
  std::size_t i = 1;
  double walked = 0.0;  // arc length at line[i-1]
  double seg = line.size() > 1 ? glm::distance(line[0], line[1]) : 0.0;
  for (int k = 0; k < n; ++k) {
    const double target = s0 + (s1 - s0) * k / (n - 1);
    while (i + 1 < line.size() && walked + seg < target) {
      walked += seg;
      ++i;
      seg = glm::distance(line[i - 1], line[i]);
    }
    if (line.size() == 1) { out.push_back(line.front()); continue; }
    const double t = seg > 0.0 ? std::clamp((target - walked) / seg, 0.0, 1.0) : 0.0;
    out.push_back(line[i - 1] + (line[i] - line[i - 1]) * t);
  }
  return out;
}

Polyline dedupe(const Polyline& line, double eps) {
  Polyline out;
  out.reserve(line.size());
  for (const Point& p : line)
    if (out.empty() || glm::distance(out.back(), p) > eps) out.push_back(p);
  return out;
}

double maxChordDeviation(const Polyline& line) {
  if (line.size() < 3) return 0.0;
  double best = 0.0;
  for (const Point& p : line) best = std::max(best, distanceToSegment(p, line.front(), line.back()));
  return best;
}

}  // namespace bifa::geometry
