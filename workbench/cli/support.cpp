#include "support.h"

#include "bifa/grids/style_codes_csv.h"
#include "bifa/inference/style_pack.h"

#include "bifa/engine/stroke_model.h"
#include "bifa/engine/traces_io.h"
#include "bifa/brush/image_io.h"
#include "bifa/brush/layout.h"
#include "bifa/pipeline/pipeline.h"
#include "bifa/geometry/file_io.h"

#include <cstdlib>
#include <iostream>

namespace bifa::cli {

CLI::App* evalCommand(CLI::App& app) {
  try {
    return app.get_subcommand("eval");
  } catch (const CLI::OptionNotFound&) {
    CLI::App* eval = app.add_subcommand("eval", "measure a module on the corpus");
    eval->require_subcommand(1);
    return eval;
  }
}

std::filesystem::path installedShareDir() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  const std::filesystem::path share = exe.parent_path().parent_path() / "share" / "bifa";
  return std::filesystem::is_directory(share / "styles", ec) ? share : std::filesystem::path();
}

std::filesystem::path defaultModelPath() {
  if (const char* env = std::getenv("BIFA_MODEL")) return env;
  const std::filesystem::path share = installedShareDir();
  std::error_code ec;
  if (!share.empty() && std::filesystem::is_regular_file(share / "models" / "phase1_mlp.txt", ec))
    return share / "models" / "phase1_mlp.txt";
  return BIFA_DEFAULT_MODEL;
}

engine::Analyzer makeAnalyzer(bool handRules, const engine::AnalyzerOptions& options) {
  if (handRules) return engine::Analyzer(nullptr, options);
  Diagnostics diags;
  engine::Analyzer analyzer = engine::loadAnalyzer(defaultModelPath(), diags, options);
  printDiagnostics(diags);
  return analyzer;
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

void printDiagnostics(const Diagnostics& diagnostics, bool quiet, const std::string& label) {
  for (const Diagnostic& d : diagnostics)
    if (!quiet || d.severity != Severity::Info)
      std::cerr << "bifa: " << (label.empty() ? "" : label + ": ") << format(d) << "\n";
}

bool writeOutput(const std::filesystem::path& path, std::string_view bytes) {
  const Diagnostics ds = geometry::writeFileAtomic(path, bytes);
  printDiagnostics(ds);
  if (hasErrors(ds)) return false;
  std::cerr << "bifa: wrote " << path.string() << "\n";
  return true;
}

bool checkSizeOption(int& size) {
  Diagnostics ds;
  const bool ok = pipeline::checkSize(size, ds);
  printDiagnostics(ds);
  return ok;
}

geometry::GreyImage characterRow(std::vector<geometry::GreyImage> images, int size) {
  if (images.size() == 1) return std::move(images.front());
  brush::PageLayout layout;
  layout.cellSize = size;
  layout.flow = brush::PageFlow::RowsLeftToRight;
  layout.perLine = int(images.size());
  layout.margin = 0;
  layout.gap = 0;
  Diagnostics ds;
  geometry::GreyImage out = brush::composePage(images, layout, ds);
  printDiagnostics(ds);
  return out;
}

bool writeImage(const std::filesystem::path& path, const geometry::GreyImage& image) {
  const Diagnostics ds = brush::writePng(path.string(), image);
  printDiagnostics(ds);
  if (hasErrors(ds)) return false;
  std::cerr << "bifa: wrote " << path.string() << " (" << image.width << "x" << image.height << ")\n";
  return true;
}

std::optional<codes::StyleCodeList> readCodesOption(const std::string& file) {
  if (file.empty()) return codes::StyleCodeList::figure45();
  grids::StyleCodesRead read = grids::readStyleCodesFile(file);
  printDiagnostics(read.diagnostics);
  if (!read.ok()) return std::nullopt;
  return std::move(read.codes);
}

grids::CsvImport importGridArgument(const std::string& path, const codes::StyleCodeList& codes) {
  const std::filesystem::path p = path;
  if (std::filesystem::is_directory(p)) {
    grids::CsvImport imp;
    inference::StylePackLoad load = inference::loadStylePack(p);
    for (Diagnostic& d : load.diagnostics)
      if (d.code != "pack.no-profiles") imp.diagnostics.push_back(std::move(d));  // the grid is what is asked for
    imp.grid = std::move(load.pack.grid);
    return imp;
  }
  std::string gridName = p.stem().string();
  if (gridName == "grid") gridName = p.parent_path().filename().string();
  return grids::importCsvFile(p, gridName, codes);
}

std::optional<grids::CsvImport> importGridArgument(const std::string& path, const std::string& codesFile) {
  // A pack folder brings its own codes: --codes is read only for a bare CSV.
  if (std::filesystem::is_directory(path)) return importGridArgument(path, codes::StyleCodeList::figure45());
  const std::optional<codes::StyleCodeList> codes = readCodesOption(codesFile);
  if (!codes) return std::nullopt;
  return importGridArgument(path, *codes);
}

}  // namespace bifa::cli
