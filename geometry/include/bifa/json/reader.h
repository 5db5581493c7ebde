#pragma once
// The one entry point through which every Bifa reader parses JSON: traces,
// stroke profiles, pack.json, bifa-pack/1 bundles, the corpus files and any
// JSON read later. Nothing else in the project calls the JSON library's
// parser (a test greps the sources for it).
//
// Contract: parse() and readFile() never throw (std::bad_alloc aside) and
// never print. Whatever is wrong with the input comes back as diagnostics,
// each with the file, the 1-based line and column (column in code points),
// the 0-based byte offset and the JSON pointer of the value being read
// (json.io, json.too-large and json.utf8 are found before parsing and have
// no pointer; the first two have no place in the text either):
//
//   json.io             the file cannot be read
//   json.too-large      the text is longer than Limits::maxBytes
//   json.utf8           the text is not valid UTF-8 (offset of the bad byte)
//   json.syntax         not JSON (RFC 8259; no comments, no NaN, no trailing commas)
//   json.number-range   a number that is not a finite double (1e400, -1e308205)
//   json.too-deep       arrays and objects nested deeper than Limits::maxDepth
//   json.duplicate-key  an object names the same key twice (neither is kept)
//
// On any error `value` is null: a caller never sees half a document.
#include "bifa/geometry/diagnostic.h"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace bifa::json {

using Value = nlohmann::json;

// Defaults, and why:
//   maxBytes  256 MiB  the largest file any Bifa reader accepts; readers with a
//                      documented smaller limit (traces: 64 MiB) pass their own
//   maxDepth  64       Bifa's formats nest at most 6 deep; 64 leaves room for
//                      other programs' extra keys and bounds every recursive walk
struct Limits {
  std::size_t maxBytes = std::size_t(256) << 20;
  int maxDepth = 64;
};

struct Parsed {
  Value value;               // null when diagnostics holds an error
  Diagnostics diagnostics;   // empty on success
  [[nodiscard]] bool ok() const { return !hasErrors(diagnostics); }
};

// Parses `text`; `file` names it in the diagnostics (may be empty).
[[nodiscard]] Parsed parse(std::string_view text, const std::string& file = {}, const Limits& limits = {});

// Reads and parses a file. The size limit is checked before the file is read.
[[nodiscard]] Parsed readFile(const std::filesystem::path& path, const Limits& limits = {});

// 1-based line and column (in code points) of a byte offset in `text`.
void locate(std::string_view text, std::size_t offset, Location& where);

// Checked accessors for readers, so that a reader never calls get<>() on a
// value of the wrong kind or out of range (which throws or is undefined).
//   number():  a JSON number (integer or float) as a finite double
//   integer(): a JSON integer, or a float with no fractional part, in [lo, hi]
[[nodiscard]] std::optional<double> number(const Value& v);
[[nodiscard]] std::optional<std::int64_t> integer(const Value& v, std::int64_t lo, std::int64_t hi);

// "/a/b~1c/0": a JSON pointer token escaped per RFC 6901.
[[nodiscard]] std::string pointerToken(std::string_view key);

}  // namespace bifa::json
