// bifa pack export | import | verify, bifa facts: style packs for other
// front-ends (issue 15, docs/style-pack.md). The work is in
// bifa/inference/pack.h; these verbs parse options, call it and print.
#include "commands.h"
#include "support.h"

#include "bifa/grids/csv.h"
#include "bifa/inference/clips_facts.h"
#include "bifa/inference/grid_diff.h"
#include "bifa/inference/inferencer.h"
#include "bifa/inference/pack.h"
#include "bifa/project/grid_rows.h"
#include "bifa/project/project.h"
#include "bifa/validation/validate.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>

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

// Both packs are verified first, like any pack read from outside.
int runDiff(const Context& ctx, const std::string& beforeSpec, const std::string& afterSpec, bool json) {
  const std::string before = packPath(ctx, beforeSpec), after = packPath(ctx, afterSpec);
  const inference::PackVerification a = inference::verifyPack(before);
  const inference::PackVerification b = inference::verifyPack(after);
  printDiagnostics(a.diagnostics, true);
  printDiagnostics(b.diagnostics, true);
  if (!a.ok() || !b.ok()) {
    if (!a.ok()) printVerdict(a, before);
    if (!b.ok()) printVerdict(b, after);
    return 1;
  }
  const inference::GridDiff d = inference::diffGrids(a.pack.grid, b.pack.grid);
  if (json) std::cout << diffJson(d, before, after).dump(1) << "\n";
  else std::cout << "pack diff " << a.pack.name << " -> " << b.pack.name << "\n" << inference::formatGridDiff(d, a.pack.grid, b.pack.grid);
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

  auto* diff = pack->add_subcommand("diff", "the rows added, removed and changed between two packs (each verified first)");
  auto after = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  diff->add_option("old", o->input, "the pack before")->required();
  diff->add_option("new", *after, "the pack after")->required();
  diff->add_flag("--json", *json, "JSON output, format bifa-pack-diff/1");
  diff->callback([&ctx, o, after, json] { ctx.exitCode = runDiff(ctx, o->input, *after, *json); });

  auto* facts = app.add_subcommand("facts", "phase 1's segments as one CLIPS deffacts (ids as bifa infer --json lists them)");
  facts->add_option("input", o->input, "characters (looked up in the corpus) or a bifa-traces/1 .json file")->required();
  facts->add_option("-o,--output", o->output, "facts.clp")->required();
  facts->callback([&ctx, o] { ctx.exitCode = runFacts(ctx, o->input, o->output); });
}

}  // namespace bifa::cli
