#include "bifa/shapes/transfer.h"

#include "bifa/geometry/raster.h"
#include "plane_p.h"

#include <algorithm>
#include <string>

namespace bifa::shapes {

using namespace detail;

namespace {

Diagnostic error(std::string code, std::string message) {
  return {Severity::Error, std::move(code), std::move(message), {}};
}

bool selfIntersects(const Polyline& ring) {
  const std::size_t n = ring.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // the two edges at point 0
      if (segmentsCross(ring[i], ring[(i + 1) % n], ring[j], ring[(j + 1) % n])) return true;
    }
  return false;
}

}  // namespace

Diagnostics checkSample(const SampleStroke& sample) {
  Diagnostics d;
  const auto allFinite = [](const Polyline& l) { return std::all_of(l.begin(), l.end(), finite); };
  if (!allFinite(sample.outline) || !allFinite(sample.axis)) {
    d.push_back(error("shapes.non-finite", "the sample's outline or axis has a NaN or infinite coordinate"));
    return d;
  }
  const Polyline outline = cleanContour(sample.outline);
  const Polyline axis = geometry::dedupe(sample.axis);
  if (outline.size() < 3)
    d.push_back(error("shapes.outline-too-small", "the sample's outline has fewer than 3 distinct points"));
  else if (std::abs(signedArea(outline)) < 1e-9)
    d.push_back(error("shapes.degenerate-outline", "the sample's outline encloses no area"));
  else if (selfIntersects(outline))
    d.push_back(error("shapes.self-intersecting-outline",
                      "the sample's outline crosses itself; a skeletal representation needs a simple contour"));
  if (axis.size() < 2 || geometry::length(axis) <= 1e-9)
    d.push_back(error("shapes.degenerate-axis", "the sample's axis has fewer than 2 distinct points or no length"));
  if (hasErrors(d)) return d;

  // The axis should run inside the stroke (it is the stroke's central axis,
  // seed 001 §3.3); test 32 points spread along it.
  const Polyline probe = geometry::resample(axis, 32);
  const std::vector<Polyline> rings{outline};
  int outside = 0;
  for (const Point& p : probe) outside += geometry::windingNumber(p, rings) == 0;
  if (outside * 2 > int(probe.size()))
    d.push_back(error("shapes.axis-outside-outline", std::to_string(outside) +
                                                         " of 32 points along the axis lie outside the outline"));
  else if (outside > 0)
    d.push_back({Severity::Warning, "shapes.axis-leaves-outline",
                 std::to_string(outside) + " of 32 points along the axis lie outside the outline", {}});
  return d;
}

Transfer transferStroke(const SampleStroke& sample, const Polyline& trajectory, const TransferOptions& options) {
  Transfer t;
  t.diagnostics = checkSample(sample);
  if (!std::all_of(trajectory.begin(), trajectory.end(), finite))
    t.diagnostics.push_back(error("shapes.non-finite", "the trajectory has a NaN or infinite coordinate"));
  else if (geometry::dedupe(trajectory).size() < 2 || geometry::length(trajectory) <= 1e-9)
    t.diagnostics.push_back(
        error("shapes.degenerate-trajectory", "the trajectory has fewer than 2 distinct points or no length"));
  if (!(options.thicknessScale > 0.0 && options.thicknessScale <= 100.0))
    t.diagnostics.push_back(error("shapes.bad-option", "thicknessScale must lie in (0, 100]"));
  if (!t.ok()) return t;

  // Step 1, thinning (§3.7): the sample's central axis is given with it. Its
  // scale before deformation sets the thickness (§3.7, Figure 31).
  Polyline outline = cleanContour(sample.outline);
  Polyline axis = geometry::dedupe(sample.axis);
  if (options.thicknessScale != 1.0) {
    const Point centre = geometry::pointAt(axis, 0.5 * geometry::length(axis));
    for (Point& p : outline) p = centre + (p - centre) * options.thicknessScale;
    for (Point& p : axis) p = centre + (p - centre) * options.thicknessScale;
  }
  // Step 2, correspondence (§3.5): a is the sample's axis, b the trajectory,
  // both resampled so that a[k] corresponds to b[k].
  t.correspondence = correspond(axis, trajectory, options.correspondence);
  t.diagnostics.insert(t.diagnostics.end(), t.correspondence.diagnostics.begin(), t.correspondence.diagnostics.end());
  if (!t.ok()) return t;
  // Step 3, the skeletal representation (§3.4) on the corresponded axis.
  SkeletonBuild built = buildSkeleton(outline, t.correspondence.a);
  t.diagnostics.insert(t.diagnostics.end(), built.diagnostics.begin(), built.diagnostics.end());
  if (!built.ok()) return t;
  t.skeleton = std::move(built.skeleton);
  // Step 4, deformation (§3.4) with the trajectory as the new backbone.
  Deformation d = deform(t.skeleton, t.correspondence.b, options.deform);
  t.diagnostics.insert(t.diagnostics.end(), d.diagnostics.begin(), d.diagnostics.end());
  if (!d.ok()) return t;
  t.outline = std::move(d.outline);
  t.loopsCut = d.loopsCut;
  return t;
}

}  // namespace bifa::shapes
