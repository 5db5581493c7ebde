#include "bifa/engine/perturb.h"

#include "random_p.h"

#include "bifa/geometry/transform.h"

#include <glm/geometric.hpp>

#include <cmath>

namespace bifa::engine {

CharacterTraces perturb(const CharacterTraces& traces, std::uint64_t seed, const PerturbOptions& o) {
  Rng rng(seed * 0x9E3779B97F4A7C15ull + 17);
  CharacterTraces out;
  out.id = traces.id;
  geometry::Polyline all;
  for (const Trajectory& t : traces.strokes) all.insert(all.end(), t.points.begin(), t.points.end());
  const geometry::Box box = geometry::bounds(all);
  const geometry::Point centre = (box.min + box.max) * 0.5;
  const geometry::Affine global =
      geometry::Affine::scaleAbout(centre, rng.uniform(1 - o.scale, 1 + o.scale))
          .then(geometry::Affine::rotateAbout(centre, rng.uniform(-o.rotation, o.rotation) * M_PI / 180.0));
  for (const Trajectory& t : traces.strokes) {
    Trajectory p;
    if (t.points.size() < 2) { out.strokes.push_back(t); continue; }
    const double len = geometry::length(t.points);
    // A dense copy so the wobble is smooth along the arc, not per input point.
    const int dense = std::max(8, int(len / 2.0));
    geometry::Polyline line = geometry::resample(t.points, dense);
    const double amp = rng.uniform(0, o.wobble), wavelength = rng.uniform(40, 160), phase = rng.uniform(0, 2 * M_PI);
    geometry::Polyline wobbled = line;
    for (std::size_t i = 0; i < line.size(); ++i) {
      const geometry::Point a = line[i == 0 ? 0 : i - 1], b = line[std::min(i + 1, line.size() - 1)];
      geometry::Point tangent = b - a;
      const double n = glm::length(tangent);
      if (n <= 0) continue;
      tangent /= n;
      const geometry::Point normal{-tangent.y, tangent.x};
      const double s = len * double(i) / double(line.size() - 1);
      wobbled[i] += normal * (amp * std::sin(2 * M_PI * s / wavelength + phase));
    }
    const int count = o.minPoints + int(rng.below(std::size_t(o.maxPoints - o.minPoints + 1)));
    p.points = geometry::resample(wobbled, count);
    for (geometry::Point& q : p.points) {
      q.x += rng.normal() * o.jitter;
      q.y += rng.normal() * o.jitter;
      q = global.apply(q);
    }
    out.strokes.push_back(std::move(p));
  }
  return out;
}

}  // namespace bifa::engine
