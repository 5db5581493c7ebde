#pragma once
// Component profiles and their similarity (seed 001 §3.6, §4.4): what the
// data-driven stylizer matches an input curve by.
//
// A character's curves (trajectories, or a library character's axes) are
// analysed together: each curve gets a profile of its own shape (the
// characteristic polyline of §3.5, its bounds, whether it is a dot, hooks
// at its ends) and of its interactions (joins at its ends, where it crosses
// the other curves of its group, where the other dots lie). A group is the
// set of curves linked by intersections (seed §2.1, "A group consists of
// all curves that intersect each other").
//
// Frame: the caller's (Bifa's 400 x 400 copybook frame, y down); every
// profile is in that frame divided by ComponentOptions::frameSize, so
// positions and lengths are in [0, 1] for a curve inside the frame (seed
// §4.3: "All shapes were resized to fit within the {0..1} bounding box").
// Angles are radians from +x towards +y. Everything is deterministic.
//
// Honesty rule: a profile is computed from the curves alone; nothing here
// knows which character they draw.
#include "bifa/geometry/diagnostic.h"
#include "bifa/geometry/polyline.h"
#include "bifa/shapes/correspondence.h"

#include <array>
#include <vector>

namespace bifa::shapes {

// One crossing of this curve's characteristic polyline with another's
// (seed §3.6 "Intersects"). Each polyline is extended at both ends by
// ComponentOptions::extendFraction of its length, so a stroke that stops
// at another (a T) still meets it: a or b then lies a little outside [0, 1]
// ("intersections out of the polyline itself are also considered").
struct Intersection {
  double a = 0.0;      // normalised path length on this curve (its characteristic polyline)
  double b = 0.0;      // the same on the other curve
  Point at{0.0, 0.0};  // where, normalised frame; for drawing only, not matched
  double angle = 0.0;  // included angle of the two directions there, [0, π]
  int other = 0;       // index of the other curve in the character
};

// Another dot of the same character (seed §3.6 "Other dots"), for dots only.
struct OtherDot {
  Point offset{0.0, 0.0};  // the other dot's bounds centre minus this one's, normalised frame
  int other = 0;           // its index in the character
};

// The component profile of one curve (seed §3.6 "Component representation").
struct ComponentProfile {
  Polyline polyline;               // the characteristic polyline (simplify(), §3.5), normalised frame
  std::vector<Feature> features;   // its points' l, θ, ∇θ on the curve (correspondence.h)
  double length = 0.0;             // the curve's arc length, normalised frame
  std::array<bool, 2> join{};      // start, end: within joinDistance of another curve's end
  std::array<bool, 2> hook{};      // start, end: a short sharp turn ending the polyline
  bool dot = false;                // a short curve: length < dotLength
  std::vector<Intersection> intersects;  // sorted by a
  std::vector<OtherDot> otherDots;       // for a dot: the other dots of the character, by index
  geometry::Box bound;             // of the curve, normalised frame
  int group = 0;                   // the curves linked by intersections share a group (0, 1, ... by first curve)
  bool valid = false;              // false: the curve was degenerate (see analyzeComponents)
};

// Defaults, each in the normalised frame unless stated:
//   frameSize       400    the caller's frame side (px); profiles are divided by it
//   simplify        §3.5's lower sampling (π/4) and corner merging (0.04)
//   joinDistance    0.04   two curve ends this close join (16 px of 400)
//   hookFraction    0.25   an end segment of the polyline shorter than this share of the curve ...
//   hookAngle       π/3    ... that turns at least this much from its neighbour is a hook
//   dotLength       0.10   a curve shorter than this is a dot (40 px of 400)
//   extendFraction  0.10   polylines are extended by this share of their length at each end for intersections
// The seed gives none of these numbers; they are Bifa's (docs/shapes.md).
struct ComponentOptions {
  double frameSize = 400.0;
  SimplifyOptions simplify;
  double joinDistance = 0.04;
  double hookFraction = 0.25;
  double hookAngle = 3.14159265358979323846 / 3.0;
  double dotLength = 0.10;
  double extendFraction = 0.10;
};

struct ComponentAnalysis {
  std::vector<ComponentProfile> profiles;  // one per input curve, same order
  int groups = 0;
  Diagnostics diagnostics;  // per bad curve: shapes.non-finite or shapes.degenerate-curve (path "curves[i]")
};

// Profiles of a character's curves (seed §3.6 "Component analysis"). A curve
// with a non-finite coordinate or fewer than 2 distinct points gets an
// Error and an invalid profile (its own group, no interactions); the others
// are still analysed (partial success). Any number of points is accepted:
// a curve is cleaned of repeated points, and only its characteristic
// polyline takes part in the O(n²) tests between curves.
[[nodiscard]] ComponentAnalysis analyzeComponents(const std::vector<Polyline>& curves,
                                                  const ComponentOptions& options = {});

// The weights of the similarity's terms (seed §3.6 "Weighted sum": "the
// exact weightings vary according to the style of illustration and unit of
// measurement"). Defaults are Bifa's, set before measuring and checked on
// TRAIN (docs/shapes.md, "Choices checked on TRAIN").
struct SimilarityWeights {
  double correspondence = 1.0;     // the §3.5 matching cost of the mutual pairs
  double unmatchedPoint = 1.0;     // per characteristic point left unmatched (either side)
  double intersects = 1.0;         // the Hungarian cost of the intersections
  double unmatchedIntersect = 1.5; // per intersection left unmatched (either side)
  double otherDots = 1.0;          // the Hungarian cost of the other dots
  double unmatchedDot = 1.0;       // per other dot left unmatched
  double aspect = 2.0;             // |Δ atan(width / height)|, radians
  double area = 20.0;              // |Δ width·height|, normalised frame
  double length = 4.0;             // |Δ length|, normalised frame (Bifa's addition: transfer keeps a sample's width, so size matters)
  double dot = 3.0;                // dot on one side only
  double join = 0.5;               // per end joined on one side only
  double hook = 1.0;               // per end hooked on one side only
};

// The terms of one comparison, each already weighted; total is their sum.
struct Similarity {
  double correspondence = 0.0, intersects = 0.0, otherDots = 0.0, bound = 0.0, length = 0.0, flags = 0.0;
  double total = 0.0;  // >= 0; 0 for two equal profiles
};

// The distance of a query profile `a` to a library profile `b` (seed §3.6
// "Component similarity"); lower is more similar, 0 for equal profiles.
// Every term but the correspondence's mutual pairs is symmetric in a and b
// (the intersections' weight w is taken at the mean of the two positions).
// Either profile invalid: total = +infinity.
[[nodiscard]] Similarity componentDistance(const ComponentProfile& a, const ComponentProfile& b,
                                           const SimilarityWeights& weights = {});

// The intersection weight w(x) of §3.6: a bell with its peak (about 1.0) at
// x = 0.5, so intersections in the middle of a curve count most.
[[nodiscard]] double intersectionWeight(double x);

// Optimal assignment cost of two sets (§4.4, the Hungarian method of
// trace_eval.h's minCostAssignment): the least sum of cost(i, j) over a
// one-to-one matching of the smaller set into the larger, plus
// `unmatchedPenalty` for each element of the larger set left over. Two empty
// sets cost 0. `cost` is rows x cols.
[[nodiscard]] double assignmentCost(const std::vector<std::vector<double>>& cost, int rows, int cols,
                                    double unmatchedPenalty);

}  // namespace bifa::shapes
