#include "bifa/engine/analysis_json.h"

#include "bifa/json/writer.h"

#include <cmath>

namespace bifa::engine {

nlohmann::json attributesJson(const SegmentAttributes& s, RealPrecision precision) {
  nlohmann::json j = nlohmann::json::object();
  for (const AttributeSpec& a : kAttributeSchema) {
    if (a.type == AttrType::Integer) j[std::string(a.name)] = int(s.number(a.id));
    else if (a.type == AttrType::Real)
      j[std::string(a.name)] = precision == RealPrecision::Exact ? s.number(a.id) : std::round(s.number(a.id) * 100) / 100;
    else j[std::string(a.name)] = s.symbol(a.id);
  }
  return j;
}

nlohmann::json segmentJson(const Segment& s) {
  nlohmann::json j = attributesJson(s.attributes, RealPrecision::Hundredths);
  j["code"] = std::string(name(s.code));
  return j;
}

const char* namedByName(NamedBy namedBy) {
  switch (namedBy) {
    case NamedBy::Stated: return "stated";
    case NamedBy::HandRules: return "hand-rules";
    case NamedBy::Context: return "context";
    case NamedBy::RulesTieBreak: return "hand-rules-tiebreak";
    case NamedBy::Learned: break;
  }
  return "learned";
}

nlohmann::json analysisJson(const CharacterAnalysis& a) {
  nlohmann::json c;
  c["id"] = a.id;
  c["strokes"] = nlohmann::json::array();
  for (const StrokeResult& r : a.strokes) {
    nlohmann::json s;
    if (!r.valid) {
      s["name"] = nullptr;
      s["segments"] = nlohmann::json::array();
    } else {
      s["name"] = std::string(name(r.name));
      s["confidence"] = std::round(r.confidence * 1000) / 1000;
      s["rule_name"] = std::string(name(r.ruleName));
      s["named_by"] = namedByName(r.namedBy);
      // The learned namer's top 3 (absent when it did not run).
      if (r.alternatives[0].probability > 0) {
        s["alternatives"] = nlohmann::json::array();
        for (const NameAlternative& alt : r.alternatives)
          s["alternatives"].push_back(
              {{"name", std::string(name(alt.name))}, {"p", std::round(double(alt.probability) * 1000) / 1000}});
      }
      s["segments"] = nlohmann::json::array();
      for (int k = 0; k < r.segmentCount; ++k) s["segments"].push_back(segmentJson(a.segments[std::size_t(r.firstSegment + k)]));
    }
    c["strokes"].push_back(s);
  }
  c["diagnostics"] = json::diagnosticsJson(a.diagnostics);
  return c;
}

}  // namespace bifa::engine
