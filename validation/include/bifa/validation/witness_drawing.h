#pragma once
// "The witness drawn as a stroke" (issue 5): for each overlap or gap of a
// report, a synthetic stroke whose attributes are the witness, rendered with
// a style pack's brush profiles, next to the copybook glyph (Debian Kai font)
// of a real corpus character inside the finding's region. One PNG per
// finding plus an index.html, so the expert sees what is uncovered or
// contested.
//
// Frame: the seed's 400 x 400 copybook frame, y down (seed 000 §3.1), as
// the attributes are.
#include "bifa/geometry/diagnostic.h"
#include "bifa/geometry/polyline.h"
#include "bifa/validation/validate.h"

#include <filesystem>
#include <string>
#include <vector>

namespace bifa::validation {

// A trajectory of the witness's type (INPUT), position and length, in the 400
// frame: from (HEADX, HEADY), extending LENGX / LENGY in the direction of the
// code (A1 right, B1 down, C1 down-left, D1 down-right, E4/F1 up-right, F3 a
// hook up-left, ...), or to (TAILX, TAILY) when `useTail`; curved codes (C2,
// C3, G1, H1) bow, B2 turns a right angle. Each extent is at least a few
// pixels (E/F codes 25, others 60) so that a witness at a domain corner
// still draws. Points are shifted (not clipped) into [0, 400].
geometry::Polyline witnessTrajectory(const engine::SegmentAttributes& witness, bool useTail = false);

// Defaults:
//   directory   (required)   created if needed; files in it are replaced
//   profiles    ""           a brush profiles file (a pack's profiles.json);
//                            empty: strokes are drawn as plain 6 px lines
//   font        ""           a Kai font; empty: the first of
//                            brush::defaultKaiFonts(); none: no glyph, no text
//   top         10           findings drawn: the first N overlaps and gaps in
//                            report order (ranked by corpus count when the
//                            report was ranked)
//   pane        320          px per pane (stroke panes, glyph pane)
struct WitnessDrawingOptions {
  std::filesystem::path directory;
  std::string profiles;
  std::string font;
  std::size_t top = 10;
  int pane = 320;
};

struct WitnessDrawing {
  std::string file;      // PNG file name inside the directory, e.g. "01-gap-A1.png"
  std::size_t finding = 0;  // index into report.findings
  std::string example;   // corpus label of the glyph shown ("东#3"), or ""
};

struct WitnessDrawingResult {
  std::vector<WitnessDrawing> drawings;  // in report order
  std::string index;                     // "index.html", or "" when not written
  Diagnostics diagnostics;               // witness.* (I/O, font, profiles)
  [[nodiscard]] bool ok() const { return !hasErrors(diagnostics); }
};

// Draws the first `top` overlap and gap findings that have a witness. Panes:
// one stroke pane per distinct style of the finding (a gap: the base profile
// of its INPUT), each on a nine-grid (九宮格, seed 000 §4.3.2.2 principle 2),
// then the glyph of the finding's first corpus example. Errors
// ("witness.io-error", "witness.bad-profiles") stop the drawing; a missing
// font is a Warning ("witness.no-font"). Files already written stay.
[[nodiscard]] WitnessDrawingResult drawWitnesses(const ValidationReport& report, const WitnessDrawingOptions& options);

}  // namespace bifa::validation
