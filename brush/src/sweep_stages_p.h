#pragma once
// The five stages of brush::sweepOutline (stroke.h), in the order it runs
// them: sampling, refinement, tangents, joins, emission. Internal to the
// brush module: stroke.cpp defines them beside sweepOutline, so that their
// hot loops (Ellipse, the common tangent solve, the envelope's point merge)
// stay in one translation unit and inline as they did as lambdas.
//
// Frame: everything here is in the copybook frame (stroke.h) unless a
// comment says "output px". `scale` is the uniform scale of the caller's
// toOutput (sqrt |det|, 1 when degenerate); `flat` is SweepParams::flatness
// converted to the frame, max(1e-3, flatness) / scale.
//
// Sizes: the samples are footprints 0..n-1 (n >= 1); interval i runs from
// footprint i to i+1 (m = n - 1 of them). Per-interval vectors have m
// entries, per-footprint vectors n.
#include "arc_walker_p.h"

#include "bifa/brush/stroke.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace bifa::brush::detail {

inline Point dirOf(double a) { return {std::cos(a), std::sin(a)}; }

// Geometry of one ellipse needed by the envelope: support width and support
// point for a unit normal at angle theta.
//   w(theta) = sqrt(A^2 cos^2(theta - phi) + B^2 sin^2(theta - phi))
//   p(theta) = c + (A^2 cos(theta-phi) u + B^2 sin(theta-phi) v) / w
struct Ellipse {
  Point c;
  double a2, b2, phi;
  Point u, v;
  explicit Ellipse(const Footprint& f)
      : c(f.centre), a2(f.major * f.major), b2(f.minor * f.minor), phi(f.angle), u(dirOf(f.angle)),
        v(-u.y, u.x) {}
  // The same three functions for a unit normal n given directly: one sincos
  // per Newton step instead of six (measured: outline time 1.46 -> see
  // bench/brush_bench.cpp).
  double width(Point n) const {
    const double cu = glm::dot(n, u), cv = glm::dot(n, v);
    return std::sqrt(a2 * cu * cu + b2 * cv * cv);
  }
  double widthDerivative(Point n) const {  // d w / d theta, n = (cos theta, sin theta)
    const Point np{-n.y, n.x};
    const double cu = glm::dot(n, u), cv = glm::dot(n, v);
    return (a2 * cu * glm::dot(np, u) + b2 * cv * glm::dot(np, v)) / std::sqrt(a2 * cu * cu + b2 * cv * cv);
  }
  Point support(Point n) const {
    const double cu = glm::dot(n, u), cv = glm::dot(n, v);
    const double w = std::sqrt(a2 * cu * cu + b2 * cv * cv);
    return c + (a2 * cu * u + b2 * cv * v) / w;
  }
  Point support(double theta) const { return support(dirOf(theta)); }
  // Largest radius of curvature (A^2/B): sets the angular step for arcs.
  double maxCurvatureRadius() const { return std::max(a2 / std::sqrt(b2), b2 / std::sqrt(a2)); }
};

// Where the stages put finished polygons: each one (in the frame) with at
// least 3 points is mapped by toOutput and appended to `out`, in the order
// emitted; shorter ones are dropped. Holds references: lives within one
// sweepOutline call.
class PieceSink {
public:
  PieceSink(const geometry::Affine& toOutput, std::vector<Polyline>& out) : m_toOutput(toOutput), m_out(out) {}
  void emit(Polyline poly) {
    if (poly.size() < 3) return;
    for (Point& p : poly) p = m_toOutput.apply(p);  // in place: the stages hand over temporaries
    m_out.push_back(std::move(poly));
  }

private:
  const geometry::Affine& m_toOutput;
  std::vector<Polyline>& m_out;
};

// Stage 1, sampling. The arc lengths of the stroke's first footprints,
// ascending, none closer than 1e-4 sampleStep to the one before, the first
// at 0 (or at a range bound validate() takes as 0), the last exactly
// walk.length(): an even grid of at least 5 samples (at most
// max(5, params.maxSamples)) max(sampleStep, maxStep) output px apart or
// closer, plus the trajectory's corners (turns above 0.15 rad), a 1 output
// px grid between corners closer than two sampleSteps, and the profile's
// knots (range midpoints; both range ends for Step). A zero-length
// trajectory (length <= 1e-9) gives the single sample {0}.
// Preconditions: trajectory non-empty with finite points, walk built on it,
// profile valid.
std::vector<double> sampleArcLengths(const Polyline& trajectory, const ArcWalker& walk, const StrokeProfile& profile,
                                     const SweepParams& params, double scale);

// The common tangents the refinement already solved for an interval (unit
// normals, side -1 and +1); ok = false when it did not solve them.
struct KnownTangents {
  Point minus{1.0, 0.0}, plus{1.0, 0.0};
  bool ok = false;
};

// Stage 2 output: the refined footprints as ellipses, and per footprint the
// tangents of the interval it starts (the last entry belongs to no interval
// and is never ok). Both vectors have n entries.
struct RefinedSamples {
  std::vector<Ellipse> ellipses;
  std::vector<KnownTangents> known;
};

// Stage 2, refinement. The footprints at `at` (stage 1's output, at least
// one) and between them: each interval is halved while the footprint
// half-way along it sticks out of the hull of its two ends by more than
// min(0.05 output px, 1% of the ends' least radius) (through a tangent
// segment: tested on intervals longer than sampleStep; with the tips of a
// turning footprint: on every interval), or while turning moves the
// footprints' sides by more than max(0.4 output px, the chord); down to a
// sixteenth of the interval or of sampleStep, whichever is shorter, and
// never below 1e-3 sampleStep. Footprints are footprintAt(trajectory,
// profile, brush, s, params.directionWindow) of walk's trajectory.
// Preconditions: as footprintAt's; at sorted.
RefinedSamples refineSamples(const ArcWalker& walk, const StrokeProfile& profile, const BrushParams& brush,
                             const SweepParams& params, double scale, const std::vector<double>& at);

// Stage 3's hulls of bad intervals. runDirections(es, first, last, flat)
// is a full turn of unit normals at increasing angle from (1, 0), evenly
// spaced, as fine as ellipsePolygon needs for each of footprints
// first..last at flatness `flat` (at least 8). supportHull(es, first,
// last, dirs) is the convex polygon through, at each normal of dirs in
// order, the support point of whichever of footprints first..last reaches
// furthest along it, and where that footprint changes between two
// normals, both ends of the two footprints' common tangent: inscribed in
// their convex hull, positively oriented (consecutive vertices may
// coincide). Its chords keep the flatness the normals were made for; a
// footprint that reaches furthest only between two normals is cut by up to
// that much again, so the polygon lies within twice the flatness of the
// hull.
std::vector<Point> runDirections(const std::vector<Ellipse>& es, std::size_t first, std::size_t last, double flat);
Polyline supportHull(const std::vector<Ellipse>& es, std::size_t first, std::size_t last,
                     const std::vector<Point>& dirs);

// Covers the bad intervals j0..j1 (footprints j0..j1+1, j0 <= j1 <
// es.size() - 1) with supportHulls of consecutive footprints, over the
// run's directions, emitted into `pieces` in order. Their union contains
// the union of the pair hulls (footprint r with r + 1, each pair in some
// group) and reaches out of it by at most `tol` (frame units) along any
// hull edge: a group takes the next footprint only while every hull edge
// between footprints two or more apart stays within tol of each footprint
// in between; each group holds at most 48 footprints, and the next group
// starts at the last footprint of the one before.
void emitBadRun(const std::vector<Ellipse>& es, std::size_t j0, std::size_t j1, double flat, double tol,
                PieceSink& pieces);

// The plain reference for hulls: Andrew's monotone chain after std::sort
// by x then y, positively oriented (the points sorted, when fewer than 3).
Polyline convexHull(Polyline pts);

// Stage 3 output, per interval (m entries each): the unit normals of the two
// common tangents (side -1, +1), whether the interval is good (both found,
// both tangent segments running forward along the chord), and the tangent
// points on its first (0) and second (1) footprint per side. For a bad
// interval only `good` is meaningful.
struct Tangents {
  std::vector<Point> minus, plus;
  std::vector<char> good;
  std::vector<Point> minus0, minus1, plus0, plus1;
};

// Stage 3, tangents. Solves each interval's common tangents (reusing
// `known`, warm-started from the previous good interval otherwise), then
// covers each maximal run of bad intervals with emitBadRun(es, first,
// last, flat, tol, pieces), runs in order.
// Preconditions: es.size() == known.size() >= 2.
Tangents solveTangents(const std::vector<Ellipse>& es, const std::vector<KnownTangents>& known, double flat,
                       double tol, PieceSink& pieces);

// How the outline enters a segment from the previous kept segment of its
// side: round on the footprint (outer), or through the miter point `at`.
struct Join {
  bool outer = true;
  Point at{0.0, 0.0};
};

// Stage 4 output, n entries each, entry k about interval k: how each side
// enters the tangent segment of interval k, whether that segment is
// skipped on the side, and cut[k] when a new envelope piece starts at
// interval k inside a run of good intervals. Entries of bad intervals and
// of intervals that start a piece are unused.
struct JoinPlan {
  std::vector<Join> minus, plus;
  std::vector<char> cut;
  std::vector<char> skipMinus, skipPlus;
};

// Stage 4, joins. Decides the joins of every run of good intervals before
// any polygon is built, cutting a run into pieces where neither side's
// chain can be joined. Preconditions: es.size() >= 2, t from solveTangents
// on es.
JoinPlan planJoins(const std::vector<Ellipse>& es, const Tangents& t, double flat);

// Stage 5, emission. Emits one envelope polygon per piece of good intervals
// (the runs stage 4 left, split at `cut`) into `pieces`, in order along the
// stroke: forward along side -1, around the end, back along side +1,
// around the start, positively oriented; arcs at flatness `flat`, points
// merged within it. Preconditions: as planJoins's, joins from planJoins.
void emitEnvelopes(const std::vector<Ellipse>& es, const Tangents& t, const JoinPlan& joins, double flat,
                   PieceSink& pieces);

}  // namespace bifa::brush::detail
