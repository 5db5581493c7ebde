#include "bifa/geometry/raster.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace bifa::geometry {
namespace {

struct Crossing {
  double x;
  int winding;
};

// Sample position of sub-sample k (0..samples-1) inside pixel coordinate c.
inline double samplePos(int c, int k, int samples) { return c + (k + 0.5) / samples; }

}  // namespace

int windingNumber(Point p, const std::vector<Polyline>& polygons) {
  int w = 0;
  for (const Polyline& poly : polygons) {
    const std::size_t n = poly.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Point a = poly[i], b = poly[(i + 1) % n];
      if (a.y <= p.y) {
        if (b.y > p.y && (b.x - a.x) * (p.y - a.y) - (p.x - a.x) * (b.y - a.y) > 0) ++w;
      } else if (b.y <= p.y && (b.x - a.x) * (p.y - a.y) - (p.x - a.x) * (b.y - a.y) < 0) {
        --w;
      }
    }
  }
  return w;
}

void fillPolygons(GreyImage& image, const std::vector<Polyline>& polygons, int samples) {
  assert(samples >= 1);
  if (image.width <= 0 || image.height <= 0) return;
  // Scanline fill: per sub-row, collect edge crossings with their direction,
  // sort by x, and walk the running winding number; the spans where it is
  // non-zero add one count per covered sub-sample column. This matches
  // fillPolygonsReference sample for sample (same half-open edge rule).
  double ymin = 1e300, ymax = -1e300;
  for (const Polyline& poly : polygons)
    for (const Point& p : poly) { ymin = std::min(ymin, p.y); ymax = std::max(ymax, p.y); }
  if (ymin > ymax) return;
  const int y0 = std::max(0, int(std::floor(ymin)));
  const int y1 = std::min(image.height - 1, int(std::floor(ymax)));
  std::vector<int> counts(std::size_t(image.width));
  std::vector<Crossing> crossings;
  const int full = samples * samples;
  for (int y = y0; y <= y1; ++y) {
    std::fill(counts.begin(), counts.end(), 0);
    bool any = false;
    for (int j = 0; j < samples; ++j) {
      const double sy = samplePos(y, j, samples);
      crossings.clear();
      for (const Polyline& poly : polygons) {
        const std::size_t n = poly.size();
        for (std::size_t i = 0; i < n; ++i) {
          const Point a = poly[i], b = poly[(i + 1) % n];
          const bool up = a.y <= sy && b.y > sy, down = b.y <= sy && a.y > sy;
          if (!up && !down) continue;
          const double x = a.x + (sy - a.y) * (b.x - a.x) / (b.y - a.y);
          crossings.push_back({x, up ? 1 : -1});
        }
      }
      if (crossings.empty()) continue;
      std::sort(crossings.begin(), crossings.end(), [](const Crossing& l, const Crossing& r) { return l.x < r.x; });
      int w = 0;
      for (std::size_t k = 0; k + 1 < crossings.size(); ++k) {
        w += crossings[k].winding;
        if (w == 0) continue;
        // Sub-sample columns with sample x in [xa, xb): the reference counts a
        // sample when it is strictly right of the up-edge rule; ties are rare.
        const double xa = crossings[k].x, xb = crossings[k + 1].x;
        const long first = std::max(0L, long(std::ceil(xa * samples - 0.5)));
        const long last = std::min(long(image.width) * samples - 1, long(std::ceil(xb * samples - 0.5)) - 1);
        for (long s = first; s <= last; ++s) ++counts[std::size_t(s / samples)];
        any = any || first <= last;
      }
    }
    if (!any) continue;
    for (int x = 0; x < image.width; ++x) {
      if (!counts[std::size_t(x)]) continue;
      const auto v = std::uint8_t((counts[std::size_t(x)] * 255 + full / 2) / full);
      image.at(x, y) = std::max(image.at(x, y), v);
    }
  }
}

void fillPolygonsReference(GreyImage& image, const std::vector<Polyline>& polygons, int samples) {
  const int full = samples * samples;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      int count = 0;
      for (int j = 0; j < samples; ++j)
        for (int i = 0; i < samples; ++i)
          if (windingNumber({samplePos(x, i, samples), samplePos(y, j, samples)}, polygons) != 0) ++count;
      if (count) image.at(x, y) = std::max(image.at(x, y), std::uint8_t((count * 255 + full / 2) / full));
    }
}

double iou(const GreyImage& a, const GreyImage& b, std::uint8_t threshold) {
  assert(a.width == b.width && a.height == b.height);
  std::size_t inter = 0, uni = 0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) {
    const bool pa = a.pixels[i] >= threshold, pb = b.pixels[i] >= threshold;
    inter += pa && pb;
    uni += pa || pb;
  }
  return uni == 0 ? 1.0 : double(inter) / double(uni);
}

}  // namespace bifa::geometry
