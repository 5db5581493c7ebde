// Component profiles and similarity (seed 001 §3.6, §4.4). See components.h.
#include "bifa/shapes/components.h"

#include "bifa/shapes/trace_eval.h"
#include "plane_p.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace bifa::shapes {

using namespace detail;

namespace {

Point centre(const geometry::Box& b) { return 0.5 * (b.min + b.max); }

// The characteristic polyline with each end pushed out along its end
// segment by `extend` (absolute length); `offset` gets the start's push,
// so that a point at arc length s on the extended line lies at s - offset
// on the polyline.
Polyline extended(const Polyline& line, double extend) {
  Polyline out = line;
  if (out.size() < 2 || extend <= 0) return out;
  const Point d0 = out[0] - out[1], d1 = out[out.size() - 1] - out[out.size() - 2];
  const double l0 = glm::length(d0), l1 = glm::length(d1);
  if (l0 > 0) out.front() += d0 * (extend / l0);
  if (l1 > 0) out.back() += d1 * (extend / l1);
  return out;
}

struct Crossing {
  double sa = 0, sb = 0;  // arc length on each extended line
  Point at{0.0, 0.0};
  double angle = 0;
};

// Every crossing of two polylines, segment by segment (ends included, so a
// crossing at a shared vertex is found twice and kept once).
std::vector<Crossing> crossings(const Polyline& a, const Polyline& b) {
  std::vector<Crossing> out;
  double sa = 0;
  for (std::size_t i = 0; i + 1 < a.size(); ++i) {
    const Point p = a[i], r = a[i + 1] - a[i];
    const double la = glm::length(r);
    double sb = 0;
    for (std::size_t j = 0; j + 1 < b.size(); ++j) {
      const Point q = b[j], s = b[j + 1] - b[j];
      const double lb = glm::length(s);
      const double den = cross(r, s);
      if (std::abs(den) > 1e-12 * la * lb && la > 0 && lb > 0) {
        const double t = cross(q - p, s) / den, u = cross(q - p, r) / den;
        if (t >= 0 && t <= 1 && u >= 0 && u <= 1) {
          Crossing c;
          c.sa = sa + t * la;
          c.sb = sb + u * lb;
          c.at = p + t * r;
          c.angle = std::acos(std::clamp(glm::dot(r, s) / (la * lb), -1.0, 1.0));
          const bool dup = std::any_of(out.begin(), out.end(), [&](const Crossing& o) {
            return std::abs(o.sa - c.sa) < 1e-9 && std::abs(o.sb - c.sb) < 1e-9;
          });
          if (!dup) out.push_back(c);
        }
      }
      sb += lb;
    }
    sa += la;
  }
  return out;
}

// One curve's own profile: polyline, features, length, bounds, dot, hooks.
ComponentProfile ownProfile(const Polyline& clean, const ComponentOptions& o) {
  ComponentProfile p;
  Polyline curve = clean;
  for (Point& q : curve) q /= o.frameSize;
  const std::vector<int> kept = simplify(curve, o.simplify);
  for (int k : kept) p.polyline.push_back(curve[std::size_t(k)]);
  p.features = features(curve, kept);
  p.length = geometry::length(curve);
  p.bound = geometry::bounds(curve);
  p.dot = p.length < o.dotLength;
  // §3.6 "Hooks": a short, sharp turning segment at the end of a polyline.
  const std::size_t m = p.polyline.size();
  if (m >= 3) {
    const auto hookAt = [&](Point end, Point corner, Point next) {
      const double turn = std::abs(wrapAngle(angleOf(next - corner) - angleOf(corner - end)));
      return glm::distance(end, corner) < o.hookFraction * p.length && turn >= o.hookAngle;
    };
    p.hook[0] = hookAt(p.polyline[0], p.polyline[1], p.polyline[2]);
    p.hook[1] = hookAt(p.polyline[m - 1], p.polyline[m - 2], p.polyline[m - 3]);
  }
  p.valid = true;
  return p;
}

int findRoot(std::vector<int>& parent, int i) {
  while (parent[std::size_t(i)] != i) i = parent[std::size_t(i)] = parent[std::size_t(parent[std::size_t(i)])];
  return i;
}

// Joins, intersections, groups and other dots: the interactions (§3.6).
void addInteractions(std::vector<ComponentProfile>& ps, const ComponentOptions& o) {
  const std::size_t n = ps.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (!ps[i].valid) continue;
    for (int e = 0; e < 2; ++e) {
      const Point end = e == 0 ? ps[i].polyline.front() : ps[i].polyline.back();
      for (std::size_t j = 0; j < n && !ps[i].join[std::size_t(e)]; ++j)
        if (j != i && ps[j].valid)
          ps[i].join[std::size_t(e)] = glm::distance(end, ps[j].polyline.front()) < o.joinDistance ||
                                       glm::distance(end, ps[j].polyline.back()) < o.joinDistance;
    }
  }
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (!ps[i].valid) continue;
    const double li = geometry::length(ps[i].polyline), ei = o.extendFraction * li;
    const Polyline ai = extended(ps[i].polyline, ei);
    for (std::size_t j = i + 1; j < n; ++j) {
      if (!ps[j].valid) continue;
      const double lj = geometry::length(ps[j].polyline), ej = o.extendFraction * lj;
      const std::vector<Crossing> cs = crossings(ai, extended(ps[j].polyline, ej));
      for (const Crossing& c : cs) {
        const double a = li > 0 ? (c.sa - ei) / li : 0.5, b = lj > 0 ? (c.sb - ej) / lj : 0.5;
        ps[i].intersects.push_back({a, b, c.at, c.angle, int(j)});
        ps[j].intersects.push_back({b, a, c.at, c.angle, int(i)});
      }
      if (!cs.empty()) parent[std::size_t(findRoot(parent, int(j)))] = findRoot(parent, int(i));
    }
  }
  std::vector<int> groupOfRoot(n, -1);
  int groups = 0;
  for (std::size_t i = 0; i < n; ++i) {
    int& g = groupOfRoot[std::size_t(findRoot(parent, int(i)))];
    if (g < 0) g = groups++;
    ps[i].group = g;
    std::stable_sort(ps[i].intersects.begin(), ps[i].intersects.end(),
                     [](const Intersection& x, const Intersection& y) { return x.a < y.a; });
  }
  // §3.6 "Other dots": a dot is usually isolated, so it is related to the
  // other dots of the character by their relative positions.
  for (std::size_t i = 0; i < n; ++i) {
    if (!ps[i].valid || !ps[i].dot) continue;
    for (std::size_t j = 0; j < n; ++j)
      if (j != i && ps[j].valid && ps[j].dot) ps[i].otherDots.push_back({centre(ps[j].bound) - centre(ps[i].bound), int(j)});
  }
}

}  // namespace

ComponentAnalysis analyzeComponents(const std::vector<Polyline>& curves, const ComponentOptions& options) {
  ComponentAnalysis out;
  out.profiles.resize(curves.size());
  for (std::size_t i = 0; i < curves.size(); ++i) {
    const Polyline& c = curves[i];
    Location where;
    where.path = "curves[" + std::to_string(i) + "]";
    if (!std::all_of(c.begin(), c.end(), finite)) {
      out.diagnostics.push_back({Severity::Error, "shapes.non-finite", "the curve has a NaN or infinite coordinate", where});
      continue;
    }
    const Polyline clean = geometry::dedupe(c);
    if (clean.size() < 2 || geometry::length(clean) <= 1e-9) {
      out.diagnostics.push_back(
          {Severity::Error, "shapes.degenerate-curve", "the curve has fewer than 2 distinct points or no length", where});
      continue;
    }
    out.profiles[i] = ownProfile(clean, options);
  }
  addInteractions(out.profiles, options);
  for (const ComponentProfile& p : out.profiles) out.groups = std::max(out.groups, p.group + 1);
  return out;
}

double intersectionWeight(double x) {
  // §3.6: w(x) = 1.25 · 1/(½·√(2π)) · exp(-(x - 0.5)² / (2 · 0.5²)).
  constexpr double kScale = 1.25 / (0.5 * 2.5066282746310002);
  return kScale * std::exp(-(x - 0.5) * (x - 0.5) / (2 * 0.25));
}

double assignmentCost(const std::vector<std::vector<double>>& cost, int rows, int cols, double unmatchedPenalty) {
  if (rows == 0 || cols == 0) return unmatchedPenalty * double(std::max(rows, cols));
  const std::vector<int> match = minCostAssignment(cost);
  double sum = 0;
  int matched = 0;
  for (int r = 0; r < rows; ++r)
    if (match[std::size_t(r)] >= 0) {
      sum += cost[std::size_t(r)][std::size_t(match[std::size_t(r)])];
      ++matched;
    }
  return sum + unmatchedPenalty * double(std::max(rows, cols) - matched);
}

Similarity componentDistance(const ComponentProfile& a, const ComponentProfile& b, const SimilarityWeights& w) {
  Similarity s;
  if (!a.valid || !b.valid) {
    s.total = std::numeric_limits<double>::infinity();
    return s;
  }
  // §3.6 "Correspondence cost": §3.5's cost over the mutual pairs;
  // unmatched points add a penalty.
  const std::vector<MatchPair> pairs = mutualPairs(a.features, b.features);
  double corr = 0;
  for (const MatchPair& p : pairs) corr += matchCost(a.features[std::size_t(p.a)], b.features[std::size_t(p.b)]);
  const double unmatched = double(a.features.size() + b.features.size() - 2 * pairs.size());
  s.correspondence = w.correspondence * corr + w.unmatchedPoint * unmatched;

  // §3.6 "Intersects": optimally matched (§4.4), 5·|Δa|·w(a) + |Δb|·w(b) + |Δag|.
  const int ni = int(a.intersects.size()), nj = int(b.intersects.size());
  std::vector<std::vector<double>> cost(static_cast<std::size_t>(ni), std::vector<double>(static_cast<std::size_t>(nj)));
  for (int i = 0; i < ni; ++i)
    for (int j = 0; j < nj; ++j) {
      const Intersection &x = a.intersects[std::size_t(i)], &y = b.intersects[std::size_t(j)];
      cost[std::size_t(i)][std::size_t(j)] = 5 * std::abs(x.a - y.a) * intersectionWeight(0.5 * (x.a + y.a)) +
                                             std::abs(x.b - y.b) * intersectionWeight(0.5 * (x.b + y.b)) +
                                             std::abs(x.angle - y.angle);
    }
  s.intersects = w.intersects * assignmentCost(cost, ni, nj, 0.0) + w.unmatchedIntersect * std::abs(ni - nj);

  // §3.6 "Other dots": 10·|Δ∠| + ||A| - |B||, optimally matched.
  const int di = int(a.otherDots.size()), dj = int(b.otherDots.size());
  std::vector<std::vector<double>> dcost(static_cast<std::size_t>(di), std::vector<double>(static_cast<std::size_t>(dj)));
  for (int i = 0; i < di; ++i)
    for (int j = 0; j < dj; ++j) {
      const Point x = a.otherDots[std::size_t(i)].offset, y = b.otherDots[std::size_t(j)].offset;
      dcost[std::size_t(i)][std::size_t(j)] =
          10 * std::abs(wrapAngle(angleOf(x) - angleOf(y))) + std::abs(glm::length(x) - glm::length(y));
    }
  s.otherDots = w.otherDots * assignmentCost(dcost, di, dj, 0.0) + w.unmatchedDot * std::abs(di - dj);

  // §3.6 "Bound error": aspect ratio and area. The ratio width/height is
  // unbounded for a straight stroke (height 0), so Bifa compares it as the
  // angle atan2(width, height), which orders the same way and lies in [0, π/2].
  const double aspectA = std::atan2(a.bound.width(), a.bound.height());
  const double aspectB = std::atan2(b.bound.width(), b.bound.height());
  s.bound = w.aspect * std::abs(aspectA - aspectB) +
            w.area * std::abs(a.bound.width() * a.bound.height() - b.bound.width() * b.bound.height());
  s.length = w.length * std::abs(a.length - b.length);

  // §3.6 "Other differences like dot, joins and hooks add certain penalty."
  s.flags = (a.dot != b.dot ? w.dot : 0.0);
  for (std::size_t e = 0; e < 2; ++e)
    s.flags += (a.join[e] != b.join[e] ? w.join : 0.0) + (a.hook[e] != b.hook[e] ? w.hook : 0.0);
  s.total = s.correspondence + s.intersects + s.otherDots + s.bound + s.length + s.flags;
  return s;
}

}  // namespace bifa::shapes
