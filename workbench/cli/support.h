#pragma once
// What the CLI's commands share: where the shipped model is, reading the
// input argument (characters or a traces file), printing diagnostics and
// writing output files. Everything else a command does is a library call.
#include "commands.h"

#include "bifa/codes/style_code_list.h"
#include "bifa/corpus/corpus.h"
#include "bifa/engine/analysis.h"
#include "bifa/geometry/raster.h"
#include "bifa/grids/csv.h"

#include <optional>
#include <string>
#include <vector>

namespace bifa::cli {

// The `eval` command, made by whichever command file registers first; the
// others add their subcommands to it.
CLI::App* evalCommand(CLI::App& app);

// `<prefix>/share/bifa` when this executable runs from an installed prefix
// (`<prefix>/bin/bifa`, with `<prefix>/share/bifa/styles`), else empty.
std::filesystem::path installedShareDir();
// The shipped model: BIFA_MODEL, else the installed one
// (<prefix>/share/bifa/models/phase1_mlp.txt), else
// <source>/engine/models/phase1_mlp.txt.
std::filesystem::path defaultModelPath();
// An analyzer with the shipped model (engine::loadAnalyzer); prints why when
// it falls back to the hand rules. `handRules` asks for the hand rules.
engine::Analyzer makeAnalyzer(bool handRules = false, const engine::AnalyzerOptions& options = {});

// A corpus character's medians as traces. The id is a display label only.
using corpus::tracesOf;

// `spec` is a traces.json file, or one or more characters looked up in the
// corpus. Prints diagnostics to stderr; returns false on errors.
bool loadInput(const Context& ctx, const std::string& spec, std::vector<engine::CharacterTraces>& out);

// "bifa: [<label>: ]<diagnostic>" per line on stderr; `quiet` leaves out
// the Info ones. `label` names the character a diagnostic is about.
void printDiagnostics(const Diagnostics& diagnostics, bool quiet = false, const std::string& label = {});

// The style codes a bare grid is read against (issue 19): the codes.csv
// `file` names (--codes), or Figure 4.5 when `file` is empty. Prints the
// diagnostics; nullopt when the file has errors.
std::optional<codes::StyleCodeList> readCodesOption(const std::string& file);

// A grid named on the command line (bifa validate, bifa grid label --with):
// a style pack folder, whose grid (pack.json may point elsewhere) is read
// against the pack's own style codes, or a grid CSV read against --codes
// (`codesFile`; Figure 4.5 when empty). Does not print the import's
// diagnostics (the caller does); nullopt, printed, when --codes cannot be
// read.
std::optional<grids::CsvImport> importGridArgument(const std::string& path, const std::string& codesFile);
// The same with the bare CSV's style codes already read.
grids::CsvImport importGridArgument(const std::string& path, const codes::StyleCodeList& codes);

// An output size in px checked at the entry point (pipeline::checkSize):
// prints its diagnostics (a clamped size's Warning too); false on an Error.
bool checkSizeOption(int& size);

// Characters of `size` px side by side in one row, no margin or gap (one
// character is returned as it is); prints the layout's diagnostics.
geometry::GreyImage characterRow(std::vector<geometry::GreyImage> images, int size);

// Writes `image` as a PNG, prints "bifa: wrote PATH (WxH)" or the error.
bool writeImage(const std::filesystem::path& path, const geometry::GreyImage& image);

// Writes a whole output file atomically (geometry::writeFileAtomic), prints
// "bifa: wrote PATH" or the error. Returns false on failure.
bool writeOutput(const std::filesystem::path& path, std::string_view bytes);

}  // namespace bifa::cli
