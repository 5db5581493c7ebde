#include "bifa/brush/stroke.h"

#include <algorithm>
#include <cmath>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace bifa::brush {
namespace {

// One polygon edge, top to bottom, already clipped to 0 <= x <= W and to the
// image's rows; `dir` = +1 for an edge running down, -1 up.
struct Edge {
  double x0, y0, x1, y1;  // y0 < y1
  double dxdy;
  float dir;
};

// Rows per band: the accumulation buffer holds one band (16 x (W + 2) floats,
// 26 KB at 400 px, in L1/L2); each edge is drawn band by band, its x stepped
// incrementally from row to row.
constexpr int kBand = 16;
// Coverage to grey rounds half down (0.5 - 1/1024 instead of 0.5): a pixel
// exactly half covered, plus the accumulation's float noise, becomes 127,
// not 128, so that at the >= 128 ink threshold "ink" means more than half
// covered. With 0.5 a trace on a pixel centre with a 2 px radius (corpus
// 躏 stroke 15, edges on pixel centres) put both edge columns in as ink and
// the stamping reference, whose samples on the boundary fall just outside,
// left them out: IoU 0.975 in the full-corpus differential.
constexpr float kRound = 0.5f - 1.0f / 1024.0f;

// Splits the edge a -> b at the image's left and right sides and appends the
// pieces with x clamped into [0, W]: a piece left of the image becomes a
// vertical edge on x = 0 (it still carries its winding across the row), a
// piece right of it a vertical edge on x = W (it only touches the
// out-of-image cell W). Rows outside [0, H) are cut off here too.
void addEdge(std::vector<Edge>& edges, Point a, Point b, double W, double H) {
  if (a.y == b.y) return;
  float dir = 1.0f;
  if (a.y > b.y) {
    std::swap(a, b);
    dir = -1.0f;
  }
  if (b.y <= 0.0 || a.y >= H) return;
  const double dxdy = (b.x - a.x) / (b.y - a.y);
  if (a.y < 0.0) a = {a.x + (0.0 - a.y) * dxdy, 0.0};
  if (b.y > H) b = {a.x + (H - a.y) * dxdy, H};
  if (a.x >= 0.0 && a.x <= W && b.x >= 0.0 && b.x <= W) {  // the usual case
    if (b.y > a.y) edges.push_back({a.x, a.y, b.x, b.y, dxdy, dir});
    return;
  }
  // Cut at x = 0 and x = W (at most two cuts, kept in y order).
  double ys[4] = {a.y, 0.0, 0.0, b.y};
  int n = 1;
  for (const double xc : {0.0, W})
    if ((a.x < xc) != (b.x < xc) && a.x != b.x) ys[n++] = std::clamp(a.y + (xc - a.x) / dxdy, a.y, b.y);
  ys[n++] = b.y;
  if (n == 4 && ys[1] > ys[2]) std::swap(ys[1], ys[2]);
  for (int k = 0; k + 1 < n; ++k) {
    const double ya = ys[k], yb = ys[k + 1];
    if (!(yb > ya)) continue;
    const double xa = std::clamp(k == 0 ? a.x : a.x + (ya - a.y) * dxdy, 0.0, W);
    const double xb = std::clamp(k + 2 == n ? b.x : a.x + (yb - a.y) * dxdy, 0.0, W);
    edges.push_back({xa, ya, xb, yb, (xb - xa) / (yb - ya), dir});
  }
}

// Fills edges[first, last) (one group of polygons) into the image with the
// non-zero rule: exact-area cell accumulation, as FreeType's smooth
// rasteriser and font-rs do. Each edge adds, per pixel row it crosses, its
// signed area and cover to the cells it passes; a running sum along the row
// is then the exact mean winding number over each pixel, and its magnitude
// clamped to 1 the coverage (exact wherever the group's winding number is 0
// or +-1 within the pixel, or non-zero over all of it).
class GroupFill {
public:
  GroupFill(geometry::GreyImage& image, std::uint8_t ink)
      : m_image(image), m_W(image.width), m_H(image.height), m_stride(std::size_t(image.width) + 2),
        m_acc(m_stride * kBand, 0.0f), m_scale(float(ink)) {}

  void fill(const std::vector<Edge>& edges, std::size_t first, std::size_t last) {
    if (first == last) return;
    // Edges bucketed by their first band (counting sort: stable, O(n)).
    int b0 = m_H, b1 = -1;
    for (std::size_t i = first; i < last; ++i) {
      b0 = std::min(b0, int(edges[i].y0) / kBand);  // y0 >= 0: truncation is floor
      b1 = std::max(b1, std::min(m_H - 1, int(edges[i].y1)) / kBand);
    }
    m_start.assign(std::size_t(b1 - b0) + 2, 0);
    for (std::size_t i = first; i < last; ++i) ++m_start[std::size_t(int(edges[i].y0) / kBand - b0) + 1];
    for (std::size_t b = 1; b < m_start.size(); ++b) m_start[b] += m_start[b - 1];
    m_order.resize(last - first);
    m_next.assign(m_start.begin(), m_start.end() - 1);
    for (std::size_t i = first; i < last; ++i)
      m_order[std::size_t(m_next[std::size_t(int(edges[i].y0) / kBand - b0)]++)] = int(i);
    m_active.clear();
    for (int band = b0; band <= b1; ++band) {
      const int top = band * kBand, bottom = std::min(m_H, top + kBand);
      for (int k = m_start[std::size_t(band - b0)]; k < m_start[std::size_t(band - b0) + 1]; ++k)
        m_active.push_back(m_order[std::size_t(k)]);
      if (m_active.empty()) continue;
      std::fill(m_lo, m_lo + kBand, m_W + 2);
      std::fill(m_hi, m_hi + kBand, -1);
      std::size_t keep = 0;
      for (const int i : m_active) {
        const Edge& e = edges[std::size_t(i)];
        if (e.y1 > bottom) m_active[keep++] = i;
        addEdgeRows(e, top, bottom);
      }
      m_active.resize(keep);
      for (int y = top; y < bottom; ++y) sweepRow(y, top);
    }
  }

private:
  // The edge's rows in [top, bottom) (font-rs's accumulation, x stepped from
  // row to row).
  void addEdgeRows(const Edge& e, int top, int bottom) {
    const double ys = std::max(double(top), e.y0), ye = std::min(double(bottom), e.y1);
    double x = ys == e.y0 ? e.x0 : e.x0 + (ys - e.y0) * e.dxdy;
    int yi = int(ys);
    double ya = ys;
    while (ya < ye) {
      const double yb = std::min(double(yi + 1), ye);
      const double xn = yb == e.y1 ? e.x1 : x + (yb - ya) * e.dxdy;
      const float d = e.dir * float(yb - ya);
      const double xa = std::min(x, xn), xb = std::max(x, xn);
      float* a = m_acc.data() + std::size_t(yi - top) * m_stride;
      const int x0i = int(xa);  // xa >= 0: truncation is floor
      int x1i = int(xb);
      if (double(x1i) < xb) ++x1i;  // ceil
      int& lo = m_lo[yi - top];
      int& hi = m_hi[yi - top];
      lo = std::min(lo, x0i);
      if (x1i <= x0i + 1) {
        // Within one cell: the area right of the edge stays in it, the rest
        // carries on to the next cell.
        const float xmf = float(0.5 * (xa + xb) - x0i);
        a[x0i] += d - d * xmf;
        a[x0i + 1] += d * xmf;
        hi = std::max(hi, x0i + 1);
      } else {
        const double s = 1.0 / (xb - xa);
        const double x0f = xa - x0i;
        const double a0 = 0.5 * s * (1.0 - x0f) * (1.0 - x0f);
        const double x1f = xb - x1i + 1.0;
        const double am = 0.5 * s * x1f * x1f;
        a[x0i] += float(d * a0);
        if (x1i == x0i + 2) {
          a[x0i + 1] += float(d * (1.0 - a0 - am));
        } else {
          const double a1 = s * (1.5 - x0f);
          a[x0i + 1] += float(d * (a1 - a0));
          const float ds = float(d * s);
          for (int xi = x0i + 2; xi < x1i - 1; ++xi) a[xi] += ds;
          const double a2 = a1 + (x1i - x0i - 3) * s;
          a[x1i - 1] += float(d * (1.0 - a2 - am));
        }
        a[x1i] += float(d * am);
        hi = std::max(hi, x1i);
      }
      x = xn;
      ya = yb;
      ++yi;
    }
  }

  void sweepRow(int y, int top) {
    const int lo = m_lo[y - top], hi = m_hi[y - top];
    if (hi < lo) return;
    float* a = m_acc.data() + std::size_t(y - top) * m_stride;
    // The running sum from lo (cells left of it are 0), coverage to grey,
    // max() into the row, cells cleared for the next use.
    float sum = 0.0f;
    std::uint8_t* row = m_image.pixels.data() + std::size_t(y) * std::size_t(m_W);
    const int last = std::min(hi, m_W - 1);
    int x = lo;
#if defined(__SSE2__)
    // 16 cells at a time (SSE2 is part of x86-64): prefix sums within each
    // group of 4 by two shifted adds plus the carry, then |sum| clamped to 1,
    // scaled, packed to bytes and max()ed into the row; the scalar loop did
    // about 15 instructions per cell (callgrind), this about 3.
    const __m128 one = _mm_set1_ps(1.0f), scale = _mm_set1_ps(m_scale), half = _mm_set1_ps(kRound);
    const __m128 signMask = _mm_set1_ps(-0.0f);
    __m128 carry = _mm_setzero_ps();
    const auto prefix = [&](float* p) {
      __m128 v = _mm_loadu_ps(p);
      v = _mm_add_ps(v, _mm_castsi128_ps(_mm_slli_si128(_mm_castps_si128(v), 4)));
      v = _mm_add_ps(v, _mm_castsi128_ps(_mm_slli_si128(_mm_castps_si128(v), 8)));
      v = _mm_add_ps(v, carry);
      carry = _mm_shuffle_ps(v, v, _MM_SHUFFLE(3, 3, 3, 3));
      _mm_storeu_ps(p, _mm_setzero_ps());
      const __m128 c = _mm_min_ps(one, _mm_andnot_ps(signMask, v));
      return _mm_cvttps_epi32(_mm_add_ps(_mm_mul_ps(c, scale), half));
    };
    // Chunks may run past `last` up to the row's end: cells there hold 0
    // and the running sum is the row's total, 0 up to rounding, so they
    // write 0 (max() leaves the row as it is).
    for (; x <= last && x + 16 <= m_W; x += 16) {
      const __m128i q0 = prefix(a + x), q1 = prefix(a + x + 4), q2 = prefix(a + x + 8), q3 = prefix(a + x + 12);
      const __m128i bytes = _mm_packus_epi16(_mm_packs_epi32(q0, q1), _mm_packs_epi32(q2, q3));
      __m128i* out = reinterpret_cast<__m128i*>(row + x);
      _mm_storeu_si128(out, _mm_max_epu8(_mm_loadu_si128(out), bytes));
    }
    sum = _mm_cvtss_f32(carry);
#endif
    for (; x <= last; ++x) {
      sum += a[x];
      a[x] = 0.0f;
      const float c = std::min(1.0f, std::fabs(sum));
      const auto v = std::uint8_t(int(c * m_scale + kRound));
      row[x] = std::max(row[x], v);
    }
    x = std::max(x, last + 1);
    for (; x <= hi; ++x) a[x] = 0.0f;
  }

  geometry::GreyImage& m_image;
  int m_W, m_H;
  std::size_t m_stride;
  std::vector<float> m_acc;  // kBand rows of W + 2 cells, all 0 between rows' use
  float m_scale;
  int m_lo[kBand], m_hi[kBand];
  std::vector<int> m_start, m_next, m_order, m_active;
};

}  // namespace

void fillNonZero(geometry::GreyImage& image, const std::vector<Polyline>& polygons, std::uint8_t ink) {
  if (image.width <= 0 || image.height <= 0 || polygons.empty()) return;
  // Why exact area, and why polygon by polygon: exact coverage from span
  // walks over x-sorted active edges costs about half the instructions of
  // sampling rows per pixel, at the same agreement with stamping.
  // Accumulated coverages add up where the boundaries of two overlapping
  // polygons share a pixel (the brush's pieces share footprint arcs): filled
  // as one group, the corpus strokes fall to IoU 0.95 against stamping
  // (pipeline differential); max() over pieces filled one by one is exact
  // there. Oppositely wound polygons (holes) must meet in one group, so a set
  // with both orientations is filled as one.
  const double W = image.width, H = image.height;
  std::vector<Edge> edges;
  std::vector<std::size_t> ends;  // per polygon, one past its last edge
  std::size_t total = 0;
  for (const Polyline& p : polygons) total += p.size();
  edges.reserve(total + 8);
  ends.reserve(polygons.size());
  bool positive = false, negative = false;
  for (const Polyline& poly : polygons) {
    // Non-finite points are dropped (their neighbours are joined), so every
    // polygon stays closed and its windings balance along each row.
    const Point* first = nullptr;
    const Point* prev = nullptr;
    double area = 0.0;
    for (const Point& p : poly) {
      if (!(std::isfinite(p.x) && std::isfinite(p.y))) continue;
      if (prev) {
        addEdge(edges, *prev, p, W, H);
        area += prev->x * p.y - prev->y * p.x;
      } else {
        first = &p;
      }
      prev = &p;
    }
    if (prev && first != prev) {
      addEdge(edges, *prev, *first, W, H);
      area += prev->x * first->y - prev->y * first->x;
    }
    positive = positive || area > 0.0;
    negative = negative || area < 0.0;
    ends.push_back(edges.size());
  }
  if (edges.empty()) return;
  GroupFill group(image, ink);
  if (positive && negative) {
    group.fill(edges, 0, edges.size());
    return;
  }
  std::size_t begin = 0;
  for (const std::size_t end : ends) {
    group.fill(edges, begin, end);
    begin = end;
  }
}

}  // namespace bifa::brush
