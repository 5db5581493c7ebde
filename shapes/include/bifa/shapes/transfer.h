#pragma once
// Stroke transfer (seed 001 §3.7): a sample stroke's shape carried onto a
// new trajectory. Four steps: thin the sample (here its axis is given with
// it, as hanzi-writer-data's median or a traced axis), find the
// correspondence between that axis and the trajectory (§3.5), build the
// skeletal representation on the corresponded axis (§3.4) and deform it
// with the trajectory as the new backbone (§3.4).
//
// Honesty rule: transfer sees only the sample's outline and axis and the
// target trajectory, never which character either came from.
#include "bifa/geometry/diagnostic.h"
#include "bifa/shapes/correspondence.h"
#include "bifa/shapes/deform.h"
#include "bifa/shapes/skeleton.h"

namespace bifa::shapes {

// A sample stroke: one closed outline and its central axis, in writing
// order, in the same frame as the trajectories it will be put on.
struct SampleStroke {
  Polyline outline;  // closed, the closing edge implied (a repeated first point is accepted)
  Polyline axis;     // >= 2 distinct points, inside the outline
};

// Checks a sample before use. Errors: shapes.non-finite,
// shapes.outline-too-small, shapes.degenerate-outline (zero area),
// shapes.self-intersecting-outline (two edges that do not share a point
// cross), shapes.degenerate-axis (fewer than 2 distinct points or no
// length), shapes.axis-outside-outline (fewer than half of 32 points spread
// evenly along the axis lie inside). Warning: shapes.axis-leaves-outline
// (some but at most half of those points lie outside; an axis end that pokes
// out a little is common in the corpus and is accepted).
[[nodiscard]] Diagnostics checkSample(const SampleStroke& sample);

struct TransferOptions {
  CorrespondenceOptions correspondence;
  DeformOptions deform;
  // The sample and its axis are scaled by this about the axis's midpoint
  // before deformation (seed 001 §3.7: "the thickness of the output stroke
  // can be effectively controlled"). The length follows the trajectory, so
  // the factor sets the width (and the caps). Range (0, 100].
  double thicknessScale = 1.0;
};

struct Transfer {
  Polyline outline;               // the deformed stroke, closed (closing edge implied); empty on errors
  Correspondence correspondence;  // a = the sample's axis resampled, b = the trajectory resampled
  Skeleton skeleton;              // of the (scaled) sample on correspondence.a
  int loopsCut = 0;               // rectify's cuts
  Diagnostics diagnostics;        // checkSample's, then the trajectory's, then the steps'
  [[nodiscard]] bool ok() const { return !hasErrors(diagnostics); }
};

// Transfers the sample onto the trajectory (an open polyline in writing
// order). Errors: everything checkSample reports, shapes.degenerate-trajectory
// (fewer than 2 distinct points or no length; a 2-point trajectory is a
// straight stroke and is fine), shapes.non-finite, shapes.bad-option (a
// thicknessScale out of range). On error the outline is empty. Any length
// of trajectory is accepted: the correspondence resamples it to
// options.correspondence.samples points, so a 10,000-point trajectory costs
// a linear pass more than a 10-point one. The sample's outline costs O(T²)
// in its T points (the self-intersection check and the visibility tests);
// a TRAIN stroke of the corpus (35 points) transfers in about 0.06 ms.
[[nodiscard]] Transfer transferStroke(const SampleStroke& sample, const Polyline& trajectory,
                                      const TransferOptions& options = {});

}  // namespace bifa::shapes
