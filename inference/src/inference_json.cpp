#include "bifa/inference/inference_json.h"

#include "bifa/engine/analysis_json.h"
#include "bifa/json/writer.h"

namespace bifa::inference {

namespace {

nlohmann::json cellJson(const grids::CellExplanation& c) {
  nlohmann::json j = {{"attribute", std::string(engine::spec(c.attribute).name)},
                      {"condition", c.condition},
                      {"value", c.value},
                      {"holds", c.holds}};
  if (!c.related.empty()) j["related"] = c.related;
  return j;
}

}  // namespace

nlohmann::json explainJson(const std::vector<grids::RowExplanation>& rows) {
  nlohmann::json out = nlohmann::json::array();
  for (const grids::RowExplanation& r : rows) {
    nlohmann::json cells = nlohmann::json::array();
    for (const grids::CellExplanation& c : r.cells) cells.push_back(cellJson(c));
    out.push_back({{"rule", r.ruleId}, {"style", r.style}, {"cells", cells}});
  }
  return out;
}

nlohmann::json whyNotJson(const std::vector<grids::NearMiss>& misses) {
  nlohmann::json out = nlohmann::json::array();
  for (const grids::NearMiss& m : misses) {
    nlohmann::json j = {{"rule", m.ruleId}, {"style", m.style}, {"first_failure", cellJson(m.firstFailure)},
                        {"failing_cells", m.failingCells}};
    j["distance"] = m.distance ? nlohmann::json(*m.distance) : nlohmann::json(nullptr);
    out.push_back(j);
  }
  return out;
}

nlohmann::json characterJson(const Inferencer& inf, const CharacterInference& r, const InferenceJsonOptions& o) {
  nlohmann::json c = engine::analysisJson(r.analysis);
  for (std::size_t i = 0; i < r.analysis.strokes.size(); ++i) {
    const engine::StrokeResult& sr = r.analysis.strokes[i];
    if (!sr.valid) continue;
    for (int k = 0; k < sr.segmentCount; ++k) {
      const std::size_t seg = std::size_t(sr.firstSegment + k);
      const SegmentStyle& s = r.segments[seg];
      nlohmann::json& j = c["strokes"][i]["segments"][std::size_t(k)];
      j["style"] = s.style ? nlohmann::json(*s.style) : nlohmann::json(nullptr);
      j["rules"] = s.rules;
      j["outcome"] = engine::outcomeName(s.outcome);
      if (s.styles.size() > 1) j["styles"] = s.styles;
      const engine::SegmentAttributes& attrs = r.analysis.segments[seg].attributes;
      if (o.explain) j["explain"] = explainJson(inf.explain(attrs, s.rules));
      if (o.whyNot) j["why_not"] = whyNotJson(inf.whyNot(attrs));
    }
  }
  c["complete"] = r.complete;
  for (const Diagnostic& d : r.diagnostics) c["diagnostics"].push_back(json::diagnosticJson(d));
  return c;
}

}  // namespace bifa::inference
