#pragma once
// Fuzz entry of kanjivg_fuzz (docs/fuzzing.md): the KanjiVG file reader,
// corpus::parseKanjiVG, on the whole input as one SVG file. Shared by the
// libFuzzer target (kanjivg_fuzz.cpp) and the replay test
// (tests/corpus/kanjivg_fuzz_replay_test.cpp).
//
// Invariants (false = broken, the fuzzer saves the input):
//   - diagnostics follow fuzz_checks.h (offsets inside the text, the file named);
//   - no error means at least one stroke; every stroke read has two or more
//     finite points;
//   - kanjiVGClasses of every type read gives distinct classes.
#include "fuzz_checks.h"

#include "bifa/corpus/kanjivg.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace bifa::fuzz::kanjivg_fuzz {

inline constexpr const char* kFile = "fuzz.svg";

inline bool fuzzOne(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = asText(data, size);
  const corpus::KanjiVGParse parsed = corpus::parseKanjiVG(text, U'\u5fc3', kFile);
  if (!checkDiagnostics(parsed.diagnostics, size, kFile)) return false;
  if (parsed.ok() && parsed.character.strokes.empty()) return broken("no error but no strokes");
  for (const corpus::KanjiVGStroke& s : parsed.character.strokes) {
    if (s.line.size() < 2) return broken("a stroke with fewer than two points");
    for (const geometry::Point& p : s.line)
      if (!std::isfinite(p.x) || !std::isfinite(p.y)) return broken("a non-finite point");
    std::vector<engine::StrokeClass> classes = corpus::kanjiVGClasses(s.type);
    std::sort(classes.begin(), classes.end());
    if (std::adjacent_find(classes.begin(), classes.end()) != classes.end()) return broken("repeated classes");
  }
  return true;
}

}  // namespace bifa::fuzz::kanjivg_fuzz
