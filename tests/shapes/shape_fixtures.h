#pragma once
// Synthetic strokes whose deformations are known analytically.
#include "bifa/geometry/polyline.h"
#include "bifa/geometry/raster.h"

#include <glm/geometric.hpp>

#include <algorithm>

#include <cmath>
#include <numbers>

namespace bifa::test {

using geometry::Point;
using geometry::Polyline;

// A straight run from a to b, `steps` segments (steps + 1 points).
inline Polyline straight(Point a, Point b, int steps) {
  Polyline l;
  for (int i = 0; i <= steps; ++i) l.push_back(a + (b - a) * (double(i) / steps));
  return l;
}

// The rectangle [0, length] x [-halfWidth, halfWidth], counter-clockwise
// (from +x towards +y), a point every `step` units along each side.
inline Polyline barOutline(double length, double halfWidth, double step = 1.0) {
  Polyline ring;
  auto side = [&](Point a, Point b) {
    const int n = std::max(1, int(std::lround(glm::distance(a, b) / step)));
    for (int i = 0; i < n; ++i) ring.push_back(a + (b - a) * (double(i) / n));
  };
  side({0, -halfWidth}, {length, -halfWidth});
  side({length, -halfWidth}, {length, halfWidth});
  side({length, halfWidth}, {0, halfWidth});
  side({0, halfWidth}, {0, -halfWidth});
  return ring;
}

// An arc about `centre` of radius r from angle a0 to a1 (radians), n points.
inline Polyline arc(Point centre, double r, double a0, double a1, int n) {
  Polyline l;
  for (int i = 0; i < n; ++i) {
    const double a = a0 + (a1 - a0) * i / (n - 1);
    l.push_back(centre + r * Point{std::cos(a), std::sin(a)});
  }
  return l;
}

// The polygons filled into a w x h raster after p -> p*scale + offset.
inline geometry::GreyImage rasterise(const std::vector<Polyline>& polys, int w, int h, double scale = 1.0,
                                     Point offset = {0, 0}) {
  geometry::GreyImage img(w, h);
  std::vector<Polyline> mapped = polys;
  for (auto& poly : mapped)
    for (auto& p : poly) p = p * scale + offset;
  geometry::fillPolygons(img, mapped);
  return img;
}

// Whether any two non-adjacent edges of a closed ring cross.
inline bool ringSelfIntersects(const Polyline& ring) {
  auto cross = [](Point a, Point b) { return a.x * b.y - a.y * b.x; };
  auto crosses = [&](Point a, Point b, Point c, Point d) {
    const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a), d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
    return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
  };
  const std::size_t n = ring.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;
      if (crosses(ring[i], ring[(i + 1) % n], ring[j], ring[(j + 1) % n])) return true;
    }
  return false;
}

inline double ringArea(const Polyline& ring) {
  double a = 0;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Point p = ring[i], q = ring[(i + 1) % ring.size()];
    a += p.x * q.y - p.y * q.x;
  }
  return 0.5 * a;
}

}  // namespace bifa::test
