#pragma once
// Fuzz entry of pack_fuzz (docs/fuzzing.md): a style pack's pack.json
// (inference::parsePackMetadata) and the "bifa-pack/1" bundle
// (inference::parseBundle, written by inference::exportBundle). Shared by
// the libFuzzer target (pack_fuzz.cpp) and the replay test
// (tests/inference/fuzz_replay_test.cpp).
//
// Input layout: byte 0 selects the reader, the rest is the file.
//   even (e.g. '0'): pack.json     odd (e.g. '1'): a bundle
// Invariants (false = broken, the fuzzer saves the input):
//   - diagnostics follow fuzz_checks.h and json_checks.h; the grid's own
//     diagnostics (file "<file>#/grid/csv") have offsets inside the CSV text;
//   - pack.json read with no error names a grid file and a profiles file;
//   - a bundle read with no error has a name, its grid is named after it, its
//     profiles text (when present) is JSON that brush::parseStylePack reads
//     without a json.* error, and exportBundle -> parseBundle gives the same
//     name, description, version, master, grid CSV and grid, with the
//     grid's compiled rules.
#include "fuzz_checks.h"
#include "json_checks.h"

#include "bifa/brush/profile.h"
#include "bifa/grids/compiler.h"
#include "bifa/inference/style_pack.h"

#include <cstddef>
#include <cstdint>
#include <string>

namespace bifa::fuzz::pack_fuzz {

inline constexpr const char* kFile = "fuzz.pack.json";

inline bool fuzzMetadata(std::string_view text) {
  const inference::PackMetadataParse r = inference::parsePackMetadata(text, kFile);
  if (!checkDiagnostics(r.diagnostics, text.size(), kFile) || !checkJsonDiagnostics(r.diagnostics, text)) return false;
  if (r.ok() && (r.gridFile.empty() || r.profilesFile.empty()))
    return broken("pack.json read with no error has an empty grid or profiles file");
  return true;
}

inline bool fuzzBundle(std::string_view text) {
  const inference::BundleLoad r = inference::parseBundle(text, kFile);
  if (!checkDiagnostics(r.diagnostics, text.size(), kFile) || !checkJsonDiagnostics(r.diagnostics, text)) return false;
  const std::string gridFile = std::string(kFile) + "#/grid/csv";
  for (const Diagnostic& d : r.diagnostics)
    if (d.where.file == gridFile && d.where.offset > std::int64_t(r.pack.gridCsv.size()))
      return broken("a grid diagnostic's offset lies beyond the grid's CSV text", &d);
  if (!r.profilesJson.empty()) {
    const brush::StylePackParseResult p = brush::parseStylePack(r.profilesJson, "fuzz.profiles");
    if (!checkDiagnostics(p.diagnostics, r.profilesJson.size())) return false;
    for (const Diagnostic& d : p.diagnostics)
      if (d.code.rfind("json.", 0) == 0) return broken("a bundle's profiles text is not JSON", &d);
  }
  if (!r.ok()) return true;
  const inference::RulePack& pack = r.pack;
  if (pack.name.empty()) return broken("a bundle read with no error has no name");
  if (pack.grid.name != pack.name) return broken("a bundle's grid is not named after the pack");

  const inference::PackExport exported = inference::exportBundle(pack);
  if (!checkDiagnostics(exported.diagnostics, text.size())) return false;
  if (!exported.ok()) {
    for (const Diagnostic& d : exported.diagnostics)
      if (d.severity == Severity::Error) return broken("a bundle read with no error does not export", &d);
  }
  const inference::BundleLoad back = inference::parseBundle(exported.text, kFile);
  if (!back.ok()) {
    for (const Diagnostic& d : back.diagnostics)
      if (d.severity == Severity::Error) return broken("exportBundle output does not read back", &d);
  }
  const inference::RulePack& b = back.pack;
  if (b.name != pack.name || b.description != pack.description || b.version != pack.version ||
      b.master != pack.master || b.gridCsv != pack.gridCsv)
    return broken("exportBundle -> parseBundle changed a text field");
  if (!(b.grid == pack.grid)) return broken("exportBundle -> parseBundle changed the grid");
  if (back.clips != grids::compileToClips(pack.grid).clips) return broken("the bundle's rules are not the grid's compiled rules");
  return true;
}

inline bool fuzzOne(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return true;
  const std::string_view text = asText(data, size).substr(1);
  return (data[0] & 1) == 0 ? fuzzMetadata(text) : fuzzBundle(text);
}

}  // namespace bifa::fuzz::pack_fuzz
