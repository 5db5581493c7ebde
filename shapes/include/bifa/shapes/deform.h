#pragma once
// Skeletal stroke deformation (seed 001 §3.4, Figure 22): when the backbone
// AX of a skeletal stroke is moved to a new backbone NX, the contour follows
// in four stages, rigid deform, joint fanning, length stretch and rectify.
// Each stage is a function of its own so it can be tested alone; deform()
// runs them in the seed's order.
//
// Contract shared by the stages: `newAxis` (NX) has exactly as many points
// as skeleton.axis (AX), NX[i] corresponding to AX[i] (curve correspondence,
// correspondence.h, produces such pairs). The stages take the contour as it
// stands after the previous stage (`current`, the seed's N) and return a new
// one, one point per skeleton.outline point, in the same order. Frames and
// units are the caller's.
#include "bifa/geometry/diagnostic.h"
#include "bifa/shapes/skeleton.h"

namespace bifa::shapes {

// Every point moves with its axis point: N[x] = S[x] + NX[i] - AX[i] for x
// bound to AX[i]. Translations are reproduced exactly.
[[nodiscard]] Polyline rigidDeform(const Skeleton& skeleton, const Polyline& newAxis);

// Joint fanning: at an interior joint the two sectors ("fans") between the
// incoming and outgoing axis directions are stretched linearly onto the new
// joint's sectors, and each bound point is turned about NX[i] to its new
// angle, keeping its distance; at the two ends the points turn with the end
// segment. Pure rotations of the whole backbone are reproduced exactly.
[[nodiscard]] Polyline fanJoints(const Skeleton& skeleton, const Polyline& newAxis, const Polyline& current);

// Length stretch: for each axis segment AX[i]→AX[i+1], a point bound to
// either end whose projection falls on the segment gets its along-segment
// component scaled by |NX[i+1]-NX[i]| / |AX[i+1]-AX[i]| and its across
// component kept, giving NP; then N = (1-blend)·N + blend·NP. The seed uses
// blend 0.5 (N = (N+NP)·0.5); blend 1 takes NP alone. Range [0, 1].
[[nodiscard]] Polyline stretchLength(const Skeleton& skeleton, const Polyline& newAxis, const Polyline& current,
                                     double blend = 0.5);

struct Rectified {
  Polyline outline;
  int loopsCut = 0;  // how many crossings were resolved
};
// Rectify: where fan leaves overlapped (the inside of a sharp bend), the
// contour crosses itself in a small loop. Each crossing of two edges whose
// loop holds at most maxLoopFraction of the contour's points is cut at the
// crossing point: the loop's points are replaced by that point. Larger
// loops are left alone. The seed states the goal but no method (§3.4,
// "Rectify"); this is Bifa's reading. Without a cut the contour comes back
// point for point; with cuts the surviving points keep their order.
[[nodiscard]] Rectified rectify(const Polyline& contour, double maxLoopFraction = 0.25);

struct DeformOptions {
  bool fan = true;               // run joint fanning
  bool stretch = true;           // run length stretch
  double stretchBlend = 0.5;     // stretchLength's blend; 0.5 as the seed
  bool rectify = true;           // run rectify
  double maxLoopFraction = 0.25; // rectify's largest loop, as a fraction of the contour's points
};

struct Deformation {
  Polyline outline;  // N; empty when there are errors
  int loopsCut = 0;
  Diagnostics diagnostics;
  [[nodiscard]] bool ok() const { return !hasErrors(diagnostics); }
};

// The four stages in order (seed 001 §3.4). Errors: shapes.axis-size-mismatch
// (newAxis.size() != skeleton.axis.size()), shapes.non-finite (newAxis has a
// NaN or infinite coordinate), shapes.empty-skeleton.
[[nodiscard]] Deformation deform(const Skeleton& skeleton, const Polyline& newAxis, const DeformOptions& options = {});

}  // namespace bifa::shapes
