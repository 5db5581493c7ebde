// Scoring traced strokes (issue 16; seed 001 §6.2). See trace_eval.h.
#include "bifa/shapes/trace_eval.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

namespace bifa::shapes {
namespace {

using geometry::GreyImage;
using geometry::Point;
using geometry::Polyline;

// Kuhn-Munkres with row and column potentials, rows <= cols (the classic
// O(n^2 m) formulation; 1-based internally, row 0 / column 0 the sentinel).
std::vector<int> assignRowsToColumns(const std::vector<std::vector<double>>& cost) {
  const int n = int(cost.size()), m = n ? int(cost[0].size()) : 0;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> u(std::size_t(n) + 1, 0.0), v(std::size_t(m) + 1, 0.0);
  std::vector<int> p(std::size_t(m) + 1, 0), way(std::size_t(m) + 1, 0);
  for (int i = 1; i <= n; ++i) {
    p[0] = i;
    int j0 = 0;
    std::vector<double> minv(std::size_t(m) + 1, kInf);
    std::vector<bool> used(std::size_t(m) + 1, false);
    do {
      used[std::size_t(j0)] = true;
      const int i0 = p[std::size_t(j0)];
      double delta = kInf;
      int j1 = 0;
      for (int j = 1; j <= m; ++j) {
        if (used[std::size_t(j)]) continue;
        const double cur = cost[std::size_t(i0 - 1)][std::size_t(j - 1)] - u[std::size_t(i0)] - v[std::size_t(j)];
        if (cur < minv[std::size_t(j)]) {
          minv[std::size_t(j)] = cur;
          way[std::size_t(j)] = j0;
        }
        if (minv[std::size_t(j)] < delta) {
          delta = minv[std::size_t(j)];
          j1 = j;
        }
      }
      for (int j = 0; j <= m; ++j) {
        if (used[std::size_t(j)]) {
          u[std::size_t(p[std::size_t(j)])] += delta;
          v[std::size_t(j)] -= delta;
        } else {
          minv[std::size_t(j)] -= delta;
        }
      }
      j0 = j1;
    } while (p[std::size_t(j0)] != 0);
    do {
      const int j1 = way[std::size_t(j0)];
      p[std::size_t(j0)] = p[std::size_t(j1)];
      j0 = j1;
    } while (j0);
  }
  std::vector<int> column(std::size_t(n), -1);
  for (int j = 1; j <= m; ++j)
    if (p[std::size_t(j)] > 0) column[std::size_t(p[std::size_t(j)] - 1)] = j - 1;
  return column;
}

double nearestPointDistance(Point q, const std::vector<Point>& points) {
  double best = std::numeric_limits<double>::infinity();
  for (const Point& p : points) {
    const double dx = p.x - q.x, dy = p.y - q.y;
    best = std::min(best, dx * dx + dy * dy);
  }
  return std::sqrt(best);
}

GreyImage filled(const std::vector<Polyline>& polygons, int width, int height) {
  GreyImage image(width, height, 0);
  geometry::fillPolygons(image, polygons, 4);
  return image;
}

// splitmix64: a portable seeded stream (std::normal_distribution is not the
// same across standard libraries).
struct SplitMix {
  std::uint64_t state;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  double uniform() { return (double(next() >> 11) + 0.5) / 9007199254740992.0; }  // (0, 1)
  double gaussian() {  // Box-Muller, one value per call
    return std::sqrt(-2.0 * std::log(uniform())) * std::cos(2.0 * std::numbers::pi * uniform());
  }
};

std::uint8_t clampByte(double v) { return std::uint8_t(std::clamp(std::lround(v), 0L, 255L)); }

GreyImage rotated(const GreyImage& in, double degrees) {
  const double a = degrees * std::numbers::pi / 180.0, c = std::cos(a), s = std::sin(a);
  const double cx = 0.5 * in.width, cy = 0.5 * in.height;
  GreyImage out(in.width, in.height, 0);
  auto sample = [&](int x, int y) -> double {
    return x < 0 || y < 0 || x >= in.width || y >= in.height ? 0.0 : double(in.at(x, y));
  };
  for (int y = 0; y < in.height; ++y)
    for (int x = 0; x < in.width; ++x) {
      // The inverse of degradedPoint's rotation, then bilinear at the source.
      const double dx = x + 0.5 - cx, dy = y + 0.5 - cy;
      const double sx = cx + dx * c - dy * s - 0.5, sy = cy + dx * s + dy * c - 0.5;
      const int x0 = int(std::floor(sx)), y0 = int(std::floor(sy));
      const double fx = sx - x0, fy = sy - y0;
      const double v = (1 - fy) * ((1 - fx) * sample(x0, y0) + fx * sample(x0 + 1, y0)) +
                       fy * ((1 - fx) * sample(x0, y0 + 1) + fx * sample(x0 + 1, y0 + 1));
      out.at(x, y) = clampByte(v);
    }
  return out;
}

GreyImage blurred(const GreyImage& in, double sigma) {
  const int r = int(std::ceil(3.0 * sigma));
  std::vector<double> k(std::size_t(2 * r + 1));
  double sum = 0.0;
  for (int i = -r; i <= r; ++i) sum += k[std::size_t(i + r)] = std::exp(-0.5 * i * i / (sigma * sigma));
  for (double& w : k) w /= sum;
  std::vector<double> tmp(in.pixels.size());
  const int w = in.width, h = in.height;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      double v = 0.0;
      for (int i = -r; i <= r; ++i) v += k[std::size_t(i + r)] * in.at(std::clamp(x + i, 0, w - 1), y);
      tmp[std::size_t(y) * std::size_t(w) + std::size_t(x)] = v;
    }
  GreyImage out(w, h, 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      double v = 0.0;
      for (int i = -r; i <= r; ++i)
        v += k[std::size_t(i + r)] * tmp[std::size_t(std::clamp(y + i, 0, h - 1)) * std::size_t(w) + std::size_t(x)];
      out.at(x, y) = clampByte(v);
    }
  return out;
}

// JPEG-like quantisation: per 8x8 block, the DCT-II, each coefficient
// rounded to a multiple of the JPEG Annex K luminance table scaled by the
// IJG quality rule, and the inverse DCT. No chroma, no entropy coding
// (neither changes the pixels). Edge blocks replicate the last row/column.
GreyImage jpegQuantised(const GreyImage& in, int quality) {
  static constexpr std::array<int, 64> kLuminance = {
      16, 11, 10, 16, 24,  40,  51,  61,  12, 12, 14, 19, 26,  58,  60,  55,  14, 13, 16, 24,  40,  57,
      69, 56, 14, 17, 22,  29,  51,  87,  80, 62, 18, 22, 37,  56,  68,  109, 103, 77, 24, 35,  55,  64,
      81, 104, 113, 92, 49, 64, 78,  87,  103, 121, 120, 101, 72, 92, 95, 98, 112, 100, 103, 99};
  quality = std::clamp(quality, 1, 100);
  const int scale = quality < 50 ? 5000 / quality : 200 - 2 * quality;
  std::array<double, 64> q{};
  for (std::size_t i = 0; i < 64; ++i) q[i] = std::clamp((kLuminance[i] * scale + 50) / 100, 1, 255);
  std::array<double, 64> basis{};  // basis[u * 8 + x] = C(u) cos((2x + 1) u pi / 16) / 2
  for (int u = 0; u < 8; ++u)
    for (int x = 0; x < 8; ++x)
      basis[std::size_t(u * 8 + x)] =
          (u == 0 ? std::sqrt(0.5) : 1.0) * std::cos((2 * x + 1) * u * std::numbers::pi / 16.0) / 2.0;
  GreyImage out = in;
  for (int by = 0; by < in.height; by += 8)
    for (int bx = 0; bx < in.width; bx += 8) {
      std::array<double, 64> block{}, coeff{}, tmp{};
      for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x)
          block[std::size_t(y * 8 + x)] =
              double(in.at(std::min(bx + x, in.width - 1), std::min(by + y, in.height - 1))) - 128.0;
      // Separable forward DCT: rows, then columns.
      for (int y = 0; y < 8; ++y)
        for (int u = 0; u < 8; ++u) {
          double s = 0.0;
          for (int x = 0; x < 8; ++x) s += basis[std::size_t(u * 8 + x)] * block[std::size_t(y * 8 + x)];
          tmp[std::size_t(y * 8 + u)] = s;
        }
      for (int v = 0; v < 8; ++v)
        for (int u = 0; u < 8; ++u) {
          double s = 0.0;
          for (int y = 0; y < 8; ++y) s += basis[std::size_t(v * 8 + y)] * tmp[std::size_t(y * 8 + u)];
          coeff[std::size_t(v * 8 + u)] = std::round(s / q[std::size_t(v * 8 + u)]) * q[std::size_t(v * 8 + u)];
        }
      // Inverse: columns, then rows.
      for (int y = 0; y < 8; ++y)
        for (int u = 0; u < 8; ++u) {
          double s = 0.0;
          for (int v = 0; v < 8; ++v) s += basis[std::size_t(v * 8 + y)] * coeff[std::size_t(v * 8 + u)];
          tmp[std::size_t(y * 8 + u)] = s;
        }
      for (int y = 0; y < 8 && by + y < in.height; ++y)
        for (int x = 0; x < 8 && bx + x < in.width; ++x) {
          double s = 0.0;
          for (int u = 0; u < 8; ++u) s += basis[std::size_t(u * 8 + x)] * tmp[std::size_t(y * 8 + u)];
          out.at(bx + x, by + y) = clampByte(s + 128.0);
        }
    }
  return out;
}

}  // namespace

std::vector<int> minCostAssignment(const std::vector<std::vector<double>>& cost) {
  if (cost.empty() || cost[0].empty()) return std::vector<int>(cost.size(), -1);
  const std::size_t rows = cost.size(), cols = cost[0].size();
  if (rows <= cols) return assignRowsToColumns(cost);
  std::vector<std::vector<double>> transposed(cols, std::vector<double>(rows));
  for (std::size_t r = 0; r < rows; ++r)
    for (std::size_t c = 0; c < cols; ++c) transposed[c][r] = cost[r][c];
  const std::vector<int> rowOfColumn = assignRowsToColumns(transposed);
  std::vector<int> column(rows, -1);
  for (std::size_t c = 0; c < cols; ++c)
    if (rowOfColumn[c] >= 0) column[std::size_t(rowOfColumn[c])] = int(c);
  return column;
}

double chamferDistance(const Polyline& a, const Polyline& b, int samples) {
  if (a.size() < 2 || b.size() < 2 || samples < 2) return kNoDistance;
  const Polyline ra = geometry::resample(a, samples), rb = geometry::resample(b, samples);
  double sa = 0.0, sb = 0.0;
  for (const Point& p : ra) sa += geometry::distanceToPolyline(p, b);
  for (const Point& p : rb) sb += geometry::distanceToPolyline(p, a);
  return 0.5 * (sa / double(ra.size()) + sb / double(rb.size()));
}

double pointSetChamferDistance(const std::vector<Point>& a, const Polyline& b, int samples) {
  if (a.empty() || b.size() < 2 || samples < 2) return kNoDistance;
  const Polyline rb = geometry::resample(b, samples);
  double sa = 0.0, sb = 0.0;
  for (const Point& p : a) sa += geometry::distanceToPolyline(p, b);
  for (const Point& p : rb) sb += nearestPointDistance(p, a);
  return 0.5 * (sa / double(a.size()) + sb / double(rb.size()));
}

GreyImage zhangSuenThinning(const GreyImage& image, std::uint8_t threshold) {
  const int w = image.width, h = image.height;
  std::vector<std::uint8_t> on(std::size_t(w) * std::size_t(h), 0);
  for (int y = 1; y + 1 < h; ++y)
    for (int x = 1; x + 1 < w; ++x) on[std::size_t(y) * std::size_t(w) + std::size_t(x)] = image.at(x, y) >= threshold;
  auto at = [&](int x, int y) -> int { return on[std::size_t(y) * std::size_t(w) + std::size_t(x)]; };
  // Zhang and Suen (CACM 27(3), 1984): two sub-iterations; a pixel goes when
  // 2 <= B <= 6 neighbours are on, the ring P2..P9 has exactly one 0->1
  // transition, and (first) P2*P4*P6 = P4*P6*P8 = 0 or (second)
  // P2*P4*P8 = P2*P6*P8 = 0. Removals of a sub-iteration are applied together.
  std::vector<std::size_t> remove;
  for (bool changed = true; changed;) {
    changed = false;
    for (int pass = 0; pass < 2; ++pass) {
      remove.clear();
      for (int y = 1; y + 1 < h; ++y)
        for (int x = 1; x + 1 < w; ++x) {
          if (!at(x, y)) continue;
          const int p[8] = {at(x, y - 1), at(x + 1, y - 1), at(x + 1, y),     at(x + 1, y + 1),
                            at(x, y + 1), at(x - 1, y + 1), at(x - 1, y), at(x - 1, y - 1)};  // P2..P9
          const int b = p[0] + p[1] + p[2] + p[3] + p[4] + p[5] + p[6] + p[7];
          if (b < 2 || b > 6) continue;
          int transitions = 0;
          for (int i = 0; i < 8; ++i) transitions += !p[i] && p[(i + 1) % 8];
          if (transitions != 1) continue;
          const bool keep = pass == 0 ? (p[0] && p[2] && p[4]) || (p[2] && p[4] && p[6])
                                      : (p[0] && p[2] && p[6]) || (p[0] && p[4] && p[6]);
          if (!keep) remove.push_back(std::size_t(y) * std::size_t(w) + std::size_t(x));
        }
      for (std::size_t i : remove) on[i] = 0;
      changed = changed || !remove.empty();
    }
  }
  GreyImage out(w, h, 0);
  for (std::size_t i = 0; i < on.size(); ++i) out.pixels[i] = on[i] ? 255 : 0;
  return out;
}

std::vector<Point> pixelCentres(const GreyImage& image, std::uint8_t threshold) {
  std::vector<Point> out;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      if (image.at(x, y) >= threshold) out.emplace_back(x + 0.5, y + 0.5);
  return out;
}

CharacterTraceScore scoreTrace(const std::vector<TracedStroke>& strokes, const std::vector<ReferenceStroke>& reference,
                               int width, int height, const TraceScoreOptions& options) {
  CharacterTraceScore score;
  score.traced = int(strokes.size());
  score.reference = int(reference.size());
  score.referenceOf.assign(strokes.size(), -1);
  score.chamfer.assign(strokes.size(), kNoDistance);
  score.iou.assign(strokes.size(), 0.0);
  if (options.morphologicalBaseline) {
    score.zhangSuen.assign(strokes.size(), kNoDistance);
    score.axisPoints.assign(strokes.size(), kNoDistance);
  }
  if (!strokes.empty() && !reference.empty()) {
    std::vector<std::vector<double>> cost(strokes.size(), std::vector<double>(reference.size()));
    for (std::size_t t = 0; t < strokes.size(); ++t)
      for (std::size_t r = 0; r < reference.size(); ++r)
        cost[t][r] = chamferDistance(strokes[t].axis, reference[r].median, options.samples);
    const std::vector<int> match = minCostAssignment(cost);
    for (std::size_t t = 0; t < strokes.size(); ++t) {
      const int r = match[t];
      if (r < 0) continue;
      score.referenceOf[t] = r;
      score.chamfer[t] = cost[t][std::size_t(r)];
      std::vector<Polyline> mine{strokes[t].outline.outer};
      mine.insert(mine.end(), strokes[t].outline.holes.begin(), strokes[t].outline.holes.end());
      const GreyImage mask = filled(mine, width, height);
      score.iou[t] = geometry::iou(mask, filled(reference[std::size_t(r)].outline, width, height));
      if (options.morphologicalBaseline) {
        score.zhangSuen[t] = pointSetChamferDistance(pixelCentres(zhangSuenThinning(mask)),
                                                     reference[std::size_t(r)].median, options.samples);
        if (strokes[t].axis.size() >= 2) {
          const int n = std::max(2, int(std::lround(geometry::length(strokes[t].axis))) + 1);
          score.axisPoints[t] = pointSetChamferDistance(geometry::resample(strokes[t].axis, n),
                                                        reference[std::size_t(r)].median, options.samples);
        }
      }
    }
  }
  std::vector<int> refs;
  for (int r : score.referenceOf)
    if (r >= 0) refs.push_back(r);
  score.inOrder = score.traced == score.reference && score.traced > 0 && std::is_sorted(refs.begin(), refs.end()) &&
                  refs.size() == strokes.size();
  for (std::size_t x = 0; x < refs.size(); ++x)
    for (std::size_t y = x + 1; y < refs.size(); ++y) {
      ++score.orderPairs;
      if (refs[x] < refs[y]) ++score.orderPairsRight;
    }
  return score;
}

void TraceEvaluation::add(const CharacterTraceScore& score) {
  ++characters;
  const int diff = score.traced - score.reference;
  ++countError[std::clamp(diff, -5, 5)];
  if (diff == 0) ++equal;
  if (diff < 0) ++fewer;
  if (diff > 0) ++more;
  if (score.inOrder) ++inOrder;
  for (std::size_t t = 0; t < score.referenceOf.size(); ++t) {
    if (score.referenceOf[t] < 0) continue;
    ++pairs;
    chamferSum += score.chamfer[t];
    iouSum += score.iou[t];
    if (t < score.zhangSuen.size() && score.zhangSuen[t] < kNoDistance && score.axisPoints[t] < kNoDistance) {
      ++zhangSuenPairs;
      zhangSuenSum += score.zhangSuen[t];
      axisPointsSum += score.axisPoints[t];
    }
  }
  orderPairs += score.orderPairs;
  orderPairsRight += score.orderPairsRight;
}

GreyImage degradeScan(const GreyImage& image, const DegradeOptions& options) {
  GreyImage out = image;
  if (out.width <= 0 || out.height <= 0) return out;
  if (options.rotationDegrees != 0.0) out = rotated(out, options.rotationDegrees);
  if (options.blurSigma > 0.0) out = blurred(out, options.blurSigma);
  if (options.noiseSigma > 0.0) {
    SplitMix rng{options.seed};
    for (std::uint8_t& v : out.pixels) v = clampByte(double(v) + options.noiseSigma * rng.gaussian());
  }
  if (options.jpegQuality > 0) out = jpegQuantised(out, options.jpegQuality);
  return out;
}

Point degradedPoint(Point p, int width, int height, const DegradeOptions& options) {
  const double a = options.rotationDegrees * std::numbers::pi / 180.0, c = std::cos(a), s = std::sin(a);
  const double cx = 0.5 * width, cy = 0.5 * height, dx = p.x - cx, dy = p.y - cy;
  return {cx + dx * c + dy * s, cy - dx * s + dy * c};
}

}  // namespace bifa::shapes
