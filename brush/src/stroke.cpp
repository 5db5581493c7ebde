#include "bifa/brush/stroke.h"

#include "arc_walker_p.h"
#include "sweep_stages_p.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace bifa::brush {
namespace {

using detail::dirOf;
using detail::Ellipse;

constexpr double kPi = std::numbers::pi;
constexpr double kTwoPi = 2.0 * std::numbers::pi;
// Grid footprints per stroke at least (before refinement).
constexpr int kMinSamples = 5;
// Trajectory vertices turning more than this (rad) are sampled exactly.
constexpr double kCornerTurn = 0.15;
// Envelope points closer than this fraction of the flatness to the line
// through their neighbours are merged away.
constexpr double kCollinear = 0.25;
// How far (output px, and as a fraction of the smaller minor radius) a
// footprint between two sampled ones may stick out of their hull; see
// Refinement::split.
constexpr double kStickOut = 0.05;
constexpr double kStickOutRel = 0.01;
// Output px; see turnShift.
constexpr double kTurnShift = 0.4;

double wrapAngle(double a) {  // to (-pi, pi]
  a = std::fmod(a, kTwoPi);
  if (a <= -kPi) a += kTwoPi;
  if (a > kPi) a -= kTwoPi;
  return a;
}

// Angle from unit vector a to unit vector b, in (-pi, pi].
double signedAngle(Point a, Point b) { return std::atan2(a.x * b.y - a.y * b.x, glm::dot(a, b)); }

double arcStep(const Ellipse& e, double flatness) {
  // Chord error of an arc of radius rho over angle d is rho * d^2 / 8.
  const double rho = std::max(e.maxCurvatureRadius(), 1e-6);
  return std::clamp(std::sqrt(8.0 * flatness / rho), 0.02, 0.5);
}

// Appends support points for normal angles strictly between from and
// from + sweep (sweep > 0: increasing angle, the outline's orientation).
// `from` is the unit normal at the arc's start.
void appendArc(Polyline& out, const Ellipse& e, Point from, double sweep, double flatness) {
  const int n = int(std::ceil(sweep / arcStep(e, flatness)));
  if (n < 2) return;
  // The normal turns by a constant step: rotate it instead of calling
  // sincos per point (n < 400, so the rounding drift stays ~1e-13).
  const double d = sweep / n;
  const double cd = std::cos(d), sd = std::sin(d);
  Point nrm = from;
  for (int k = 1; k < n; ++k) {
    nrm = Point{cd * nrm.x - sd * nrm.y, sd * nrm.x + cd * nrm.y};
    out.push_back(e.support(nrm));
  }
}

// Common outer tangent of E0 and E1 (seed 001 §7.1, slope theorem: the
// boundary of the swept shape consists of brush points whose tangent is
// parallel to the trajectory; for the discrete pair of footprints this is
// the line touching both). Solves g(theta) = n.(c1 - c0) + w1 - w0 = 0 by
// Newton from the chord normal theta0. `side` is +1 for the normal at
// chord + 90 degrees, -1 for chord - 90 degrees. Fails when one footprint
// contains the other on that side (no common tangent near the chord normal).
bool commonTangent(const Ellipse& e0, const Ellipse& e1, int side, Point& normal, const Point* hint = nullptr) {
  const Point dc = e1.c - e0.c;
  const double len = glm::length(dc);
  if (!(len > 1e-9)) return false;
  // Start at the chord normal; keep the normal as a unit vector and rotate it
  // by each Newton step (a polynomial sincos for the small steps), so that a
  // solve costs a few dot products instead of a few libm sincos calls.
  const Point d = dc / len;
  const Point n0 = side > 0 ? Point{-d.y, d.x} : Point{d.y, -d.x};
  Point n;
  if (hint && glm::dot(*hint, n0) > 0.95) {
    // Warm start: the neighbouring interval's tangent (footprints a few px
    // apart change little, so Newton usually stops after one step). Only
    // within ~18 degrees of this chord's normal: from farther (footprints
    // turning fast at a tail) Newton can land on another common tangent
    // (corpus stroke 隰 6 drew a notch, IoU 0.9797 against stamping).
    n = *hint;
  } else {
    // First-order guess: rotate by the width difference over the chord.
    const double w0 = (e1.width(n0) - e0.width(n0)) / len;
    const double guess = std::clamp(side * w0, -0.5, 0.5);
    n = Point{std::cos(guess) * n0.x - std::sin(guess) * n0.y, std::sin(guess) * n0.x + std::cos(guess) * n0.y};
  }
  const double tol = 1e-6 * (1.0 + len);  // px; far below the fill's resolution
  for (int it = 0; it < 16; ++it) {
    const Point nPerp{-n.y, n.x};
    const double g = glm::dot(n, dc) + e1.width(n) - e0.width(n);
    if (std::fabs(g) < tol) {
      normal = n;
      return true;
    }
    const double dg = glm::dot(nPerp, dc) + e1.widthDerivative(n) - e0.widthDerivative(n);
    // A proper tangent has dg of sign -side (|dc| dominates); else the pair nests.
    if (!(dg * -side > 1e-12)) return false;
    const double step = -std::clamp(g / dg, -0.5, 0.5);
    double cs, sn;
    if (std::fabs(step) < 0.05) {
      const double s2 = step * step;
      cs = 1.0 - s2 * (0.5 - s2 / 24.0);
      sn = step * (1.0 - s2 * (1.0 / 6.0 - s2 / 120.0));
    } else {
      cs = std::cos(step);
      sn = std::sin(step);
    }
    n = Point{cs * n.x - sn * n.y, sn * n.x + cs * n.y};
    n /= glm::length(n);
    // More than 90 degrees from the chord normal: not the tangent we want.
    if (glm::dot(n, n0) < 1e-3) return false;
  }
  return false;
}

Polyline ellipsePolygon(const Ellipse& e, double flatness) {
  Polyline out;
  const int n = std::max(8, int(std::ceil(kTwoPi / arcStep(e, flatness))));
  out.reserve(std::size_t(n));
  const double cd = std::cos(kTwoPi / n), sd = std::sin(kTwoPi / n);
  Point nrm{1.0, 0.0};
  for (int k = 0; k < n; ++k) {
    out.push_back(e.support(nrm));
    nrm = Point{cd * nrm.x - sd * nrm.y, sd * nrm.x + cd * nrm.y};
  }
  return out;
}

double uniformScale(const geometry::Affine& m) {
  const double s = std::sqrt(std::fabs(m.a * m.d - m.b * m.c));
  return s > 1e-12 ? s : 1.0;
}

Footprint footprintFromWalker(const ArcWalker& walk, const StrokeProfile& profile, const BrushParams& brush, double s,
                              double h) {
  const double total = walk.length();
  s = std::clamp(s, 0.0, total);
  Point d = walk.pointAt(std::min(total, s + h)) - walk.pointAt(std::max(0.0, s - h));
  const double dl = glm::length(d);
  d = dl > 1e-12 ? d / dl : Point{1.0, 0.0};
  const ProfileSample ps = profile.sample(total > 0.0 ? s / total : 0.5);
  // Deviation: positive = writer's right on the y-down page, i.e. the normal
  // (-d.y, d.x) (docs/stroke-profile.md "Deviation").
  Footprint f;
  f.centre = walk.pointAt(s) + ps.deviation * Point{-d.y, d.x};
  const double rel = profile.orientation == OrientationMode::Relative ? std::atan2(d.y, d.x) : 0.0;
  f.angle = rel + ps.angle * kPi / 180.0;
  f.major = std::max(ps.major, brush.minRadius);
  f.minor = std::max(ps.minor, brush.minRadius);
  return f;
}

bool checkProfile(const StrokeProfile& profile, Diagnostics& diagnostics) {
  Diagnostics v = validate(profile, "/profiles/" + profile.code);
  const bool ok = !hasErrors(v);
  diagnostics.insert(diagnostics.end(), v.begin(), v.end());
  return ok;
}

// Stage 2's bounds for a pair of footprints. How far a footprint turned half-way between two others sticks out of
// their hull: its support width w(t) = sqrt(A^2 cos^2 t + B^2 sin^2 t)
// bulges over the chord of the ends' by w'' (dtheta / 2)^2 / 2, and
// w'' <= (A^2 - B^2) / B (across the minor axis, not at the tips).
double turnBulge(const Footprint& f0, const Footprint& f1) {
  const double a = std::max({f0.major, f0.minor, f1.major, f1.minor});
  const double b = std::min({f0.major, f0.minor, f1.major, f1.minor});
  const double d = wrapAngle(f1.angle - f0.angle);
  return (a * a - b * b) / (8.0 * std::max(b, 1e-9)) * d * d;
}

// How far turning moves the footprint's sides: |dtheta| (A - B). Past
// the chord's length the common tangents swing far from the chord
// normal from one interval to the next (footprints nearly nest) and the
// joins lose ink: a radius-8 spiral under a 16 x 5 footprint at a fixed
// angle fell to IoU 0.967 against stamping with the bulge bound alone
// (0.995 with this).
double turnShift(const Footprint& f0, const Footprint& f1) {
  return std::fabs(wrapAngle(f1.angle - f0.angle)) *
         std::fabs(std::max(f0.major, f1.major) - std::min(f0.minor, f1.minor));
}

// Stage 2's recursion, with what it reads and the samples it appends to.
struct Refinement {
  const ArcWalker& walk;
  const StrokeProfile& profile;
  const BrushParams& brush;
  const SweepParams& params;
  double scale;
  double step;    // sampleStep in the frame
  double tol;     // kStickOut in the frame
  double minLen;  // intervals this short are never halved
  detail::RefinedSamples& out;

  void add(const Ellipse& e) {
    out.ellipses.push_back(e);
    out.known.push_back({});
  }

  // Stick-out limit for a pair: thin footprints get a finer one (a
  // thresholded IoU on a stroke w px wide moves by ~2e/w for an error e).
  double limit(const Footprint& f0, const Footprint& f1) const {
    return std::min(tol, kStickOutRel * std::min({f0.major, f0.minor, f1.major, f1.minor}));
  }

  // Halves [s0, s1] while it needs it, appending the footprints strictly
  // between s0 and s1 in order (s0's is the last appended).
  void split(double s0, const Footprint& f0, const Ellipse& e0, double s1, const Footprint& f1, const Ellipse& e1,
             int depth) {
    if (depth <= 0 || !(s1 - s0 > minLen)) return;
    const double lim = limit(f0, f1);
    bool need = turnBulge(f0, f1) > lim || turnShift(f0, f1) > std::max(kTurnShift / scale, glm::length(f1.centre - f0.centre));
    if (!need && s1 - s0 <= step * (1.0 + 1e-9)) return;
    const double sm = 0.5 * (s0 + s1);
    const Footprint fm = footprintFromWalker(walk, profile, brush, sm, params.directionWindow);
    const Ellipse em(fm);
    if (!need) {
      // Coarse interval: the middle footprint must not stick out of the
      // hull's tangent segments (curvature, deviation, radius changes) nor
      // turn away from both neighbours.
      Point tm{1.0, 0.0}, tp{1.0, 0.0};
      need = turnBulge(f0, fm) > lim || turnBulge(fm, f1) > lim || !commonTangent(e0, e1, -1, tm) ||
             !commonTangent(e0, e1, +1, tp) || glm::dot(tm, em.c - e0.c) + em.width(tm) - e0.width(tm) > lim ||
             glm::dot(tp, em.c - e0.c) + em.width(tp) - e0.width(tp) > lim;
      if (!need) {
        // Kept: its tangents are the outline's (the last appended is s0's).
        out.known.back() = {tm, tp, true};
        return;
      }
    }
    split(s0, f0, e0, sm, fm, em, depth - 1);
    add(em);
    split(sm, fm, em, s1, f1, e1, depth - 1);
  }
};

// Stage 4's geometry.

// signedAngle(from, to) <= 0 without the atan2.
bool inner(Point from, Point to) {
  const double c = from.x * to.y - from.y * to.x;
  return c < 0.0 || (c == 0.0 && glm::dot(from, to) > 0.0);
}

// Crossing of segments p0-p1 and q0-q1 at p0 + s (p1 - p0) = q0 + u (q1 - q0).
bool crossing(Point p0, Point p1, Point q0, Point q1, double& s, double& u) {
  const Point r = p1 - p0, q = q1 - q0, w = q0 - p0;
  const double den = r.x * q.y - r.y * q.x;
  if (!(std::fabs(den) > 1e-12 * (glm::dot(r, r) + glm::dot(q, q)))) return false;
  s = (w.x * q.y - w.y * q.x) / den;
  u = (w.x * r.y - w.y * r.x) / den;
  return s >= 0.0 && s <= 1.0 && u >= 0.0 && u <= 1.0;
}

// One side's chain, built forward over the segments of a piece: a stack of
// kept segments, each entered at parameter `start` (0 at its footprint).
struct Side {
  const std::vector<Point>& p0;  // segment k runs p0[k] -> p1[k] (footprint k -> k+1)
  const std::vector<Point>& p1;
  const std::vector<Point>& t;  // outward unit normals
  bool minus;                   // side -1 (the outline runs it forward)
  std::vector<detail::Join>& join;
  std::vector<char>& skip;
  std::vector<int> stack;
  std::vector<double> start;
};

// Adds segment k (last: the piece's last segment) to a side. Outer turns
// (the normals turn with the outline's orientation) join round on the
// footprint. Inner turns: both hulls contain the footprint, so the
// union's boundary is the kept segment up to where it crosses the next,
// then the next (a miter point; the outline never overlaps itself).
// Where they miss each other (sharp turns over short chords: neighbouring
// hulls swallow a segment), a segment lying wholly on the inner side of
// the other's line is dropped from the chain: the new one (not the
// piece's last), or the kept one (not the piece's first), after which the
// new one is tried against the one kept before it: near a crossing the
// outline's inside is the union of both half-planes, so a dropped segment
// stays inside. Only when neither applies is the piece cut into two
// polygons sharing the footprint (returns false). (Session 3 cut at every
// miss: 40 cuts per corpus character, each two caps and a separate fill;
// now 16. Pieces 58 -> 35 per character, fill 1.52 M -> 1.14 M
// instructions, pipeline differential min 0.9866 -> 0.9865.)
bool addSegment(Side& sd, int k, bool last, const std::vector<Ellipse>& es, double flat) {
  const std::size_t kk = std::size_t(k);
  for (;;) {
    const int T = sd.stack.back();
    const std::size_t tt = std::size_t(T);
    const bool adjacent = T == k - 1;
    const bool in = sd.minus ? inner(sd.t[tt], sd.t[kk]) : inner(sd.t[kk], sd.t[tt]);
    if (adjacent && !in) {
      sd.join[kk] = {true, {0.0, 0.0}};
      sd.start[kk] = 0.0;
      sd.stack.push_back(k);
      return true;
    }
    double s = 0.0, u = 0.0;
    if (crossing(sd.p0[tt], sd.p1[tt], sd.p0[kk], sd.p1[kk], s, u) && s >= sd.start[tt]) {
      sd.join[kk] = {false, sd.p0[tt] + s * (sd.p1[tt] - sd.p0[tt])};
      sd.start[kk] = u;
      sd.stack.push_back(k);
      return true;
    }
    if (adjacent) {
      // Nearly straight inner joins whose segments miss each other
      // (parallel within rounding) keep the direct edge: when r sin|turn|
      // is below half of both chords and below the flatness, its small
      // reversed loop lies where the two hulls overlap and is sub-flatness.
      const double rad = std::sqrt(std::max(es[kk].a2, es[kk].b2));
      const double chord = std::min(glm::length(es[kk].c - es[kk - 1].c), glm::length(es[kk + 1].c - es[kk].c));
      const Point from = sd.minus ? sd.t[tt] : sd.t[kk], to = sd.minus ? sd.t[kk] : sd.t[tt];
      // (Unit normals: sin|turn| is the cross product, 1 past 90 degrees.)
      const double sn = glm::dot(from, to) >= 0.0 ? -(from.x * to.y - from.y * to.x) : 1.0;
      if (rad * sn <= std::min(0.5 * chord, flat)) {
        sd.join[kk] = {true, {0.0, 0.0}};
        sd.start[kk] = 0.0;
        sd.stack.push_back(k);
        return true;
      }
    }
    const auto behind = [&](Point x, std::size_t j) { return glm::dot(x - sd.p0[j], sd.t[j]) <= 0.0; };
    if (!last && behind(sd.p0[kk], tt) && behind(sd.p1[kk], tt)) {
      sd.skip[kk] = 1;
      return true;
    }
    const Point rest = sd.p0[tt] + sd.start[tt] * (sd.p1[tt] - sd.p0[tt]);
    if (sd.stack.size() > 1 && behind(rest, kk) && behind(sd.p1[tt], kk)) {
      sd.skip[tt] = 1;
      sd.stack.pop_back();
      continue;
    }
    return false;
  }
}

// Stage 5: one envelope polygon, point by point. Consecutive tangent points
// on one footprint nearly coincide on smooth stretches; dropping those
// closer than the flatness halves the edges. On straight stretches the
// tangent points are collinear: points are merged away while every dropped
// one stays within kCollinear x flatness of the chord from the last kept
// point (sleeve fitting, after Zhao and Saalfeld: the chord's direction
// must stay inside the intersection of the dropped points' tolerance
// wedges). A long bar's side becomes a few edges, and the fill's work
// follows the edge count.
class EnvelopeBuilder {
public:
  EnvelopeBuilder(const std::vector<Ellipse>& es, double flat, std::size_t reserve)
      : m_es(es), m_flat(flat), m_dupe2(0.25 * flat * flat), m_tol(kCollinear * flat) {
    m_poly.reserve(reserve);
  }

  // Appends p unmerged (the start cap's first point).
  void pushExact(Point p) { m_poly.push_back(p); }
  // The arc on footprint k from normal `from`, turning by sweep > 0
  // (appendArc: no merging).
  void arc(int k, Point from, double sweep) { appendArc(m_poly, m_es[std::size_t(k)], from, sweep, m_flat); }

  // Appends p, or merges it (see the class comment).
  void push(Point p) {
    if (!m_poly.empty() && glm::dot(p - m_poly.back(), p - m_poly.back()) <= m_dupe2) return;
    if (m_poly.size() >= 2 && m_anchor + 1 == m_poly.size() - 1) {
      const Point a = m_poly[m_anchor], b = m_poly.back();
      const Point ab = b - a, ap = p - a;
      const double db = glm::length(ab), dp = glm::length(ap);
      if (db > m_tol && dp > db && glm::dot(ab, ap) > 0.0) {
        // b's wedge: directions from a passing within tol of b.
        const Point u = ab / db;
        const double sn = m_tol / db, cs = std::sqrt(1.0 - sn * sn);
        Point nlo{cs * u.x + sn * u.y, -sn * u.x + cs * u.y}, nhi{cs * u.x - sn * u.y, sn * u.x + cs * u.y};
        if (m_wedge) {
          if (cross(nlo, m_lo) > 0.0) nlo = m_lo;
          if (cross(m_hi, nhi) > 0.0) nhi = m_hi;
        }
        const Point v = ap / dp;
        if (cross(nlo, nhi) >= 0.0 && cross(nlo, v) >= 0.0 && cross(v, nhi) >= 0.0) {
          m_poly.back() = p;  // drop b
          m_lo = nlo, m_hi = nhi, m_wedge = true;
          return;
        }
      }
    }
    // Keep: the previous last point becomes the chord's start.
    if (!m_poly.empty()) m_anchor = m_poly.size() - 1;
    m_wedge = false;
    m_poly.push_back(p);
  }

  // The join on footprint k from the segment ending at `end` (normal
  // `from`) to the one starting at `start` (normal `to`). Outer joins:
  // round, on the footprint (direct edges: no arc); inner: the miter point.
  void join(int k, Point from, Point to, Point end, Point start, const detail::Join& j) {
    if (!j.outer) {
      push(j.at);
      return;
    }
    push(end);
    const double turn = signedAngle(from, to);
    if (turn > 0.0) arc(k, from, turn);
    push(start);
  }

  Polyline take() { return std::move(m_poly); }

private:
  static double cross(Point u, Point v) { return u.x * v.y - u.y * v.x; }

  const std::vector<Ellipse>& m_es;
  double m_flat;
  double m_dupe2;
  double m_tol;
  Polyline m_poly;
  std::size_t m_anchor = 0;  // index of the last kept point the chord starts at
  bool m_wedge = false;      // false: no dropped point constrains the chord yet
  Point m_lo{0.0, 0.0}, m_hi{0.0, 0.0};
};

// The envelope polygon of the piece over intervals i0..i1 (footprints
// i0..i1+1), all good and joined as `joins` says.
Polyline envelopePolygon(int i0, int i1, const std::vector<Ellipse>& es, const detail::Tangents& t,
                         const detail::JoinPlan& joins, double flat) {
  const auto at = [](int i) { return std::size_t(i); };
  EnvelopeBuilder b(es, flat, std::size_t(6 * (i1 - i0 + 2)));
  // Start cap: from the +1 normal around the back to the -1 normal.
  {
    const Point from = t.plus[at(i0)];
    double sweep = signedAngle(from, t.minus[at(i0)]);
    if (sweep < 0) sweep += kTwoPi;
    b.pushExact(es[at(i0)].support(from));
    b.arc(i0, from, sweep);
  }
  b.push(t.minus0[at(i0)]);
  for (int k = i0 + 1; k <= i1; ++k)
    if (!joins.skipMinus[at(k)])
      b.join(k, t.minus[at(k - 1)], t.minus[at(k)], t.minus1[at(k - 1)], t.minus0[at(k)], joins.minus[at(k)]);
  b.push(t.minus1[at(i1)]);
  // End cap: from the -1 normal around the front to the +1 normal.
  {
    const Point from = t.minus[at(i1)];
    double sweep = signedAngle(from, t.plus[at(i1)]);
    if (sweep < 0) sweep += kTwoPi;
    b.arc(i1 + 1, from, sweep);
  }
  b.push(t.plus1[at(i1)]);
  for (int k = i1; k > i0; --k)
    if (!joins.skipPlus[at(k)])
      b.join(k, t.plus[at(k)], t.plus[at(k - 1)], t.plus0[at(k)], t.plus1[at(k - 1)], joins.plus[at(k)]);
  b.push(t.plus0[at(i0)]);
  return b.take();
}

}  // namespace

namespace detail {

Polyline convexHull(Polyline pts) {
  std::sort(pts.begin(), pts.end(), [](const Point& a, const Point& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  if (pts.size() < 3) return pts;
  const auto cross = [](const Point& o, const Point& a, const Point& b) {
    return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
  };
  Polyline h(2 * pts.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
    h[k++] = pts[i];
  }
  for (std::size_t i = pts.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], pts[i - 1]) <= 0) --k;
    h[k++] = pts[i - 1];
  }
  h.resize(k - 1);
  return h;
}

// Stage 1 (seed 000 §4.1: the footprint follows the profile range by range).
std::vector<double> sampleArcLengths(const Polyline& trajectory, const ArcWalker& walk, const StrokeProfile& profile,
                                     const SweepParams& params, double scale) {
  const double total = walk.length();
  std::vector<double> at;  // arc lengths of the footprints
  if (!(total > 1e-9)) {
    at.push_back(0.0);
    return at;
  }
  const double step = std::max(1e-3, params.sampleStep) / scale;
  const double coarse = std::max(step, params.maxStep / scale);
  // The trajectory's corners (turns above kCornerTurn) are kept exactly.
  // Other vertices are not: traces come densely resampled (phase 1 uses
  // 2 px), and between footprints a few px apart the polyline leaves the
  // chord by its sagitta, far below the flatness; sampling every vertex
  // made the outline 3x slower for nothing.
  const std::vector<double>& cum = walk.cumulative();
  std::vector<double> corners;
  for (std::size_t i = 1; i + 1 < trajectory.size(); ++i) {
    const Point a = trajectory[i] - trajectory[i - 1], b = trajectory[i + 1] - trajectory[i];
    const double la = glm::length(a), lb = glm::length(b);
    if (la > 1e-12 && lb > 1e-12 && glm::dot(a, b) < std::cos(kCornerTurn) * la * lb) corners.push_back(cum[i]);
  }
  const int grid = std::clamp(int(std::ceil(total / coarse)) + 1, kMinSamples, std::max(kMinSamples, params.maxSamples));
  at.reserve(std::size_t(grid) + 2 * profile.ranges.size() + 3 * corners.size());
  for (int i = 0; i < grid; ++i) at.push_back(total * i / (grid - 1));
  at.insert(at.end(), corners.begin(), corners.end());
  // Where the trace zig-zags (corners closer than two steps), the 1 px
  // grid between them: there the coarse grid disagreed with the stamping
  // reference (IoU 0.97 on the dense-jitter test stroke). There too the
  // footprint turns back and forth between samples: the travel direction
  // at s comes from P(s + h) - P(s - h), so it turns fastest when s + h or
  // s - h passes a corner; those points are sampled as well (the jitter
  // stroke rose from 0.979 to 0.989-0.998 against the reference that stamps
  // wherever a footprint point moves 0.25 px).
  const double fine = 1.0 / scale, h = params.directionWindow;
  for (std::size_t i = 1; i < corners.size(); ++i)
    if (corners[i] - corners[i - 1] < 2.0 * step) {
      for (double t = corners[i - 1] + fine; t < corners[i]; t += fine) at.push_back(t);
      for (const double c : {corners[i - 1], corners[i]})
        for (const double t : {c - h, c + h})
          if (h > 0.0 && t > 0.0 && t < total) at.push_back(t);
    }
  // Also sample at every profile knot (range midpoints; both range ends
  // for Step), so that short strokes keep their profile's extremes
  // (docs/stroke-profile.md "Interpolation").
  for (const ProfileRange& r : profile.ranges) {
    if (profile.interpolation == Interpolation::Step) {
      at.push_back(total * r.from / 100.0);
      at.push_back(std::max(0.0, total * r.to / 100.0 - 1e-6 * total));
    } else {
      at.push_back(total * 0.005 * (r.from + r.to));
    }
  }
  std::sort(at.begin(), at.end());
  const double minGap = 1e-4 * step;
  at.erase(std::unique(at.begin(), at.end(), [&](double a, double b) { return b - a < minGap; }), at.end());
  at.back() = total;
  return at;
}

// Stage 2. An interval is halved while the footprint half-way along it
// sticks out of the hull of its two ends, which is what the outline draws
// for it (seed 001 §7.1: the swept shape's boundary is made of footprint
// points; between samples the hull stands in for it). Two ways to stick
// out:
//  - through a tangent segment (the stroke bends, the deviation or radii
//    change non-linearly): tested at the two common tangents' normals on
//    intervals longer than sampleStep;
//  - with the tips of a turning footprint (seed 000 §4.1: the ellipse
//    turns with the travel direction): bounded from the ends' angle
//    difference alone, on every interval (down to 1/16 of it or of
//    sampleStep).
// (Until session 4: every 3 px, halved up to 4 times wherever
// |dtheta| (A - B) exceeded 0.4 px, a bound linear in the turn where the
// bulge is quadratic, and at least 17 per stroke: 755 footprints per
// corpus character; now 353. Pipeline differential min 0.9867 -> 0.9866,
// mean 0.9973 -> 0.9968; a stick-out of 0.02 px (min 0.9872, mean 0.9972)
// cost 14 % more instructions.)
RefinedSamples refineSamples(const ArcWalker& walk, const StrokeProfile& profile, const BrushParams& brush,
                             const SweepParams& params, double scale, const std::vector<double>& at) {
  std::vector<Footprint> fs;
  fs.reserve(at.size());
  for (double s : at) fs.push_back(footprintFromWalker(walk, profile, brush, s, params.directionWindow));
  RefinedSamples out;
  out.ellipses.reserve(at.size() * 4);
  out.known.reserve(at.size() * 4);
  const double step = std::max(1e-3, params.sampleStep) / scale;
  Refinement r{walk, profile, brush, params, scale, step, kStickOut / scale, 1e-3 * step, out};
  std::vector<Ellipse> es0;
  es0.reserve(at.size());
  for (const Footprint& f : fs) es0.emplace_back(f);
  for (std::size_t i = 0; i + 1 < at.size(); ++i) {
    r.add(es0[i]);
    // Down to a sixteenth of the interval or of sampleStep, whichever is
    // shorter.
    const double len = at[i + 1] - at[i];
    const int depth = 4 + (len > step ? int(std::ceil(std::log2(len / step))) : 0);
    r.split(at[i], fs[i], es0[i], at[i + 1], fs[i + 1], es0[i + 1], depth);
  }
  r.add(es0.back());
  return out;
}

// Stage 3's hulls of bad runs. The normals: the finest any footprint of
// the run needs at `flat` (as ellipsePolygon's), a full turn from (1, 0).
std::vector<Point> runDirections(const std::vector<Ellipse>& es, std::size_t first, std::size_t last, double flat) {
  int n = 8;
  for (std::size_t r = first; r <= last; ++r) n = std::max(n, int(std::ceil(kTwoPi / arcStep(es[r], flat))));
  std::vector<Point> dirs(static_cast<std::size_t>(n));
  const double cd = std::cos(kTwoPi / n), sd = std::sin(kTwoPi / n);
  Point nrm{1.0, 0.0};
  for (Point& d : dirs) {
    d = nrm;
    nrm = Point{cd * nrm.x - sd * nrm.y, sd * nrm.x + cd * nrm.y};
  }
  return dirs;
}

namespace {

// The support function of a group of footprints sampled at the run's
// normals: per normal, how far the group reaches and which footprint does.
struct GroupSupport {
  std::vector<double> reach;
  std::vector<std::size_t> owner;

  void start(const std::vector<Ellipse>& es, std::size_t r, const std::vector<Point>& dirs) {
    reach.resize(dirs.size());
    owner.assign(dirs.size(), r);
    for (std::size_t t = 0; t < dirs.size(); ++t) reach[t] = glm::dot(dirs[t], es[r].c) + es[r].width(dirs[t]);
  }
  void add(const std::vector<Ellipse>& es, std::size_t r, const std::vector<Point>& dirs) {
    for (std::size_t t = 0; t < dirs.size(); ++t) {
      const double h = glm::dot(dirs[t], es[r].c) + es[r].width(dirs[t]);
      if (h > reach[t]) reach[t] = h, owner[t] = r;
    }
  }

  // The normal between dirs[t] and the next where footprints p = owner[t]
  // and q = owner of the next reach equally: their common tangent's. By
  // false position on the angle a past dirs[t] (Illinois: the retained
  // end's value is halved); a <= step <= 0.5 rad, so cos and sin by their
  // series to a^6 (error 2e-5, then normalised).
  Point switchNormal(const std::vector<Ellipse>& es, const std::vector<Point>& dirs, std::size_t t) const {
    const std::size_t n = dirs.size(), t1 = t + 1 == n ? 0 : t + 1;
    const Ellipse &p = es[owner[t]], &q = es[owner[t1]];
    const Point n0 = dirs[t], n0p{-n0.y, n0.x};
    const auto at = [&](double a) {
      const double a2 = a * a;
      const Point v = n0 * (1.0 - a2 / 2.0 + a2 * a2 / 24.0 - a2 * a2 * a2 / 720.0) +
                      n0p * (a * (1.0 - a2 / 6.0 + a2 * a2 / 120.0));
      return v / glm::length(v);
    };
    const auto gap = [&](Point nrm) { return glm::dot(nrm, p.c - q.c) + p.width(nrm) - q.width(nrm); };
    double lo = 0.0, hi = kTwoPi / double(n), flo = gap(n0), fhi = gap(dirs[t1]);
    double mid = 0.5 * hi;
    for (int it = 0; it < 4 && flo > 0.0 && fhi < 0.0; ++it) {
      mid = lo + (hi - lo) * flo / (flo - fhi);
      const double fm = gap(at(mid));
      if (fm > 0.0) lo = mid, flo = fm, fhi *= 0.5;
      else hi = mid, fhi = fm, flo *= 0.5;
    }
    return at(mid);
  }

  // The hull polygon: the support points at the normals, and where the
  // owner changes between two normals, both ends of the two footprints'
  // common tangent. Without those the edge from one footprint's last
  // support point to the next's first cut the hull's corner by up to half
  // the normals' step squared times the radius: 4x the flatness the arcs
  // keep.
  Polyline polygon(const std::vector<Ellipse>& es, const std::vector<Point>& dirs) const {
    Polyline pts;
    const std::size_t n = dirs.size();
    pts.reserve(n + 8);
    for (std::size_t t = 0; t < n; ++t) {
      const std::size_t p = owner[t], q = owner[t + 1 == n ? 0 : t + 1];
      pts.push_back(es[p].support(dirs[t]));
      if (p == q) continue;
      const Point nrm = switchNormal(es, dirs, t);
      pts.push_back(es[p].support(nrm));
      pts.push_back(es[q].support(nrm));
    }
    return pts;
  }

  // Every common tangent between footprints two or more apart (a bridge
  // over the ones between) within tol of each footprint it passes. Why
  // that is enough: the support points of footprints p..q along the
  // bridge's normal, joined in order, make a path inside the pair hulls
  // from one end of the bridge to the other; each point within tol of the
  // bridge's line, so no point of the bridge is further than tol from the
  // union.
  bool bridgesHold(const std::vector<Ellipse>& es, const std::vector<Point>& dirs, double tol) const {
    const std::size_t n = dirs.size();
    for (std::size_t t = 0; t < n; ++t) {
      const std::size_t t1 = t + 1 == n ? 0 : t + 1;
      const std::size_t p = std::min(owner[t], owner[t1]), q = std::max(owner[t], owner[t1]);
      if (q < p + 2) continue;
      const Point out = switchNormal(es, dirs, t);
      const double line = glm::dot(out, es[owner[t]].c) + es[owner[t]].width(out);
      for (std::size_t r = p + 1; r < q; ++r)
        if (line - glm::dot(out, es[r].c) - es[r].width(out) > tol) return false;
    }
    return true;
  }
};

// Footprints a hull may group at most: bounds the bridge checks' work
// (O(group) per bridge) on long runs.
constexpr std::size_t kMaxGroup = 48;

}  // namespace

Polyline supportHull(const std::vector<Ellipse>& es, std::size_t first, std::size_t last,
                     const std::vector<Point>& dirs) {
  GroupSupport g;
  g.start(es, first, dirs);
  for (std::size_t r = first + 1; r <= last; ++r) g.add(es, r, dirs);
  return g.polygon(es, dirs);
}

void emitBadRun(const std::vector<Ellipse>& es, std::size_t j0, std::size_t j1, double flat, double tol,
                PieceSink& pieces) {
  const std::vector<Point> dirs = runDirections(es, j0, j1 + 1, flat);
  GroupSupport group, grown;
  std::size_t first = j0;
  group.start(es, j0, dirs);
  group.add(es, j0 + 1, dirs);
  // Greedy: the group (first..r) takes footprint r + 1 while its bridges
  // hold; otherwise it is emitted and the next starts at footprint r, so
  // that consecutive hulls share it as the pair hulls do.
  for (std::size_t r = j0 + 1; r <= j1; ++r) {
    grown = group;
    grown.add(es, r + 1, dirs);
    if (r + 1 - first < kMaxGroup && grown.bridgesHold(es, dirs, tol)) {
      std::swap(group, grown);
      continue;
    }
    pieces.emit(group.polygon(es, dirs));
    first = r;
    group.start(es, r, dirs);
    group.add(es, r + 1, dirs);
  }
  pieces.emit(group.polygon(es, dirs));
}

// Stage 3 (seed 001 §7.1, slope theorem: per interval, the lines touching
// both footprints). An interval without both common tangents ("bad": one
// footprint nests in the next, or the chord vanished) is covered by the
// convex hull of its two footprints, which is always correct; runs of bad
// intervals share hulls (emitBadRun), runs of good intervals become one
// envelope polygon (stages 4 and 5). Fitted Kai profiles turn thin
// footprints along short chords (kai-ref: 6.2 bad intervals a stroke,
// mostly in runs), where one hull per interval was 40% of the time.
Tangents solveTangents(const std::vector<Ellipse>& es, const std::vector<KnownTangents>& known, double flat,
                       double tol, PieceSink& pieces) {
  const std::size_t m = es.size() - 1;
  Tangents t;
  // Tangent normals as unit vectors (support points need no sincos).
  t.minus.resize(m), t.plus.resize(m), t.good.resize(m);
  // Their tangent points: side -1 on footprints i and i+1, side +1 likewise.
  t.minus0.resize(m), t.minus1.resize(m), t.plus0.resize(m), t.plus1.resize(m);
  for (std::size_t i = 0; i < m; ++i) {
    Point a = known[i].minus, b = known[i].plus;
    const bool warm = i > 0 && t.good[i - 1];
    bool ok = known[i].ok || (commonTangent(es[i], es[i + 1], -1, a, warm ? &t.minus[i - 1] : nullptr) &&
                              commonTangent(es[i], es[i + 1], +1, b, warm ? &t.plus[i - 1] : nullptr));
    if (ok) {
      // The tangent segments must run forward along the chord on both sides.
      const Point dc = es[i + 1].c - es[i].c;
      t.minus0[i] = es[i].support(a);
      t.minus1[i] = es[i + 1].support(a);
      t.plus0[i] = es[i].support(b);
      t.plus1[i] = es[i + 1].support(b);
      ok = glm::dot(t.minus1[i] - t.minus0[i], dc) > 0.0 && glm::dot(t.plus1[i] - t.plus0[i], dc) > 0.0;
    }
    t.good[i] = ok;
    t.minus[i] = a;
    t.plus[i] = b;
  }
  for (std::size_t i = 0; i < m;) {
    if (t.good[i]) { ++i; continue; }
    std::size_t j = i;
    while (j + 1 < m && !t.good[j + 1]) ++j;
    emitBadRun(es, i, j, flat, tol, pieces);
    i = j + 1;
  }
  return t;
}

// Stage 4. Joins between consecutive intervals of a run of good intervals,
// per side, decided before the outline is built (see addSegment). (Session
// 2 joined inner sides through the footprint's centre, as Skia's stroker
// does: exact under the non-zero rule, but it doubles the boundary wherever
// consecutive tangent points step back, every few px on curved strokes'
// inner sides, and an area-accumulating fill adds coverages there: corpus
// strokes fell to IoU 0.96 against stamping.)
JoinPlan planJoins(const std::vector<Ellipse>& es, const Tangents& t, double flat) {
  const std::size_t n = es.size();
  const int m = int(n) - 1;
  JoinPlan plan;
  plan.minus.resize(n), plan.plus.resize(n);
  plan.cut.assign(n, 0);
  plan.skipMinus.assign(n, 0), plan.skipPlus.assign(n, 0);
  Side sm{t.minus0, t.minus1, t.minus, true, plan.minus, plan.skipMinus, {}, std::vector<double>(n, 0.0)};
  Side sp{t.plus0, t.plus1, t.plus, false, plan.plus, plan.skipPlus, {}, std::vector<double>(n, 0.0)};
  for (int i0 = 0; i0 < m;) {
    if (!t.good[std::size_t(i0)]) { ++i0; continue; }
    int i1 = i0;
    while (i1 + 1 < m && t.good[std::size_t(i1 + 1)]) ++i1;
    // Pieces first..end; a failure at k ends the piece at the last segment
    // both sides kept on top (its chains are rebuilt up to there).
    int first = i0, end = i1;
    while (first <= i1) {
      for (Side* sd : {&sm, &sp}) {
        sd->stack.assign(1, first);
        sd->start[std::size_t(first)] = 0.0;
        std::fill(sd->skip.begin() + first, sd->skip.begin() + end + 1, 0);
      }
      int lastBoth = first, failAt = -1;
      for (int k = first + 1; k <= end; ++k) {
        if (!addSegment(sm, k, k == end, es, flat) || !addSegment(sp, k, k == end, es, flat)) {
          failAt = k;
          break;
        }
        if (sm.stack.back() == k && sp.stack.back() == k) lastBoth = k;
      }
      if (failAt < 0) {
        if (end < i1) plan.cut[std::size_t(end + 1)] = 1;
        first = end + 1;
        end = i1;
      } else {
        end = lastBoth;  // rebuild first..lastBoth, then cut after it
      }
    }
    i0 = i1 + 1;
  }
  return plan;
}

// Stage 5. Chains over the pieces' intervals; every arc turns with
// increasing angle (positive orientation), as the fill's grouping expects
// (stroke.h, fillNonZero).
void emitEnvelopes(const std::vector<Ellipse>& es, const Tangents& t, const JoinPlan& joins, double flat,
                   PieceSink& pieces) {
  const int m = int(es.size()) - 1;
  for (int i0 = 0; i0 < m;) {
    if (!t.good[std::size_t(i0)]) { ++i0; continue; }
    int i1 = i0;
    while (i1 + 1 < m && t.good[std::size_t(i1 + 1)] && !joins.cut[std::size_t(i1 + 1)]) ++i1;
    pieces.emit(envelopePolygon(i0, i1, es, t, joins, flat));
    i0 = i1 + 1;
  }
}

}  // namespace detail

Footprint footprintAt(const Polyline& trajectory, const StrokeProfile& profile, const BrushParams& brush, double s,
                      double directionWindow) {
  return footprintFromWalker(ArcWalker(trajectory), profile, brush, s, directionWindow);
}

Polyline footprintPolygon(const Footprint& footprint, double flatness) { return ellipsePolygon(Ellipse(footprint), flatness); }

bool checkTrajectory(const Polyline& trajectory, Diagnostics& diagnostics, std::string_view path) {
  Diagnostic d;
  d.where.path = std::string(path);
  if (trajectory.empty()) {
    d.code = "brush.empty-trajectory";
    d.message = "trajectory has no points; nothing drawn";
    diagnostics.push_back(d);
    return false;
  }
  for (const Point& p : trajectory)
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
      d.code = "brush.bad-trajectory";
      d.message = "trajectory has a non-finite point; nothing drawn";
      diagnostics.push_back(d);
      return false;
    }
  if (geometry::length(trajectory) <= 1e-9) {
    d.severity = Severity::Warning;
    d.code = "brush.zero-length-trajectory";
    d.message = "trajectory has zero length; drawn as one footprint";
    diagnostics.push_back(d);
  }
  return true;
}

// The five stages are declared, with their contracts, in sweep_stages_p.h.
std::vector<Polyline> sweepOutline(const Polyline& trajectory, const StrokeProfile& profile, const BrushParams& brush,
                                   const geometry::Affine& toOutput, const SweepParams& params,
                                   Diagnostics& diagnostics) {
  std::vector<Polyline> pieces;
  if (!checkTrajectory(trajectory, diagnostics) || !checkProfile(profile, diagnostics)) return pieces;
  const ArcWalker walk(trajectory);
  const double scale = uniformScale(toOutput);
  const double flat = std::max(1e-3, params.flatness) / scale;  // in the frame
  detail::PieceSink sink(toOutput, pieces);

  // Footprints on a maxStep grid, refined to sampleStep where the stroke
  // bends and further where footprints turn.
  const std::vector<double> at = detail::sampleArcLengths(trajectory, walk, profile, params, scale);
  const detail::RefinedSamples refined = detail::refineSamples(walk, profile, brush, params, scale, at);
  const std::vector<Ellipse>& es = refined.ellipses;
  if (es.size() == 1) {
    sink.emit(ellipsePolygon(es[0], flat));
    return pieces;
  }
  // Bad intervals' hulls first, then the envelopes of the good runs.
  const detail::Tangents tangents = detail::solveTangents(es, refined.known, flat, kStickOut / scale, sink);
  const detail::JoinPlan joins = detail::planJoins(es, tangents, flat);
  detail::emitEnvelopes(es, tangents, joins, flat, sink);
  return pieces;
}

void stampReference(geometry::GreyImage& image, const Polyline& trajectory, const StrokeProfile& profile,
                    const BrushParams& brush, const geometry::Affine& toOutput, const SweepParams& params,
                    Diagnostics& diagnostics, std::uint8_t ink) {
  if (image.width <= 0 || image.height <= 0) return;
  if (!checkTrajectory(trajectory, diagnostics) || !checkProfile(profile, diagnostics)) return;
  const ArcWalker walk(trajectory);
  const double scale = uniformScale(toOutput);
  const double total = walk.length();
  const int ss = std::max(1, params.stampSamples);
  const int mw = image.width * ss, mh = image.height * ss;
  std::vector<std::uint8_t> mask(std::size_t(mw) * std::size_t(mh), 0);

  // Inverse of toOutput: sample points go back to the frame, where the
  // ellipse test is the plain quadratic form (no polygons involved).
  const geometry::Affine& m = toOutput;
  const double det = m.a * m.d - m.b * m.c;
  if (std::fabs(det) < 1e-15) return;
  const double ia = m.d / det, ib = -m.b / det, ic = -m.c / det, id = m.a / det;

  const double step = std::max(1e-3, params.stampStep) / scale;
  // At least 201 stamps (every 0.5% of the stroke), so that short strokes
  // are as densely stamped in profile terms as long ones. Between two grid
  // stamps more are added where any point of the footprint moves further
  // than the step: a thin footprint turning sweeps its tips round faster
  // than its centre moves (kai-ref's fitted needles, 30 px long and 1 px
  // wide, turning at a stroke's end: with the grid alone the reference
  // left the fan between stamps grey, IoU 0.945 against stamping every
  // 0.02 px).
  const int n = total <= 1e-9 ? 1 : std::max(201, int(std::ceil(total / step)) + 1);
  const auto at = [&](double s) { return footprintFromWalker(walk, profile, brush, s, params.directionWindow); };
  // How far any point of the footprint can move from f0 to f1: the
  // centre's move, the tips' turn, the radii's change.
  const auto moves = [](const Footprint& f0, const Footprint& f1) {
    return glm::length(f1.centre - f0.centre) + std::max(f0.major, f1.major) * std::fabs(wrapAngle(f1.angle - f0.angle)) +
           std::fabs(f1.major - f0.major) + std::fabs(f1.minor - f0.minor);
  };
  std::vector<Footprint> stamps;
  stamps.reserve(std::size_t(n));
  Footprint prev = at(0.0);
  stamps.push_back(prev);
  for (int i = 1; i < n; ++i) {
    const double s0 = total * (i - 1) / (n - 1), s1 = total * i / (n - 1);
    const Footprint next = at(s1);
    const int extra = std::min(64, int(std::ceil(moves(prev, next) / step)) - 1);
    for (int k = 1; k <= extra; ++k) stamps.push_back(at(s0 + (s1 - s0) * k / (extra + 1)));
    stamps.push_back(next);
    prev = next;
  }
  for (const Footprint& f : stamps) {
    // Seed 000 §4.1 / §3.1: the seed drew every footprint with glDrawPixels;
    // this is that stamping, done on a super-sampled mask.
    const Point u = dirOf(f.angle), v{-u.y, u.x};
    // Axis-aligned half extents of the ellipse, then of its affine image.
    const double ex = std::hypot(f.major * u.x, f.minor * v.x), ey = std::hypot(f.major * u.y, f.minor * v.y);
    const double hx = std::fabs(m.a) * ex + std::fabs(m.b) * ey + 1.0, hy = std::fabs(m.c) * ex + std::fabs(m.d) * ey + 1.0;
    const Point c = toOutput.apply(f.centre);
    const int x0 = std::max(0, int(std::floor((c.x - hx) * ss))), x1 = std::min(mw - 1, int(std::ceil((c.x + hx) * ss)));
    const int y0 = std::max(0, int(std::floor((c.y - hy) * ss))), y1 = std::min(mh - 1, int(std::ceil((c.y + hy) * ss)));
    const double ia2 = 1.0 / (f.major * f.major), ib2 = 1.0 / (f.minor * f.minor);
    for (int y = y0; y <= y1; ++y) {
      const double py = (y + 0.5) / ss - m.ty;
      for (int x = x0; x <= x1; ++x) {
        const double px = (x + 0.5) / ss - m.tx;
        const Point q = Point{ia * px + ib * py, ic * px + id * py} - f.centre;
        const double du = glm::dot(q, u), dv = glm::dot(q, v);
        if (du * du * ia2 + dv * dv * ib2 <= 1.0) mask[std::size_t(y) * mw + x] = 1;
      }
    }
  }
  const int full = ss * ss;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      int count = 0;
      for (int j = 0; j < ss; ++j)
        for (int i = 0; i < ss; ++i) count += mask[std::size_t(y * ss + j) * mw + x * ss + i];
      if (!count) continue;
      const auto value = std::uint8_t((count * int(ink) + full / 2) / full);
      image.at(x, y) = std::max(image.at(x, y), value);
    }
}

}  // namespace bifa::brush
