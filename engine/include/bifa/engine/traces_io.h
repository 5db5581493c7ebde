#pragma once
// The traces file, "bifa-traces/1": how other front-ends and tablets hand
// traces to Bifa. Stable and documented in docs/formats.md.
//
//   {"format": "bifa-traces/1", "frame": [400, 400],
//    "characters": [{"id": "any label",
//                    "strokes": [{"points": [[x, y], ...], "pressure": [p, ...],
//                                 "name": "横", "outline": "M x y L x y ... Z"}]}]}
//
// Points are in the given frame, y down; they are scaled into the 400x400
// copybook frame on reading. `pressure`, `name` and `outline` are optional.
// `outline` is the stroke's shape as SVG path data (M L H V Q C S Z) in the
// same frame; it is flattened into Trajectory::outline. `id` is opaque.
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

// What the reader accepts; above a limit it refuses with a diagnostic
// (docs/formats.md lists them). The defaults are the CLI's limits.
//   maxBytes       64 MiB    the file; nothing is read (json.too-large). This
//                            also bounds the points in all (6 bytes a point at
//                            least) and the memory: reading takes about 7x
//                            the file at its peak (bifa-bench io), so about
//                            450 MiB at the limit, ~40,000 corpus characters
//   maxCharacters  100,000   the whole document is refused (traces.too-many-characters)
//   maxStrokes     256       per character; that character is dropped (traces.too-many-strokes)
//   maxPoints      100,000   per stroke (a 200 Hz tablet for 8 minutes), and per
//                            outline (a curve counts 64 points); that
//                            character is dropped (traces.too-many-points)
// An outline's points must lie within one frame of the frame
// (traces.outline-range); its path syntax errors are traces.outline.
// The frame's sides, in the file's units: a tablet's counts or a scan's pixels.
inline constexpr double kMinFrame = 1e-3;
inline constexpr double kMaxFrame = 1e9;

struct TracesLimits {
  std::size_t maxBytes = std::size_t(64) << 20;
  std::size_t maxCharacters = 100'000;
  std::size_t maxStrokes = 256;
  std::size_t maxPoints = 100'000;
};

struct TracesLoad {
  TracesDocument document;  // every character that could be read
  Diagnostics diagnostics;  // line/column for JSON syntax, a JSON path for structure
  [[nodiscard]] bool ok() const { return !hasErrors(diagnostics); }
};

// Structural problems in one character (a stroke that is not a list of
// points, say) drop that character with an error; the others are kept.
// Trajectory-level problems (too few points, points outside the frame) are
// left to Analyzer. The JSON itself is read by bifa/json/reader.h, whose
// json.* diagnostics (syntax, number-range, utf8, too-deep, ...) come back
// unchanged. Never throws (std::bad_alloc aside) and never prints.
[[nodiscard]] TracesLoad parseTraces(std::string_view text, const std::string& fileName = {},
                                     const TracesLimits& limits = {});
[[nodiscard]] TracesLoad readTraces(const std::filesystem::path& file, const TracesLimits& limits = {});
// Writes a document in the 400 frame, points with shortest round-trip numbers;
// an outline as M/L/Z path data, one subpath a polygon.
[[nodiscard]] std::string writeTraces(const std::vector<CharacterTraces>& characters);

}  // namespace bifa::engine
