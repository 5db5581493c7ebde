#pragma once
// What a segment's neighbours in its character say about its width, read
// off the trajectories alone (never the outline, never the character's
// identity): the free room beside it and the gaps left by other strokes'
// ends that touch it. Fitted packs weigh these with a range's context
// slopes (ProfileRange::byRoomRight, byRoomLeft, byTouchGap, whenTouched;
// see adapted()). Seed 000 §4.3.2.1 describes strokes by their relations
// (the HEAD / TAIL touches of the attribute set); docs/rendering.md says
// how the fit uses these, and README's figures table what they bring.
//
// Frame: the 400 frame, y down, as profile.h.
#include "bifa/brush/profile.h"
#include "bifa/brush/render.h"
#include "bifa/geometry/polyline.h"

#include <span>
#include <vector>

namespace bifa::brush {

using geometry::Polyline;

// An end of another stroke touches a segment when it lies this close to it (px).
inline constexpr double kTouchGapTolerance = 14.0;
// A touch this far along the segment from a knot (px) still speaks for the
// knot; farther, the knot takes the median gap of all touches on the segment.
inline constexpr double kTouchGapReach = 30.0;

// Another segment of the character, as the context sees it. `trajectory`
// must outlive the call.
struct Neighbour {
  const Polyline* trajectory = nullptr;
  bool freeStart = true;  // its ends that are real stroke ends (not joined)
  bool freeEnd = true;
};

// The unit travel direction at arc length s of a line `length` px long:
// P(s + 3) - P(s - 3), clamped to the line (as footprintAt's default
// window); (1, 0) where the line has no length there.
geometry::Point travelDirection(const Polyline& line, double s, double length);

// Arc fractions (0..1) of a profile's knots on a segment of `length` px: the
// range midpoints after end anchoring (anchoredPercent), one per range.
[[nodiscard]] std::vector<double> knotFractions(const StrokeProfile& profile, double length);

// The context of `trajectory` at each fraction in `fractions`, against the
// segments of the character's other trajectories. The rays are pruned by
// bounding boxes of runs of the neighbours' edges; the result is the same as
// knotContextsReference's.
[[nodiscard]] std::vector<KnotContext> knotContexts(const Polyline& trajectory, std::span<const double> fractions,
                                      std::span<const Neighbour> others);

// The same by the plain loops (every knot's rays against every edge of every
// neighbour): the reference knotContexts is tested against.
[[nodiscard]] std::vector<KnotContext> knotContextsReference(const Polyline& trajectory,
                                                             std::span<const double> fractions,
                                                             std::span<const Neighbour> others);

// The contexts of stroke `stroke` of a character for `profile` (one per
// range): its neighbours are the strokes of the other trajectories, where a
// trajectory is a run of strokes chained by joined ends (StrokeInput::start
// / end). Empty when the profile does not use context.
[[nodiscard]] std::vector<KnotContext> strokeContext(const CharacterInput& character, std::size_t stroke,
                                       const StrokeProfile& profile);

}  // namespace bifa::brush
