#pragma once
// Diagnostics shared by every Bifa library. Libraries never print: parsers,
// compilers and validators return a result plus a list of these.
#include <cstdint>
#include <string>
#include <vector>

namespace bifa {

enum class Severity { Info, Warning, Error };

// Where a problem sits. Every field is optional (-1 / empty = unknown).
// Rows, columns and lines are 1-based; offset is a 0-based byte offset.
struct Location {
  std::string file;
  int line = -1;
  int column = -1;
  std::int64_t offset = -1;
  std::string path;  // a JSON pointer or a logical path such as "characters[3].strokes[1]"
};

struct Diagnostic {
  Severity severity = Severity::Error;
  std::string code;     // stable machine-readable code, e.g. "traces.too-few-points"
  std::string message;  // human-readable, one sentence
  Location where;
};

using Diagnostics = std::vector<Diagnostic>;

[[nodiscard]] bool hasErrors(const Diagnostics& diagnostics);
const char* severityName(Severity severity);
// "file:line:column: error: message [code]" with the parts that are known.
[[nodiscard]] std::string format(const Diagnostic& diagnostic);

}  // namespace bifa
