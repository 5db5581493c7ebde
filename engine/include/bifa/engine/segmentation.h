#pragma once
// Phase 1 internals that are useful on their own: corner detection, the
// seed's direction graph (seed 000 §4.3.1, Figure 4.6) for one simple
// segment, the mapping from standard names to expected segment codes, and
// the hand-rule namer (the explainable baseline). See docs/phase1.md.
#include "bifa/engine/codes.h"
#include "bifa/engine/stroke_names.h"
#include "bifa/geometry/polyline.h"

#include <string>
#include <vector>

namespace bifa::engine {

struct Corner {
  int index = 0;      // into StrokeGeometry::points
  double turn = 0;    // turning angle, degrees (0 = straight, 180 = reversal)
};

// A cleaned trajectory resampled at a fixed arc step, with its corner candidates.
struct StrokeGeometry {
  geometry::Polyline points;     // resampled, kStep apart
  std::vector<Corner> corners;   // local maxima of turning, by index, turn >= kMinCandidateTurn
  double length = 0;
};

inline constexpr double kStep = 2.0;             // px between resampled points
inline constexpr double kCornerTurn = 50.0;      // a candidate this sharp is a corner
inline constexpr double kMinCandidateTurn = 20.0;

StrokeGeometry strokeGeometry(const geometry::Polyline& cleaned);

// Chooses the corners that split the stroke into [minSegments, maxSegments]
// pieces: the corners at least kCornerTurn sharp, then trimmed to the
// strongest or topped up with the next strongest candidates. Sorted by index.
[[nodiscard]] std::vector<int> chooseCorners(const StrokeGeometry& g, int minSegments, int maxSegments);
// Cuts the resampled points at the corner indices (the corner point is shared).
[[nodiscard]] std::vector<geometry::Polyline> splitAt(const geometry::Polyline& points, const std::vector<int>& corners);

// Measures the direction graph uses: chord angle (degrees, y up, from the
// +x axis), chord length, deviation (max distance from chord / chord length),
// and the travel directions of the first and last 20% (degrees, y up).
struct SegmentShape {
  double angle = 0, chord = 0, deviation = 0, startAngle = 0, endAngle = 0, length = 0;
};
SegmentShape segmentShape(const geometry::Polyline& segment);
// The direction graph: rings E (short) < F (medium) < long, slope sectors,
// then deviation inside the overlapping long sectors.
SegmentCode classifySegment(const SegmentShape& shape);
inline SegmentCode classifySegment(const geometry::Polyline& s) { return classifySegment(segmentShape(s)); }

// How many simple segments a standard stroke has, e.g. 横折钩 -> [3, 3],
// 竖弯 -> [1, 2] (one rounded B2, or B1 then A1).
struct SegmentRange { int min = 1, max = 1; };
SegmentRange segmentRange(StrokeClass name);
// Expected segment families, e.g. 横折钩 -> "H V|L K" (docs/phase1.md).
[[nodiscard]] std::string expectedCodes(StrokeClass name);
// The codes of a named stroke's segments: the name fixes each segment's
// family (横, 竖, 撇, 钩, ...), the direction graph chooses among a
// position's alternatives, and length and deviation choose the code.
[[nodiscard]] std::vector<SegmentCode> codesForName(StrokeClass name, const std::vector<SegmentShape>& shapes);

// The hand-rule namer: natural corners, codes by the direction graph, then
// the name from the code pattern. Explainable, no learning.
StrokeClass nameByRules(const StrokeGeometry& g);

}  // namespace bifa::engine
