#pragma once
// Synthetic trajectories of every shape for the differential tests, in the
// 400 frame, y down. Deterministic (no randomness). Corpus strokes are added
// by the corpus engineer later.
#include "bifa/geometry/polyline.h"

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace bifa::brush::testing {

struct SyntheticStroke {
  std::string name;
  geometry::Polyline trajectory;
  std::string base;  // the base code whose profiles fit the shape
};

inline geometry::Polyline arc(geometry::Point c, double r, double a0, double a1, int n) {
  geometry::Polyline out;
  for (int i = 0; i <= n; ++i) {
    const double a = a0 + (a1 - a0) * i / n;
    out.push_back(c + r * geometry::Point{std::cos(a), std::sin(a)});
  }
  return out;
}

inline std::vector<SyntheticStroke> syntheticStrokes() {
  using P = geometry::Point;
  constexpr double pi = std::numbers::pi;
  std::vector<SyntheticStroke> s;
  s.push_back({"horizontal", {P{80, 200}, P{320, 196}}, "A1"});
  s.push_back({"horizontal-short", {P{170, 120}, P{230, 118}}, "A1"});
  s.push_back({"horizontal-long", {P{10, 300}, P{390, 290}}, "A1"});
  s.push_back({"vertical", {P{200, 60}, P{202, 340}}, "B1"});
  s.push_back({"vertical-short", {P{120, 150}, P{121, 210}}, "B1"});
  s.push_back({"left-falling", {P{260, 80}, P{220, 180}, P{140, 300}}, "C1"});
  s.push_back({"right-falling", {P{150, 100}, P{230, 220}, P{330, 320}}, "D1"});
  s.push_back({"dot", {P{190, 70}, P{210, 95}}, "E1"});
  s.push_back({"rise", {P{100, 300}, P{220, 230}}, "F1"});
  s.push_back({"quarter-arc", arc({200, 200}, 120, -pi / 2, 0, 40), "G1"});
  s.push_back({"long-arc", arc({120, 80}, 250, 0.1, 1.2, 60), "H1"});
  s.push_back({"s-curve", [] {
                 geometry::Polyline p;
                 for (int i = 0; i <= 60; ++i) p.push_back({80 + 4.0 * i, 200 + 60 * std::sin(i * 0.1)});
                 return p;
               }(), "H1"});
  s.push_back({"hook", {P{200, 60}, P{200, 300}, P{160, 270}}, "B1"});
  s.push_back({"corner-90", {P{100, 100}, P{300, 100}, P{300, 300}}, "B2"});
  s.push_back({"corner-135", {P{100, 120}, P{300, 120}, P{160, 260}}, "A1"});
  s.push_back({"hairpin-170", {P{80, 200}, P{320, 200}, P{90, 240}}, "A1"});
  s.push_back({"zigzag", {P{60, 100}, P{140, 300}, P{220, 100}, P{300, 300}, P{360, 120}}, "C1"});
  s.push_back({"spiral", [] {
                 geometry::Polyline p;
                 for (int i = 0; i <= 120; ++i) {
                   const double a = i * 0.1, r = 30 + 1.2 * i;
                   p.push_back({200 + r * std::cos(a), 200 + r * std::sin(a)});
                 }
                 return p;
               }(), "H1"});
  s.push_back({"tiny", {P{200, 200}, P{202, 201}}, "E1"});
  s.push_back({"tiny-sub-pixel", {P{200, 200}, P{200.4, 200.2}}, "E1"});
  s.push_back({"dense-jitter", [] {
                 geometry::Polyline p;
                 for (int i = 0; i <= 200; ++i) p.push_back({100 + i * 1.0, 200 + ((i % 2) ? 0.8 : -0.8)});
                 return p;
               }(), "A1"});
  s.push_back({"repeated-points", {P{100, 100}, P{100, 100}, P{200, 150}, P{200, 150}, P{300, 120}}, "A1"});
  return s;
}

}  // namespace bifa::brush::testing
