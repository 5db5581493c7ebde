#pragma once
// Stage A, step 4 of seed 001 §2.3: thinning by contour pairing (§3.3).
// Points of a stroke's contour are paired across the stroke, and the
// midpoints of the pairs form its central axis, the best guess of the
// brush's trajectory. A pair (A, B) has velocities in opposite directions
// and minimises the weighted sum of
//   (1) the section line's length |D| = |A - B|, over the stroke thickness;
//   (2) the angle difference |angle(v_b) + angle(v_a)|, i.e. how far v_b is
//       from -v_a, radians;
//   (3) |angle(-D) - angle(v_a) - 90| + |angle(D) - angle(v_b) - 90|, how far
//       the section line is from perpendicular to both velocities, radians.
// The first pair is the best over the whole contour; from it the pairing
// walks towards both ends of the stroke, each next pair searched within
// reach x |D| along the contour ahead of A and behind B (the seed's πD for a
// round joint), at least one of them advancing, until no valid pair is
// left. (The search looks within a quarter of |D| first and over the full
// reach only when that finds no valid pair; the first pair is found on a
// grid of a quarter thickness, then refined.) Each end of the axis is then carried to the middle of the contour
// left between the last pair's points, the stroke's tip.
//
// Frame as in vectorize.h (pixels, y down, outer contour clockwise).
#include "bifa/geometry/diagnostic.h"
#include "bifa/geometry/polyline.h"
#include "bifa/shapes/vectorize.h"

#include <vector>

namespace bifa::shapes {

// Parameters, with their defaults:
//   spacing              1.0   contour resampling step, px
//   lengthWeight         1.0   weight of criterion (1)
//   angleWeight          1.0   weight of criterion (2)
//   perpendicularWeight  1.0   weight of criterion (3)
//   maxOpposition        60    a pair's velocities are at most this far
//                              from opposite, degrees
//   maxSkew              60    the section line is at most this far from
//                              perpendicular to either velocity, degrees
//   reach                3.1416  search distance along the contour, x |D|
//   maxPairs             2e7   pairs the walks may score in all; past it the
//                              axis is what was found ("thin.work-limit").
//                              Every 4th TRAIN glyph at 256 px takes 1.6e4
//                              pairs (median), 7.0e4 at most, all its strokes
//                              together (bifa eval trace prints it); a section
//                              hundreds of px long, which no stroke has,
//                              would take minutes
struct ThinOptions {
  double spacing = 1.0;
  double lengthWeight = 1.0;
  double angleWeight = 1.0;
  double perpendicularWeight = 1.0;
  double maxOpposition = 60.0;
  double maxSkew = 60.0;
  double reach = 3.14159265358979323846;
  double maxPairs = 2e7;
};

// One pair: the section line from A to B across the stroke.
struct SectionLine {
  geometry::Point a{};
  geometry::Point b{};
};

struct CentralAxis {
  geometry::Polyline axis;             // from one end of the stroke to the other; its direction is arbitrary
  std::vector<double> widths;          // |D| at each axis point (0 at the two tips)
  std::vector<SectionLine> sections;   // the pairs, in axis order
  int firstPair = -1;                  // index in `sections` of the initial pair
  double pairsScored = 0.0;            // by the walks (ThinOptions::maxPairs)
  Diagnostics diagnostics;
  [[nodiscard]] bool ok() const { return !hasErrors(diagnostics); }
};

// The longest contour centralAxis takes, in samples (its length / spacing):
// 100 times the perimeter of a 1000 px character's ink, far beyond any stroke.
inline constexpr long kMaxThinSamples = 1L << 18;

// The central axis of one stroke (its outer contour; holes are ignored).
// Errors: "thin.bad-option", "thin.degenerate" (under 3 points or no area),
// "thin.too-long" (a contour over kMaxThinSamples samples: refused before
// it is resampled); Warning "thin.work-limit" (the walks reached maxPairs);
// Warning "thin.no-pair" when no two contour points can be paired (a blob
// with no sides): the axis is then the stroke's centroid alone.
[[nodiscard]] CentralAxis centralAxis(const Shape& stroke, const ThinOptions& options = {});

}  // namespace bifa::shapes
