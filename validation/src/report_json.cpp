#include "bifa/validation/report_json.h"

#include "bifa/engine/analysis_json.h"
#include "bifa/json/writer.h"

namespace bifa::validation {

namespace {

nlohmann::json setJson(const CellSet& s) {
  nlohmann::json j;
  j["any"] = s.any;
  if (!s.any) {
    j["intervals"] = nlohmann::json::array();
    for (const auto& iv : s.intervals)
      j["intervals"].push_back({{"lo", iv.lo}, {"hi", iv.hi}, {"loOpen", iv.loOpen}, {"hiOpen", iv.hiOpen}});
    j["bits"] = s.bits;
  }
  return j;
}

nlohmann::json rowJson(const grids::Row& r) {
  nlohmann::json j;
  for (int c = 0; c < engine::kAttributeCount; ++c)
    j[std::string(engine::spec(engine::Attr(c)).name)] = r.cells[std::size_t(c)].text;
  j["STYLE"] = r.style;
  return j;
}

nlohmann::json findingJson(const Finding& f, bool ranked) {
  nlohmann::json x;
  x["severity"] = severityName(f.severity);
  x["code"] = f.code;
  x["kind"] = std::string(toString(f.kind));
  x["group"] = std::string(engine::name(f.group));
  x["rules"] = f.ruleIds;
  x["rows"] = f.rows;
  x["styles"] = f.styles;
  x["region"] = f.regionText;
  x["message"] = f.message;
  // Witnesses are read back (docs/validation.md): every digit is kept.
  if (f.witness) x["witness"] = engine::attributesJson(*f.witness, engine::RealPrecision::Exact);
  if (ranked) x["corpus"] = {{"count", f.corpus.count}, {"examples", f.corpus.examples}};
  nlohmann::json box = nlohmann::json::array();
  for (const auto& s : f.region.columns) box.push_back(setJson(s));
  x["box"] = box;
  return x;
}

}  // namespace

nlohmann::json toJson(const ValidationReport& report, const CorpusCheck* corpus, const std::vector<FixProposal>* fixes,
                      const Diagnostics* import) {
  nlohmann::json j;
  j["schema"] = "bifa.validation/1";
  j["grid"] = report.gridName;
  j["ok"] = report.ok() && !(import && hasErrors(*import));
  j["truncated"] = report.truncated;
  j["summary"] = {{"groups", report.groups},
                  {"errors", report.count(Severity::Error)},
                  {"warnings", report.count(Severity::Warning)},
                  {"infos", report.count(Severity::Info)},
                  {"overlapSets", report.count(FindingKind::Overlap)},
                  {"gapBoxes", report.count(FindingKind::Gap)}};
  if (corpus) j["corpus"] = {{"segments", corpus->segments}, {"epsilon", corpus->epsilon}};
  if (import && !import->empty()) j["import"] = json::diagnosticsJson(*import);
  j["findings"] = nlohmann::json::array();
  for (const Finding& f : report.findings) j["findings"].push_back(findingJson(f, report.ranked));
  if (corpus) {
    j["sensitive"] = nlohmann::json::array();
    for (const auto& s : corpus->sensitive)
      j["sensitive"].push_back({{"label", s.label}, {"attribute", std::string(engine::spec(s.attribute).name)},
                                {"delta", s.delta}, {"before", s.before}, {"after", s.after}});
  }
  if (fixes) {
    j["fixes"] = nlohmann::json::array();
    for (const auto& p : *fixes) {
      nlohmann::json rows = nlohmann::json::array();
      for (const auto& r : p.rows) rows.push_back(rowJson(r));
      j["fixes"].push_back({{"finding", p.finding}, {"description", p.description}, {"replaceRow", p.replaceRow}, {"rows", rows}});
    }
  }
  return j;
}

std::vector<LabeledVector> labeledSegments(const engine::CharacterAnalysis& analysis, const std::string& label) {
  std::vector<LabeledVector> out;
  out.reserve(analysis.segments.size());
  for (std::size_t k = 0; k < analysis.segments.size(); ++k)
    out.push_back({analysis.segments[k].attributes, label + "#" + std::to_string(k + 1)});
  return out;
}

}  // namespace bifa::validation
