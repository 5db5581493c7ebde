#include "bifa/json/writer.h"

namespace bifa::json {

nlohmann::json diagnosticJson(const Diagnostic& d) {
  return {{"severity", severityName(d.severity)}, {"code", d.code}, {"message", d.message}, {"path", d.where.path}};
}

nlohmann::json diagnosticsJson(const Diagnostics& diagnostics) {
  nlohmann::json out = nlohmann::json::array();
  for (const Diagnostic& d : diagnostics) out.push_back(diagnosticJson(d));
  return out;
}

}  // namespace bifa::json
