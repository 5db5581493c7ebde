#pragma once
// Arc-length lookup on a polyline: O(log n) point at s, shared by the fast
// outline and the stamping reference so both see the same footprints.
#include "bifa/geometry/polyline.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <vector>

namespace bifa::brush {

class ArcWalker {
public:
  explicit ArcWalker(const geometry::Polyline& line) : m_line(line) {
    m_cum.reserve(line.size());
    double s = 0.0;
    for (std::size_t i = 0; i < line.size(); ++i) {
      if (i > 0) s += glm::distance(line[i - 1], line[i]);
      m_cum.push_back(s);
    }
  }
  const std::vector<double>& cumulative() const { return m_cum; }
  double length() const { return m_cum.empty() ? 0.0 : m_cum.back(); }
  // Point at arc length s, clamped to [0, length]. Precondition: non-empty line.
  geometry::Point pointAt(double s) const {
    if (m_line.size() == 1 || s <= 0.0) return m_line.front();
    if (s >= length()) return m_line.back();
    const auto it = std::upper_bound(m_cum.begin(), m_cum.end(), s);
    const std::size_t i = std::size_t(it - m_cum.begin());  // m_cum[i-1] <= s < m_cum[i]
    const double seg = m_cum[i] - m_cum[i - 1];
    const double t = seg > 0.0 ? (s - m_cum[i - 1]) / seg : 0.0;
    return m_line[i - 1] + (m_line[i] - m_line[i - 1]) * t;
  }

private:
  const geometry::Polyline& m_line;
  std::vector<double> m_cum;
};

}  // namespace bifa::brush
