#include "bifa/shapes/deform.h"

#include "plane_p.h"

#include <algorithm>
#include <cassert>

namespace bifa::shapes {

using namespace detail;

Polyline rigidDeform(const Skeleton& sk, const Polyline& nx) {
  assert(nx.size() == sk.axis.size());
  // Seed 001 §3.4, "Rigid deform": N[SK[i][j]] += NX[i] - AX[i].
  Polyline n = sk.outline;
  for (std::size_t i = 0; i < sk.bones.size(); ++i) {
    const Point d = nx[i] - sk.axis[i];
    for (int x : sk.bones[i]) n[std::size_t(x)] += d;
  }
  return n;
}

Polyline fanJoints(const Skeleton& sk, const Polyline& nx, const Polyline& current) {
  assert(nx.size() == sk.axis.size() && current.size() == sk.outline.size());
  const Polyline& ax = sk.axis;
  const std::size_t k = ax.size();
  Polyline n = current;
  // The seed's pseudo code (§3.4, "Joint fanning") reads ar = ap/(ab-aa) and
  // then writes NX[i]+V, dropping the rotated NV; both are slips. The intent,
  // Figure 24, is a linear stretch of the fan: a leaf at a fraction r of its
  // sector from the outgoing direction lands at the same fraction of the new
  // sector. A joint has two sectors, one each side of the axis; both are
  // mapped, so a point's side never flips.
  for (std::size_t i = 1; i + 1 < k; ++i) {
    const double aa = angleOf(ax[i - 1] - ax[i]), ab = angleOf(ax[i + 1] - ax[i]);
    const double na = angleOf(nx[i - 1] - nx[i]), nb = angleOf(nx[i + 1] - nx[i]);
    const double oldFirst = sweep(ab, aa), newFirst = sweep(nb, na);  // ccw from outgoing to incoming
    for (int x : sk.bones[i]) {
      const Point rel = sk.outline[std::size_t(x)] - ax[i];
      const Point v = n[std::size_t(x)] - nx[i];
      const double len = glm::length(v);
      if (glm::length(rel) < 1e-12 || len < 1e-12) continue;
      const double phi = sweep(ab, angleOf(rel));
      double np;
      if (phi <= oldFirst) {
        const double r = oldFirst > 0 ? phi / oldFirst : 0.0;
        np = nb + r * newFirst;
      } else {
        const double r = (phi - oldFirst) / (kTwoPi - oldFirst);
        np = na + r * (kTwoPi - newFirst);
      }
      n[std::size_t(x)] = nx[i] + Point{std::cos(np), std::sin(np)} * len;
    }
  }
  // The ends turn rigidly with their segment (the seed's i = 0 and
  // i = SK.length-1 blocks).
  auto turnEnd = [&](std::size_t i, std::size_t j) {
    const double turn = angleOf(nx[j] - nx[i]) - angleOf(ax[j] - ax[i]);
    for (int x : sk.bones[i]) n[std::size_t(x)] = nx[i] + rotated(n[std::size_t(x)] - nx[i], turn);
  };
  turnEnd(0, 1);
  turnEnd(k - 1, k - 2);
  return n;
}

Polyline stretchLength(const Skeleton& sk, const Polyline& nx, const Polyline& current, double blend) {
  assert(nx.size() == sk.axis.size() && current.size() == sk.outline.size());
  blend = std::clamp(blend, 0.0, 1.0);
  const Polyline& ax = sk.axis;
  Polyline n = current;
  // Seed 001 §3.4, "Length stretch" and Figure 25: the component of B along
  // axv is scaled by |nxv|/|axv|, the perpendicular one kept, measured on
  // the new segment's normal nxn.
  auto stretch = [&](std::size_t i, int x) {
    const Point axv = ax[i + 1] - ax[i], nxv = nx[i + 1] - nx[i];
    const double alen = glm::length(axv), nlen = glm::length(nxv);
    if (alen < 1e-12 || nlen < 1e-12) return;
    const Point a = axv / alen;
    const Point b = sk.outline[std::size_t(x)] - ax[i];
    const double l = glm::dot(a, b);
    // A hair of slack, so that a point square to an axis end is stretched
    // whichever way rounding falls.
    if (l < -1e-9 * alen || l > alen * (1 + 1e-9)) return;
    const double h = cross(a, b);  // signed distance to the left of axv
    const Point np = nx[i] + nxv * (l / alen) + perp(nxv / nlen) * h;
    n[std::size_t(x)] = (1.0 - blend) * n[std::size_t(x)] + blend * np;
  };
  for (std::size_t i = 0; i + 1 < ax.size(); ++i) {
    for (int x : sk.bones[i]) stretch(i, x);
    for (int x : sk.bones[i + 1]) stretch(i, x);
  }
  return n;
}

namespace {

// One forward pass of loop cutting over the contour as a ring read from
// index 0; returns the number of cuts.
int cutLoops(Polyline& ring, std::size_t maxLoop) {
  int cuts = 0;
  std::size_t i = 0;
  while (i + 1 < ring.size()) {
    const std::size_t n = ring.size();
    bool cut = false;
    // Edge i is ring[i]→ring[i+1]; try the edges that close a loop of at
    // most maxLoop points, nearest first, so the smallest loop goes first.
    for (std::size_t j = i + 2; j < n && j - i <= maxLoop + 1; ++j) {
      const std::size_t j1 = (j + 1) % n;
      if (j1 == i) break;
      if (!segmentsCross(ring[i], ring[i + 1], ring[j], ring[j1])) continue;
      const Point c = crossingPoint(ring[i], ring[i + 1], ring[j], ring[j1]);
      // Points i+1..j form the loop; they become the one crossing point.
      ring.erase(ring.begin() + std::ptrdiff_t(i + 2), ring.begin() + std::ptrdiff_t(j + 1));
      ring[i + 1] = c;
      ++cuts;
      cut = true;
      break;
    }
    // After a cut, edge i ends at the crossing point and may cross again.
    if (!cut) ++i;
  }
  return cuts;
}

}  // namespace

Rectified rectify(const Polyline& contour, double maxLoopFraction) {
  Rectified r{contour, 0};
  if (contour.size() < 4) return r;
  const std::size_t maxLoop =
      std::max<std::size_t>(1, std::size_t(std::clamp(maxLoopFraction, 0.0, 0.5) * double(contour.size())));
  r.loopsCut += cutLoops(r.outline, maxLoop);
  // A loop may straddle index 0, where a forward pass cannot see it: read
  // the ring again from its middle.
  if (r.outline.size() >= 4) {
    const Point first = r.outline.front();
    std::rotate(r.outline.begin(), r.outline.begin() + std::ptrdiff_t(r.outline.size() / 2), r.outline.end());
    r.loopsCut += cutLoops(r.outline, maxLoop);
    // Turn the ring back so it starts where it did (when that point survived).
    const auto at = std::find(r.outline.begin(), r.outline.end(), first);
    if (at != r.outline.end()) std::rotate(r.outline.begin(), at, r.outline.end());
  }
  return r;
}

Deformation deform(const Skeleton& sk, const Polyline& nx, const DeformOptions& options) {
  Deformation d;
  if (sk.axis.size() < 2 || sk.outline.size() < 3 || sk.bones.size() != sk.axis.size()) {
    d.diagnostics.push_back({Severity::Error, "shapes.empty-skeleton", "the skeleton has no axis or no outline", {}});
    return d;
  }
  if (nx.size() != sk.axis.size()) {
    d.diagnostics.push_back({Severity::Error, "shapes.axis-size-mismatch",
                             "the new axis has " + std::to_string(nx.size()) + " points, the skeleton's axis " +
                                 std::to_string(sk.axis.size()),
                             {}});
    return d;
  }
  if (!std::all_of(nx.begin(), nx.end(), finite)) {
    d.diagnostics.push_back({Severity::Error, "shapes.non-finite", "the new axis has a NaN or infinite coordinate", {}});
    return d;
  }
  // Seed 001 §3.4: "Initialize N = S", then the four stages in order.
  Polyline n = rigidDeform(sk, nx);
  if (options.fan) n = fanJoints(sk, nx, n);
  if (options.stretch) n = stretchLength(sk, nx, n, options.stretchBlend);
  if (options.rectify) {
    Rectified r = rectify(n, options.maxLoopFraction);
    n = std::move(r.outline);
    d.loopsCut = r.loopsCut;
  }
  d.outline = std::move(n);
  return d;
}

}  // namespace bifa::shapes
