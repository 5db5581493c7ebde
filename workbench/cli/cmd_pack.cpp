// bifa pack export | import | verify, bifa facts: style packs for other
// front-ends (issue 15, docs/style-pack.md). The work is in
// bifa/inference/pack.h; these verbs parse options, call it and print.
#include "commands.h"
#include "support.h"

#include "bifa/brush/copybook.h"
#include "bifa/brush/image_io.h"
#include "bifa/brush/layout.h"
#include "bifa/corpus/corpus.h"
#include "bifa/grids/csv.h"
#include "bifa/inference/clips_facts.h"
#include "bifa/inference/grid_diff.h"
#include "bifa/inference/inferencer.h"
#include "bifa/inference/pack.h"
#include "bifa/pipeline/pipeline.h"
#include "bifa/project/grid_rows.h"
#include "bifa/project/project.h"
#include "bifa/validation/conclusion_diff.h"
#include "bifa/validation/report_json.h"
#include "bifa/validation/validate.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>
#include <map>
#include <set>

namespace bifa::cli {
namespace {

namespace fs = std::filesystem;

struct PackOptions {
  std::string input;
  std::string output;
  std::string project;
  std::string name;
  inference::PackExportOptions exportOptions;
};

// A pack argument: a path, or a style name looked up in the styles folder
// (as --style does: a bare name that is no file or folder here).
std::string packPath(const Context& ctx, const std::string& spec) {
  std::error_code ec;
  if (spec.find('/') != std::string::npos || fs::exists(fs::symlink_status(spec, ec))) return spec;
  return (ctx.stylesDir / spec).string();
}

bool endsWith(const std::string& s, std::string_view tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// The pack named `name` (or the only one) of a .bifa project, with its grid
// and its profiles blob, as a RulePack plus the profiles' text.
bool packFromProject(const std::string& file, const std::string& name, inference::RulePack& pack, std::string& profiles) {
  Diagnostics d;
  auto p = project::Project::open(file, d, project::OpenMode::ReadOnly);
  if (!p) {
    printDiagnostics(d);
    return false;
  }
  const std::vector<project::StoredPack> packs = p->stylePacks();
  const project::StoredPack* chosen = nullptr;
  for (const project::StoredPack& s : packs)
    if (s.name == name || (name.empty() && packs.size() == 1)) chosen = &s;
  if (chosen == nullptr) {
    std::cerr << "bifa: error: " << file << " has " << packs.size() << " style packs; name one with --name\n";
    return false;
  }
  pack.name = chosen->name;
  pack.description = chosen->description;
  pack.version = chosen->version;
  std::optional<project::Grid> grid = p->grid(chosen->name, d);
  const std::optional<project::Blob> blob = p->blob(project::BlobKind::Profile, chosen->name);
  if (!grid || !blob) {
    printDiagnostics(d);
    std::cerr << "bifa: error: " << file << " lacks the grid or the profiles blob named '" << chosen->name << "'\n";
    return false;
  }
  // The pack's own style codes (issue 19), when it declares them.
  if (const std::optional<project::Blob> codes = p->blob(project::BlobKind::Profile, chosen->name + ".codes.csv")) {
    pack.codesCsv.assign(codes->data.begin(), codes->data.end());
    Diagnostics cd;
    const bool read = inference::readPackCodes(pack, file + ":" + chosen->name + ".codes.csv", cd);
    printDiagnostics(cd);
    if (!read) return false;
  }
  const grids::CsvImport imported = project::toGrid(*grid, file + ":" + chosen->name, pack.codes);
  printDiagnostics(imported.diagnostics, true);
  if (!imported.ok()) return false;
  pack.grid = imported.grid;
  pack.grid.name = pack.name;
  pack.gridCsv = grids::exportCsv(imported.grid);
  profiles.assign(blob->data.begin(), blob->data.end());
  return true;
}

int runExport(const Context& ctx, PackOptions o) {
  inference::RulePack pack;
  std::string profiles, samples;
  if (endsWith(o.input, ".bifa")) {
    if (!packFromProject(o.input, o.name, pack, profiles)) return 1;
  } else {
    inference::StylePackLoad load = inference::loadStylePack(o.input, ctx.stylesDir);
    printDiagnostics(load.diagnostics, true);
    if (!load.ok()) return 1;
    pack = std::move(load.pack);
  }
  if (endsWith(o.output, ".json")) {  // the legacy bifa-pack/1 bundle, as before issue 15
    inference::PackExport bundle = inference::exportBundle(pack);
    printDiagnostics(bundle.diagnostics);
    if (!bundle.ok() || !writeOutput(o.output, bundle.text)) return 1;
    std::printf("wrote %s (bifa-pack/1 bundle of %s, %zu rules)\n", o.output.c_str(), pack.name.c_str(), pack.grid.rows.size());
    return 0;
  }
  o.exportOptions.validationSummary = validation::formatReport(validation::validateGrid(pack.grid));
  inference::PackBuild built = profiles.empty() ? inference::buildPack(pack, o.exportOptions)
                                                : inference::buildPack(pack, profiles, samples, o.exportOptions);
  printDiagnostics(built.diagnostics);
  if (!built.ok()) return 1;
  const bool zip = endsWith(o.output, ".zip");
  std::error_code ec;
  if (!zip && fs::exists(o.output, ec)) {
    std::cerr << "bifa: error: " << o.output << " exists; a pack folder is written only where nothing is\n";
    return 1;
  }
  const Diagnostics written = zip ? inference::writePackZip(built.tree, o.output) : inference::writePackFolder(built.tree, o.output);
  printDiagnostics(written);
  if (hasErrors(written)) return 1;
  std::printf("wrote %s (bifa-pack/2 %s of %s, %zu rules, %zu files)\n", o.output.c_str(), zip ? "zip" : "folder",
              pack.name.c_str(), pack.grid.rows.size(), built.tree.files.size());
  return 0;
}

void printVerdict(const inference::PackVerification& v, const std::string& input) {
  if (!v.ok()) {
    std::printf("%s: refused (%zu errors)\n", input.c_str(),
                std::size_t(std::count_if(v.diagnostics.begin(), v.diagnostics.end(),
                                          [](const Diagnostic& d) { return d.severity == Severity::Error; })));
    return;
  }
  std::printf("%s: ok, %s \"%s\" %s (%s), %zu rules, %zu files checked", input.c_str(), v.manifest.format.c_str(),
              v.manifest.name.c_str(), v.manifest.packVersion.c_str(), v.manifest.calligrapher.c_str(),
              v.pack.grid.rows.size(), v.manifest.files.size());
  if (v.sourceFormat != v.manifest.format) std::printf(", migrated from %s", v.sourceFormat.c_str());
  std::printf("\n");
}

int runVerify(const std::string& input) {
  const inference::PackVerification v = inference::verifyPack(input);
  printDiagnostics(v.diagnostics);
  printVerdict(v, input);
  return v.ok() ? 0 : 1;
}

// Stores a verified pack in a project: the pack record, its grid and its
// profiles blob, in one transaction.
int importIntoProject(const inference::PackVerification& v, const std::string& file) {
  Diagnostics d;
  auto p = project::Project::open(file, d);
  if (!p) {
    printDiagnostics(d);
    return 1;
  }
  project::Transaction t(*p);
  project::Grid grid = project::fromGrid(v.pack.grid);
  grid.name = v.pack.name;
  grid.stylePack = v.pack.name;
  const std::string* profiles = v.tree.find("profiles.json");
  project::Blob blob{v.pack.name, "application/json", {profiles->begin(), profiles->end()}};
  const project::Blob codes{v.pack.name + ".codes.csv", "text/csv", {v.pack.codesCsv.begin(), v.pack.codesCsv.end()}};
  const bool ok = p->saveStylePack({v.pack.name, v.pack.description, v.pack.version}, d) && p->saveGrid(grid, d) &&
                  p->saveBlob(project::BlobKind::Profile, blob, d) &&
                  (!v.pack.declaresCodes() || p->saveBlob(project::BlobKind::Profile, codes, d)) && t.commit(d);
  printDiagnostics(d);
  if (!ok) return 1;
  std::printf("%s: stored style pack '%s' (grid, profiles)\n", file.c_str(), v.pack.name.c_str());
  return 0;
}

int runImport(const Context& ctx, const PackOptions& o) {
  if (!o.project.empty()) {
    const inference::PackVerification v = inference::verifyPack(o.input);
    printDiagnostics(v.diagnostics, true);
    printVerdict(v, o.input);
    return v.ok() ? importIntoProject(v, o.project) : 1;
  }
  // The target is known only once the manifest is read: verify first.
  const inference::PackVerification v = inference::verifyPack(o.input);
  if (!v.ok()) {
    printDiagnostics(v.diagnostics);
    printVerdict(v, o.input);
    return 1;
  }
  const fs::path target = o.output.empty() ? ctx.stylesDir / v.pack.name : fs::path(o.output);
  const inference::PackImport r = inference::importPack(o.input, target);
  printDiagnostics(r.diagnostics, true);
  printVerdict(r.verification, o.input);
  if (!r.ok()) return 1;
  std::printf("imported into %s\n", r.directory.string().c_str());
  return 0;
}

nlohmann::json diffJson(const inference::GridDiff& d, const std::string& before, const std::string& after) {
  nlohmann::json changed = nlohmann::json::array();
  for (const inference::RowChange& c : d.changed) {
    nlohmann::json cells = nlohmann::json::array();
    for (const inference::CellChange& x : c.cells) cells.push_back({{"column", x.column}, {"before", x.before}, {"after", x.after}});
    changed.push_back({{"before", c.before}, {"after", c.after}, {"cells", cells}});
  }
  return {{"format", "bifa-pack-diff/1"}, {"before", before}, {"after", after}, {"removed", d.removed},
          {"added", d.added}, {"changed", changed}, {"unchanged", d.unchanged}};
}

nlohmann::json conclusionsJson(const validation::ConclusionDiff& d) {
  nlohmann::json regions = nlohmann::json::array();
  for (const validation::ConclusionChange& c : d.changes)
    regions.push_back({{"input", std::string(engine::name(c.group))},
                       {"before", c.before},
                       {"after", c.after},
                       {"region", c.regionText},
                       {"witness", validation::segmentText(c.witness)},
                       {"before_rows", c.beforeRows},
                       {"after_rows", c.afterRows},
                       {"approximate", c.approximate},
                       {"confirmed", !c.unconfirmed}});
  return {{"regions", regions}, {"truncated", d.truncated}};
}

std::string joined(const std::vector<std::string>& v, const char* sep = ", ") {
  std::string out;
  for (const std::string& x : v) out += (out.empty() ? "" : sep) + x;
  return out.empty() ? "none" : out;
}

void printConclusions(const validation::ConclusionDiff& d) {
  std::set<engine::SegmentCode> groups;
  for (const validation::ConclusionChange& c : d.changes) groups.insert(c.group);
  std::printf("conclusions: %zu region%s changed in %zu INPUT group%s%s\n", d.changes.size(),
              d.changes.size() == 1 ? "" : "s", groups.size(), groups.size() == 1 ? "" : "s",
              d.truncated ? " (truncated: more exist)" : "");
  for (const validation::ConclusionChange& c : d.changes) {
    std::printf("  %s  %s -> %s  %s%s%s\n", std::string(engine::name(c.group)).c_str(),
                validation::conclusionText(c.before).c_str(), validation::conclusionText(c.after).c_str(),
                c.regionText.c_str(), c.approximate ? "  (approximate)" : "", c.unconfirmed ? "  (witness unconfirmed)" : "");
    std::printf("      rows %s -> %s; witness %s\n", joined(c.beforeRows).c_str(), joined(c.afterRows).c_str(),
                validation::segmentText(c.witness).c_str());
  }
}

// The corpus side of a diff (--corpus): the reference evaluator on every
// labelled corpus segment under both grids, then sheets of the characters
// with the most segments changed, drawn by both packs' pipelines.
struct CorpusSide {
  validation::CorpusDiff diff;
  std::size_t characters = 0;
  struct Affected {
    std::string text;  // the character
    std::size_t changed = 0, segments = 0;
    std::string sheet;
  };
  std::vector<Affected> top;
  std::size_t affectedCharacters = 0;
};

// A pane of a diff sheet: the character drawn by `style`, with the segments
// whose style differs in `other` in grey, so the eye finds what changed.
geometry::GreyImage withChangesGrey(const pipeline::StyledCharacter& styled, const pipeline::StyledCharacter& other,
                                    const pipeline::Style& style) {
  geometry::GreyImage full = pipeline::renderStyled(styled, style, 400, false).image;
  pipeline::StyledCharacter changed = styled;
  changed.segments.clear();
  for (std::size_t j = 0; j < styled.segments.size() && j < other.segments.size(); ++j)
    if (styled.segments[j].style != other.segments[j].style) changed.segments.push_back(styled.segments[j]);
  if (changed.segments.empty()) return full;
  const geometry::GreyImage mask = pipeline::renderStyled(changed, style, 400, false).image;
  for (std::size_t i = 0; i < full.pixels.size() && i < mask.pixels.size(); ++i)
    full.pixels[i] = std::uint8_t(std::max(0, int(full.pixels[i]) - int(mask.pixels[i]) * 45 / 100));
  return full;
}

bool corpusSide(const Context& ctx, inference::PackVerification& a, inference::PackVerification& b,
                const std::string& beforeSpec, const std::string& afterSpec, const std::string& sheetsDir,
                std::size_t topN, CorpusSide& out) {
  corpus::CorpusLoad load = corpus::loadCorpus(ctx.dataDir);
  printDiagnostics(load.diagnostics, true);
  if (!load.ok()) return false;
  const engine::Analyzer analyzer = makeAnalyzer();
  std::vector<validation::LabeledVector> vectors;
  std::vector<std::size_t> characterOf;
  std::vector<std::size_t> segmentsOf(load.characters.size(), 0);
  for (std::size_t i = 0; i < load.characters.size(); ++i) {
    const corpus::CorpusCharacter& ch = load.characters[i];
    std::vector<validation::LabeledVector> v = validation::labeledSegments(analyzer.analyze(tracesOf(ch)), ch.text);
    segmentsOf[i] = v.size();
    for (validation::LabeledVector& x : v) {
      vectors.push_back(std::move(x));
      characterOf.push_back(i);
    }
  }
  out.characters = load.characters.size();
  out.diff = validation::diffOnCorpus(a.pack.grid, b.pack.grid, vectors);
  std::map<std::size_t, std::size_t> changedOf;
  for (std::size_t k : out.diff.changed) ++changedOf[characterOf[k]];
  out.affectedCharacters = changedOf.size();
  std::vector<std::pair<std::size_t, std::size_t>> ranked(changedOf.begin(), changedOf.end());
  std::stable_sort(ranked.begin(), ranked.end(), [](const auto& x, const auto& y) { return x.second > y.second; });
  if (ranked.size() > topN) ranked.resize(topN);
  if (ranked.empty()) return true;

  Diagnostics ds;
  std::optional<pipeline::Style> before = pipeline::styleFromPack(a, ds), after = pipeline::styleFromPack(b, ds);
  printDiagnostics(ds, true);
  if (!before || !after) return false;
  pipeline::PipelineBuild pb = pipeline::Pipeline::create(*before, makeAnalyzer());
  pipeline::PipelineBuild pa = pipeline::Pipeline::create(*after, makeAnalyzer());
  printDiagnostics(pb.diagnostics, true);
  printDiagnostics(pa.diagnostics, true);
  if (!pb.pipeline || !pa.pipeline) return false;
  std::error_code ec;
  fs::create_directories(sheetsDir, ec);
  if (ec) {
    std::cerr << "bifa: error: cannot create " << sheetsDir << ": " << ec.message() << "\n";
    return false;
  }
  const std::optional<brush::Font> font = brush::openDefaultKaiFont();
  for (std::size_t k = 0; k < ranked.size(); ++k) {
    const corpus::CorpusCharacter& ch = load.characters[ranked[k].first];
    const engine::CharacterTraces t = tracesOf(ch);
    const pipeline::StyledCharacter sb = pb.pipeline->style(t), sa = pa.pipeline->style(t);
    brush::Sheet sheet;
    sheet.copybook = withChangesGrey(sb, sa, *before);
    sheet.result = withChangesGrey(sa, sb, *after);
    std::vector<geometry::Polyline> lines;
    for (const engine::Trajectory& tr : t.strokes) lines.push_back(tr.points);
    sheet.trajectories = brush::drawTrajectories(lines, 400);
    // Labels only where the style changed: "before->after" on the new pane.
    const std::vector<brush::SheetLabel> at = pipeline::segmentLabels(sa, 400);
    for (std::size_t j = 0; j < at.size() && j < sa.segments.size() && j < sb.segments.size(); ++j)
      if (sb.segments[j].style != sa.segments[j].style)
        sheet.labels.push_back({at[j].at, sb.segments[j].style + "->" + sa.segments[j].style});
    sheet.labelBoth = true;
    sheet.labelResult = false;
    const bool sameName = before->name == after->name;
    sheet.titles[0] = "before: " + before->name + (sameName ? " (" + beforeSpec + ")" : "");
    sheet.titles[1] = "after: " + after->name + (sameName ? " (" + afterSpec + ")" : "");
    Diagnostics sd;
    const geometry::GreyImage image = brush::composeSheet(sheet, font ? &*font : nullptr, sd);
    printDiagnostics(sd, true);
    char file[64];
    std::snprintf(file, sizeof file, "%02zu_U+%04X.png", k + 1, unsigned(ch.codePoint));
    const std::string path = (fs::path(sheetsDir) / file).string();
    const Diagnostics wd = brush::writePng(path, image);
    printDiagnostics(wd);
    if (hasErrors(wd)) return false;
    out.top.push_back({ch.text, ranked[k].second, segmentsOf[ranked[k].first], path});
  }
  return true;
}
struct DiffOptions {
  std::string after;
  bool json = false;
  bool corpus = false;
  std::string sheets = "out/pack-diff";
  std::size_t top = 10;
};

// Both packs are verified first, like any pack read from outside.
int runDiff(const Context& ctx, const std::string& beforeSpec, const DiffOptions& o) {
  const std::string before = packPath(ctx, beforeSpec), after = packPath(ctx, o.after);
  inference::PackVerification a = inference::verifyPack(before);
  inference::PackVerification b = inference::verifyPack(after);
  printDiagnostics(a.diagnostics, true);
  printDiagnostics(b.diagnostics, true);
  if (!a.ok() || !b.ok()) {
    if (!a.ok()) printVerdict(a, before);
    if (!b.ok()) printVerdict(b, after);
    return 1;
  }
  const inference::GridDiff d = inference::diffGrids(a.pack.grid, b.pack.grid);
  const validation::ConclusionDiff conclusions = validation::diffConclusions(a.pack.grid, b.pack.grid);
  printDiagnostics(conclusions.diagnostics, true);
  const std::string rowsText = inference::formatGridDiff(d, a.pack.grid, b.pack.grid);
  const std::string nameBefore = a.pack.name, nameAfter = b.pack.name;
  CorpusSide side;
  if (o.corpus && !corpusSide(ctx, a, b, beforeSpec, o.after, o.sheets, o.top, side)) return 1;
  if (o.json) {
    nlohmann::json j = diffJson(d, before, after);
    j["conclusions"] = conclusionsJson(conclusions);
    if (o.corpus) {
      nlohmann::json pairs = nlohmann::json::array(), top = nlohmann::json::array();
      for (const validation::CorpusChange& c : side.diff.pairs)
        pairs.push_back({{"before", c.before}, {"after", c.after}, {"segments", c.segments}});
      for (const CorpusSide::Affected& x : side.top)
        top.push_back({{"character", x.text}, {"changed", x.changed}, {"segments", x.segments}, {"sheet", x.sheet}});
      j["corpus"] = {{"characters", side.characters},
                     {"segments", side.diff.segments},
                     {"changed_segments", side.diff.changed.size()},
                     {"changed_characters", side.affectedCharacters},
                     {"pairs", pairs},
                     {"most_affected", top}};
    }
    std::cout << j.dump(1) << "\n";
    return 0;
  }
  std::cout << "pack diff " << nameBefore << " -> " << nameAfter << "\n" << rowsText;
  printConclusions(conclusions);
  if (o.corpus) {
    std::printf("corpus: %zu of %zu segments (%zu of %zu characters) change conclusion\n", side.diff.changed.size(),
                side.diff.segments, side.affectedCharacters, side.characters);
    for (const validation::CorpusChange& c : side.diff.pairs)
      std::printf("  %-12s -> %-12s %zu\n", c.before.c_str(), c.after.c_str(), c.segments);
    if (!side.top.empty()) std::printf("most affected (before | after | trajectories, in %s):\n", o.sheets.c_str());
    for (std::size_t k = 0; k < side.top.size(); ++k)
      std::printf("  %2zu. %s  %zu of %zu segments  %s\n", k + 1, side.top[k].text.c_str(), side.top[k].changed,
                  side.top[k].segments, side.top[k].sheet.c_str());
  }
  return 0;
}

int runFacts(const Context& ctx, const std::string& input, const std::string& output) {
  std::vector<engine::CharacterTraces> traces;
  if (!loadInput(ctx, input, traces)) return 1;
  const engine::Analyzer analyzer = makeAnalyzer();
  std::vector<engine::CharacterAnalysis> analyses;
  bool ok = true;
  for (const engine::CharacterTraces& t : traces) {
    analyses.push_back(analyzer.analyze(t));
    printDiagnostics(analyses.back().diagnostics, true, t.id);
    ok = ok && !hasErrors(analyses.back().diagnostics);
  }
  if (!writeOutput(output, inference::segmentDeffacts(analyses))) return 1;
  return ok ? 0 : 1;
}

}  // namespace

void addPackCommands(CLI::App& app, Context& ctx) {
  auto* pack = app.add_subcommand("pack", "style packs for other front-ends (bifa-pack/2)");
  pack->require_subcommand(1);
  auto o = std::make_shared<PackOptions>();
  auto* exportCmd = pack->add_subcommand(
      "export", "export a pack: a bifa-pack/2 folder, a .zip of it, or a legacy bifa-pack/1 bundle if -o ends in .json");
  exportCmd->add_option("style", o->input, "style pack name or folder, or a .bifa project")->required();
  exportCmd->add_option("-o,--output", o->output, "yan.bifapack (folder), yan.bifapack.zip, or x.json (legacy)")->required();
  exportCmd->add_option("--name", o->name, "with a .bifa project: which of its style packs");
  exportCmd->add_option("--script", o->exportOptions.script, "manifest: the script")->capture_default_str();
  exportCmd->add_option("--license", o->exportOptions.license, "manifest: the license")->capture_default_str();
  exportCmd->add_option("--author", o->exportOptions.author, "manifest: the author")->capture_default_str();
  exportCmd->callback([&ctx, o] { ctx.exitCode = runExport(ctx, *o); });

  auto* verify = pack->add_subcommand("verify", "check a pack: checksums, manifest, grid, rules against the allowlist, profiles");
  verify->add_option("pack", o->input, "a bifa-pack/2 folder or .zip, a bifa-style-pack/1 folder or a bifa-pack/1 .json")->required();
  verify->callback([&ctx, o] { ctx.exitCode = runVerify(packPath(ctx, o->input)); });

  auto* import = pack->add_subcommand("import", "verify a pack, then install it as a folder or store it in a project");
  import->add_option("pack", o->input, "a bifa-pack/2 folder or .zip, or a legacy pack")->required();
  import->add_option("-o,--output", o->output, "the folder to create (default: <styles>/<name>)");
  import->add_option("--project", o->project, "store the pack (grid, profiles) in this .bifa project instead");
  import->callback([&ctx, o] { ctx.exitCode = runImport(ctx, *o); });

  auto* diff = pack->add_subcommand(
      "diff", "two packs compared (each verified first): rows added, removed and changed, and the regions of attribute space whose conclusion changed");
  auto d = std::make_shared<DiffOptions>();
  diff->add_option("old", o->input, "the pack before")->required();
  diff->add_option("new", d->after, "the pack after")->required();
  diff->add_flag("--json", d->json, "JSON output, format bifa-pack-diff/1");
  diff->add_flag("--corpus", d->corpus,
                 "also the corpus segments whose style changes, per pair of styles, and sheets of the most affected characters");
  diff->add_option("--sheets", d->sheets, "with --corpus: the folder for the before | after sheets")->capture_default_str();
  diff->add_option("--top", d->top, "with --corpus: how many characters get a sheet")->capture_default_str();
  diff->callback([&ctx, o, d] { ctx.exitCode = runDiff(ctx, o->input, *d); });

  auto* facts = app.add_subcommand("facts", "phase 1's segments as one CLIPS deffacts (ids as bifa infer --json lists them)");
  facts->add_option("input", o->input, "characters (looked up in the corpus) or a bifa-traces/1 .json file")->required();
  facts->add_option("-o,--output", o->output, "facts.clp")->required();
  facts->callback([&ctx, o] { ctx.exitCode = runFacts(ctx, o->input, o->output); });
}

}  // namespace bifa::cli
