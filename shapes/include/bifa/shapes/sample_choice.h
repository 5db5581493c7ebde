#pragma once
// Choosing a sample stroke for a trajectory by shape (issue 17: "the sample
// is chosen by the trajectory's shape"). The measure is stated simply: the
// mean distance between corresponding points (correspond(), seed 001 §3.5)
// of the sample's axis and the trajectory once their centroids coincide,
// over the trajectory's length. It sees axes and trajectories only.
#include "bifa/geometry/diagnostic.h"
#include "bifa/shapes/correspondence.h"
#include "bifa/shapes/transfer.h"

#include <limits>
#include <vector>

namespace bifa::shapes {

struct AxisDistance {
  double value = std::numeric_limits<double>::infinity();  // dimensionless, >= 0; 0 = congruent up to translation
  Diagnostics diagnostics;                                 // correspond()'s
  [[nodiscard]] bool ok() const { return !hasErrors(diagnostics); }
};
[[nodiscard]] AxisDistance axisDistance(const Polyline& axis, const Polyline& trajectory,
                                        const CorrespondenceOptions& options = {});

struct SampleChoice {
  int index = -1;  // into the candidates; -1 when none is usable
  double distance = std::numeric_limits<double>::infinity();
};
// The candidate with the smallest axisDistance (ties to the lower index).
// Candidates whose axis cannot be corresponded are passed over; the caller
// is expected to have checked the samples (checkSample) when it loaded them.
[[nodiscard]] SampleChoice chooseSample(const std::vector<SampleStroke>& candidates, const Polyline& trajectory,
                                        const CorrespondenceOptions& options = {});

}  // namespace bifa::shapes
