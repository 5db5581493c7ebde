#pragma once
// Arc-length walks over a polyline whose segment lengths were measured once.
// Phase 1 walks the same points many times (total length, the 2 px
// resampling, the feature resamplings, segment shapes, touch shapes), and
// geometry:: re-measures every segment (a square root) on every walk.
//
// Contract: seg has one entry per point; seg[i] = glm::distance(line[i-1],
// line[i]) for i >= 1, seg[0] is not read. Every function here returns bit
// for bit what its geometry:: namesake returns for the same points: the same
// operations in the same order, only the distances are looked up instead of
// recomputed. tests/engine/phase1_fast_path_test.cpp checks them against
// geometry:: on the corpus.
#include "bifa/geometry/polyline.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cassert>
#include <span>
#include <vector>

namespace bifa::engine::detail {

using geometry::Point;

// seg.size() == line.size().
inline void measureSegments(std::span<const Point> line, std::span<double> seg) {
  assert(seg.size() == line.size());
  if (!line.empty()) seg[0] = 0.0;
  for (std::size_t i = 1; i < line.size(); ++i) seg[i] = glm::distance(line[i - 1], line[i]);
}
inline void measureSegments(std::span<const Point> line, std::vector<double>& seg) {
  seg.resize(line.size());
  measureSegments(line, std::span<double>(seg));
}

// geometry::length: the segment lengths summed from 0 in order.
inline double measuredLength(std::span<const double> seg) {
  double total = 0.0;
  for (std::size_t i = 1; i < seg.size(); ++i) total += seg[i];
  return total;
}

// geometry::resample(line, n) into out[0, n); total = measuredLength(seg).
inline void resampleMeasured(std::span<const Point> line, std::span<const double> seg, double total, int n,
                             Point* out) {
  assert(!line.empty() && n >= 2 && seg.size() == line.size());
  if (total <= 0.0) {
    std::fill(out, out + n, line.front());
    return;
  }
  const double step = total / (n - 1);
  std::size_t i = 1;
  double walked = 0.0;  // arc length at line[i-1]
  double s = seg[1];
  out[0] = line.front();
  for (int k = 1; k < n - 1; ++k) {
    const double target = step * k;
    while (walked + s < target && i + 1 < line.size()) {
      walked += s;
      ++i;
      s = seg[i];
    }
    const double t = s > 0.0 ? std::clamp((target - walked) / s, 0.0, 1.0) : 0.0;
    out[k] = line[i - 1] + (line[i] - line[i - 1]) * t;
  }
  out[n - 1] = line.back();
}

// geometry::resampleRange(line, s0, s1, n) into out[0, n).
inline void resampleRangeMeasured(std::span<const Point> line, std::span<const double> seg, double s0, double s1,
                                  int n, Point* out) {
  assert(!line.empty() && n >= 2 && s0 <= s1 && seg.size() == line.size());
  std::size_t i = 1;
  double walked = 0.0;  // arc length at line[i-1]
  double s = line.size() > 1 ? seg[1] : 0.0;
  for (int k = 0; k < n; ++k) {
    const double target = s0 + (s1 - s0) * k / (n - 1);
    while (i + 1 < line.size() && walked + s < target) {
      walked += s;
      ++i;
      s = seg[i];
    }
    if (line.size() == 1) {
      out[k] = line.front();
      continue;
    }
    const double t = s > 0.0 ? std::clamp((target - walked) / s, 0.0, 1.0) : 0.0;
    out[k] = line[i - 1] + (line[i] - line[i - 1]) * t;
  }
}

// geometry::pointAt(line, s).
inline Point pointAtMeasured(std::span<const Point> line, std::span<const double> seg, double s) {
  assert(!line.empty() && seg.size() == line.size());
  if (s <= 0.0 || line.size() == 1) return line.front();
  for (std::size_t i = 1; i < line.size(); ++i) {
    const double d = seg[i];
    if (s <= d && d > 0.0) return line[i - 1] + (line[i] - line[i - 1]) * (s / d);
    s -= d;
  }
  return line.back();
}

}  // namespace bifa::engine::detail
