// bifa validate <grid.csv | pack dir> [--corpus] [--json] [--fix-proposals]
//               [--apply-fixes -o fixed.csv] [--epsilon 2]
//               [--draw-witnesses DIR [--draw-top 10] [--profiles FILE]]
// Issue 5: exits 1 when the report has errors, so it can gate CI.
// JSON schema: docs/validation.md.
#include "commands.h"
#include "phase1_support.h"

#include "bifa/grids/csv.h"
#include "bifa/validation/validate.h"
#include "bifa/validation/witness_drawing.h"

#include <nlohmann/json.hpp>

#include <fstream>
#include <iostream>
#include <sstream>

namespace bifa::cli {
namespace {

struct ValidateOptions {
  std::string path;
  bool corpus = false;
  bool json = false;
  bool fixProposals = false;
  bool applyFixes = false;
  std::string output;
  double epsilon = 2.0;
  int showSensitive = 20;
  std::string drawDir;
  std::size_t drawTop = 10;
  std::string profiles;
};

nlohmann::json setJson(const validation::CellSet& s) {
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

nlohmann::json segmentAttrJson(const engine::SegmentAttributes& s) {
  nlohmann::json j;
  for (const engine::AttributeSpec& a : engine::kAttributeSchema) {
    if (a.type == engine::AttrType::Integer) j[std::string(a.name)] = int(s.number(a.id));
    else if (a.type == engine::AttrType::Real) j[std::string(a.name)] = s.number(a.id);
    else j[std::string(a.name)] = s.symbol(a.id);
  }
  return j;
}

nlohmann::json rowJson(const grids::Row& r) {
  nlohmann::json j;
  for (int c = 0; c < engine::kAttributeCount; ++c) j[std::string(engine::spec(engine::Attr(c)).name)] = r.cells[std::size_t(c)].text;
  j["STYLE"] = r.style;
  return j;
}

int run(const Context& ctx, const ValidateOptions& o) {
  std::filesystem::path path = o.path;
  if (std::filesystem::is_directory(path)) path /= "grid.csv";
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::cerr << "bifa: error: cannot read " << path.string() << "\n";
    return 2;
  }
  std::stringstream buf;
  buf << in.rdbuf();
  std::string gridName = path.stem().string();
  if (gridName == "grid") gridName = path.parent_path().filename().string();
  const grids::CsvImport imp = grids::importCsv(buf.str(), path.string(), gridName);
  for (const Diagnostic& d : imp.diagnostics)
    if (d.severity != Severity::Info) std::cerr << format(d) << "\n";
  if (imp.grid.rows.empty()) return 2;

  const validation::ValidationOptions vo;
  validation::ValidationReport report = validation::validateGrid(imp.grid, vo);
  std::vector<validation::SensitiveVector> sensitive;
  std::size_t corpusSegments = 0;
  if (o.corpus) {
    corpus::CorpusLoad load = corpus::loadCorpus(ctx.dataDir);
    printDiagnostics(load.diagnostics);
    if (!load.ok()) return 2;
    const engine::Analyzer analyzer = makeAnalyzer();
    std::vector<validation::LabeledVector> vectors;
    for (const corpus::CorpusCharacter& ch : load.characters) {
      const engine::CharacterAnalysis a = analyzer.analyze(tracesOf(ch));
      for (std::size_t k = 0; k < a.segments.size(); ++k)
        vectors.push_back({a.segments[k].attributes, ch.text + "#" + std::to_string(k + 1)});
    }
    corpusSegments = vectors.size();
    validation::rankByCorpus(report, vectors);
    validation::placeWitnesses(report, imp.grid, &vectors, vo);
    sensitive = validation::boundarySensitivity(imp.grid, vectors, o.epsilon);
  }
  std::vector<validation::FixProposal> fixes;
  if (o.fixProposals || o.applyFixes) fixes = validation::proposeFixes(imp.grid, report, vo);

  if (o.json) {
    nlohmann::json j;
    j["schema"] = "bifa.validation/1";
    j["grid"] = report.gridName;
    j["ok"] = report.ok();
    j["truncated"] = report.truncated;
    j["summary"] = {{"groups", report.groups},
                    {"errors", report.count(Severity::Error)},
                    {"warnings", report.count(Severity::Warning)},
                    {"infos", report.count(Severity::Info)},
                    {"overlapSets", report.count(validation::FindingKind::Overlap)},
                    {"gapBoxes", report.count(validation::FindingKind::Gap)}};
    if (o.corpus) j["corpus"] = {{"segments", corpusSegments}, {"epsilon", o.epsilon}};
    j["findings"] = nlohmann::json::array();
    for (const validation::Finding& f : report.findings) {
      nlohmann::json x;
      x["severity"] = severityName(f.severity);
      x["code"] = f.code;
      x["kind"] = std::string(validation::toString(f.kind));
      x["group"] = std::string(engine::name(f.group));
      x["rules"] = f.ruleIds;
      x["rows"] = f.rows;
      x["styles"] = f.styles;
      x["region"] = f.regionText;
      x["message"] = f.message;
      if (f.witness) x["witness"] = segmentAttrJson(*f.witness);
      if (report.ranked) x["corpus"] = {{"count", f.corpus.count}, {"examples", f.corpus.examples}};
      nlohmann::json box = nlohmann::json::array();
      for (const auto& s : f.region.columns) box.push_back(setJson(s));
      x["box"] = box;
      j["findings"].push_back(std::move(x));
    }
    if (o.corpus) {
      j["sensitive"] = nlohmann::json::array();
      for (const auto& s : sensitive)
        j["sensitive"].push_back({{"label", s.label}, {"attribute", std::string(engine::spec(s.attribute).name)},
                                  {"delta", s.delta}, {"before", s.before}, {"after", s.after}});
    }
    if (o.fixProposals) {
      j["fixes"] = nlohmann::json::array();
      for (const auto& p : fixes) {
        nlohmann::json rows = nlohmann::json::array();
        for (const auto& r : p.rows) rows.push_back(rowJson(r));
        j["fixes"].push_back({{"finding", p.finding}, {"description", p.description}, {"replaceRow", p.replaceRow}, {"rows", rows}});
      }
    }
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << validation::formatReport(report);
    if (o.corpus) {
      std::cout << "corpus: " << corpusSegments << " segments; " << sensitive.size()
                << " (segment, attribute) pairs change conclusion within +-" << o.epsilon << " px\n";
      for (std::size_t i = 0; i < sensitive.size() && int(i) < o.showSensitive; ++i) {
        const auto& s = sensitive[i];
        std::string b, a;
        for (const auto& x : s.before) b += (b.empty() ? "" : "/") + x;
        for (const auto& x : s.after) a += (a.empty() ? "" : "/") + x;
        std::cout << "  " << s.label << " " << engine::spec(s.attribute).name << (s.delta > 0 ? "+" : "") << s.delta << ": "
                  << (b.empty() ? "(none)" : b) << " -> " << (a.empty() ? "(none)" : a) << "\n";
      }
    }
    if (o.fixProposals) {
      std::cout << fixes.size() << " fix proposals\n";
      for (const auto& p : fixes) std::cout << "  " << p.description << "\n";
    }
  }
  if (!o.drawDir.empty()) {
    validation::WitnessDrawingOptions wo;
    wo.directory = o.drawDir;
    wo.top = o.drawTop;
    wo.profiles = o.profiles;
    // A pack folder: its profiles.json by default.
    if (wo.profiles.empty() && std::filesystem::is_directory(o.path) &&
        std::filesystem::exists(std::filesystem::path(o.path) / "profiles.json"))
      wo.profiles = (std::filesystem::path(o.path) / "profiles.json").string();
    const validation::WitnessDrawingResult drawn = validation::drawWitnesses(report, wo);
    for (const Diagnostic& d : drawn.diagnostics) std::cerr << format(d) << "\n";
    if (!drawn.ok()) return 2;
    std::cerr << "bifa: drew " << drawn.drawings.size() << " witnesses into " << o.drawDir << " (" << drawn.index << ")\n";
  }
  if (o.applyFixes) {
    const grids::Grid fixed = validation::fixUntilClean(imp.grid, vo);
    const std::string csv = grids::exportCsv(fixed);
    if (o.output.empty()) std::cout << csv;
    else {
      std::ofstream out(o.output, std::ios::binary);
      out << csv;
      if (!out) {
        std::cerr << "bifa: error: cannot write " << o.output << "\n";
        return 2;
      }
      const auto after = validation::validateGrid(fixed, vo);
      std::cerr << "bifa: wrote " << o.output << " (" << fixed.rows.size() << " rows; " << after.count(Severity::Error)
                << " errors left)\n";
    }
  }
  return report.ok() ? 0 : 1;
}

}  // namespace

void addValidateCommands(CLI::App& app, Context& ctx) {
  auto o = std::make_shared<ValidateOptions>();
  CLI::App* cmd = app.add_subcommand("validate", "check a grid's rules for overlaps, gaps and redundancy (exit 1 on errors)");
  cmd->add_option("grid", o->path, "grid.csv or a style pack folder holding grid.csv")->required();
  cmd->add_flag("--corpus", o->corpus, "rank findings by the corpus segments inside them; boundary sensitivity");
  cmd->add_flag("--json", o->json, "JSON report (schema: docs/validation.md)");
  cmd->add_flag("--fix-proposals", o->fixProposals, "propose rows that close gaps and split conflicting overlaps");
  cmd->add_flag("--apply-fixes", o->applyFixes, "apply the proposals (repeatedly, until clean) and write the grid");
  cmd->add_option("-o,--output", o->output, "where --apply-fixes writes the fixed grid (default stdout)");
  cmd->add_option("--epsilon", o->epsilon, "boundary sensitivity step, px (default 2)");
  cmd->add_option("--show-sensitive", o->showSensitive, "how many sensitive segments to list (default 20)");
  cmd->add_option("--draw-witnesses", o->drawDir, "draw each overlap / gap witness as a stroke beside a corpus glyph: PNGs and index.html in this folder");
  cmd->add_option("--draw-top", o->drawTop, "how many findings to draw (default 10)");
  cmd->add_option("--profiles", o->profiles, "brush profiles for the drawings (default: the pack's profiles.json)");
  cmd->callback([o, &ctx] { ctx.exitCode = run(ctx, *o); });
}

}  // namespace bifa::cli
