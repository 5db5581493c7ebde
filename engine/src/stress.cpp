// Stress transforms for phase 1 (issue 12). Each one imitates one way a
// hand trace differs from the corpus's medians, inside the range a class
// takes in the corpus, so that the standard name stays what it was.
#include "bifa/engine/stress.h"

#include "random_p.h"

#include "bifa/geometry/transform.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace bifa::engine {
namespace {

bool hooked(StrokeClass c) {
  switch (c) {
    case StrokeClass::ShuGou:
    case StrokeClass::HengZheGou:
    case StrokeClass::WanGou:
    case StrokeClass::ShuWanGou:
    case StrokeClass::HengXieGou:
    case StrokeClass::XieGouWoGou:
    case StrokeClass::HengZheZheZheGou:
    case StrokeClass::ShuZheZheGou: return true;
    default: return false;
  }
}

geometry::Point middle(const geometry::Polyline& p) { return geometry::pointAt(p, geometry::length(p) / 2); }

geometry::Box boxOf(const CharacterTraces& t, std::size_t from, std::size_t to) {
  geometry::Polyline all;
  for (std::size_t i = from; i < to; ++i) all.insert(all.end(), t.strokes[i].points.begin(), t.strokes[i].points.end());
  return geometry::bounds(all);
}

void applyAffine(Trajectory& t, const geometry::Affine& a) {
  for (geometry::Point& p : t.points) p = a.apply(p);
}

// Bows a stroke sideways: each point moves along the chord's normal by
// amount * L * sin(pi * s / L), so the ends stay put.
void bow(Trajectory& t, double amount) {
  const double len = geometry::length(t.points);
  const geometry::Point chord = t.points.back() - t.points.front();
  const double c = glm::length(chord);
  if (len <= 0 || c <= 0) return;
  const geometry::Point normal{-chord.y / c, chord.x / c};
  double s = 0;
  for (std::size_t i = 0; i < t.points.size(); ++i) {
    if (i) s += glm::length(t.points[i] - t.points[i - 1]);
    t.points[i] += normal * (amount * len * std::sin(M_PI * s / len));
  }
}

// Tablet sampling: a pen that slows into corners and at both ends, sampled
// at a steady rate. Dense where slow, sparse where fast, plus jitter.
Trajectory tabletSampled(const Trajectory& t, Rng& rng) {
  const double len = geometry::length(t.points);
  if (len <= 0 || t.points.size() < 2) return t;
  const geometry::Polyline dense = geometry::resample(t.points, std::max(8, int(len)));  // ~1 px
  const std::size_t n = dense.size();
  std::vector<double> turn(n, 0.0);  // turning over +-3 points, radians
  for (std::size_t i = 3; i + 3 < n; ++i) {
    const geometry::Point a = dense[i] - dense[i - 3], b = dense[i + 3] - dense[i];
    const double la = glm::length(a), lb = glm::length(b);
    if (la > 0 && lb > 0) turn[i] = std::acos(std::clamp(glm::dot(a, b) / (la * lb), -1.0, 1.0));
  }
  const double vmax = rng.uniform(4.0, 9.0);  // px per sample at full speed
  Trajectory out;
  double carry = 0;
  out.points.push_back(dense.front());
  for (std::size_t i = 1; i < n; ++i) {
    const double s = len * double(i) / double(n - 1);
    const double ends = std::min({1.0, 0.25 + s / 30.0, 0.25 + (len - s) / 30.0});
    const double v = std::max(0.6, vmax * ends * (1.0 - 0.8 * std::min(1.0, turn[i] / 1.2)));
    carry += glm::length(dense[i] - dense[i - 1]);
    if (carry >= v) {
      out.points.push_back(dense[i]);
      carry = 0;
    }
  }
  if (out.points.back() != dense.back()) out.points.push_back(dense.back());
  for (geometry::Point& p : out.points) {
    p.x += rng.normal() * 0.8;
    p.y += rng.normal() * 0.8;
  }
  return out;
}

}  // namespace

std::optional<std::size_t> hookCorner(const geometry::Polyline& points, StrokeClass label) {
  if (!hooked(label) || points.size() < 3) return std::nullopt;
  const double len = geometry::length(points);
  if (len <= 0) return std::nullopt;
  std::vector<double> at(points.size(), 0.0);
  for (std::size_t i = 1; i < points.size(); ++i) at[i] = at[i - 1] + glm::length(points[i] - points[i - 1]);
  constexpr double kWindow = 6.0, kMinTurn = 45.0 * M_PI / 180.0;
  std::optional<std::size_t> best;
  double bestTurn = kMinTurn;
  for (std::size_t i = 1; i + 1 < points.size(); ++i) {
    if (at[i] < 0.55 * len || len - at[i] < 2.0) continue;
    const geometry::Point before = points[i] - geometry::pointAt(points, std::max(0.0, at[i] - kWindow));
    const geometry::Point after = geometry::pointAt(points, std::min(len, at[i] + kWindow)) - points[i];
    const double lb = glm::length(before), la = glm::length(after);
    if (lb <= 0 || la <= 0) continue;
    const double turn = std::acos(std::clamp(glm::dot(before, after) / (lb * la), -1.0, 1.0));
    if (turn > bestTurn) {
      bestTurn = turn;
      best = i;
    }
  }
  return best;
}

std::optional<StressedCharacter> applyStress(std::string_view name, const CharacterTraces& traces,
                                             const std::vector<StrokeClass>& labels, std::uint64_t seed) {
  if (labels.size() != traces.strokes.size()) return std::nullopt;
  if (std::none_of(kStressTransforms.begin(), kStressTransforms.end(), [&](const StressTransform& t) { return t.name == name; }))
    return std::nullopt;
  StressedCharacter out{traces, std::vector<bool>(traces.strokes.size(), false)};
  Rng rng(seed * 0x9E3779B97F4A7C15ull + 1009);
  const std::size_t n = traces.strokes.size();
  if (name.substr(0, 5) == "hook-") {
    const double factor = name == "hook-0.35" ? 0.35 : name == "hook-0.5" ? 0.5 : 1.5;
    for (std::size_t i = 0; i < n; ++i) {
      geometry::Polyline& p = out.traces.strokes[i].points;
      const auto corner = hookCorner(p, labels[i]);
      if (!corner) continue;
      const geometry::Point c = p[*corner];
      for (std::size_t k = *corner + 1; k < p.size(); ++k) p[k] = c + (p[k] - c) * factor;
      out.changed[i] = true;
    }
    return out;
  }
  if (name == "small" || name == "component") {
    const std::size_t upto = name == "small" ? n : (n + 1) / 2;
    if (upto == 0 || (name == "component" && n < 2)) return out;
    const geometry::Box box = boxOf(traces, 0, upto);
    const geometry::Affine a = geometry::Affine::scaleAbout((box.min + box.max) * 0.5, name == "small" ? 0.5 : 0.6);
    for (std::size_t i = 0; i < upto; ++i) {
      applyAffine(out.traces.strokes[i], a);
      out.changed[i] = true;
    }
    return out;
  }
  for (std::size_t i = 0; i < n; ++i) {
    Trajectory& t = out.traces.strokes[i];
    if (t.points.size() < 2) continue;
    if (name == "length") {
      applyAffine(t, geometry::Affine::scaleAbout(middle(t.points), std::exp(rng.uniform(std::log(0.8), std::log(1.25)))));
    } else if (name == "angle") {
      applyAffine(t, geometry::Affine::rotateAbout(middle(t.points), rng.uniform(-4.0, 4.0) * M_PI / 180.0));
    } else if (name == "curvature") {
      bow(t, rng.uniform(-0.03, 0.03));
    } else if (name == "tablet") {
      t = tabletSampled(t, rng);
    }
    out.changed[i] = true;
  }
  return out;
}

}  // namespace bifa::engine
