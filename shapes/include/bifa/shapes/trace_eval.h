#pragma once
// Scoring traced strokes against reference strokes (issue 16, "Measured on
// real data"; seed 001 §6.2), one home for the figures of `bifa eval trace`
// and the tests. The scorer is given the reference; the tracer never is.
//
//   matching    traced strokes and reference strokes are paired one to
//               one by the Hungarian method on the Chamfer distance
//               between traced axis and reference median; the smaller side
//               is matched whole, the rest of the larger side is left over
//   Chamfer     symmetric mean distance of two polylines, each resampled to
//               `samples` points: (mean over a of d(a, B) + mean over b of
//               d(b, A)) / 2, px
//   IoU         of the traced stroke's outline and the matched reference
//               outline, both filled into the image's raster (4x4 samples)
//   order       a character is in order when its counts are equal and the
//               matched reference indices rise in traced (writing) order;
//               pair by pair, the share of matched stroke pairs whose
//               references rise
//   baseline    Zhang-Suen thinning (Zhang and Suen 1984) of each traced
//               stroke's filled outline, scored by the Chamfer distance of
//               its skeleton pixels to the matched median: the seed's
//               morphological comparison (Figures 14, 19, 20, 37). It is a
//               reference implementation for the evaluation, not a tracer.
//               For a like-for-like figure the traced axis is also scored
//               that way, as its points one px apart.
//   degrade     a "scan" made from a clean glyph: a slight rotation, a
//               Gaussian blur, seeded noise and JPEG-like 8x8 DCT
//               quantisation, in that order; deterministic for a seed.
//
// Frame: image pixels, y down (as vectorize.h). Reference strokes are given
// in that frame by the caller (this library does not read the corpus).
#include "bifa/geometry/polyline.h"
#include "bifa/geometry/raster.h"
#include "bifa/shapes/trace.h"

#include <cstdint>
#include <map>
#include <vector>

namespace bifa::shapes {

// Optimal assignment minimising the total cost (Kuhn-Munkres with
// potentials, O(n^2 m)). `cost` is rows x cols, any shape, every row the
// same length, finite values. Returns for each row its column, or -1 for
// rows left over when rows > cols. An empty matrix gives an empty result.
[[nodiscard]] std::vector<int> minCostAssignment(const std::vector<std::vector<double>>& cost);

// Chamfer distance of two polylines as above, px. Either with fewer than
// two points: kNoDistance.
inline constexpr double kNoDistance = 1e9;
[[nodiscard]] double chamferDistance(const geometry::Polyline& a, const geometry::Polyline& b, int samples = 32);
// The same with `a` a set of points (skeleton pixel centres) used as they
// are, and d(b, A) the distance to the nearest point. Empty `a` or `b`
// with fewer than two points: kNoDistance.
[[nodiscard]] double pointSetChamferDistance(const std::vector<geometry::Point>& a, const geometry::Polyline& b,
                                             int samples = 32);

// Zhang-Suen thinning of the mask value >= threshold: 255 on the skeleton
// (8-connected, one pixel wide on straight runs), 0 elsewhere. The border
// row and column of the image are never skeleton.
[[nodiscard]] geometry::GreyImage zhangSuenThinning(const geometry::GreyImage& image, std::uint8_t threshold = 128);
// The centres (x + 0.5, y + 0.5) of the pixels with value >= threshold, row by row.
[[nodiscard]] std::vector<geometry::Point> pixelCentres(const geometry::GreyImage& image, std::uint8_t threshold = 128);

struct ReferenceStroke {
  geometry::Polyline median;               // in writing direction, px
  std::vector<geometry::Polyline> outline; // closed polygons, px
};

struct TraceScoreOptions {
  int samples = 32;                   // resampling of the Chamfer distance
  bool morphologicalBaseline = true;  // also score Zhang-Suen skeletons
};

// One character's score. Per traced stroke (in writing order): the matched
// reference index or -1, and for matched strokes the figures (unmatched:
// kNoDistance, 0).
struct CharacterTraceScore {
  int traced = 0;
  int reference = 0;
  std::vector<int> referenceOf;
  std::vector<double> chamfer;        // axis to median, px
  std::vector<double> iou;            // outline to reference outline
  std::vector<double> zhangSuen;      // Zhang-Suen skeleton to median, px (empty without the baseline)
  std::vector<double> axisPoints;     // the axis sampled every px, scored as the skeleton is (likewise)
  bool inOrder = false;               // counts equal and referenceOf rising
  long orderPairs = 0, orderPairsRight = 0;
};

// Scores `strokes` (a Trace's, in writing order) against `reference` in a
// width x height image. Never throws; strokes without an axis still get
// matched (at kNoDistance cost) so the counts stay honest.
[[nodiscard]] CharacterTraceScore scoreTrace(const std::vector<TracedStroke>& strokes,
                                             const std::vector<ReferenceStroke>& reference, int width, int height,
                                             const TraceScoreOptions& options = {});

// The sums over characters and the five figures of issue 16 (phase 1 is
// counted by the caller, which owns the analyzer).
struct TraceEvaluation {
  long characters = 0, equal = 0, fewer = 0, more = 0, inOrder = 0;
  long pairs = 0, zhangSuenPairs = 0;
  double chamferSum = 0.0, iouSum = 0.0, zhangSuenSum = 0.0, axisPointsSum = 0.0;
  long orderPairs = 0, orderPairsRight = 0;
  std::map<int, long> countError;  // traced - reference, clamped to +-5

  void add(const CharacterTraceScore& score);
  [[nodiscard]] double countShare() const { return characters ? double(equal) / double(characters) : 0.0; }
  [[nodiscard]] double meanChamfer() const { return pairs ? chamferSum / double(pairs) : 0.0; }
  [[nodiscard]] double meanIou() const { return pairs ? iouSum / double(pairs) : 0.0; }
  [[nodiscard]] double meanZhangSuen() const { return zhangSuenPairs ? zhangSuenSum / double(zhangSuenPairs) : 0.0; }
  // The contour-pair axes under the skeleton's measure, over the same strokes.
  [[nodiscard]] double meanAxisPoints() const { return zhangSuenPairs ? axisPointsSum / double(zhangSuenPairs) : 0.0; }
  [[nodiscard]] double orderShare() const { return equal ? double(inOrder) / double(equal) : 0.0; }
  [[nodiscard]] double pairOrderShare() const {
    return orderPairs ? double(orderPairsRight) / double(orderPairs) : 0.0;
  }
};

// Degraded scans. Defaults:
//   rotationDegrees  2.0   about the image centre, anticlockwise on screen for > 0
//   blurSigma        1.0   Gaussian blur, px (0: none)
//   noiseSigma       12    additive Gaussian noise, grey levels (0: none)
//   jpegQuality      50    JPEG-like: 8x8 DCT, the JPEG luminance table
//                          scaled by the IJG quality rule, rounded (0: none)
//   seed             1     of the noise
struct DegradeOptions {
  double rotationDegrees = 2.0;
  double blurSigma = 1.0;
  double noiseSigma = 12.0;
  int jpegQuality = 50;
  std::uint64_t seed = 1;
};

// The degraded image (same size) of `image` (0 = paper, 255 = ink).
[[nodiscard]] geometry::GreyImage degradeScan(const geometry::GreyImage& image, const DegradeOptions& options);
// Where a point of the clean image lies in the degraded one (the rotation
// only): apply it to reference strokes to score in the scan's frame.
[[nodiscard]] geometry::Point degradedPoint(geometry::Point p, int width, int height, const DegradeOptions& options);

}  // namespace bifa::shapes
