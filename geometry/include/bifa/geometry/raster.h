#pragma once
// 8-bit grey rasters, polygon fill and overlap measures. Pixel (x, y) covers
// [x, x+1) x [y, y+1) in the raster's frame; value 0 = no ink, 255 = full ink.
#include "bifa/geometry/polyline.h"

#include <cstdint>
#include <vector>

namespace bifa::geometry {

struct GreyImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;  // row-major, width*height

  GreyImage() = default;
  GreyImage(int w, int h, std::uint8_t fill = 0) : width(w), height(h), pixels(std::size_t(w) * h, fill) {}
  std::uint8_t at(int x, int y) const { return pixels[std::size_t(y) * width + x]; }
  std::uint8_t& at(int x, int y) { return pixels[std::size_t(y) * width + x]; }
};

// Fills the union of closed polygons with the non-zero winding rule, with
// coverage anti-aliasing (samples x samples per pixel). The ink is combined
// with max(), so overlapping fills never exceed 255.
void fillPolygons(GreyImage& image, const std::vector<Polyline>& polygons, int samples = 4);
// Reference twin of fillPolygons: tests every sample point with a plain
// winding-number point-in-polygon test. Slow; for differential tests.
void fillPolygonsReference(GreyImage& image, const std::vector<Polyline>& polygons, int samples = 4);
// Non-zero winding number of p with respect to the polygons.
[[nodiscard]] int windingNumber(Point p, const std::vector<Polyline>& polygons);

// Intersection over union of the masks (value >= threshold). Two empty masks
// have IoU 1. Precondition: same size.
[[nodiscard]] double iou(const GreyImage& a, const GreyImage& b, std::uint8_t threshold = 128);

}  // namespace bifa::geometry
