#pragma once
// The traces file, "bifa-traces/1": how other front-ends and tablets hand
// traces to Bifa. Stable and documented in docs/formats.md.
//
//   {"format": "bifa-traces/1", "frame": [400, 400],
//    "characters": [{"id": "any label",
//                    "strokes": [{"points": [[x, y], ...], "pressure": [p, ...]}]}]}
//
// Points are in the given frame, y down; they are scaled into the 400x400
// copybook frame on reading. `pressure` is optional. `id` is opaque.
#include "bifa/engine/analysis.h"
#include "bifa/geometry/diagnostic.h"

#include <array>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace bifa::engine {

struct TracesDocument {
  std::array<double, 2> frame{400, 400};  // as given in the file
  std::vector<CharacterTraces> characters;  // points already in the 400 frame
};

struct TracesLoad {
  TracesDocument document;  // every character that could be read
  Diagnostics diagnostics;  // line/column for JSON syntax, a JSON path for structure
  bool ok() const { return !hasErrors(diagnostics); }
};

// Structural problems in one character (a stroke that is not a list of
// points, say) drop that character with an error; the others are kept.
// Trajectory-level problems (too few points, NaN) are left to Analyzer.
TracesLoad parseTraces(std::string_view text, const std::string& fileName = {});
TracesLoad readTraces(const std::filesystem::path& file);
// Writes a document in the 400 frame, points with shortest round-trip numbers.
std::string writeTraces(const std::vector<CharacterTraces>& characters);

}  // namespace bifa::engine
