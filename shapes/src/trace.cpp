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

struct ComponentBox {
  double minX = 1e300, minY = 1e300, maxX = -1e300, maxY = -1e300;
  void add(const geometry::Polyline& p) {
    for (const Point& q : p) {
      minX = std::min(minX, q.x);
      minY = std::min(minY, q.y);
      maxX = std::max(maxX, q.x);
      maxY = std::max(maxY, q.y);
    }
  }
};

// D comes before C: D lies to C's left (their x ranges overlap by at most
// a fifth of the narrower) and beside it (their y ranges overlap by a
// third of the lower), or likewise above it.
bool precedes(const ComponentBox& d, const ComponentBox& c) {
  const double wD = d.maxX - d.minX, wC = c.maxX - c.minX, hD = d.maxY - d.minY, hC = c.maxY - c.minY;
  const double xOverlap = std::min(d.maxX, c.maxX) - std::max(d.minX, c.minX);
  const double yOverlap = std::min(d.maxY, c.maxY) - std::max(d.minY, c.minY);
  const bool left = d.maxX - c.minX <= 0.2 * std::min(wD, wC) && yOverlap >= 0.33 * std::min(hD, hC) &&
                    d.minX < c.minX;
  const bool above = d.maxY - c.minY <= 0.2 * std::min(hD, hC) && xOverlap >= 0.33 * std::min(wD, wC) &&
                     d.minY < c.minY;
  return left || above;
}

// The component analysis of writingOrder: `order` (the stroke rules) is
// regrouped so that each component's strokes come together, components
// picked greedily: the first (by its first stroke in `order`) among those
// that no remaining component precedes, or the first of all on a cycle.
std::vector<int> byComponent(const std::vector<TracedStroke>& strokes, const std::vector<int>& order) {
  std::vector<int> ids;
  for (const TracedStroke& s : strokes) ids.push_back(s.component);
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  if (ids.size() < 2) return order;
  const int n = int(ids.size());
  auto slot = [&](int component) { return int(std::lower_bound(ids.begin(), ids.end(), component) - ids.begin()); };
  std::vector<ComponentBox> box(n);
  std::vector<int> first(n, int(order.size()));
  for (int pos = 0; pos < int(order.size()); ++pos) {
    const TracedStroke& s = strokes[order[pos]];
    const int k = slot(s.component);
    box[k].add(s.outline.outer.empty() ? s.axis : s.outline.outer);
    first[k] = std::min(first[k], pos);
  }
  // Enclosure before its closing stroke (国: the frame, the inside, then
  // the frame's bottom 横): a component whose box holds others holds back
  // its horizontal strokes lying below all of them until they are written.
  auto holds = [&](int d, int c) {
    const double cx = 0.5 * (box[c].minX + box[c].maxX), cy = 0.5 * (box[c].minY + box[c].maxY);
    return d != c && cx > box[d].minX && cx < box[d].maxX && cy > box[d].minY && cy < box[d].maxY &&
           box[c].maxX - box[c].minX < box[d].maxX - box[d].minX && box[c].maxY - box[c].minY < box[d].maxY - box[d].minY;
  };
  std::vector<bool> done(n, false);
  std::vector<int> out;
  struct Held {
    std::vector<int> strokes, waitFor;
  };
  std::vector<Held> held;
  auto flush = [&]() {
    for (auto it = held.begin(); it != held.end();) {
      if (std::all_of(it->waitFor.begin(), it->waitFor.end(), [&](int c) { return bool(done[c]); })) {
        out.insert(out.end(), it->strokes.begin(), it->strokes.end());
        it = held.erase(it);
      } else {
        ++it;
      }
    }
  };
  for (int round = 0; round < n; ++round) {
    int pick = -1, fallback = -1;
    for (int c = 0; c < n; ++c) {
      if (done[c]) continue;
      if (fallback < 0 || first[c] < first[fallback]) fallback = c;
      bool free = true;
      for (int d = 0; d < n && free; ++d)
        if (d != c && !done[d] && precedes(box[d], box[c])) free = false;
      if (free && (pick < 0 || first[c] < first[pick])) pick = c;
    }
    if (pick < 0) pick = fallback;
    done[pick] = true;
    Held h;
    double insideBottom = -1e300;
    for (int c = 0; c < n; ++c)
      if (!done[c] && holds(pick, c)) {
        h.waitFor.push_back(c);
        insideBottom = std::max(insideBottom, 0.5 * (box[c].minY + box[c].maxY));
      }
    for (int i : order) {
      if (slot(strokes[i].component) != pick) continue;
      const Polyline& a = strokes[i].axis;
      const bool closing = !h.waitFor.empty() && a.size() >= 2 && isHorizontal(a) &&
                           std::min(a.front().y, a.back().y) > insideBottom;
      (closing ? h.strokes : out).push_back(i);
    }
    if (!h.strokes.empty()) held.push_back(std::move(h));
    flush();
  }
  flush();
  for (const Held& h : held) out.insert(out.end(), h.strokes.begin(), h.strokes.end());
  return out;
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
  return byComponent(strokes, order);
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
  out.decomposeWork = d.work;
  if (hasErrors(d.diagnostics)) return out;
  std::vector<TracedStroke> strokes;
  for (std::size_t k = 0; k < d.strokes.size(); ++k) {
    Shape& s = d.strokes[k];
    CentralAxis c = centralAxis(s, options.thin);
    out.thinPairs += c.pairsScored;
    out.diagnostics.insert(out.diagnostics.end(), c.diagnostics.begin(), c.diagnostics.end());
    if (!c.ok() || c.axis.empty()) continue;
    TracedStroke t;
    t.outline = std::move(s);
    t.axis = std::move(c.axis);
    t.widths = std::move(c.widths);
    t.component = k < d.component.size() ? d.component[k] : 0;
    orientAxis(t.axis, &t.widths);
    strokes.push_back(std::move(t));
  }
  for (int i : writingOrder(strokes)) out.strokes.push_back(strokes[i]);
  return out;
}

}  // namespace bifa::shapes
