#pragma once
// Fuzz entry of traces_fuzz (docs/fuzzing.md): the "bifa-traces/1" reader,
// engine::parseTraces, then phase 1 (engine::Analyzer) on what it read.
// Shared by the libFuzzer target (traces_fuzz.cpp) and the replay test
// (tests/engine/traces_fuzz_replay_test.cpp). The input is the whole file.
//
// Invariants (false = broken, the fuzzer saves the input):
//   - diagnostics follow fuzz_checks.h and json_checks.h (offsets in the
//     text, line/column of json.* matching their offset, codes, the file);
//   - read with tight limits (a few characters, strokes, points) the
//     characters kept are a subsequence of those read with the defaults,
//     and an input within the tight limits reads the same under both;
//   - a document read with no error has finite points and pressures,
//     outline polygons of 3 or more points within one frame of the frame and
//     at most 2 x maxPoints of them a stroke, and
//     writeTraces -> parseTraces gives it back exactly (ids, points, pressure,
//     outlines);
//   - phase 1 gives one StrokeResult per trajectory, segment ranges inside
//     the segment list, confidences in [0, 1] and every numeric attribute in
//     its domain (engine/attributes.h).
#include "fuzz_checks.h"
#include "json_checks.h"

#include "bifa/engine/analysis.h"
#include "bifa/engine/stroke_model.h"
#include "bifa/engine/traces_io.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

namespace bifa::fuzz::traces_fuzz {

inline constexpr const char* kFile = "fuzz.traces.json";

inline bool sameTrajectory(const engine::Trajectory& a, const engine::Trajectory& b) {
  if (a.points.size() != b.points.size() || a.pressure != b.pressure || a.outline.size() != b.outline.size())
    return false;
  for (std::size_t i = 0; i < a.points.size(); ++i)
    if (a.points[i].x != b.points[i].x || a.points[i].y != b.points[i].y) return false;
  for (std::size_t k = 0; k < a.outline.size(); ++k) {
    if (a.outline[k].size() != b.outline[k].size()) return false;
    for (std::size_t i = 0; i < a.outline[k].size(); ++i)
      if (a.outline[k][i].x != b.outline[k][i].x || a.outline[k][i].y != b.outline[k][i].y) return false;
  }
  return true;
}

inline bool sameCharacter(const engine::CharacterTraces& a, const engine::CharacterTraces& b) {
  if (a.id != b.id || a.strokes.size() != b.strokes.size()) return false;
  for (std::size_t s = 0; s < a.strokes.size(); ++s)
    if (!sameTrajectory(a.strokes[s], b.strokes[s])) return false;
  return true;
}

// The learned namer (with the hand rules beside it) when the shipped model
// is at hand, else the hand rules alone. Loaded once per process.
inline const engine::Analyzer& analyzer() {
  static const engine::Analyzer a = [] {
#ifdef BIFA_SOURCE_DIR
    Diagnostics ignored;
    if (auto model = engine::StrokeModel::load(std::string(BIFA_SOURCE_DIR) + "/engine/models/phase1_mlp.txt", ignored))
      return engine::Analyzer(std::make_shared<const engine::StrokeModel>(std::move(*model)));
#endif
    return engine::Analyzer();
  }();
  return a;
}

inline bool checkAnalysis(const engine::CharacterTraces& ch, const engine::CharacterAnalysis& a, std::size_t size) {
  if (!checkDiagnostics(a.diagnostics, size)) return false;
  if (a.strokes.size() != ch.strokes.size()) return broken("analysis: not one StrokeResult per trajectory");
  for (const engine::StrokeResult& s : a.strokes) {
    if (s.firstSegment < 0 || s.segmentCount < 0 ||
        std::size_t(s.firstSegment) + std::size_t(s.segmentCount) > a.segments.size())
      return broken("analysis: a stroke's segments lie outside the segment list");
    if (!(s.confidence >= 0 && s.confidence <= 1)) return broken("analysis: confidence outside [0, 1]");
  }
  for (const engine::Segment& seg : a.segments) {
    if (seg.stroke < 0 || std::size_t(seg.stroke) >= ch.strokes.size())
      return broken("analysis: a segment names no input stroke");
    if (!std::isfinite(seg.length) || seg.length < 0 || !std::isfinite(seg.deviation))
      return broken("analysis: segment length or deviation not finite");
    for (int k = 0; k < engine::kAttributeCount; ++k) {
      const auto attr = engine::Attr(k);
      if (!engine::isNumeric(attr)) continue;
      const double v = seg.attributes.number(attr);
      const engine::AttributeSpec& spec = engine::spec(attr);
      if (!(v >= spec.min && v <= spec.max))
        return broken("analysis: attribute " + std::string(spec.name) + " = " + std::to_string(v) +
                      " outside its domain");
    }
    if (seg.attributes.nth > seg.attributes.strkn) return broken("analysis: NTH > STRKN");
  }
  return true;
}

inline bool fuzzOne(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = asText(data, size);
  const engine::TracesLoad r = engine::parseTraces(text, kFile);
  if (!checkDiagnostics(r.diagnostics, size, kFile) || !checkJsonDiagnostics(r.diagnostics, text)) return false;

  engine::TracesLimits tight;
  tight.maxCharacters = 3;
  tight.maxStrokes = 4;
  tight.maxPoints = 16;
  const engine::TracesLoad t = engine::parseTraces(text, kFile, tight);
  if (!checkDiagnostics(t.diagnostics, size, kFile) || !checkJsonDiagnostics(t.diagnostics, text)) return false;
  {
    std::size_t j = 0;
    for (const engine::CharacterTraces& ch : t.document.characters) {
      while (j < r.document.characters.size() && !sameCharacter(r.document.characters[j], ch)) ++j;
      if (j == r.document.characters.size())
        return broken("tight limits kept a character that the default limits did not read the same");
      ++j;
    }
    if (t.ok() && (!r.ok() || t.document.characters.size() != r.document.characters.size()))
      return broken("an input within the tight limits reads differently under the defaults");
  }

  for (const engine::CharacterTraces& ch : r.document.characters) {
    if (!checkAnalysis(ch, analyzer().analyze(ch), size)) return false;
  }

  if (!r.ok()) return true;
  for (const engine::CharacterTraces& ch : r.document.characters)
    for (const engine::Trajectory& tr : ch.strokes) {
      for (const geometry::Point& p : tr.points)
        if (!std::isfinite(p.x) || !std::isfinite(p.y))
          return broken("a document read with no error holds a non-finite point (id " + ch.id + ")");
      for (double p : tr.pressure)
        if (!std::isfinite(p)) return broken("a document read with no error holds a non-finite pressure");
      std::size_t outlinePoints = 0;
      for (const geometry::Polyline& poly : tr.outline) {
        if (poly.size() < 3) return broken("an outline polygon has fewer than 3 points");
        outlinePoints += poly.size();
        for (const geometry::Point& p : poly)
          if (!(p.x >= -400 && p.x <= 800 && p.y >= -400 && p.y <= 800))
            return broken("an outline point lies more than one frame outside the frame");
      }
      if (outlinePoints > 2 * engine::TracesLimits{}.maxPoints) return broken("an outline flattened into too many points");
    }
  const std::string written = engine::writeTraces(r.document.characters);
  const engine::TracesLoad back = engine::parseTraces(written, kFile);
  if (!back.ok()) {
    const Diagnostic* d = back.diagnostics.empty() ? nullptr : &back.diagnostics.front();
    return broken("writeTraces output does not read back", d);
  }
  if (back.document.characters.size() != r.document.characters.size())
    return broken("writeTraces -> parseTraces changed the number of characters");
  for (std::size_t c = 0; c < back.document.characters.size(); ++c)
    if (!sameCharacter(back.document.characters[c], r.document.characters[c]))
      return broken("writeTraces -> parseTraces changed character " + std::to_string(c));
  return true;
}

}  // namespace bifa::fuzz::traces_fuzz
