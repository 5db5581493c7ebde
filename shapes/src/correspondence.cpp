#include "bifa/shapes/correspondence.h"

#include "bifa/shapes/skeleton.h"
#include "plane_p.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace bifa::shapes {

using namespace detail;

std::vector<int> lowerSample(const Polyline& curve, double angleThreshold) {
  const int n = int(curve.size());
  if (n <= 2) {
    std::vector<int> all(std::size_t(std::max(n, 0)));
    for (int i = 0; i < n; ++i) all[std::size_t(i)] = i;
    return all;
  }
  // Seed 001 §3.5, "Lower sampling": from one end, drop points until the
  // cumulative angular error reaches the threshold (π/4), keep that point
  // and start again.
  std::vector<int> kept{0};
  double turned = 0.0;
  for (int i = 1; i + 1 < n; ++i) {
    const Point in = curve[std::size_t(i)] - curve[std::size_t(i - 1)];
    const Point out = curve[std::size_t(i + 1)] - curve[std::size_t(i)];
    turned += wrapAngle(angleOf(out) - angleOf(in));
    if (std::abs(turned) >= angleThreshold - 1e-9) {  // 1e-9: 45 steps of 1° reach π/4 despite rounding
      kept.push_back(i);
      turned = 0.0;
    }
  }
  kept.push_back(n - 1);
  return kept;
}

std::vector<int> mergeCorners(const Polyline& curve, const std::vector<int>& kept, double mergeFraction) {
  if (kept.size() < 4 || mergeFraction <= 0) return kept;
  const std::vector<double> s = arcLengths(curve);
  const double total = s.back();
  auto turnAt = [&](const std::vector<int>& k, std::size_t i) {
    const Point in = curve[std::size_t(k[i])] - curve[std::size_t(k[i - 1])];
    const Point out = curve[std::size_t(k[i + 1])] - curve[std::size_t(k[i])];
    return wrapAngle(angleOf(out) - angleOf(in));
  };
  // Seed 001 §3.5, "Corner merging": a butt corner (two kept points close
  // together turning the same way, Figure 27) is merged from 2 points to 1.
  std::vector<int> k = kept;
  bool merged = true;
  while (merged) {
    merged = false;
    for (std::size_t i = 1; i + 2 < k.size(); ++i) {
      const double gap = s[std::size_t(k[i + 1])] - s[std::size_t(k[i])];
      if (gap >= mergeFraction * total) continue;
      const double t0 = turnAt(k, i), t1 = turnAt(k, i + 1);
      if (t0 * t1 <= 0) continue;
      const double mid = 0.5 * (s[std::size_t(k[i])] + s[std::size_t(k[i + 1])]);
      int best = k[i];
      for (int c = k[i]; c <= k[i + 1]; ++c)
        if (std::abs(s[std::size_t(c)] - mid) < std::abs(s[std::size_t(best)] - mid)) best = c;
      k[i] = best;
      k.erase(k.begin() + std::ptrdiff_t(i + 1));
      merged = true;
      break;
    }
  }
  return k;
}

std::vector<int> simplify(const Polyline& curve, const SimplifyOptions& options) {
  return mergeCorners(curve, lowerSample(curve, options.angleThreshold), options.cornerMergeFraction);
}

std::vector<Feature> features(const Polyline& curve, const std::vector<int>& kept) {
  std::vector<Feature> f(kept.size());
  if (kept.empty()) return f;
  const std::vector<double> s = arcLengths(curve);
  const double total = s.back() > 0 ? s.back() : 1.0;
  const std::size_t m = kept.size();
  for (std::size_t i = 0; i < m; ++i) {
    f[i].index = kept[i];
    f[i].l = s[std::size_t(kept[i])] / total;
    if (m >= 2) {
      const std::size_t from = i + 1 < m ? i : i - 1;
      f[i].theta = angleOf(curve[std::size_t(kept[from + 1])] - curve[std::size_t(kept[from])]);
    }
  }
  // §3.1: ∇θ = (∠v[t] - ∠v[t-1]) / |v[t]|. |v| is normalised by the curve's
  // length so the term does not depend on the frame's scale; a floor keeps a
  // very short segment from dominating the cost.
  for (std::size_t i = 1; i + 1 < m; ++i) {
    const double v = glm::distance(curve[std::size_t(kept[i + 1])], curve[std::size_t(kept[i])]) / total;
    f[i].curvature = wrapAngle(f[i].theta - f[i - 1].theta) / std::max(v, 1e-3);
  }
  return f;
}

double matchCost(const Feature& a, const Feature& b) {
  return 5.0 * std::abs(a.l - b.l) + std::abs(wrapAngle(a.theta - b.theta)) + std::abs(a.curvature - b.curvature);
}

std::vector<MatchPair> mutualPairs(const std::vector<Feature>& a, const std::vector<Feature>& b) {
  std::vector<MatchPair> pairs;
  if (a.empty() || b.empty()) return pairs;
  auto bestOf = [](const Feature& f, const std::vector<Feature>& other) {
    int best = 0;
    double cost = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < other.size(); ++j) {
      const double c = matchCost(f, other[j]);
      if (c < cost) {
        cost = c;
        best = int(j);
      }
    }
    return best;
  };
  std::vector<int> bestForB(b.size());
  for (std::size_t j = 0; j < b.size(); ++j) bestForB[j] = bestOf(b[j], a);
  // Seed 001 §3.5: "Only the mutual pairs ... are kept. Some points will be
  // left unmatched."
  for (std::size_t i = 0; i < a.size(); ++i) {
    const int j = bestOf(a[i], b);
    if (bestForB[std::size_t(j)] != int(i)) continue;
    if (!pairs.empty() && j <= pairs.back().b) continue;  // would cross an earlier pair
    pairs.push_back({int(i), j});
  }
  return pairs;
}

namespace {

Diagnostics checkCurve(const Polyline& c, const char* which) {
  Diagnostics d;
  if (!std::all_of(c.begin(), c.end(), finite))
    d.push_back({Severity::Error, "shapes.non-finite", std::string(which) + " has a NaN or infinite coordinate", {}});
  else if (c.size() < 2 || geometry::length(c) <= 1e-9)
    d.push_back({Severity::Error, "shapes.degenerate-curve",
                 std::string(which) + " has fewer than 2 distinct points or no length", {}});
  return d;
}

// Splits `samples - 1` steps over the sections by their weights, at least one
// each, the remainder by largest fraction (ties to the earlier section).
std::vector<int> shareSteps(const std::vector<double>& weights, int steps) {
  const std::size_t n = weights.size();
  std::vector<int> share(n, 1);
  int left = steps - int(n);
  if (left <= 0) return share;
  double total = 0;
  for (double w : weights) total += w;
  std::vector<double> frac(n);
  int given = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double exact = total > 0 ? weights[i] / total * left : double(left) / double(n);
    const int whole = int(std::floor(exact));
    share[i] += whole;
    given += whole;
    frac[i] = exact - whole;
  }
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) { return frac[x] > frac[y]; });
  for (std::size_t k = 0; given < left; ++k, ++given) ++share[order[k % n]];
  return share;
}

}  // namespace

Correspondence correspond(const Polyline& aIn, const Polyline& bIn, const CorrespondenceOptions& options) {
  Correspondence r;
  r.diagnostics = checkCurve(aIn, "the first curve");
  const Diagnostics db = checkCurve(bIn, "the second curve");
  r.diagnostics.insert(r.diagnostics.end(), db.begin(), db.end());
  if (!r.ok()) return r;
  const Polyline a = geometry::dedupe(aIn), b = geometry::dedupe(bIn);

  r.characteristicA = simplify(a, options.simplify);
  r.characteristicB = simplify(b, options.simplify);
  const std::vector<Feature> fa = features(a, r.characteristicA), fb = features(b, r.characteristicB);
  const std::vector<MatchPair> mutual = mutualPairs(fa, fb);
  // The ends always pair; interior mutual pairs that touch an end are dropped.
  const int lastA = int(fa.size()) - 1, lastB = int(fb.size()) - 1;
  std::vector<MatchPair> kp{{0, 0}};
  for (const MatchPair& p : mutual)
    if (p.a > 0 && p.a < lastA && p.b > 0 && p.b < lastB) kp.push_back(p);
  kp.push_back({lastA, lastB});
  for (const MatchPair& p : kp)
    r.pairs.push_back({r.characteristicA[std::size_t(p.a)], r.characteristicB[std::size_t(p.b)]});

  // Seed 001 §3.5, "Resampling": the sections between two corresponded
  // pairs are resampled to a definite number of points. Bifa also cuts each
  // section at the unmatched characteristic points of either curve, placed
  // on the other curve at the same fraction of the section's length, so the
  // resampling never cuts a corner off either curve (a straight sample put
  // on an L keeps the L's corner as a sample point).
  const std::vector<double> sa = arcLengths(a), sb = arcLengths(b);
  const double la = sa.back(), lb = sb.back();
  struct Break {
    double sa, sb;
    bool matched;
  };
  std::vector<Break> breaks;
  for (std::size_t k = 0; k + 1 < r.pairs.size(); ++k) {
    const double a0 = sa[std::size_t(r.pairs[k].a)], a1 = sa[std::size_t(r.pairs[k + 1].a)];
    const double b0 = sb[std::size_t(r.pairs[k].b)], b1 = sb[std::size_t(r.pairs[k + 1].b)];
    breaks.push_back({a0, b0, true});
    std::vector<double> fractions;
    for (int c : r.characteristicA)
      if (sa[std::size_t(c)] > a0 && sa[std::size_t(c)] < a1) fractions.push_back((sa[std::size_t(c)] - a0) / (a1 - a0));
    for (int c : r.characteristicB)
      if (sb[std::size_t(c)] > b0 && sb[std::size_t(c)] < b1) fractions.push_back((sb[std::size_t(c)] - b0) / (b1 - b0));
    std::sort(fractions.begin(), fractions.end());
    double last = 0.0;
    for (double f : fractions) {
      if (f - last < 1e-6 || f > 1.0 - 1e-6) continue;
      breaks.push_back({a0 + f * (a1 - a0), b0 + f * (b1 - b0), false});
      last = f;
    }
  }
  breaks.push_back({la, lb, true});

  const std::size_t sections = breaks.size() - 1;
  std::vector<double> weights(sections);
  for (std::size_t k = 0; k < sections; ++k)
    weights[k] = 0.5 * ((breaks[k + 1].sa - breaks[k].sa) / la + (breaks[k + 1].sb - breaks[k].sb) / lb);
  const int samples = std::max({options.samples, 2, int(sections) + 1});
  const std::vector<int> steps = shareSteps(weights, samples - 1);
  r.anchors.push_back(0);
  r.a.push_back(a.front());
  r.b.push_back(b.front());
  for (std::size_t k = 0; k < sections; ++k) {
    const int n = steps[k] + 1;
    const Polyline pa = geometry::resampleRange(a, breaks[k].sa, breaks[k + 1].sa, n);
    const Polyline pb = geometry::resampleRange(b, breaks[k].sb, breaks[k + 1].sb, n);
    // The section's first point is the previous section's last: skip it.
    r.a.insert(r.a.end(), pa.begin() + 1, pa.end());
    r.b.insert(r.b.end(), pb.begin() + 1, pb.end());
    if (breaks[k + 1].matched) r.anchors.push_back(int(r.a.size()) - 1);
  }
  // resampleRange ends a section on its last arc length, which rounding can
  // leave a hair from the curve's end point: pin the ends exactly.
  r.a.back() = a.back();
  r.b.back() = b.back();
  return r;
}

Correspondence correspondNaive(const Polyline& aIn, const Polyline& bIn, int samples) {
  Correspondence r;
  r.diagnostics = checkCurve(aIn, "the first curve");
  const Diagnostics db = checkCurve(bIn, "the second curve");
  r.diagnostics.insert(r.diagnostics.end(), db.begin(), db.end());
  if (!r.ok()) return r;
  const int n = std::max(samples, 2);
  r.a = geometry::resample(geometry::dedupe(aIn), n);
  r.b = geometry::resample(geometry::dedupe(bIn), n);
  r.anchors = {0, n - 1};
  return r;
}

}  // namespace bifa::shapes
