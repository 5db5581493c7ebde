#include "bifa/json/writer.h"

namespace bifa::json {

nlohmann::json diagnosticJson(const Diagnostic& d) {
  nlohmann::json j = {{"severity", severityName(d.severity)}, {"code", d.code}, {"message", d.message}, {"path", d.where.path}};
  if (!d.where.file.empty()) j["file"] = d.where.file;
  if (d.where.line >= 0) j["line"] = d.where.line;
  if (d.where.column >= 0) j["column"] = d.where.column;
  if (d.where.offset >= 0) j["offset"] = d.where.offset;
  return j;
}

nlohmann::json diagnosticsJson(const Diagnostics& diagnostics) {
  nlohmann::json out = nlohmann::json::array();
  for (const Diagnostic& d : diagnostics) out.push_back(diagnosticJson(d));
  return out;
}

}  // namespace bifa::json
