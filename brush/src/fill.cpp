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
  // The active edges with their x at the current sample row, kept sorted by
  // x. From one sample row to the next the order barely changes (edges of
  // one outline cross rarely), so an insertion sort after each step costs
  // about one comparison per edge; re-sorting every row's crossings from
  // scratch was a third of the character's time.
  struct Active {
    double x, slope, yBottom;
    int winding;
  };
  std::vector<Active> active;
  // Pixel intervals the spans of one pixel row touched: the row is written
  // only there (a row of a character is mostly blank between its strokes).
  struct Interval {
    int from, to;  // inclusive
  };
  std::vector<Interval> touched;
  std::size_t next = 0;
  const float w = 1.0f / float(subRows);

  const auto addSpan = [&](double xa, double xb) {
    xa = std::max(xa, 0.0);
    xb = std::min(xb, double(W));
    if (!(xb > xa)) return;
    const int i0 = int(xa), i1 = int(xb);  // xa, xb >= 0, so truncation is floor
    touched.push_back({i0, std::min(i1, W - 1)});
    if (i0 == i1) {
      cover[std::size_t(i0)] += w * float(xb - xa);
      return;
    }
    cover[std::size_t(i0)] += w * float(i0 + 1 - xa);
    run[std::size_t(i0) + 1] += w;
    run[std::size_t(i1)] -= w;
    if (i1 < W) cover[std::size_t(i1)] += w * float(xb - i1);
  };

  double prevSy = 0.0;
  bool first = true;
  for (int y = rowFirst; y <= rowLast; ++y) {
    for (int j = 0; j < subRows; ++j) {
      const double sy = y + (j + 0.5) / subRows;
      // Advance the survivors to this row, dropping finished edges
      // (half-open rule yTop <= sy < yBottom, as in geometry::fillPolygons).
      const double step = first ? 0.0 : sy - prevSy;
      std::size_t keep = 0;
      for (std::size_t k = 0; k < active.size(); ++k) {
        Active a = active[k];
        if (a.yBottom <= sy) continue;
        a.x += a.slope * step;
        active[keep++] = a;
      }
      active.resize(keep);
      // Insertion sort of the survivors by x (stable, so equal x keep their
      // order); nearly sorted, so about one comparison each.
      for (std::size_t k = 1; k < active.size(); ++k) {
        const Active a = active[k];
        std::size_t m = k;
        while (m > 0 && active[m - 1].x > a.x) {
          active[m] = active[m - 1];
          --m;
        }
        active[m] = a;
      }
      // Edges starting here go in at their place (binary search and one
      // block move each; appending them for the insertion sort moved each
      // across half the list element by element).
      while (next < edges.size() && edges[next].yTop <= sy) {
        const Edge& e = edges[next++];
        if (e.yBottom <= sy) continue;
        const Active a{e.xAtTop + (sy - e.yTop) * e.slope, e.slope, e.yBottom, e.winding};
        const auto at = std::upper_bound(active.begin(), active.end(), a.x,
                                         [](double x, const Active& r) { return x < r.x; });
        active.insert(at, a);
      }
      prevSy = sy;
      first = false;
      if (active.size() < 2) continue;
      int wn = 0;
      double start = 0.0;
      for (const Active& c : active) {
        const int before = wn;
        wn += c.winding;
        if (before == 0 && wn != 0) start = c.x;
        else if (before != 0 && wn == 0) addSpan(start, c.x);
      }
    }
    if (touched.empty()) continue;
    std::sort(touched.begin(), touched.end(), [](const Interval& l, const Interval& r) { return l.from < r.from; });
    std::uint8_t* row = image.pixels.data() + std::size_t(y) * std::size_t(W);
    for (std::size_t t = 0; t < touched.size();) {
      // Merge overlapping or adjacent intervals; every span lies wholly in
      // one merged interval, so the running sum starts at 0 in each.
      const int from = touched[t].from;
      int to = touched[t].to;
      for (++t; t < touched.size() && touched[t].from <= to + 1; ++t) to = std::max(to, touched[t].to);
      float acc = 0.0f;
      for (int x = from; x <= to; ++x) {
        acc += run[std::size_t(x)];
        const float c = std::min(1.0f, acc + cover[std::size_t(x)]);
        cover[std::size_t(x)] = 0.0f;
        run[std::size_t(x)] = 0.0f;
        if (c <= 0.0f) continue;
        const auto v = std::uint8_t(c * float(ink) + 0.5f);
        row[x] = std::max(row[x], v);
      }
      run[std::size_t(to) + 1] = 0.0f;
    }
    touched.clear();
    run[std::size_t(W)] = 0.0f;
    cover[std::size_t(W)] = 0.0f;
  }
}

}  // namespace bifa::brush
