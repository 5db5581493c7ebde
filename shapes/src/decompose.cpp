#include "bifa/shapes/decompose.h"

#include "shapes_common_p.h"

#include "bifa/geometry/raster.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <optional>
#include <set>
#include <utility>

namespace bifa::shapes {
namespace {

using geometry::Point;
using geometry::Polyline;

using detail::kDeg;
using detail::kPi;

using detail::makeDiagnostic;

using detail::cross;

// Unsigned angle between two vectors, radians in [0, pi].
double angleBetween(Point a, Point b) {
  const double la = glm::length(a), lb = glm::length(b);
  if (la <= 0.0 || lb <= 0.0) return kPi;
  return std::acos(std::clamp(glm::dot(a, b) / (la * lb), -1.0, 1.0));
}

// Signed turn from a to b, radians in (-pi, pi]; > 0 turns clockwise on
// screen (y down), which for a contour with the ink on its right is a turn
// towards the ink, a convex corner.
using detail::signedTurn;

Point unit(Point v) {
  const double l = glm::length(v);
  return l > 0.0 ? v / l : Point{0.0, 0.0};
}

std::string fmt(double v, int decimals = 1) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, v);
  return buffer;
}
std::string fmtPoint(Point p) { return "(" + fmt(p.x) + ", " + fmt(p.y) + ")"; }

double perimeter(const Polyline& c) {
  double l = 0.0;
  for (std::size_t i = 0; i < c.size(); ++i) l += glm::length(c[(i + 1) % c.size()] - c[i]);
  return l;
}

// A closed contour resampled at a uniform step (no repeated end point).
Polyline resampleClosed(const Polyline& contour, double spacing) {
  Polyline open = contour;
  open.push_back(contour.front());
  const double len = geometry::length(open);
  const int n = std::max(8, int(std::lround(len / spacing)));
  Polyline out = geometry::resample(open, n + 1);
  out.pop_back();
  return out;
}

// One end of a crossing stroke that a cut through a ring split in two
// (see cut()): the two ends of a join are the same stroke, and the final
// pieces that hold them are united again.
struct JoinEnd {
  int join = 0;     // the join's number; -1 in a cut's result for the cut's own new join
  Point probe{};    // a point of the stroke just past the cut
};

// A piece in work: contour 0 the outer, the rest holes, all resampled.
struct Piece {
  std::vector<Polyline> contours;
  int depth = 0;
  std::vector<JoinEnd> ends;  // ends of joins this piece holds
};

Shape toShape(const Piece& piece) {
  Shape s;
  s.outer = piece.contours.front();
  s.holes.assign(piece.contours.begin() + 1, piece.contours.end());
  return s;
}

Piece toPiece(const Shape& shape, double spacing, int depth) {
  Piece p;
  p.depth = depth;
  p.contours.push_back(resampleClosed(shape.outer, spacing));
  for (const Polyline& h : shape.holes)
    if (h.size() >= 3) p.contours.push_back(resampleClosed(h, spacing));
  return p;
}

// Scales derived from the thickness, in samples.
struct Scales {
  double thickness = 0.0;
  int window = 2;   // corner turn window
  int retreat = 1;  // bridge retreat
  int reach = 2;    // velocity estimate length
  double maxGap = 0.0;
};

Scales scalesFor(double thickness, const DecomposeOptions& o) {
  Scales s;
  s.thickness = thickness;
  s.window = std::max(2, int(std::lround(o.cornerWindow * thickness / o.spacing)));
  s.retreat = std::max(1, int(std::lround(o.retreat * thickness / o.spacing)));
  s.reach = std::max(2, int(std::lround(o.velocityReach * thickness / o.spacing)));
  s.maxGap = o.maxGap * thickness;
  return s;
}

int wrap(int i, int n) { return ((i % n) + n) % n; }

std::vector<InwardCorner> findCorners(const Piece& piece, const Scales& s, const DecomposeOptions& o) {
  std::vector<InwardCorner> corners;
  for (int c = 0; c < int(piece.contours.size()); ++c) {
    const Polyline& p = piece.contours[c];
    const int n = int(p.size());
    const int k = s.window;
    if (n < 4 * k + 1) continue;
    // The turn over a window of +-k samples, seed 001 §3.1's discrete
    // curvature taken at the scale of the stroke so that potrace's rounding
    // of a corner does not hide it.
    std::vector<double> turn(n);
    for (int i = 0; i < n; ++i)
      turn[i] = signedTurn(p[i] - p[wrap(i - k, n)], p[wrap(i + k, n)] - p[i]);
    const double limit = -std::min(o.cornerAngle, o.partnerAngle) * kDeg;
    for (int i = 0; i < n; ++i) {
      if (turn[i] > limit) continue;
      // Inward corners are the negative impulses (seed 001 §3.2): keep a
      // sample only if it is the strict minimum of its +-k neighbourhood
      // (ties go to the first sample).
      bool best = true;
      for (int j = -k; j <= k && best; ++j) {
        if (j == 0) continue;
        const double t = turn[wrap(i + j, n)];
        if (t < turn[i] || (t == turn[i] && j < 0)) best = false;
      }
      if (best) corners.push_back({c, i, p[i], -turn[i] / kDeg});
    }
  }
  return corners;
}

// A corner with the velocities a junction needs: u_in arriving at the
// bridge's start (retreat samples before the corner), u_out leaving the
// bridge's end (retreat samples after), and at the corner itself for lines.
struct CornerInfo {
  InwardCorner corner;
  bool strong = true;  // turns by cornerAngle or more: may start a junction search
  Point bridgeFrom{}, bridgeTo{};   // the retreated cut points
  Point inBridge{}, outBridge{};    // velocities there
  Point inLine{}, outLine{};        // velocities at the corner
};

CornerInfo cornerInfo(const Piece& piece, const InwardCorner& c, const Scales& s, const DecomposeOptions& o) {
  const Polyline& p = piece.contours[c.contour];
  const int n = int(p.size());
  auto at = [&](int i) { return p[wrap(i, n)]; };
  const int i = c.index, r = s.retreat, m = s.reach;
  CornerInfo info;
  info.corner = c;
  info.strong = c.turn >= o.cornerAngle;
  info.bridgeFrom = at(i - r);
  info.bridgeTo = at(i + r);
  info.inBridge = unit(at(i - r) - at(i - r - m));
  info.outBridge = unit(at(i + r + m) - at(i + r));
  info.inLine = unit(at(i - r) - at(i - r - m));
  info.outLine = unit(at(i + r + m) - at(i + r));
  return info;
}

bool inside(const Piece& piece, Point q) { return geometry::windingNumber(q, piece.contours) != 0; }

// One link of a junction's cycle: from a corner (arriving) to the next
// corner (departing), either a bridge or a branch's closing line.
struct LinkScore {
  bool valid = false;
  double cost = 0.0;
  std::string why;
};

// Seed 001 §3.2, bridge: the bridge runs near parallel to the sections it
// joins, so its chord deviates little from the velocity before (v_a) and
// after (v_b) it; it must be short (the gap is a stroke crossing) and lie
// in the ink.
LinkScore scoreBridge(const Piece& piece, const CornerInfo& a, const CornerInfo& b, const Scales& s,
                      const DecomposeOptions& o) {
  LinkScore r;
  const Point d = b.bridgeTo - a.bridgeFrom;
  const double gap = glm::length(d);
  if (gap > s.maxGap || gap < 0.5 * o.spacing) return r;
  const double aa = angleBetween(a.inBridge, d), ab = angleBetween(d, b.outBridge);
  if (aa > o.maxBridgeAngle * kDeg || ab > o.maxBridgeAngle * kDeg) return r;
  for (double t : {0.25, 0.5, 0.75})
    if (!inside(piece, a.bridgeFrom + t * d)) return r;
  r.valid = true;
  r.cost = 0.5 * (aa + ab);
  r.why = "bridge " + fmtPoint(a.corner.at) + "->" + fmtPoint(b.corner.at) + " gap " + fmt(gap) + " px, deviates " +
          fmt(aa / kDeg, 0) + "/" + fmt(ab / kDeg, 0) + " deg";
  return r;
}

// Seed 001 §3.2, branch: the two sides of a branch run anti-parallel, and
// the line that closes it crosses them at about a right angle, turning
// towards the ink (a convex end).
LinkScore scoreLine(const Piece& piece, const CornerInfo& a, const CornerInfo& b, const Scales& s,
                    const DecomposeOptions& o) {
  LinkScore r;
  const Point d = b.corner.at - a.corner.at;
  const double gap = glm::length(d);
  if (gap > s.maxGap || gap < 0.5 * o.spacing) return r;
  const double anti = angleBetween(a.inLine, -b.outLine);
  const double turnIn = signedTurn(a.inLine, d), turnOut = signedTurn(d, b.outLine);
  const double perp = std::max(std::abs(turnIn - kPi / 2), std::abs(turnOut - kPi / 2));
  if (anti > o.maxBranchAngle * kDeg || perp > o.maxBranchAngle * kDeg) return r;
  if (!inside(piece, a.corner.at + 0.5 * d)) return r;
  r.valid = true;
  r.cost = 0.5 * (anti + perp);
  r.why = "branch closed " + fmtPoint(a.corner.at) + "->" + fmtPoint(b.corner.at) + " width " + fmt(gap) +
          " px, sides " + fmt(anti / kDeg, 0) + " deg off anti-parallel";
  return r;
}

struct Junction {
  JunctionKind kind = JunctionKind::None;
  std::vector<int> corners;   // indices into the piece's CornerInfo, in cycle order
  std::vector<bool> bridged;  // link i: corners[i] -> corners[i+1], bridge or line
  double cost = 0.0;
  std::string why;
};

// Scores a cycle of links; false if any link fails.
bool scoreJunction(const Piece& piece, const std::vector<CornerInfo>& info, Junction& j, const Scales& s,
                   const DecomposeOptions& o) {
  const std::size_t m = j.corners.size();
  double cost = 0.0;
  std::string why;
  for (std::size_t i = 0; i < m; ++i) {
    const CornerInfo& a = info[j.corners[i]];
    const CornerInfo& b = info[j.corners[(i + 1) % m]];
    const LinkScore link = j.bridged[i] ? scoreBridge(piece, a, b, s, o) : scoreLine(piece, a, b, s, o);
    if (!link.valid) return false;
    cost += link.cost;
    why += (why.empty() ? "" : "; ") + link.why;
  }
  j.cost += cost / double(m);
  j.why = why;
  return true;
}

// The seed's cut: sections between the junction's cut points, joined
// through the links. Works across contours (hollow shapes, §3.2): each
// cycle of sections and links is a new contour, and the new contours are
// sorted by orientation into outers and holes.
struct CutResult {
  bool valid = false;
  std::vector<Piece> pieces;
  std::string reason;
  bool joins = false;  // the cut split a crossing stroke: pieces hold the two ends of a new join (-1)
  Polyline seam;       // then the band of that stroke along the cut, ink on both sides
};

void appendBezier(Polyline& out, Point p0, Point u0, Point p3, Point u3, double spacing) {
  // Seed 001 §3.2, interpolation: the velocities before and after the gap,
  // scaled to half the gap, are the cubic's control handles.
  const double g = glm::length(p3 - p0);
  const Point p1 = p0 + u0 * (0.5 * g), p2 = p3 - u3 * (0.5 * g);
  const int n = std::max(2, int(std::ceil(g / spacing)));
  for (int i = 1; i < n; ++i) {
    const double t = double(i) / n, u = 1.0 - t;
    out.push_back(u * u * u * p0 + 3 * u * u * t * p1 + 3 * u * t * t * p2 + t * t * t * p3);
  }
}

void appendLine(Polyline& out, Point p0, Point p1, double spacing) {
  const int n = std::max(2, int(std::ceil(glm::length(p1 - p0) / spacing)));
  for (int i = 1; i < n; ++i) out.push_back(p0 + (p1 - p0) * (double(i) / n));
}

double netArea(const Piece& p) {
  double a = 0.0;
  for (const Polyline& c : p.contours) a += signedArea(c);
  return a;
}

// A hole lies in an outer if its first point does or, failing that, most
// of its points do: a bridge may graze a hole near the junction, leaving a
// few of its points (the first among them) just outside. The count runs
// only when the first point is outside, so the usual case costs one test;
// it takes at most 256 of the hole's points, evenly spread, so that a hole of
// thousands (no glyph's at 256 px; a fuzzed polygon's) costs 256 tests.
bool holeInside(const Polyline& hole, const Polyline& outer) {
  if (geometry::windingNumber(hole.front(), {outer}) != 0) return true;
  const std::size_t stride = (hole.size() + 255) / 256;
  int in = 0, tested = 0;
  for (std::size_t i = 0; i < hole.size(); i += stride, ++tested)
    in += geometry::windingNumber(hole[i], {outer}) != 0 ? 1 : 0;
  return 2 * in > tested;
}

CutResult cut(const Piece& piece, const std::vector<CornerInfo>& info, const Junction& j, const Scales& s,
              const DecomposeOptions& o) {
  CutResult result;
  const int m = int(j.corners.size());
  // Cut indices: a corner whose outgoing link is a bridge is left
  // `retreat` samples early; one entered by a bridge is re-entered
  // `retreat` samples late (seed 001 §3.2, segmentation).
  std::vector<int> arrive(m), depart(m);
  for (int k = 0; k < m; ++k) {
    const InwardCorner& c = info[j.corners[k]].corner;
    arrive[k] = c.index - (j.bridged[k] ? s.retreat : 0);
    depart[k] = c.index + (j.bridged[(k + m - 1) % m] ? s.retreat : 0);
  }
  // Per contour, the junction's corners in index order.
  const int nc = int(piece.contours.size());
  std::vector<std::vector<int>> onContour(nc);
  for (int k = 0; k < m; ++k) onContour[info[j.corners[k]].corner.contour].push_back(k);
  // Section starting at corner k (departing) runs to the next corner on its
  // contour (arriving); sectionEnd[k] names that corner.
  std::vector<int> sectionEnd(m, -1), sectionSpan(m, 0);
  for (int c = 0; c < nc; ++c) {
    auto& ks = onContour[c];
    std::sort(ks.begin(), ks.end(), [&](int a, int b) {
      return info[j.corners[a]].corner.index < info[j.corners[b]].corner.index;
    });
    const int n = int(piece.contours[c].size());
    for (std::size_t q = 0; q < ks.size(); ++q) {
      const int from = ks[q], to = ks[(q + 1) % ks.size()];
      const int iFrom = info[j.corners[from]].corner.index, iTo = info[j.corners[to]].corner.index;
      const int base = ks.size() == 1 ? n : wrap(iTo - iFrom, n);
      const int span = base - (depart[from] - iFrom) - (iTo - arrive[to]);
      if (span < 2) {
        result.reason = "corners too close on one contour";
        return result;
      }
      sectionEnd[from] = to;
      sectionSpan[from] = span;
    }
  }
  // A hole the junction touches at one corner only, entered and left there
  // by bridges (an X's corner), is passed by the cut, not necessarily
  // opened. If the ring around it stays closed (the stroke that crosses
  // it goes on, as 虫's 竖 through its box), the hole stays a hole of the
  // piece around it and the cycle runs round its corner; inlined, its loop
  // would hang off that cycle as a lobe of the wrong sense (a piece wrapped
  // round a hole it does not hold, and a hole-less piece beside it). If
  // the cut opens the ring (the strokes of the X are the ring's, as 女's),
  // no new outer holds the hole, and its loop becomes part of the cut
  // piece's outer boundary. A hole entered or left by a branch's closing
  // line or a joint's cut is always opened so.
  std::vector<bool> passes(m, false);
  for (int k = 0; k < m; ++k) {
    const int c = info[j.corners[k]].corner.contour;
    passes[k] = c > 0 && onContour[c].size() == 1 && j.bridged[k] && j.bridged[(k + m - 1) % m];
  }
  // Trace the cycles: section from k, its end corner e, the link e -> next(e).
  std::vector<int> cycleOf(m, -1);  // the cycle that runs through corner k
  std::optional<int> joinCycle;     // the crossing stroke's cycle, if the X split one
  int joinHole = -1;
  Point probeIn{}, probeOut{};
  Polyline seam;
  auto trace = [&](const std::vector<bool>& keepWhole) {
    std::vector<Polyline> cycles;
    std::vector<bool> used(m, false);
    for (int start = 0; start < m; ++start) {
      if (used[start]) continue;
      Polyline cycle;
      int k = start;
      int guard = 0;
      while (!used[k]) {
        used[k] = true;
        cycleOf[k] = int(cycles.size());
        const int c = info[j.corners[k]].corner.contour;
        const Polyline& p = piece.contours[c];
        const int n = int(p.size());
        const int e = sectionEnd[k];
        const int span = sectionSpan[k];
        if (keepWhole[k]) {
          cycle.push_back(p[wrap(depart[k], n)]);
          cycle.push_back(p[wrap(info[j.corners[k]].corner.index, n)]);
          cycle.push_back(p[wrap(depart[k] + span, n)]);
        } else {
          for (int t = 0; t <= span; ++t) cycle.push_back(p[wrap(depart[k] + t, n)]);
        }
        const int next = (e + 1) % m;  // the junction's cycle: e links to the next corner
        const CornerInfo& a = info[j.corners[e]];
        const CornerInfo& b = info[j.corners[next]];
        if (j.bridged[e]) {
          appendBezier(cycle, a.bridgeFrom, a.inBridge, b.bridgeTo, b.outBridge, o.spacing);
        } else {
          appendLine(cycle, a.corner.at, b.corner.at, o.spacing);
        }
        k = next;
        if (++guard > m + 1) break;
      }
      cycles.push_back(std::move(cycle));
    }
    for (int k = 0; k < m; ++k)
      if (keepWhole[k]) cycles.push_back(piece.contours[info[j.corners[k]].corner.contour]);
    return cycles;
  };
  std::vector<Polyline> cycles = trace(passes);
  if (std::find(passes.begin(), passes.end(), true) != passes.end()) {
    // A passed hole that no other new outer holds is opened after all: the
    // cycle through its corner goes round it (the ring is cut open there).
    std::vector<bool> keep = passes;
    bool changed = false;
    for (int k = 0; k < m; ++k) {
      if (!passes[k]) continue;
      const Polyline& h = piece.contours[info[j.corners[k]].corner.contour];
      bool held = false;
      for (int q = 0; q < int(cycles.size()) && !held; ++q)
        held = q != cycleOf[k] && cycles[q].size() >= 3 && signedArea(cycles[q]) > 0 && holeInside(h, cycles[q]);
      if (!held) {
        keep[k] = false;
        changed = true;
      }
    }
    if (changed) cycles = trace(keep);
    // Two kept holes' corners linked by a bridge in one cycle: the X cut a
    // stroke that crosses the ring between the two holes (虫's 竖 through
    // its box, between the 口's two halves). The cycle is the crossing
    // stroke's part outside the ring, closed by that bridge; its part
    // inside goes on in the piece that holds the holes. The two are one
    // stroke: probes just either side of the bridge name them.
    for (int k = 0; k < m && !joinCycle.has_value(); ++k) {
      const int nx = (k + 1) % m;
      if (!keep[k] || !keep[nx] || !j.bridged[k] || cycleOf[k] != cycleOf[nx]) continue;
      const CornerInfo& a = info[j.corners[k]];
      const CornerInfo& b = info[j.corners[nx]];
      const Point d = b.bridgeTo - a.bridgeFrom;
      const Point normal = unit(Point{d.y, -d.x});  // away from the cycle's ink (ink on the right)
      const Point mid = 0.5 * (a.bridgeFrom + b.bridgeTo);
      joinCycle = cycleOf[k];
      joinHole = info[j.corners[k]].corner.contour;
      probeIn = mid - 0.5 * s.thickness * normal;
      probeOut = mid + 0.5 * s.thickness * normal;
      const Point band = 0.4 * s.thickness * normal;
      seam = {a.bridgeFrom - band, a.bridgeFrom + band, b.bridgeTo + band, b.bridgeTo - band};
    }
  }
  // Contours the junction does not touch are kept whole.
  for (int c = 0; c < nc; ++c)
    if (onContour[c].empty()) cycles.push_back(piece.contours[c]);

  // Sort into outers (clockwise) and holes; a hole goes to the smallest
  // outer around it.
  std::vector<Polyline> outers, holes;
  int joinOuter = -1;
  const Polyline* joinHoleContour = joinHole >= 0 ? &piece.contours[joinHole] : nullptr;
  int joinHoleIndex = -1;
  for (std::size_t q = 0; q < cycles.size(); ++q) {
    Polyline& cy = cycles[q];
    cy = geometry::dedupe(cy, 1e-9);
    if (cy.size() < 3) continue;
    const bool isOuter = signedArea(cy) > 0;
    if (isOuter && joinCycle && int(q) == *joinCycle) joinOuter = int(outers.size());
    if (!isOuter && joinHoleContour && joinHoleIndex < 0 && cy == *joinHoleContour) joinHoleIndex = int(holes.size());
    (isOuter ? outers : holes).push_back(std::move(cy));
  }
  // A piece smaller than a square of the stroke's thickness is the tip of a
  // stroke poking through another (扌's 提 past the 竖钩), not a stroke.
  const double minArea = o.minPieceArea * s.thickness * s.thickness;
  for (const Polyline& outer : outers) {
    if (signedArea(outer) < minArea) {
      result.reason = "a piece would be a sliver of " + fmt(signedArea(outer)) + " px2";
      return result;
    }
  }
  std::vector<Piece> pieces(outers.size());
  for (std::size_t i = 0; i < outers.size(); ++i) {
    pieces[i].contours.push_back(outers[i]);
    pieces[i].depth = piece.depth + 1;
  }
  int joinHolder = -1;
  for (std::size_t hi = 0; hi < holes.size(); ++hi) {
    Polyline& h = holes[hi];
    int best = -1;
    double bestArea = 0.0;
    for (std::size_t i = 0; i < outers.size(); ++i) {
      if (!holeInside(h, outers[i])) continue;
      const double a = signedArea(outers[i]);
      if (best < 0 || a < bestArea) {
        best = int(i);
        bestArea = a;
      }
    }
    if (best < 0) {
      if (-signedArea(h) < minArea) continue;  // a sliver of a hole left by the bridges
      result.reason = "a hole would lie outside every piece";
      return result;
    }
    if (int(hi) == joinHoleIndex) joinHolder = best;
    pieces[best].contours.push_back(std::move(h));
  }
  if (pieces.size() < 2 && (pieces.empty() || pieces[0].contours.size() >= piece.contours.size())) {
    result.reason = "the cut separates nothing";
    return result;
  }
  // Strokes overlap in the junction, so their areas add up to at least the
  // shape's; much less means the cycles crossed themselves.
  double total = 0.0;
  for (const Piece& p : pieces) total += netArea(p);
  if (total < 0.9 * netArea(piece)) {
    result.reason = "the pieces lose area (" + fmt(total) + " of " + fmt(netArea(piece)) + " px2)";
    return result;
  }
  for (Piece& p : pieces)
    for (Polyline& c : p.contours) c = resampleClosed(c, o.spacing);
  // The ends of the parent's joins go to the pieces that hold their probes.
  for (const JoinEnd& e : piece.ends)
    for (Piece& p : pieces)
      if (geometry::windingNumber(e.probe, p.contours) != 0) {
        p.ends.push_back(e);
        break;
      }
  if (joinOuter >= 0 && joinHolder >= 0 && joinOuter != joinHolder &&
      geometry::windingNumber(probeIn, pieces[joinOuter].contours) != 0 &&
      geometry::windingNumber(probeOut, pieces[joinOuter].contours) == 0 &&
      geometry::windingNumber(probeOut, pieces[joinHolder].contours) != 0) {
    pieces[joinOuter].ends.push_back({-1, probeIn});
    pieces[joinHolder].ends.push_back({-1, probeOut});
    result.joins = true;
    result.seam = seam;
  }
  result.valid = true;
  result.pieces = std::move(pieces);
  return result;
}

// The nearest `count` other corners to corner i, by distance (ties by index).
std::vector<int> nearest(const std::vector<CornerInfo>& info, int i, int count) {
  std::vector<int> others;
  for (int k = 0; k < int(info.size()); ++k)
    if (k != i) others.push_back(k);
  std::stable_sort(others.begin(), others.end(), [&](int a, int b) {
    return glm::length(info[a].corner.at - info[i].corner.at) < glm::length(info[b].corner.at - info[i].corner.at);
  });
  if (int(others.size()) > count) others.resize(count);
  return others;
}

double interiorAngle(Point prev, Point at, Point next) { return angleBetween(prev - at, next - at); }

// Seed 001 §3.2, junction search. X: four corners "rectangular looking",
// every internal angle near 90 degrees, with four bridges around the
// quadrilateral in the contour's running sense (clockwise on screen).
std::vector<Junction> xCandidates(const Piece& piece, const std::vector<CornerInfo>& info, const Scales& s,
                                  const DecomposeOptions& o) {
  std::vector<Junction> out;
  std::set<std::vector<int>> seen;
  for (int i = 0; i < int(info.size()); ++i) {
    if (!info[i].strong) continue;
    const std::vector<int> near = nearest(info, i, o.nearestCorners);
    const int n = int(near.size());
    for (int a = 0; a < n; ++a)
      for (int b = a + 1; b < n; ++b)
        for (int c = b + 1; c < n; ++c) {
          std::vector<int> q{i, near[a], near[b], near[c]};
          std::vector<int> key = q;
          std::sort(key.begin(), key.end());
          if (!seen.insert(key).second) continue;
          Point centre{0.0, 0.0};
          for (int k : q) centre += info[k].corner.at / 4.0;
          // atan2 grows clockwise on screen in the y-down frame.
          std::sort(q.begin(), q.end(), [&](int u, int v) {
            const Point du = info[u].corner.at - centre, dv = info[v].corner.at - centre;
            return std::atan2(du.y, du.x) < std::atan2(dv.y, dv.x);
          });
          double worst = 0.0;
          for (int k = 0; k < 4; ++k) {
            const double ang = interiorAngle(info[q[(k + 3) % 4]].corner.at, info[q[k]].corner.at,
                                             info[q[(k + 1) % 4]].corner.at);
            worst = std::max(worst, std::abs(ang - kPi / 2));
          }
          if (worst > std::max(o.xAngleRange, o.xSkewRange) * kDeg) continue;
          Junction j;
          j.kind = JunctionKind::X;
          j.corners = q;
          j.bridged.assign(4, true);
          j.cost = 0.25 * worst;
          // A skewed X (decompose.h, xSkewRange): two strokes crossing at a
          // narrow angle, as a rising 提 crosses a 竖, only if every bridge
          // runs on along the edges it joins.
          double skewBridge = 0.0;
          if (worst > o.xAngleRange * kDeg) {
            for (int k = 0; k < 4; ++k) {
              const CornerInfo& from = info[q[k]];
              const CornerInfo& to = info[q[(k + 1) % 4]];
              const Point d = to.bridgeTo - from.bridgeFrom;
              skewBridge = std::max({skewBridge, angleBetween(from.inBridge, d), angleBetween(d, to.outBridge)});
            }
            if (skewBridge > o.xSkewBridge * kDeg) continue;
          }
          if (!scoreJunction(piece, info, j, s, o)) continue;
          j.why = "X: internal angles within " + fmt(worst / kDeg, 0) + " deg of 90 (limit " + fmt(o.xAngleRange, 0) +
                  (worst > o.xAngleRange * kDeg ? "; skewed, within " + fmt(o.xSkewRange, 0) + " as every bridge deviates at most " +
                                                      fmt(skewBridge / kDeg, 0) + " deg (limit " + fmt(o.xSkewBridge, 0) + ")"
                                                : std::string()) +
                  "); " + j.why;
          out.push_back(std::move(j));
        }
  }
  return out;
}

// K: three corners, a "short isosceles triangle": the longest side is the
// trunk's bridge, the two shorter sides (of similar length) close the two
// branches.
std::vector<Junction> kCandidates(const Piece& piece, const std::vector<CornerInfo>& info, const Scales& s,
                                  const DecomposeOptions& o) {
  std::vector<Junction> out;
  std::set<std::vector<int>> seen;
  for (int i = 0; i < int(info.size()); ++i) {
    if (!info[i].strong) continue;
    const std::vector<int> near = nearest(info, i, o.nearestCorners);
    for (int a = 0; a < int(near.size()); ++a)
      for (int b = a + 1; b < int(near.size()); ++b) {
        std::vector<int> t{i, near[a], near[b]};
        std::vector<int> key = t;
        std::sort(key.begin(), key.end());
        if (!seen.insert(key).second) continue;
        // Find the apex: the corner opposite the longest side.
        int apex = 0;
        double longest = -1.0;
        for (int k = 0; k < 3; ++k) {
          const double side = glm::length(info[t[(k + 1) % 3]].corner.at - info[t[(k + 2) % 3]].corner.at);
          if (side > longest) {
            longest = side;
            apex = k;
          }
        }
        const int m = t[apex], p = t[(apex + 1) % 3], q = t[(apex + 2) % 3];
        const double s1 = glm::length(info[m].corner.at - info[p].corner.at);
        const double s2 = glm::length(info[m].corner.at - info[q].corner.at);
        if (std::min(s1, s2) < o.kSideRatio * std::max(s1, s2)) continue;
        // "short": the apex sits low over the trunk.
        const Point base = info[q].corner.at - info[p].corner.at;
        const double height = std::abs(cross(base, info[m].corner.at - info[p].corner.at)) / std::max(longest, 1e-9);
        if (height > 0.6 * longest) continue;
        for (int flip = 0; flip < 2; ++flip) {
          Junction j;
          j.kind = JunctionKind::K;
          j.corners = flip ? std::vector<int>{q, p, m} : std::vector<int>{p, q, m};
          j.bridged = {true, false, false};
          if (!scoreJunction(piece, info, j, s, o)) continue;
          j.why = "K: short sides " + fmt(s1) + "/" + fmt(s2) + " px under trunk " + fmt(longest) + " px; " + j.why;
          out.push_back(std::move(j));
        }
      }
  }
  return out;
}

// T: two corners, one bridge across the trunk and one closing line for the branch.
std::vector<Junction> tCandidates(const Piece& piece, const std::vector<CornerInfo>& info, const Scales& s,
                                  const DecomposeOptions& o) {
  std::vector<Junction> out;
  for (int i = 0; i < int(info.size()); ++i) {
    if (!info[i].strong) continue;
    for (int k : nearest(info, i, o.nearestCorners)) {
      Junction j;
      j.kind = JunctionKind::T;
      j.corners = {i, k};
      j.bridged = {true, false};
      // A shallow dent facing a sharp corner across the stroke: the Kai
      // shoulder of a 折 (decompose.h, tSoftTurn), not a branch.
      const double softer = std::min(info[i].corner.turn, info[k].corner.turn);
      const Point d = info[k].bridgeTo - info[i].bridgeFrom;
      const double deviation = std::max(angleBetween(info[i].inBridge, d), angleBetween(d, info[k].outBridge));
      if (softer < o.tSoftTurn && deviation > o.tSoftBridge * kDeg) continue;
      if (!scoreJunction(piece, info, j, s, o)) continue;
      j.why = "T: " + j.why;
      out.push_back(std::move(j));
    }
  }
  return out;
}

// A corner joint (L, see decompose.h): one inward corner whose two arms
// both point into the sector no stroke enters a turn from. The cut runs
// from the corner along the bisector of the ink's outer angle (away from
// both arms) to where it leaves the ink: a straight line that both pieces
// share, each link of a 2-corner cycle a closing line. The far end becomes
// a pseudo-corner at the nearest contour sample.
struct JointCandidate {
  Junction junction;
  CornerInfo far;
};

double screenAngle(Point v) { return std::atan2(v.y, v.x) / kDeg; }

bool inSector(double degrees, double from, double to) {
  while (degrees < from) degrees += 360.0;
  while (degrees >= from + 360.0) degrees -= 360.0;
  return degrees <= to;
}

std::vector<JointCandidate> jointCandidates(const Piece& piece, const std::vector<CornerInfo>& info,
                                            const Scales& s, const DecomposeOptions& o) {
  std::vector<JointCandidate> out;
  if (!(o.jointTurn > 0.0)) return out;
  const int reach = std::max(2, int(std::lround(o.jointReach * s.thickness / o.spacing)));
  for (int i = 0; i < int(info.size()); ++i) {
    const InwardCorner& c = info[i].corner;
    if (c.turn < o.jointTurn) continue;
    const Polyline& p = piece.contours[c.contour];
    const int n = int(p.size());
    if (n < 4 * reach) continue;
    const Point armIn = unit(p[wrap(c.index - reach, n)] - c.at);   // the ink the contour arrives along
    const Point armOut = unit(p[wrap(c.index + reach, n)] - c.at);  // the ink it leaves along
    const double aIn = screenAngle(armIn), aOut = screenAngle(armOut);
    const bool joint = inSector(aIn, o.jointSectorFrom, o.jointSectorTo) && inSector(aOut, o.jointSectorFrom, o.jointSectorTo);
    // A joint with a rising arm needs its arms spread (decompose.h,
    // jointRisingSpread): the narrow corner a 捺 or 点 makes leaving a
    // rising 横's side is not where two strokes start.
    const double spread = angleBetween(armIn, armOut) / kDeg;
    const bool rising = aIn < 0.0 || aOut < 0.0;
    if (joint && rising && spread < o.jointRisingSpread) continue;
    // The foot joint (┘, decompose.h): arms up and left, and still so
    // footReach along, where a hook's arm has already turned back.
    bool foot = false;
    if (!joint && o.footReach > 0.0) {
      const int longReach = std::max(reach + 1, int(std::lround(o.footReach * s.thickness / o.spacing)));
      if (n < 4 * longReach) continue;
      const double lIn = screenAngle(p[wrap(c.index - longReach, n)] - c.at);
      const double lOut = screenAngle(p[wrap(c.index + longReach, n)] - c.at);
      auto towards = [&](double angle, double centre) {
        return inSector(angle, centre - o.footTolerance, centre + o.footTolerance);
      };
      auto straight = [&](double near, double far) {
        return std::abs(std::remainder(far - near, 360.0)) <= o.footStraight;
      };
      auto upThenLeft = [&](double up, double upFar, double left, double leftFar) {
        return towards(up, -90.0) && towards(left, 180.0) && straight(up, upFar) && straight(left, leftFar);
      };
      foot = upThenLeft(aIn, lIn, aOut, lOut) || upThenLeft(aOut, lOut, aIn, lIn);
    }
    if (!joint && !foot) continue;
    const Point dir = unit(-(armIn + armOut));
    if (glm::length(dir) <= 0.0) continue;
    // Where the ray leaves the ink: the nearest crossing with any contour
    // segment not touching the corner's own neighbourhood.
    // A joint's cut may run up to jointGap: two strokes leaving a corner at
    // a narrow angle (a 木's 撇 leaving its 丨) overlap for several
    // thicknesses above the notch. A foot's stays within maxGap.
    double best = joint ? o.jointGap * s.thickness : s.maxGap;
    int bestContour = -1, bestIndex = 0;
    Point bestAt{};
    for (int k = 0; k < int(piece.contours.size()); ++k) {
      const Polyline& q = piece.contours[k];
      const int m = int(q.size());
      for (int e = 0; e < m; ++e) {
        if (k == c.contour) {
          const int d = std::min(wrap(e - c.index, m), wrap(c.index - e, m));
          if (d <= 2) continue;
        }
        const Point a = q[e], b = q[(e + 1) % m];
        const Point seg = b - a;
        const double den = cross(dir, seg);
        if (std::abs(den) < 1e-12) continue;
        const double t = cross(a - c.at, seg) / den;     // along the ray
        const double u = cross(a - c.at, dir) / den;     // along the segment
        if (t <= 0.5 * o.spacing || t >= best || u < 0.0 || u > 1.0) continue;
        best = t;
        bestContour = k;
        bestIndex = u < 0.5 ? e : (e + 1) % m;
        bestAt = q[bestIndex];
      }
    }
    if (bestContour < 0) continue;
    // A foot's cut ends at the ┘'s outer corner, turning outwards; at a
    // 丄 or a crossing's quadrant it would end on a straight edge.
    double outward = 0.0;
    if (foot) {
      const Polyline& q = piece.contours[bestContour];
      const int m = int(q.size());
      outward = signedTurn(q[bestIndex] - q[wrap(bestIndex - reach, m)], q[wrap(bestIndex + reach, m)] - q[bestIndex]) / kDeg;
      if (outward < o.footOuterTurn) continue;
    }
    JointCandidate jc;
    jc.far = info[i];
    jc.far.corner = InwardCorner{bestContour, bestIndex, bestAt, 0.0};
    jc.far.strong = false;
    jc.junction.kind = JunctionKind::L;
    jc.junction.corners = {i, int(info.size())};  // the far end is appended to info by the caller
    jc.junction.bridged = {false, false};
    jc.junction.cost = -c.turn * kDeg;  // the sharpest corner first
    const std::string arms = "L: corner " + fmtPoint(c.at) + " turns " + fmt(c.turn, 0) + " deg (least " +
                             fmt(o.jointTurn, 0) + "), arms at " + fmt(aIn, 0) + "/" + fmt(aOut, 0) + " deg";
    const std::string across = "; cut across the ink to " + fmtPoint(bestAt) + ", " + fmt(best) + " px";
    if (joint) {
      jc.junction.why = arms + ", both within " + fmt(o.jointSectorFrom, 0) + ".." + fmt(o.jointSectorTo, 0) +
                        " (no stroke turns there)" +
                        (rising ? ", " + fmt(spread, 0) + " deg apart (least " + fmt(o.jointRisingSpread, 0) + " with a rising arm)" : "") +
                        across;
    } else {
      jc.junction.why = arms + ", a foot: up and left within " + fmt(o.footTolerance, 0) + " deg, still so " +
                        fmt(o.footReach) + " t along within " + fmt(o.footStraight, 0) + " deg (no hook), the far side turns out " + fmt(outward, 0) +
                        " deg (least " + fmt(o.footOuterTurn, 0) + ")" + across;
    }
    out.push_back(std::move(jc));
  }
  std::stable_sort(out.begin(), out.end(), [](const JointCandidate& a, const JointCandidate& b) {
    return a.junction.cost < b.junction.cost;
  });
  return out;
}

// Sorts the strokes by the top-left of their bounds, keeping each one's
// component (the input shape it came from) beside it.
void sortStrokes(std::vector<Shape>& strokes, std::vector<int>& component) {
  std::vector<int> order(strokes.size());
  std::iota(order.begin(), order.end(), 0);
  std::vector<geometry::Box> box;
  for (const Shape& s : strokes) box.push_back(geometry::bounds(s.outer));
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    if (box[a].min.y != box[b].min.y) return box[a].min.y < box[b].min.y;
    return box[a].min.x < box[b].min.x;
  });
  std::vector<Shape> sorted;
  std::vector<int> sortedComponent;
  for (int i : order) {
    sorted.push_back(std::move(strokes[i]));
    sortedComponent.push_back(component[i]);
  }
  strokes = std::move(sorted);
  component = std::move(sortedComponent);
}

bool validOptions(const DecomposeOptions& o) {
  return o.spacing > 0.0 && o.cornerAngle > 0.0 && o.cornerAngle < 180.0 && o.partnerAngle > 0.0 && o.cornerWindow > 0.0 &&
         o.nearestCorners >= 1 && o.nearestCorners <= 32 && o.maxBridgeAngle > 0.0 && o.maxBranchAngle > 0.0 &&
         o.maxGap > 0.0 && o.retreat >= 0.0 && o.velocityReach > 0.0 && o.xAngleRange > 0.0 && o.xSkewRange >= 0.0 && o.xSkewRange < 90.0 && o.xSkewBridge >= 0.0 && o.kSideRatio > 0.0 && o.kSideRatio <= 1.0 &&
         o.jointTurn >= 0.0 && o.jointSectorTo > o.jointSectorFrom && o.jointReach > 0.0 && o.jointGap > 0.0 && o.jointRisingSpread >= 0.0 &&
         o.footReach >= 0.0 && o.footTolerance > 0.0 && o.footTolerance < 90.0 && o.footStraight > 0.0 && o.tSoftTurn >= 0.0 && o.tSoftBridge > 0.0 && o.minPieceArea >= 0.0 &&
         o.maxCuts >= 0 && o.maxCorners >= 0 && o.maxWork >= 0;
}

// The union of strokes that overlap or touch, filled at 4x with the bands
// along the cuts between them (the cuts' two sides need not meet exactly)
// and traced again: the pieces of one crossing stroke (cut()'s joins).
// Nothing if the union is not one shape (the parts are then kept apart) or
// would need a raster of over 4 Mpx even at 1x (no glyph's stroke does).
// `work` counts the raster's pixels against `maxWork` (DecomposeOptions):
// over it, nothing is drawn, `overBudget` is set and the parts are kept
// apart.
std::optional<Shape> unite(const std::vector<Shape>& parts, const std::vector<Polyline>& seams, double spacing,
                           double& work, double maxWork, bool& overBudget) {
  geometry::Box box = geometry::bounds(parts.front().outer);
  for (const Shape& p : parts) {
    const geometry::Box b = geometry::bounds(p.outer);
    box.min = glm::min(box.min, b.min);
    box.max = glm::max(box.max, b.max);
  }
  const Point origin = box.min - Point{2.0, 2.0};
  const double area = (box.max.x - origin.x + 2.0) * (box.max.y - origin.y + 2.0);
  if (!(area > 0.0) || area > 4e6) return std::nullopt;
  const double kScale = std::min(4.0, std::floor(std::sqrt(4e6 / area)));
  const int w = int(std::ceil((box.max.x - origin.x + 2.0) * kScale));
  const int h = int(std::ceil((box.max.y - origin.y + 2.0) * kScale));
  if (work + double(w) * double(h) > maxWork) {
    overBudget = true;
    return std::nullopt;
  }
  work += double(w) * double(h);
  geometry::GreyImage image(w, h);
  for (const Shape& p : parts) {
    std::vector<Polyline> polys{p.outer};
    polys.insert(polys.end(), p.holes.begin(), p.holes.end());
    for (Polyline& q : polys)
      for (Point& v : q) v = (v - origin) * kScale;
    fillPolygons(image, polys, 2);
  }
  for (Polyline q : seams) {
    for (Point& v : q) v = (v - origin) * kScale;
    fillPolygons(image, {q}, 2);
  }
  VectorizeOptions vo;
  vo.level = 128;
  const Vectorization v = vectorize(image, vo);
  if (v.shapes.size() != 1) return std::nullopt;
  Shape out = v.shapes.front();
  auto back = [&](Polyline& q) {
    for (Point& p : q) p = p / kScale + origin;
    q = resampleClosed(q, spacing);
  };
  back(out.outer);
  for (Polyline& q : out.holes) back(q);
  return out;
}

void decomposeInto(const Shape& shape, int shapeIndex, const DecomposeOptions& o, Decomposition& out, int& cutsLeft) {
  const double thickness = strokeThickness(shape);
  if (!(thickness > 0.0) || shape.outer.size() < 3) {
    out.diagnostics.push_back(makeDiagnostic(Severity::Error, "decompose.degenerate",
                                             "a shape with fewer than 3 points or no area was skipped"));
    return;
  }
  out.thickness = std::max(out.thickness, thickness);
  const Scales s = scalesFor(thickness, o);
  // The work budget is checked before resampling: a contour thousands of
  // times longer than any glyph's would take its length in samples to
  // resample alone.
  const double workLeft = o.maxWork - out.work;
  double length = perimeter(shape.outer);
  for (const Polyline& h : shape.holes) length += perimeter(h);
  if (!(length / o.spacing <= workLeft)) {
    const std::string why = "kept uncut: " + fmt(length, 0) + " px of contour, over the work left (" +
                            fmt(workLeft, 0) + " samples)";
    out.steps.push_back(DecompositionStep{0, JunctionKind::None, {}, 0.0, 1, why});
    out.diagnostics.push_back(makeDiagnostic(Severity::Warning, "decompose.work-limit", why));
    out.strokes.push_back(shape);
    out.component.push_back(shapeIndex);
    return;
  }
  std::vector<Piece> work{toPiece(shape, o.spacing, 0)};
  bool limitHit = false, workHit = false;
  // Joins (cut()): a crossing stroke split where it crosses a ring. Each
  // join's two ends are followed down to the strokes that hold them, and
  // those strokes are united again at the end.
  int joins = 0;
  std::vector<std::vector<int>> joinStrokes;
  std::vector<Polyline> seams;
  auto adopt = [&](CutResult& r) {
    if (r.joins) {
      joinStrokes.emplace_back();
      seams.push_back(r.seam);
    }
    for (Piece& p : r.pieces) {
      for (JoinEnd& e : p.ends)
        if (e.join < 0) e.join = joins;
      work.push_back(std::move(p));
    }
    if (r.joins) ++joins;
  };
  auto keepStroke = [&](const Piece& piece) {
    for (const JoinEnd& e : piece.ends) joinStrokes[e.join].push_back(int(out.strokes.size()));
    out.strokes.push_back(toShape(piece));
    out.component.push_back(shapeIndex);
  };
  auto uniteJoined = [&]() {
    const int n = int(out.strokes.size());
    std::vector<int> root(n);
    std::iota(root.begin(), root.end(), 0);
    auto find = [&](int x) {
      while (root[x] != x) x = root[x] = root[root[x]];
      return x;
    };
    bool any = false;
    for (const std::vector<int>& js : joinStrokes) {
      if (js.size() != 2 || js[0] == js[1]) continue;
      const int a = find(js[0]), b = find(js[1]);
      if (a == b) continue;
      root[std::max(a, b)] = std::min(a, b);
      any = true;
    }
    if (!any) return;
    std::vector<std::vector<int>> groups(n);
    for (int i = 0; i < n; ++i) groups[find(i)].push_back(i);
    std::vector<std::vector<Polyline>> groupSeams(n);
    for (std::size_t q = 0; q < joinStrokes.size(); ++q)
      if (joinStrokes[q].size() == 2) groupSeams[find(joinStrokes[q][0])].push_back(seams[q]);
    std::vector<Shape> strokes;
    std::vector<int> component;
    for (int i = 0; i < n; ++i) {
      if (groups[i].empty()) continue;
      if (groups[i].size() == 1) {
        strokes.push_back(std::move(out.strokes[i]));
      } else {
        std::vector<Shape> parts;
        for (int k : groups[i]) parts.push_back(out.strokes[k]);
        bool overBudget = false;
        std::optional<Shape> united = unite(parts, groupSeams[i], o.spacing, out.work, o.maxWork, overBudget);
        if (united) {
          strokes.push_back(std::move(*united));
          component.push_back(out.component[i]);
          out.steps.push_back(DecompositionStep{0, JunctionKind::None, {}, 0.0, 1,
                                                "joined " + std::to_string(groups[i].size()) +
                                                    " pieces of one stroke crossing a ring (split by its crossings)"});
          continue;
        }
        for (int k : groups[i]) {
          strokes.push_back(std::move(out.strokes[k]));
          component.push_back(out.component[k]);
        }
        const std::string why =
            "kept apart: " + std::to_string(groups[i].size()) + " pieces of one stroke crossing a ring " +
            (overBudget ? "would need a raster over the work left" : "do not unite into one shape");
        out.steps.push_back(DecompositionStep{0, JunctionKind::None, {}, 0.0, int(groups[i].size()), why});
        if (overBudget) out.diagnostics.push_back(makeDiagnostic(Severity::Warning, "decompose.work-limit", why));
        continue;
      }
      component.push_back(out.component[i]);
    }
    out.strokes = std::move(strokes);
    out.component = std::move(component);
  };
  while (!work.empty()) {
    Piece piece = std::move(work.back());
    work.pop_back();
    DecompositionStep step;
    step.depth = piece.depth;
    std::size_t samples = 0;
    for (const Polyline& c : piece.contours) samples += c.size();
    if (cutsLeft <= 0 || workHit || double(samples) > o.maxWork - out.work) {
      (cutsLeft <= 0 ? limitHit : workHit) = true;
      step.pieces = 1;
      step.why = cutsLeft <= 0 ? "kept uncut: the cut limit was reached" : "kept uncut: the work limit was reached";
      out.steps.push_back(step);
      keepStroke(piece);
      continue;
    }
    const std::vector<InwardCorner> corners = findCorners(piece, s, o);
    if (int(corners.size()) > o.maxCorners) {
      step.pieces = 1;
      step.why = "kept uncut: " + std::to_string(corners.size()) + " inward corners, over the limit of " +
                 std::to_string(o.maxCorners);
      out.steps.push_back(step);
      out.diagnostics.push_back(makeDiagnostic(Severity::Warning, "decompose.too-many-corners", step.why));
      keepStroke(piece);
      continue;
    }
    // The junction search scores pairs among each corner's nearest, and a
    // bridge's test walks the contour: about samples x corners x nearest.
    const double cost = double(samples) * (1.0 + double(corners.size()) * double(o.nearestCorners));
    if (cost > o.maxWork - out.work) {
      workHit = true;
      step.pieces = 1;
      step.why = "kept uncut: the work limit was reached";
      out.steps.push_back(step);
      keepStroke(piece);
      continue;
    }
    out.work += cost;
    std::vector<CornerInfo> info;
    for (const InwardCorner& c : corners) info.push_back(cornerInfo(piece, c, s, o));
    bool done = false;
    int tried = 0;
    std::string lastReason;
    // Seed 001 §3.2, detection order: X before T (an X is also a T); K,
    // with three corners, between them.
    using Finder = std::vector<Junction> (*)(const Piece&, const std::vector<CornerInfo>&, const Scales&,
                                             const DecomposeOptions&);
    for (Finder find : {Finder(xCandidates), Finder(kCandidates), Finder(tCandidates)}) {
      if (done || info.size() < 2) break;
      std::vector<Junction> candidates = find(piece, info, s, o);
      std::stable_sort(candidates.begin(), candidates.end(),
                       [](const Junction& a, const Junction& b) { return a.cost < b.cost; });
      for (const Junction& j : candidates) {
        if (++tried > 64) break;
        CutResult r = cut(piece, info, j, s, o);
        if (!r.valid) {
          lastReason = std::string(junctionName(j.kind)) + " candidate refused: " + r.reason;
          continue;
        }
        step.kind = j.kind;
        for (int k : j.corners) step.corners.push_back(info[k].corner.at);
        step.cost = j.cost;
        step.pieces = int(r.pieces.size());
        step.why = j.why + " -> " + std::to_string(r.pieces.size()) + " piece(s), best of " +
                   std::to_string(candidates.size()) + " " + junctionName(j.kind) + " candidate(s)";
        out.steps.push_back(step);
        --cutsLeft;
        adopt(r);
        done = true;
        break;
      }
    }
    // Corner joints, where the seed's junctions found nothing.
    if (!done) {
      for (JointCandidate& jc : jointCandidates(piece, info, s, o)) {
        std::vector<CornerInfo> withFar = info;
        withFar.push_back(jc.far);
        CutResult r = cut(piece, withFar, jc.junction, s, o);
        if (!r.valid) {
          lastReason = "L candidate refused: " + r.reason;
          continue;
        }
        step.kind = JunctionKind::L;
        for (int k : jc.junction.corners) step.corners.push_back(withFar[k].corner.at);
        step.cost = jc.junction.cost;
        step.pieces = int(r.pieces.size());
        step.why = jc.junction.why + " -> " + std::to_string(r.pieces.size()) + " piece(s)";
        out.steps.push_back(step);
        --cutsLeft;
        adopt(r);
        done = true;
        break;
      }
    }
    if (done) continue;
    step.pieces = 1;
    step.why = "kept: no X, K, T or L junction among " + std::to_string(corners.size()) + " inward corner(s), soft ones included" +
               (lastReason.empty() ? "" : " (" + lastReason + ")");
    out.steps.push_back(step);
    if (piece.contours.size() > 1) {
      out.diagnostics.push_back(makeDiagnostic(
          Severity::Warning, "decompose.hollow-stroke",
          "a stroke still has " + std::to_string(piece.contours.size() - 1) +
              " hole(s): no junction opens it, so it is kept as one hollow stroke"));
    }
    keepStroke(piece);
  }
  uniteJoined();
  if (limitHit) {
    out.diagnostics.push_back(makeDiagnostic(Severity::Warning, "decompose.cut-limit",
                                             "the cut limit (" + std::to_string(o.maxCuts) +
                                                 ") was reached: the remaining pieces are kept uncut"));
  }
  if (workHit) {
    out.diagnostics.push_back(makeDiagnostic(Severity::Warning, "decompose.work-limit",
                                             "the work limit (" + fmt(o.maxWork, 0) +
                                                 " contour samples) was reached: the remaining pieces are kept uncut"));
  }
}

}  // namespace

const char* junctionName(JunctionKind kind) {
  switch (kind) {
    case JunctionKind::X: return "X";
    case JunctionKind::K: return "K";
    case JunctionKind::T: return "T";
    case JunctionKind::L: return "L";
    case JunctionKind::None: break;
  }
  return "none";
}

double strokeThickness(const Shape& shape) {
  if (shape.outer.size() < 3) return 0.0;
  double area = signedArea(shape.outer), length = perimeter(shape.outer);
  for (const Polyline& h : shape.holes) {
    area += signedArea(h);
    length += perimeter(h);
  }
  if (!(area > 0.0) || !(length > 0.0)) return 0.0;
  return 2.0 * area / length;
}

std::vector<InwardCorner> inwardCorners(const Shape& shape, double thickness, const DecomposeOptions& options) {
  if (shape.outer.size() < 3 || !(thickness > 0.0) || !validOptions(options)) return {};
  std::vector<InwardCorner> all = findCorners(toPiece(shape, options.spacing, 0), scalesFor(thickness, options), options);
  std::erase_if(all, [&](const InwardCorner& c) { return c.turn < options.cornerAngle; });
  return all;
}

Decomposition decompose(const std::vector<Shape>& shapes, const DecomposeOptions& options) {
  Decomposition out;
  if (!validOptions(options)) {
    out.diagnostics.push_back(makeDiagnostic(Severity::Error, "decompose.bad-option",
                                             "a decomposition option is out of its range (decompose.h)"));
    return out;
  }
  int cutsLeft = options.maxCuts;
  for (std::size_t i = 0; i < shapes.size(); ++i) decomposeInto(shapes[i], int(i), options, out, cutsLeft);
  sortStrokes(out.strokes, out.component);
  return out;
}

Decomposition decompose(const Shape& shape, const DecomposeOptions& options) {
  return decompose(std::vector<Shape>{shape}, options);
}

}  // namespace bifa::shapes
