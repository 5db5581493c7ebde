#pragma once
// Phase 1 internals that reuse measured segment lengths (arc_p.h) and the
// caller's scratch buffers, for Analyzer. Each returns exactly what the
// public function of the same name (segmentation.h, stroke_model.h) returns:
// those are thin wrappers over these.
#include "bifa/engine/segmentation.h"
#include "bifa/engine/stroke_model.h"

#include <span>
#include <vector>

namespace bifa::engine::detail {

// The most corners chooseCorners can pick: no name has more than 5 segments.
inline constexpr int kMaxCorners = 4;

// strokeGeometry(cleaned); seg are cleaned's measured segments, length their
// sum. cosTurn is scratch (any contents; resized).
void strokeGeometryMeasured(std::span<const geometry::Point> cleaned, std::span<const double> seg, double length,
                            StrokeGeometry& g, std::vector<double>& cosTurn);
// chooseCorners(g, minSegments, maxSegments) into out[0, count), returns
// count (<= kMaxCorners when maxSegments <= 5). byStrength is scratch.
int chooseCornersInto(const StrokeGeometry& g, int minSegments, int maxSegments, std::vector<Corner>& byStrength,
                      int* out);
// segmentShape(segment); seg are its measured segments.
SegmentShape segmentShapeMeasured(std::span<const geometry::Point> segment, std::span<const double> seg);
// codesForName(name, shapes) into out[0, shapes.size()).
void codesForNameInto(StrokeClass name, std::span<const SegmentShape> shapes, SegmentCode* out);
// strokeFeatures(points, context); seg are points' measured segments, length
// their sum, box = geometry::bounds(points).
FeatureVector strokeFeaturesMeasured(std::span<const geometry::Point> points, std::span<const double> seg,
                                     double length, const geometry::Box& box, const StrokeContext& context);

}  // namespace bifa::engine::detail
