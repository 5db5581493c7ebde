// bifa validate <grid.csv | pack dir> [--corpus] [--json] [--fix-proposals]
//               [--apply-fixes -o fixed.csv] [--epsilon 2]
//               [--draw-witnesses DIR [--draw-top 10] [--profiles FILE]]
// Issue 5: exits 1 when the report has errors, so it can gate CI; also when
// the grid's import refused something (a row, a cell), though the rows it
// kept are validated and reported: a grid that lost a row is not clean.
// Exits 2 when nothing could be read.
// JSON schema: docs/validation.md.
#include "commands.h"
#include "support.h"

#include "bifa/grids/csv.h"
#include "bifa/inference/style_pack.h"
#include "bifa/validation/report_json.h"
#include "bifa/validation/validate.h"
#include "bifa/validation/witness_drawing.h"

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
  std::string codes;
};

int run(const Context& ctx, const ValidateOptions& o) {
  // A pack folder: its grid read against its own style codes (issue 19).
  std::optional<grids::CsvImport> read = importGridArgument(o.path, o.codes);
  if (!read) return 1;
  grids::CsvImport& imp = *read;
  printDiagnostics(imp.diagnostics, true);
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
      const std::vector<validation::LabeledVector> v = validation::labeledSegments(analyzer.analyze(tracesOf(ch)), ch.text);
      vectors.insert(vectors.end(), v.begin(), v.end());
    }
    corpusSegments = vectors.size();
    validation::rankByCorpus(report, vectors);
    validation::placeWitnesses(report, imp.grid, &vectors, vo);
    sensitive = validation::boundarySensitivity(imp.grid, vectors, o.epsilon);
  }
  std::vector<validation::FixProposal> fixes;
  if (o.fixProposals || o.applyFixes) fixes = validation::proposeFixes(imp.grid, report, vo);

  if (o.json) {
    const validation::CorpusCheck check{corpusSegments, o.epsilon, sensitive};
    std::cout << validation::toJson(report, o.corpus ? &check : nullptr, o.fixProposals ? &fixes : nullptr,
                                    &imp.diagnostics)
                     .dump(2)
              << "\n";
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
    printDiagnostics(drawn.diagnostics);
    if (!drawn.ok()) return 2;
    std::cerr << "bifa: drew " << drawn.drawings.size() << " witnesses into " << o.drawDir << " (" << drawn.index << ")\n";
  }
  if (o.applyFixes) {
    const grids::Grid fixed = validation::fixUntilClean(imp.grid, vo);
    const std::string csv = grids::exportCsv(fixed);
    if (o.output.empty()) std::cout << csv;
    else {
      if (!writeOutput(o.output, csv)) return 2;
      const auto after = validation::validateGrid(fixed, vo);
      std::cerr << "bifa: the fixed grid has " << fixed.rows.size() << " rows; " << after.count(Severity::Error)
                << " errors left\n";
    }
  }
  return report.ok() && !hasErrors(imp.diagnostics) ? 0 : 1;
}

}  // namespace

void addValidateCommands(CLI::App& app, Context& ctx) {
  auto o = std::make_shared<ValidateOptions>();
  CLI::App* cmd = app.add_subcommand("validate", "check a grid's rules for overlaps, gaps and redundancy (exit 1 on errors, the import's included)");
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
  cmd->add_option("--codes", o->codes, "for a grid CSV: the style codes its rows may conclude (a pack's codes.csv; default: seed Figure 4.5)");
  cmd->add_option("--profiles", o->profiles, "brush profiles for the drawings (default: the pack's profiles.json)");
  cmd->callback([o, &ctx] { ctx.exitCode = run(ctx, *o); });
}

}  // namespace bifa::cli
