#pragma once
// JSON output shared by every writer: the one shape a diagnostic takes in
// any Bifa JSON document (bifa classify / infer --json, pack reports).
#include "bifa/geometry/diagnostic.h"

#include <nlohmann/json.hpp>

namespace bifa::json {

// {"severity": "error", "code": ..., "message": ..., "path": ...}: the
// fields of machine output. `path` is the JSON pointer or logical path ("" if
// none). "file", "line", "column" (1-based, bytes) and "offset" (0-based,
// bytes) follow only where the diagnostic knows them (a CSV cell, a JSON
// token), so a program reading the report finds the place as a person
// reading bifa::format does.
[[nodiscard]] nlohmann::json diagnosticJson(const Diagnostic& diagnostic);
// One diagnosticJson per diagnostic, in order.
[[nodiscard]] nlohmann::json diagnosticsJson(const Diagnostics& diagnostics);

}  // namespace bifa::json
