#include "bifa/shapes/sample_choice.h"

#include <glm/geometric.hpp>

namespace bifa::shapes {

AxisDistance axisDistance(const Polyline& axis, const Polyline& trajectory, const CorrespondenceOptions& options) {
  AxisDistance d;
  const Correspondence c = correspond(axis, trajectory, options);
  d.diagnostics = c.diagnostics;
  if (!c.ok()) return d;
  // Translation does not matter to the deformation (seed 001 §3.7), length
  // and turning do: compare the corresponded points with the centroids
  // made to coincide.
  Point ca{0, 0}, cb{0, 0};
  for (std::size_t k = 0; k < c.a.size(); ++k) {
    ca += c.a[k];
    cb += c.b[k];
  }
  const Point shift = (cb - ca) / double(c.a.size());
  double sum = 0;
  for (std::size_t k = 0; k < c.a.size(); ++k) sum += glm::distance(c.a[k] + shift, c.b[k]);
  d.value = sum / double(c.a.size()) / geometry::length(c.b);
  return d;
}

SampleChoice chooseSample(const std::vector<SampleStroke>& candidates, const Polyline& trajectory,
                          const CorrespondenceOptions& options) {
  SampleChoice best;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const AxisDistance d = axisDistance(candidates[i].axis, trajectory, options);
    if (d.ok() && d.value < best.distance) best = {int(i), d.value};
  }
  return best;
}

}  // namespace bifa::shapes
