#include "bifa/brush/stroke.h"

#include <algorithm>
#include <cmath>

namespace bifa::brush {
namespace {

struct Edge {
  double yTop, yBottom;  // yTop < yBottom
  double xAtTop, slope;  // x = xAtTop + (y - yTop) * slope
  int winding;           // +1 downward edge, -1 upward
};

struct Crossing {
  double x;
  int winding;
};

}  // namespace

void fillNonZero(geometry::GreyImage& image, const std::vector<Polyline>& polygons, int subRows, std::uint8_t ink) {
  if (image.width <= 0 || image.height <= 0 || polygons.empty()) return;
  subRows = std::clamp(subRows, 1, 16);
  // Why not geometry::fillPolygons: it walks every edge on every sub-row
  // (O(rows * edges)) and counts sub-samples one by one. Here an edge table
  // sorted by top keeps only the active edges per sub-row, and each span adds
  // its exact horizontal coverage through a difference array, so the cost is
  // O(edges + crossings + touched pixels). Plain equivalent: fillPolygons
  // with samples = subRows horizontally replaced by the exact span length.
  std::vector<Edge> edges;
  std::size_t total = 0;
  for (const Polyline& p : polygons) total += p.size();
  edges.reserve(total);
  for (const Polyline& poly : polygons) {
    const std::size_t n = poly.size();
    if (n < 3) continue;
    for (std::size_t i = 0; i < n; ++i) {
      const Point a = poly[i], b = poly[(i + 1) % n];
      if (!(std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(b.x) && std::isfinite(b.y))) continue;
      if (a.y == b.y) continue;
      if (a.y < b.y) edges.push_back({a.y, b.y, a.x, (b.x - a.x) / (b.y - a.y), +1});
      else edges.push_back({b.y, a.y, b.x, (a.x - b.x) / (a.y - b.y), -1});
    }
  }
  if (edges.empty()) return;
  std::sort(edges.begin(), edges.end(), [](const Edge& l, const Edge& r) { return l.yTop < r.yTop; });
  double yMax = -1e300;
  for (const Edge& e : edges) yMax = std::max(yMax, e.yBottom);
  const int W = image.width;
  const int rowFirst = std::max(0, int(std::floor(edges.front().yTop)));
  const int rowLast = std::min(image.height - 1, int(std::floor(yMax)));

  std::vector<float> cover(std::size_t(W) + 1, 0.0f), run(std::size_t(W) + 2, 0.0f);
  std::vector<std::size_t> active;
  std::vector<Crossing> xs;
  std::size_t next = 0;
  const float w = 1.0f / float(subRows);

  const auto addSpan = [&](double xa, double xb, int& lo, int& hi) {
    xa = std::max(xa, 0.0);
    xb = std::min(xb, double(W));
    if (!(xb > xa)) return;
    const int i0 = int(xa), i1 = int(xb);  // xa, xb >= 0, so truncation is floor
    lo = std::min(lo, i0);
    hi = std::max(hi, std::min(i1, W - 1));
    if (i0 == i1) {
      cover[std::size_t(i0)] += w * float(xb - xa);
      return;
    }
    cover[std::size_t(i0)] += w * float(i0 + 1 - xa);
    run[std::size_t(i0) + 1] += w;
    run[std::size_t(i1)] -= w;
    if (i1 < W) cover[std::size_t(i1)] += w * float(xb - i1);
  };

  for (int y = rowFirst; y <= rowLast; ++y) {
    int lo = W, hi = -1;
    for (int j = 0; j < subRows; ++j) {
      const double sy = y + (j + 0.5) / subRows;
      while (next < edges.size() && edges[next].yTop <= sy) active.push_back(next++);
      // Half-open rule yTop <= sy < yBottom, as in geometry::fillPolygons.
      std::erase_if(active, [&](std::size_t k) { return edges[k].yBottom <= sy; });
      xs.clear();
      for (std::size_t k : active) {
        const Edge& e = edges[k];
        if (e.yTop > sy) continue;
        xs.push_back({e.xAtTop + (sy - e.yTop) * e.slope, e.winding});
      }
      if (xs.size() < 2) continue;
      std::sort(xs.begin(), xs.end(), [](const Crossing& l, const Crossing& r) { return l.x < r.x; });
      int wn = 0;
      double start = 0.0;
      for (const Crossing& c : xs) {
        const int before = wn;
        wn += c.winding;
        if (before == 0 && wn != 0) start = c.x;
        else if (before != 0 && wn == 0) addSpan(start, c.x, lo, hi);
      }
    }
    if (hi < lo) continue;
    float acc = 0.0f;
    std::uint8_t* row = image.pixels.data() + std::size_t(y) * std::size_t(W);
    for (int x = lo; x <= hi; ++x) {
      acc += run[std::size_t(x)];
      const float c = std::min(1.0f, acc + cover[std::size_t(x)]);
      cover[std::size_t(x)] = 0.0f;
      run[std::size_t(x)] = 0.0f;
      if (c <= 0.0f) continue;
      const auto v = std::uint8_t(c * float(ink) + 0.5f);
      row[x] = std::max(row[x], v);
    }
    run[std::size_t(hi) + 1] = 0.0f;
    if (hi + 1 <= W) cover[std::size_t(std::min(hi + 1, W))] = 0.0f;
  }
}

}  // namespace bifa::brush
