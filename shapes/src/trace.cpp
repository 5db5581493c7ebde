#include "bifa/shapes/trace.h"

#include "shapes_common_p.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace bifa::shapes {
namespace {

using geometry::Point;
using geometry::Polyline;

bool isHorizontal(const Polyline& axis) {
  const Point d = axis.back() - axis.front();
  return std::abs(d.x) >= std::abs(d.y);
}

using detail::cross;

// Proper crossing of segments [p, q] and [r, s].
bool segmentsCross(Point p, Point q, Point r, Point s) {
  const double d1 = cross(q - p, r - p), d2 = cross(q - p, s - p);
  const double d3 = cross(s - r, p - r), d4 = cross(s - r, q - r);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
}

bool axesCross(const Polyline& a, const Polyline& b) {
  for (std::size_t i = 0; i + 1 < a.size(); ++i)
    for (std::size_t j = 0; j + 1 < b.size(); ++j)
      if (segmentsCross(a[i], a[i + 1], b[j], b[j + 1])) return true;
  return false;
}

}  // namespace

void orientAxis(Polyline& axis, std::vector<double>* widths) {
  if (axis.size() < 2) return;
  const Point d = axis.back() - axis.front();
  const bool reverse = isHorizontal(axis) ? d.x < 0 : d.y < 0;
  if (!reverse) return;
  std::reverse(axis.begin(), axis.end());
  if (widths && widths->size() == axis.size()) std::reverse(widths->begin(), widths->end());
}

std::vector<int> writingOrder(const std::vector<TracedStroke>& strokes) {
  std::vector<int> order(strokes.size());
  std::iota(order.begin(), order.end(), 0);
  auto key = [&](int i) {
    const Polyline& a = strokes[i].axis;
    return a.empty() ? 0.0 : a.front().y + 1.0 * a.front().x;
  };
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return key(a) < key(b); });
  // 横 before a crossing 竖: move each horizontal stroke just before the
  // first vertical stroke it crosses that comes earlier. One pass in order
  // of position keeps it deterministic.
  for (std::size_t pos = 0; pos < order.size(); ++pos) {
    const int h = order[pos];
    const Polyline& ha = strokes[h].axis;
    if (ha.size() < 2 || !isHorizontal(ha)) continue;
    for (std::size_t earlier = 0; earlier < pos; ++earlier) {
      const Polyline& va = strokes[order[earlier]].axis;
      if (va.size() < 2 || isHorizontal(va) || !axesCross(ha, va)) continue;
      order.erase(order.begin() + std::ptrdiff_t(pos));
      order.insert(order.begin() + std::ptrdiff_t(earlier), h);
      break;
    }
  }
  return order;
}

Trace traceImage(const geometry::GreyImage& image, const TraceOptions& options) {
  Trace out;
  out.width = image.width;
  out.height = image.height;
  Vectorization v = vectorize(image, options.vectorize);
  out.level = v.level;
  out.diagnostics = std::move(v.diagnostics);
  if (hasErrors(out.diagnostics)) return out;
  Decomposition d = decompose(v.shapes, options.decompose);
  out.diagnostics.insert(out.diagnostics.end(), d.diagnostics.begin(), d.diagnostics.end());
  out.steps = std::move(d.steps);
  if (hasErrors(d.diagnostics)) return out;
  std::vector<TracedStroke> strokes;
  for (Shape& s : d.strokes) {
    CentralAxis c = centralAxis(s, options.thin);
    out.diagnostics.insert(out.diagnostics.end(), c.diagnostics.begin(), c.diagnostics.end());
    if (!c.ok() || c.axis.empty()) continue;
    TracedStroke t;
    t.outline = std::move(s);
    t.axis = std::move(c.axis);
    t.widths = std::move(c.widths);
    orientAxis(t.axis, &t.widths);
    strokes.push_back(std::move(t));
  }
  for (int i : writingOrder(strokes)) out.strokes.push_back(strokes[i]);
  return out;
}

}  // namespace bifa::shapes
