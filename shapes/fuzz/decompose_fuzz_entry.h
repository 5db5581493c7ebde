#pragma once
// Fuzz entry of decompose_fuzz (docs/fuzzing.md): seed 001's stage A after
// the image reader, on shapes no font draws. Shared by the libFuzzer target
// (decompose_fuzz.cpp) and the replay test (tests/shapes/fuzz_replay_test.cpp).
//
// Input, by byte 0:
//   even  bytes 1 and 2 give a grid of w x h cells (1..32 each), the rest
//         its bits row by row (missing bits are paper); each cell is a 4 x 4
//         block of ink, and shapes::traceImage runs on the image (threshold,
//         potrace, decomposition, thinning, order);
//   odd   the rest is little-endian int16 pairs, each / 16 a point: the outer
//         contour of one shape, (-32768, -32768) starting a hole; then
//         shapes::decompose on it and shapes::centralAxis of every stroke.
//         Contours may cross themselves, repeat points or have no area.
//
// Invariants (false = broken, the fuzzer saves the input):
//   - diagnostics follow fuzz_checks.h;
//   - a trace with no error has finite strokes: outlines of 3 or more points
//     and axes within the image grown by its own size, widths one per axis
//     point and finite, components in range, and the same input traced
//     again gives the same strokes (determinism);
//   - a decomposition has one component index per stroke, finite stroke
//     contours, no more strokes than its cut limit allows, and work within
//     maxWork;
//   - a central axis is finite, with one width per point, and its walks
//     scored no more than maxPairs.
#include "fuzz_checks.h"

#include "bifa/shapes/decompose.h"
#include "bifa/shapes/thin.h"
#include "bifa/shapes/trace.h"

#include <cmath>
#include <cstddef>
#include <cstdint>

namespace bifa::fuzz::decompose_fuzz {

inline bool finite(geometry::Point p) { return std::isfinite(p.x) && std::isfinite(p.y); }

inline bool finiteLine(const geometry::Polyline& line) {
  for (const geometry::Point& p : line)
    if (!finite(p)) return false;
  return true;
}

inline bool checkAxis(const geometry::Polyline& axis, const std::vector<double>& widths, const char* what) {
  if (!finiteLine(axis)) return broken(std::string(what) + ": a non-finite axis point");
  if (!widths.empty() && widths.size() != axis.size()) return broken(std::string(what) + ": widths not one per axis point");
  for (double w : widths)
    if (!std::isfinite(w) || w < 0) return broken(std::string(what) + ": a width is negative or not finite");
  return true;
}

inline bool sameTrace(const shapes::Trace& a, const shapes::Trace& b) {
  if (a.strokes.size() != b.strokes.size() || a.level != b.level) return false;
  for (std::size_t i = 0; i < a.strokes.size(); ++i)
    if (a.strokes[i].axis != b.strokes[i].axis || a.strokes[i].outline.outer != b.strokes[i].outline.outer)
      return false;
  return true;
}

inline bool fuzzImage(const std::uint8_t* data, std::size_t size) {
  if (size < 3) return true;
  const int w = 1 + data[1] % 32, h = 1 + data[2] % 32;
  constexpr int kCell = 4;
  geometry::GreyImage image(w * kCell, h * kCell);
  for (int cy = 0; cy < h; ++cy)
    for (int cx = 0; cx < w; ++cx) {
      const std::size_t bit = std::size_t(cy) * std::size_t(w) + std::size_t(cx), byte = 3 + bit / 8;
      if (byte >= size || !((data[byte] >> (bit % 8)) & 1)) continue;
      for (int y = 0; y < kCell; ++y)
        for (int x = 0; x < kCell; ++x) image.at(cx * kCell + x, cy * kCell + y) = 255;
    }
  // The polygon path's budgets (below), for the same reason: with the
  // defaults a 92 px grid of specks and bars (crashes/timeout-6e1a06d5…)
  // traces in about 0.3 s, 4-9 s under ASan, and traced twice it passed
  // libFuzzer's 10 s timeout on a busy machine.
  shapes::TraceOptions options;
  options.decompose.maxWork = 1e6;
  options.thin.maxPairs = 2e5;
  const shapes::Trace t = shapes::traceImage(image, options);
  if (!checkDiagnostics(t.diagnostics, size)) return false;
  if (t.decomposeWork > options.decompose.maxWork) return broken("traceImage: the decomposition passed maxWork");
  if (!t.ok()) return true;
  const double W = image.width, H = image.height;
  int components = 0;
  for (const shapes::TracedStroke& s : t.strokes) components = std::max(components, s.component + 1);
  for (const shapes::TracedStroke& s : t.strokes) {
    if (s.outline.outer.size() < 3 || !finiteLine(s.outline.outer)) return broken("a traced outline is degenerate or not finite");
    if (!checkAxis(s.axis, s.widths, "trace")) return false;
    for (const geometry::Point& p : s.axis)
      if (p.x < -W || p.x > 2 * W || p.y < -H || p.y > 2 * H) return broken("a traced axis leaves the image far behind");
    if (s.component < 0 || s.component >= components) return broken("a stroke's component is out of range");
  }
  if (!sameTrace(t, shapes::traceImage(image, options))) return broken("the same image traced twice gives different strokes");
  return true;
}

inline bool fuzzPolygon(const std::uint8_t* data, std::size_t size) {
  shapes::Shape shape;
  geometry::Polyline* contour = &shape.outer;
  for (std::size_t at = 1; at + 4 <= size; at += 4) {
    const auto x = std::int16_t(std::uint16_t(data[at] | (data[at + 1] << 8)));
    const auto y = std::int16_t(std::uint16_t(data[at + 2] | (data[at + 3] << 8)));
    if (x == -32768 && y == -32768) {
      shape.holes.emplace_back();
      contour = &shape.holes.back();
      continue;
    }
    contour->push_back({x / 16.0, y / 16.0});
  }
  // Budgets a hundredth of the defaults keep each run short under ASan
  // (a run is the fuzzer's unit of progress); the bounds work the same way
  // at any budget.
  shapes::DecomposeOptions options;
  options.maxWork = 1e6;
  shapes::ThinOptions thin;
  thin.maxPairs = 2e5;
  const shapes::Decomposition d = shapes::decompose(shape, options);
  if (!checkDiagnostics(d.diagnostics, size)) return false;
  if (d.component.size() != d.strokes.size()) return broken("decompose: not one component index per stroke");
  if (d.strokes.size() > std::size_t(options.maxCuts) * 8 + 1) return broken("decompose: more strokes than its cuts allow");
  if (d.work > options.maxWork) return broken("decompose: the work passed maxWork");
  for (const shapes::Shape& s : d.strokes) {
    if (!finiteLine(s.outer)) return broken("decompose: a stroke contour is not finite");
    const shapes::CentralAxis axis = shapes::centralAxis(s, thin);
    if (!checkDiagnostics(axis.diagnostics, size)) return false;
    if (!checkAxis(axis.axis, axis.widths, "centralAxis")) return false;
    if (axis.pairsScored > thin.maxPairs) return broken("centralAxis: the walks passed maxPairs");
  }
  return true;
}

inline bool fuzzOne(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return true;
  return (data[0] & 1) ? fuzzPolygon(data, size) : fuzzImage(data, size);
}

}  // namespace bifa::fuzz::decompose_fuzz
