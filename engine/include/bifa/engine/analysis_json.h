#pragma once
// JSON of phase 1's results: the one writer of attributes, segments and
// analyses for every front-end (bifa classify --json, bifa infer --json,
// bifa validate --json witnesses, the workbench). Shapes: docs/formats.md.
#include "bifa/engine/analysis.h"

#include <nlohmann/json.hpp>

namespace bifa::engine {

// How reals are written: Exact keeps every digit (machine output that is read
// back, such as validation witnesses); Hundredths rounds to 0.01 px, which is
// below the trace's own precision (classify and infer output).
enum class RealPrecision { Exact, Hundredths };

// {"HEADX": 120.5, ..., "NEXT2": "nil"}: every attribute of the schema by name.
[[nodiscard]] nlohmann::json attributesJson(const SegmentAttributes& attributes, RealPrecision precision);
// {"code": "A1", ...attributes (Hundredths)}.
[[nodiscard]] nlohmann::json segmentJson(const Segment& segment);
// "learned", "hand-rules" or "stated".
[[nodiscard]] const char* namedByName(NamedBy namedBy);
// {"id", "strokes": [{"name", "confidence", "rule_name", "named_by",
// "alternatives"?, "segments"}], "diagnostics"}; a rejected stroke has
// "name": null and no segments.
[[nodiscard]] nlohmann::json analysisJson(const CharacterAnalysis& analysis);

}  // namespace bifa::engine
