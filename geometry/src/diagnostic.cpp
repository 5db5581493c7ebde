#include "bifa/geometry/diagnostic.h"

#include <algorithm>

namespace bifa {

bool hasErrors(const Diagnostics& diagnostics) {
  return std::any_of(diagnostics.begin(), diagnostics.end(),
                     [](const Diagnostic& d) { return d.severity == Severity::Error; });
}

const char* severityName(Severity severity) {
  switch (severity) {
    case Severity::Info: return "info";
    case Severity::Warning: return "warning";
    case Severity::Error: return "error";
  }
  return "error";
}

std::string format(const Diagnostic& d) {
  std::string out;
  if (!d.where.file.empty()) out += d.where.file;
  if (d.where.line >= 0) out += ":" + std::to_string(d.where.line);
  if (d.where.column >= 0) out += ":" + std::to_string(d.where.column);
  if (d.where.offset >= 0) out += (out.empty() ? "" : ":") + std::string("offset ") + std::to_string(d.where.offset);
  if (!d.where.path.empty()) out += (out.empty() ? "" : ": ") + d.where.path;
  if (!out.empty()) out += ": ";
  out += severityName(d.severity);
  out += ": " + d.message;
  if (!d.code.empty()) out += " [" + d.code + "]";
  return out;
}

}  // namespace bifa
