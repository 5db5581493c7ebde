#pragma once
// What profile.cpp (the model) and profile_json.cpp (its file format) share.
#include "bifa/geometry/diagnostic.h"

#include <string>
#include <string_view>
#include <utility>

namespace bifa::brush::detail {

// A diagnostic at `path` (a JSON pointer) of `file` ("" = no file).
inline Diagnostic diag(Severity s, std::string code, std::string message, std::string path, std::string_view file = "") {
  Diagnostic d;
  d.severity = s;
  d.code = std::move(code);
  d.message = std::move(message);
  d.where.path = std::move(path);
  d.where.file = std::string(file);
  return d;
}

}  // namespace bifa::brush::detail
