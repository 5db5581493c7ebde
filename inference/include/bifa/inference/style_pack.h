#pragma once
// A style pack (issue 3; seed 000 §6 "modifying the stroke profiles and
// inference rules" gives a new master): a folder styles/<name>/ holding
//   grid.csv       the repertory grid (required; see grids/csv.h)
//   profiles.json  the brush profiles (optional here; only its path is kept,
//                  bifa::brush reads it)
//   samples/samples.json  optional sample strokes per style code
//                  (bifa-samples/1, docs/formats.md; only its path is kept,
//                  bifa::pipeline reads it with bifa::shapes)
//   codes.csv      optional: the pack's style codes (grids/style_codes_csv.h,
//                  issue 19); a pack without one concludes Figure 4.5's
//   pack.json      optional metadata, schema "bifa-style-pack/1" in
//                  docs/style-pack.md; it may point the grid elsewhere
//                  ("grid": "../yan/grid.csv"), relative to the pack folder.
//
// Exports: a self-contained "bifa-pack/1" JSON bundle (grid CSV text,
// compiled CLIPS text, profiles JSON) or a folder, so other programs can run
// the rules without Bifa's parser.
#include "bifa/geometry/diagnostic.h"
#include "bifa/grids/compiler.h"
#include "bifa/grids/grid.h"

#include <filesystem>
#include <string>
#include <string_view>

namespace bifa::inference {

inline constexpr std::string_view kPackFormat = "bifa-style-pack/1";  // pack.json
inline constexpr std::string_view kBundleFormat = "bifa-pack/1";      // exported bundle

// The runnable side of a style pack: its metadata and its grid (the rules),
// as inference runs them. Its brush is a brush::ProfileSet; the project
// file's record of a pack is a project::StoredPack.
struct RulePack {
  std::string name;         // pack.json "name", else the folder's name; names the compiled rules
  std::string description;  // free text, may be empty
  std::string version;      // free text, e.g. "1.0.0"; may be empty
  std::string master;       // the calligrapher, e.g. "Yan Zhenqing"; may be empty
  std::filesystem::path directory;     // the pack folder as given (not canonicalised)
  std::filesystem::path gridPath;      // the grid file actually read
  std::filesystem::path profilesPath;  // empty when the pack has no profiles file
  std::filesystem::path samplesPath;   // bifa-samples/1 sample strokes (issue 17); empty when none
  std::filesystem::path codesPath;     // the codes file read; empty when the pack declares none
  std::string gridCsv;      // the grid file's bytes, verbatim
  grids::Grid grid;         // parsed from gridCsv (against `codes`); grid.name == name
  // The style codes the grid may conclude (issue 19): the pack's codes.csv,
  // or Figure 4.5 when it declares none. codesCsv is that file's bytes,
  // verbatim, and empty exactly when the pack declares no list.
  codes::StyleCodeList codes;
  std::string codesCsv;
  [[nodiscard]] bool declaresCodes() const { return !codesCsv.empty(); }
};

// The compiler's options for `pack`: its code list.
[[nodiscard]] grids::CompileOptions compileOptionsFor(const RulePack& pack);

// Reads pack.codesCsv (located as `fileName`) into pack.codes, named
// "pack <name> (<file name without its folder>)" in later messages; an empty codesCsv sets
// Figure 4.5. Appends the codes.* diagnostics; false when there are errors
// (pack.codes is then Figure 4.5's, so nothing reads a half list).
bool readPackCodes(RulePack& pack, const std::string& fileName, Diagnostics& diagnostics);

struct StylePackLoad {
  RulePack pack;           // meaningful only when ok()
  Diagnostics diagnostics;  // see loadStylePack
  [[nodiscard]] bool ok() const { return !hasErrors(diagnostics); }
};

// Loads the pack in folder `dir`. Never throws (std::bad_alloc aside), never prints.
// A folder that holds manifest.json is a bifa-pack/2 pack (pack.h): it is
// verified as a whole first (verifyPack, with its codes) and read only when
// it passes; a .zip file is refused with pack.zip-needs-import (import it).
// Fatal (Error, ok() false):
//   pack.not-found        `dir` is not a folder
//   json.*                pack.json is not JSON, or above 1 MiB (bifa/json/reader.h:
//                         line, column, offset and JSON pointer of the problem)
//   pack.bad-field        pack.json is not an object, "format" is not
//                         "bifa-style-pack/1", or a field has the wrong type
//   pack.missing-grid     the grid file does not exist or cannot be read
//   pack.missing-samples  pack.json names a "samples" file that does not exist
//   pack.missing-codes    pack.json names a "codes" file that does not exist
//   codes.*               errors in the codes file (grids/style_codes_csv.h)
//   csv.* / condition.* / grid.*  errors of grids::importCsv on the grid, read
//                         against the pack's codes (grid.unknown-style names the list)
// Tolerable (Warning / Info, ok() true):
//   pack.unknown-field    a key pack.json does not define (Warning)
//   pack.no-profiles      no profiles file (Warning)
//   pack.no-metadata      no pack.json; name = folder name (Info)
//   and the grid's own warnings / infos.
[[nodiscard]] StylePackLoad loadStylePack(const std::filesystem::path& dir);

// `nameOrDir` is a pack name looked up as stylesDir/<name>, or, if it contains
// a '/' or names an existing folder, a folder path.
[[nodiscard]] StylePackLoad loadStylePack(std::string_view nameOrDir, const std::filesystem::path& stylesDir);

// pack.json alone, from its text (what loadStylePack reads first). Fills
// the pack's name, description, version and master; the grid and profiles
// paths as written (relative to the pack folder). Same diagnostics as
// loadStylePack's pack.json part, plus the json.* ones of bifa/json/reader.h.
// pack.json above 1 MiB is refused (json.too-large).
struct PackMetadataParse {
  RulePack pack;
  std::string gridFile = "grid.csv";
  std::string profilesFile = "profiles.json";
  std::string samplesFile;  // "" when pack.json names none
  std::string codesFile;    // "" when pack.json names none
  Diagnostics diagnostics;
  [[nodiscard]] bool ok() const { return !hasErrors(diagnostics); }
};
[[nodiscard]] PackMetadataParse parsePackMetadata(std::string_view text, const std::string& fileName = {});

// A "bifa-pack/1" bundle read back (the format exportBundle writes). The
// grid is parsed from its CSV text; `clips` is the compiled rules as stored
// (empty when the bundle has none), `profilesJson` the profiles object as
// JSON text (empty when null or absent), for bifa::brush to parse. gridPath,
// profilesPath and directory stay empty: a bundle is one file.
// Errors: json.*, pack.bad-field (a missing or mistyped member; the JSON
// pointer names it), csv.* / condition.* / grid.* of the grid, whose file is
// "<fileName>#/grid/csv" and whose line, column and offset are in the
// decoded CSV text, not in the bundle. Unknown keys
// are a Warning (pack.unknown-field).
struct BundleLoad {
  RulePack pack;
  std::string clips;
  std::string profilesJson;
  Diagnostics diagnostics;
  [[nodiscard]] bool ok() const { return !hasErrors(diagnostics); }
};
[[nodiscard]] BundleLoad parseBundle(std::string_view text, const std::string& fileName = {});

struct PackExport {
  std::string text;         // the bundle; empty when !ok()
  Diagnostics diagnostics;  // compile.* from the grid compiler, pack.bad-profiles
  [[nodiscard]] bool ok() const { return !hasErrors(diagnostics); }
};

// The "bifa-pack/1" bundle: one JSON object, keys sorted, deterministic:
//   {"format": "bifa-pack/1", "name", "description", "version", "master",
//    "grid": {"file": "grid.csv", "csv": "<CSV text>"},
//    "rules": {"file": "<name>.clp", "clips": "<CLIPS text>"},
//    "profiles": <profiles.json's object, or null>}
[[nodiscard]] PackExport exportBundle(const RulePack& pack);

// pack.json's text for `pack` (the inverse of parsePackMetadata): "format",
// "name", "description", "version", "master", "grid" = gridFile, when
// profilesFile is not empty "profiles", and when the pack declares its
// codes "codes": codesFile (or "codes.csv" when codesFile is empty), in that
// order, one key a line.
// Both files are relative to the pack folder.
[[nodiscard]] std::string packMetadataJson(const RulePack& pack, const std::string& gridFile,
                                           const std::string& profilesFile, const std::string& codesFile = {});

// Writes the pack as a folder: pack.json (grid "grid.csv"), grid.csv,
// <name>.clp, profiles.json (if the pack has one) and codes.csv (if the
// pack declares its codes). Creates `dir` if
// needed; existing files of those names are replaced, each atomically. On
// error some files may already be written (the diagnostics name them).
[[nodiscard]] Diagnostics exportFolder(const RulePack& pack, const std::filesystem::path& dir);

}  // namespace bifa::inference
