#pragma once
// Curve correspondence (seed 001 §3.5): pair up the characteristically
// important points of two open curves, in three stages, simplification
// (lower sampling, then corner merging), matching (cost 5·|Δl| + |Δθ| +
// |Δ∇θ|, mutual pairs only) and resampling between the matched pairs.
//
// Curves are open polylines in writing order, in any plane frame. Angles
// are radians from +x towards +y. Every function is deterministic (ties go
// to the lower index).
#include "bifa/geometry/diagnostic.h"
#include "bifa/geometry/polyline.h"

#include <numbers>
#include <vector>

namespace bifa::shapes {

using geometry::Point;
using geometry::Polyline;

struct SimplifyOptions {
  // Lower sampling keeps a point once the direction has turned this much
  // since the last kept point (seed 001 §3.5: π/4).
  double angleThreshold = std::numbers::pi / 4;
  // Corner merging joins two neighbouring kept points that turn the same
  // way and lie closer than this fraction of the curve's length (a "butt
  // corner", Figure 27). 0 turns merging off. The seed gives no distance;
  // 0.04 is measured on TRAIN stroke pairs (transfer_corpus_test: mean IoU
  // 0.831 at 0.04, 0.829 with no merging, 0.822 at 0.08).
  double cornerMergeFraction = 0.04;
};

// Lower sampling: indices into `curve` of the kept points, ascending, the
// two ends always kept. The turning is summed with its sign (the net change
// of direction since the last kept point), so jitter on a straight run
// cancels instead of adding up. Precondition: no consecutive duplicates.
[[nodiscard]] std::vector<int> lowerSample(const Polyline& curve, double angleThreshold = std::numbers::pi / 4);
// Corner merging on lowerSample's output: each qualifying pair becomes the
// one curve point nearest their arc-length midpoint. The ends never merge.
[[nodiscard]] std::vector<int> mergeCorners(const Polyline& curve, const std::vector<int>& kept,
                                            double mergeFraction = 0.04);
// Both passes: the characteristic polyline, as indices into `curve`.
[[nodiscard]] std::vector<int> simplify(const Polyline& curve, const SimplifyOptions& options = {});

// The matching terms of one characteristic point.
struct Feature {
  int index = 0;          // into the curve
  double l = 0.0;         // normalised path length along the curve, [0, 1]
  double theta = 0.0;     // angle of the outgoing segment of the characteristic polyline (incoming at the end), (-π, π]
  double curvature = 0.0; // ∇θ = (θ[i] - θ[i-1]) / |v[i]|, |v| normalised by the curve's length; 0 at the ends
};
[[nodiscard]] std::vector<Feature> features(const Polyline& curve, const std::vector<int>& kept);
// 5·|l_a - l_b| + |θ_a - θ_b| (wrapped to [0, π]) + |∇θ_a - ∇θ_b| (seed 001 §3.5).
[[nodiscard]] double matchCost(const Feature& a, const Feature& b);

struct MatchPair {
  int a = 0;  // index into the first list
  int b = 0;  // index into the second
  friend bool operator==(const MatchPair&, const MatchPair&) = default;
};
// Mutual pairs only: a[i] and b[j] pair when j is i's cheapest partner and
// i is j's. Sorted by a; a pair that would cross an earlier one (b not
// increasing) is dropped, so the pairs keep the curves' order.
[[nodiscard]] std::vector<MatchPair> mutualPairs(const std::vector<Feature>& a, const std::vector<Feature>& b);

struct CorrespondenceOptions {
  SimplifyOptions simplify;
  // Points of each resampled curve (>= 2; raised to one more than the number
  // of pieces, see correspond(), if that is larger).
  int samples = 64;
};

struct Correspondence {
  Polyline a, b;                  // both resampled to the same count; a[k] corresponds to b[k]
  std::vector<int> anchors;       // indices into a / b where matched pairs sit, ascending, first 0 and last size-1
  std::vector<int> characteristicA, characteristicB;  // simplify() of each cleaned curve
  std::vector<MatchPair> pairs;   // matched curve indices (into the cleaned curves), the ends included
  Diagnostics diagnostics;
  [[nodiscard]] bool ok() const { return !hasErrors(diagnostics); }
};

// The whole of §3.5. Both curves are cleaned of consecutive duplicates
// first. The two starts and the two ends always pair (Bifa's reading: a
// stroke is written from one end to the other, so the ends correspond); the
// interior mutual pairs fix the sections in between. Each section is also cut
// at the unmatched characteristic points of both curves (placed on the other
// curve at the same fraction of the section), so both curves' corners are
// sample points. Each piece is resampled with a share of the points in
// proportion to its mean normalised length (largest remainder, at least one
// step per piece).
// Errors: shapes.non-finite, shapes.degenerate-curve (fewer than 2 distinct
// points or zero length). Any number of points is accepted; the cost is
// linear in it apart from the characteristic points' O(m·n) matching.
[[nodiscard]] Correspondence correspond(const Polyline& a, const Polyline& b, const CorrespondenceOptions& options = {});

// The naive correspondence that seed 001 §3.5 argues against (Figure 26):
// both curves resampled evenly by arc length to n points.
[[nodiscard]] Correspondence correspondNaive(const Polyline& a, const Polyline& b, int samples = 64);

}  // namespace bifa::shapes
