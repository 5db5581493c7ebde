#pragma once
// JSON output shared by every writer: the one shape a diagnostic takes in
// any Bifa JSON document (bifa classify / infer --json, pack reports).
#include "bifa/geometry/diagnostic.h"

#include <nlohmann/json.hpp>

namespace bifa::json {

// {"severity": "error", "code": ..., "message": ..., "path": ...}: the
// fields of machine output. `path` is the JSON pointer or logical path ("" if
// none); file, line and column stay in the human form (bifa::format).
[[nodiscard]] nlohmann::json diagnosticJson(const Diagnostic& diagnostic);
// One diagnosticJson per diagnostic, in order.
[[nodiscard]] nlohmann::json diagnosticsJson(const Diagnostics& diagnostics);

}  // namespace bifa::json
