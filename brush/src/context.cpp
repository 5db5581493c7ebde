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

// The fast path's pruning slack (px): a box or a point this close to a
// bound is treated as touching it. The plain loop's own tests round at
// ~1e-13 px on 400-frame coordinates, so nothing it accepts lies beyond.
constexpr double kPruneSlack = 1e-6;

// A run of kChunkEdges consecutive edges of a neighbour's trajectory and
// their bounding box.
constexpr std::size_t kChunkEdges = 8;
struct EdgeChunk {
  double x0, y0, x1, y1;
  std::size_t first, last;  // edges [first, last): line[i] -> line[i + 1]
};

// The box of points first..last of a line, from line[first] on: a NaN
// point after the first is left out (min and max keep their first
// argument against NaN; its edges never hit, as rayToPolyline's tests
// fail on NaN), a NaN first point makes the box NaN (never pruned).
EdgeChunk boxOf(const Polyline& line, std::size_t first, std::size_t last) {
  EdgeChunk c{line[first].x, line[first].y, line[first].x, line[first].y, first, last};
  for (std::size_t i = first + 1; i <= last; ++i) {
    c.x0 = std::min(c.x0, line[i].x), c.x1 = std::max(c.x1, line[i].x);
    c.y0 = std::min(c.y0, line[i].y), c.y1 = std::max(c.y1, line[i].y);
  }
  return c;
}

void appendChunks(const Polyline& line, std::vector<EdgeChunk>& out) {
  for (std::size_t first = 0; first + 1 < line.size(); first += kChunkEdges)
    out.push_back(boxOf(line, first, std::min(first + kChunkEdges, line.size() - 1)));
}

// Whether p lies farther than `reach` from an axis-aligned box. False when
// p or the box's low corner is NaN (the caller then keeps the box, which is
// always safe); the boxes here have NaN bounds only in pairs (min and max
// pass a NaN through only from their first point). Squared, without hypot:
// only the comparison matters, and its rounding is far inside kPruneSlack.
bool beyond(Point p, double x0, double y0, double x1, double y1, double reach) {
  const double dx = std::max(std::max(x0 - p.x, p.x - x1), 0.0), dy = std::max(std::max(y0 - p.y, p.y - y1), 0.0);
  return dx * dx + dy * dy > reach * reach;
}

// Both rays of rayToPolyline, p + t * dir and p - t * dir, over the edges of
// one chunk, into bestPlus and bestMinus. The same arithmetic as
// rayToPolyline: for -dir its den, t and u are -den, -t and u exactly
// (negation commutes with IEEE rounding), so one pass gives both.
// Edges with both ends off the rays' line on one side (by kPruneSlack) are
// skipped before the divisions, as the chunks are.
void raysOverChunk(Point p, Point dir, const Polyline& line, const EdgeChunk& c, double& bestPlus, double& bestMinus) {
  const auto sideOf = [&](Point q) { return dir.x * (q.y - p.y) - dir.y * (q.x - p.x); };
  double sideA = sideOf(line[c.first]);
  for (std::size_t i = c.first; i < c.last; ++i) {
    const double sideB = sideOf(line[i + 1]);
    const bool oneSide = (sideA > kPruneSlack && sideB > kPruneSlack) || (sideA < -kPruneSlack && sideB < -kPruneSlack);
    sideA = sideB;
    if (oneSide) continue;
    const Point e = line[i + 1] - line[i];
    const double den = dir.x * e.y - dir.y * e.x;
    if (std::abs(den) < 1e-12) continue;
    const Point w = line[i] - p;
    const double t = (w.x * e.y - w.y * e.x) / den;
    const double u = (w.x * dir.y - w.y * dir.x) / den;
    if (!(u >= 0 && u <= 1)) continue;
    if (t > 0) bestPlus = std::min(bestPlus, t);
    if (-t > 0) bestMinus = std::min(bestMinus, -t);
  }
}

// Whether no edge of the chunk can give either ray a distance below
// `bound`: the box is farther than that from p, or wholly on one side of
// the rays' line.
bool chunkOutOfReach(Point p, Point dir, const EdgeChunk& c, double bound) {
  if (beyond(p, c.x0, c.y0, c.x1, c.y1, bound + kPruneSlack)) return true;
  int above = 0, below = 0;
  for (const Point q : {Point{c.x0, c.y0}, Point{c.x1, c.y0}, Point{c.x0, c.y1}, Point{c.x1, c.y1}}) {
    const double side = dir.x * (q.y - p.y) - dir.y * (q.x - p.x);
    above += side > kPruneSlack;
    below += side < -kPruneSlack;
  }
  return above == 4 || below == 4;
}

struct Touch {
  double arc, gap;
};

// Touches on the body: other strokes' free ends within the tolerance, away
// from this segment's own ends (there they are joins or crossings, not a
// stroke set against this one). `prune`: skip the distance for ends
// farther than the tolerance from the trajectory's bounding box, and the
// projection for ends beyond the tolerance (neither can touch).
std::vector<Touch> bodyTouches(const Polyline& trajectory, double len, std::span<const Neighbour> others, bool prune) {
  double x0 = trajectory.front().x, y0 = trajectory.front().y, x1 = x0, y1 = y0;
  for (const Point& q : trajectory) x0 = std::min(x0, q.x), x1 = std::max(x1, q.x), y0 = std::min(y0, q.y), y1 = std::max(y1, q.y);
  std::vector<Touch> touches;
  for (const Neighbour& n : others) {
    if (!n.trajectory || n.trajectory->size() < 2) continue;
    for (int side = 0; side < 2; ++side) {
      if (!(side ? n.freeEnd : n.freeStart)) continue;
      const Point e = side ? n.trajectory->back() : n.trajectory->front();
      if (prune && beyond(e, x0, y0, x1, y1, kTouchGapTolerance + kPruneSlack)) continue;
      const double gap = geometry::distanceToPolyline(e, trajectory);
      if (prune && !(gap <= kTouchGapTolerance)) continue;
      const double arc = geometry::projectArcLength(e, trajectory);
      if (gap <= kTouchGapTolerance && arc > 2.0 && arc < len - 2.0) touches.push_back({arc, gap});
    }
  }
  return touches;
}

// knotContexts and knotContextsReference: the plain loops (fast = false),
// or the rays pruned by chunk boxes and both directions solved in one pass.
// The plain loops take 16% of a kai-samples character's time (perf,
// brush/corpus_samples_profiles_only), O(knots x neighbours x points); the
// pruned ones are about 4%.
std::vector<KnotContext> contexts(const Polyline& trajectory, std::span<const double> fractions,
                                  std::span<const Neighbour> others, bool fast) {
  std::vector<KnotContext> out(fractions.size());
  const double len = geometry::length(trajectory);
  if (trajectory.size() < 2 || !(len > 0.0)) return out;

  const std::vector<Touch> touches = bodyTouches(trajectory, len, others, fast);
  double medianGap = 0.0;
  if (!touches.empty()) {
    std::vector<double> gaps;
    for (const Touch& t : touches) gaps.push_back(t.gap);
    std::nth_element(gaps.begin(), gaps.begin() + std::ptrdiff_t(gaps.size() / 2), gaps.end());
    medianGap = gaps[gaps.size() / 2];
  }

  // Per neighbour, its chunks [chunkEnd[j - 1], chunkEnd[j]) and a box
  // around them all (tested first: most neighbours are out of reach).
  std::vector<EdgeChunk> chunks, whole;
  std::vector<std::size_t> chunkEnd;
  if (fast) {
    for (const Neighbour& n : others) {
      const bool edges = n.trajectory && n.trajectory->size() >= 2;
      if (edges) appendChunks(*n.trajectory, chunks);
      whole.push_back(edges ? boxOf(*n.trajectory, 0, n.trajectory->size() - 1) : EdgeChunk{});
      chunkEnd.push_back(chunks.size());
    }
  }

  for (std::size_t k = 0; k < fractions.size(); ++k) {
    KnotContext& c = out[k];
    const double s = std::clamp(fractions[k], 0.0, 1.0) * len;
    const Point p = geometry::pointAt(trajectory, s);
    const Point d = travelDirection(trajectory, s, len);
    const Point right{-d.y, d.x};  // y down: travel +x -> +y, the +deviation side
    c.x = p.x, c.y = p.y, c.dx = d.x, c.dy = d.y;
    if (fast) {
      // Distances past kRoomCap are capped below, so chunks beyond it (or
      // beyond both rays' nearest hit so far) cannot change the result.
      double bestRight = kRoomCap, bestLeft = kRoomCap;
      for (std::size_t j = 0, from = 0; j < others.size(); from = chunkEnd[j++]) {
        if (!others[j].trajectory || from == chunkEnd[j]) continue;
        if (chunkOutOfReach(p, right, whole[j], std::max(bestRight, bestLeft))) continue;
        for (std::size_t q = from; q < chunkEnd[j]; ++q)
          if (!chunkOutOfReach(p, right, chunks[q], std::max(bestRight, bestLeft)))
            raysOverChunk(p, right, *others[j].trajectory, chunks[q], bestRight, bestLeft);
      }
      c.roomRight = std::min(c.roomRight, bestRight);
      c.roomLeft = std::min(c.roomLeft, bestLeft);
    } else {
      for (const Neighbour& n : others) {
        if (!n.trajectory) continue;
        c.roomRight = std::min(c.roomRight, rayToPolyline(p, right, *n.trajectory));
        c.roomLeft = std::min(c.roomLeft, rayToPolyline(p, -right, *n.trajectory));
      }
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
  return contexts(trajectory, fractions, others, true);
}

std::vector<KnotContext> knotContextsReference(const Polyline& trajectory, std::span<const double> fractions,
                                               std::span<const Neighbour> others) {
  return contexts(trajectory, fractions, others, false);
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
