#include "bifa/brush/context.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace bifa::brush {
namespace {

using geometry::Point;

// Distance along p + t * dir (t > 0) to the first edge of an open polyline.
double rayToPolyline(Point p, Point dir, const Polyline& line) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    const Point e = line[i + 1] - line[i];
    const double den = dir.x * e.y - dir.y * e.x;
    if (std::abs(den) < 1e-12) continue;
    const Point w = line[i] - p;
    const double t = (w.x * e.y - w.y * e.x) / den;
    const double u = (w.x * dir.y - w.y * dir.x) / den;
    if (t > 0 && u >= 0 && u <= 1) best = std::min(best, t);
  }
  return best;
}

}  // namespace

Point travelDirection(const Polyline& line, double s, double len) {
  const Point a = geometry::pointAt(line, std::max(0.0, s - 3.0));
  const Point b = geometry::pointAt(line, std::min(len, s + 3.0));
  const Point d = b - a;
  const double n = std::hypot(d.x, d.y);
  return n > 1e-12 ? d / n : Point{1.0, 0.0};
}

std::vector<double> knotFractions(const StrokeProfile& profile, double length) {
  std::vector<double> out;
  out.reserve(profile.ranges.size());
  for (const ProfileRange& r : profile.ranges) {
    const double from = anchoredPercent(r.from, profile.anchoredEnds, profile.lengthReference, length);
    const double to = anchoredPercent(r.to, profile.anchoredEnds, profile.lengthReference, length);
    out.push_back(std::clamp(0.005 * (from + to), 0.0, 1.0));
  }
  return out;
}

std::vector<KnotContext> knotContexts(const Polyline& trajectory, std::span<const double> fractions,
                                      std::span<const Neighbour> others) {
  std::vector<KnotContext> out(fractions.size());
  const double len = geometry::length(trajectory);
  if (trajectory.size() < 2 || !(len > 0.0)) return out;

  // Touches on the body: other strokes' free ends within the tolerance, away
  // from this segment's own ends (there they are joins or crossings, not a
  // stroke set against this one).
  struct Touch {
    double arc, gap;
  };
  std::vector<Touch> touches;
  for (const Neighbour& n : others) {
    if (!n.trajectory || n.trajectory->size() < 2) continue;
    for (int side = 0; side < 2; ++side) {
      if (!(side ? n.freeEnd : n.freeStart)) continue;
      const Point e = side ? n.trajectory->back() : n.trajectory->front();
      const double gap = geometry::distanceToPolyline(e, trajectory), arc = geometry::projectArcLength(e, trajectory);
      if (gap <= kTouchGapTolerance && arc > 2.0 && arc < len - 2.0) touches.push_back({arc, gap});
    }
  }
  double medianGap = 0.0;
  if (!touches.empty()) {
    std::vector<double> gaps;
    for (const Touch& t : touches) gaps.push_back(t.gap);
    std::nth_element(gaps.begin(), gaps.begin() + std::ptrdiff_t(gaps.size() / 2), gaps.end());
    medianGap = gaps[gaps.size() / 2];
  }

  for (std::size_t k = 0; k < fractions.size(); ++k) {
    KnotContext& c = out[k];
    const double s = std::clamp(fractions[k], 0.0, 1.0) * len;
    const Point p = geometry::pointAt(trajectory, s);
    const Point d = travelDirection(trajectory, s, len);
    const Point right{-d.y, d.x};  // y down: travel +x -> +y, the +deviation side
    c.x = p.x, c.y = p.y, c.dx = d.x, c.dy = d.y;
    for (const Neighbour& n : others) {
      if (!n.trajectory) continue;
      c.roomRight = std::min(c.roomRight, rayToPolyline(p, right, *n.trajectory));
      c.roomLeft = std::min(c.roomLeft, rayToPolyline(p, -right, *n.trajectory));
    }
    c.roomRight = std::min(c.roomRight, kRoomCap);
    c.roomLeft = std::min(c.roomLeft, kRoomCap);
    if (touches.empty()) continue;
    const Touch* near = nullptr;
    for (const Touch& t : touches)
      if (!near || std::fabs(t.arc - s) < std::fabs(near->arc - s)) near = &t;
    c.touched = true;
    c.touchGap = std::fabs(near->arc - s) <= kTouchGapReach ? near->gap : medianGap;
  }
  return out;
}

std::vector<KnotContext> strokeContext(const CharacterInput& character, std::size_t stroke,
                                       const StrokeProfile& profile) {
  if (!profile.usesContext() || stroke >= character.strokes.size()) return {};
  std::vector<int> chain(character.strokes.size(), 0);
  for (std::size_t i = 1; i < chain.size(); ++i) {
    const bool joined = character.strokes[i].start.joined && character.strokes[i - 1].end.joined;
    chain[i] = joined ? chain[i - 1] : chain[i - 1] + 1;
  }
  std::vector<Neighbour> others;
  for (std::size_t i = 0; i < character.strokes.size(); ++i) {
    if (chain[i] == chain[stroke]) continue;
    const StrokeInput& s = character.strokes[i];
    others.push_back({&s.trajectory, !s.start.joined, !s.end.joined});
  }
  const Polyline& line = character.strokes[stroke].trajectory;
  const std::vector<double> u = knotFractions(profile, geometry::length(line));
  return knotContexts(line, u, others);
}

}  // namespace bifa::brush
