#pragma once
// The JSON reader's own rules (bifa/json/reader.h), checked on the
// diagnostics of any reader built on it. Needs bifa::json.
//
// Every json.* diagnostic that is about a place in the text (all but
// json.too-large and json.io) carries the byte offset, and the line and
// column that bifa::json::locate gives for that offset. All but json.utf8
// (found before parsing starts, when no value is being read) also carry
// the JSON pointer of the value being read ("/" at the top).
#include "fuzz_checks.h"

#include "bifa/json/reader.h"

#include <string_view>

namespace bifa::fuzz {

inline bool checkJsonDiagnostics(const Diagnostics& diagnostics, std::string_view text) {
  for (const Diagnostic& d : diagnostics) {
    if (d.code.rfind("json.", 0) != 0 || d.code == "json.too-large" || d.code == "json.io") continue;
    if (d.where.offset < 0 || d.where.offset > std::int64_t(text.size()))
      return broken("json diagnostic without an offset in the text", &d);
    Location at;
    bifa::json::locate(text, std::size_t(d.where.offset), at);
    if (at.line != d.where.line || at.column != d.where.column)
      return broken("json diagnostic: line/column do not match the offset", &d);
    if (d.code != "json.utf8" && (d.where.path.empty() || d.where.path[0] != '/'))
      return broken("json diagnostic without a JSON pointer", &d);
  }
  return true;
}

}  // namespace bifa::fuzz
