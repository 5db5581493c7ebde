#pragma once
// Synthetic ink images for the tracer's tests: rectangles, rings and
// polygons drawn with the project's raster helpers (geometry::fillPolygons).
#include "bifa/geometry/raster.h"

#include <cmath>
#include <vector>

namespace bifa::test {

inline geometry::Polyline rectangle(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

// Full ink inside the union of the rectangles (pixel-exact for integer corners).
inline geometry::GreyImage drawRectangles(int w, int h, const std::vector<geometry::Polyline>& rects) {
  geometry::GreyImage image(w, h, 0);
  geometry::fillPolygons(image, rects, 4);
  return image;
}

// An annulus centred at (cx, cy): ink where r0 <= distance < r1.
inline geometry::GreyImage drawRing(int w, int h, double cx, double cy, double r0, double r1) {
  geometry::GreyImage image(w, h, 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double d = std::hypot(x + 0.5 - cx, y + 0.5 - cy);
      if (d >= r0 && d < r1) image.at(x, y) = 255;
    }
  return image;
}

}  // namespace bifa::test
