#include "phase1_support.h"

#include "bifa/engine/stroke_model.h"
#include "bifa/engine/traces_io.h"

#include <cstdlib>
#include <iostream>

namespace bifa::cli {

std::filesystem::path defaultModelPath() {
  const char* env = std::getenv("BIFA_MODEL");
  return env ? std::filesystem::path(env) : std::filesystem::path(BIFA_DEFAULT_MODEL);
}

engine::Analyzer makeAnalyzer(bool handRules) {
  if (handRules) return engine::Analyzer();
  Diagnostics diags;
  auto model = engine::StrokeModel::load(defaultModelPath(), diags);
  if (!model) {
    printDiagnostics(diags);
    std::cerr << "bifa: falling back to the hand rules\n";
    return engine::Analyzer();
  }
  return engine::Analyzer(std::make_shared<const engine::StrokeModel>(std::move(*model)));
}

bool loadInput(const Context& ctx, const std::string& spec, std::vector<engine::CharacterTraces>& out) {
  if (spec.size() > 5 && spec.substr(spec.size() - 5) == ".json") {
    engine::TracesLoad load = engine::readTraces(spec);
    printDiagnostics(load.diagnostics);
    for (auto& c : load.document.characters) out.push_back(std::move(c));
    return load.ok();
  }
  std::vector<std::string> texts;
  std::size_t pos = 0;
  while (pos < spec.size()) {
    const auto cp = corpus::firstCodePoint(spec.substr(pos));
    if (!cp) {
      std::cerr << "bifa: error: '" << spec << "' is not valid UTF-8 at byte " << pos << "\n";
      return false;
    }
    texts.push_back(corpus::toUtf8(*cp));
    pos += texts.back().size();
  }
  bool ok = true;
  for (corpus::CharacterLoad& load : corpus::loadCharacters(ctx.dataDir, texts)) {
    printDiagnostics(load.diagnostics);
    if (load.character) out.push_back(tracesOf(*load.character));
    else ok = false;
  }
  return ok;
}

nlohmann::json segmentJson(const engine::Segment& s) {
  nlohmann::json j;
  j["code"] = std::string(engine::name(s.code));
  for (const engine::AttributeSpec& a : engine::kAttributeSchema) {
    if (a.type == engine::AttrType::Integer)
      j[std::string(a.name)] = int(s.attributes.number(a.id));
    else if (a.type == engine::AttrType::Real)
      j[std::string(a.name)] = std::round(s.attributes.number(a.id) * 100) / 100;
    else
      j[std::string(a.name)] = s.attributes.symbol(a.id);
  }
  return j;
}

nlohmann::json analysisJson(const engine::CharacterAnalysis& a) {
  nlohmann::json c;
  c["id"] = a.id;
  c["strokes"] = nlohmann::json::array();
  for (const engine::StrokeResult& r : a.strokes) {
    nlohmann::json s;
    if (!r.valid) {
      s["name"] = nullptr;
      s["segments"] = nlohmann::json::array();
    } else {
      s["name"] = std::string(engine::name(r.name));
      s["confidence"] = std::round(r.confidence * 1000) / 1000;
      s["rule_name"] = std::string(engine::name(r.ruleName));
      s["named_by"] = r.namedBy == engine::NamedBy::Stated      ? "stated"
                      : r.namedBy == engine::NamedBy::HandRules ? "hand-rules"
                                                                : "learned";
      // The learned namer's top 3 (absent when it did not run).
      if (r.alternatives[0].probability > 0) {
        s["alternatives"] = nlohmann::json::array();
        for (const engine::NameAlternative& alt : r.alternatives)
          s["alternatives"].push_back({{"name", std::string(engine::name(alt.name))},
                                       {"p", std::round(double(alt.probability) * 1000) / 1000}});
      }
      s["segments"] = nlohmann::json::array();
      for (int k = 0; k < r.segmentCount; ++k) s["segments"].push_back(segmentJson(a.segments[r.firstSegment + k]));
    }
    c["strokes"].push_back(s);
  }
  c["diagnostics"] = nlohmann::json::array();
  for (const Diagnostic& d : a.diagnostics)
    c["diagnostics"].push_back({{"severity", severityName(d.severity)}, {"code", d.code}, {"message", d.message},
                                {"path", d.where.path}});
  return c;
}

void printDiagnostics(const Diagnostics& diagnostics) {
  for (const Diagnostic& d : diagnostics) std::cerr << "bifa: " << format(d) << "\n";
}

}  // namespace bifa::cli
