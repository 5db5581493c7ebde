#pragma once
// `bifa-pack/2` packs (issue 15, docs/style-pack.md): the format in which a
// style pack leaves Bifa for other front-ends and comes back from them.
//
//   manifest.json   pack_manifest.h: what the pack is, the attribute schema,
//                   the CLIPS version, the SHA-256 and size of every other file
//   rules.clp       the grid compiled to plain CLIPS 6.3 (grids::compileToClips)
//   grid.csv        the source grid
//   profiles.json   a brush profile for every style code the grid concludes
//   samples/samples.json  optional sample strokes (bifa-samples/1)
//   README.md       what the pack is, and its `bifa validate` summary at export
//   LICENSE.md ...  optional licence texts (isLicenceFile)
//
// A pack is a folder or the same tree as one .zip (pack_archive.h). Reading
// one always verifies it (verifyPack); the old `bifa-style-pack/1` folders
// and `bifa-pack/1` bundles are read, migrated to this tree in memory and
// verified the same way.
#include "bifa/inference/pack_archive.h"
#include "bifa/inference/pack_manifest.h"
#include "bifa/inference/style_pack.h"

#include <filesystem>
#include <string>
#include <string_view>

namespace bifa::inference {

struct PackExportOptions {
  std::string script = "Kai";                  // manifest "script"
  std::string license = "GPL-3.0-or-later";    // manifest "license" (Bifa's own, and the shipped packs')
  std::string author = "the Bifa project";     // manifest "author"
  // `bifa validate`'s summary of the grid, written into README.md as given
  // (inference does not link validation; the caller runs it). May be empty.
  std::string validationSummary;
  // Licence texts carried at the pack's top level as they are (isLicenceFile
  // names). buildPack(pack, options) fills it from the pack's folder when empty.
  std::vector<PackFile> licenceFiles;
};

// A top-level name a pack may carry as a licence text: LICENSE*, LICENCE*,
// COPYING*, or *.TXT (upper case, as in ARPHICPL.TXT).
[[nodiscard]] bool isLicenceFile(std::string_view name);

struct PackBuild {
  PackTree tree;            // every file, manifest.json included; empty when !ok()
  Manifest manifest;
  Diagnostics diagnostics;  // compile.* of the grid compiler, pack.bad-profiles, json.*
  [[nodiscard]] bool ok() const { return !hasErrors(diagnostics); }
};

// The bifa-pack/2 tree of `pack`. `profilesJson` is profiles.json's text
// (required: empty is pack.no-profiles, an Error), `samplesJson` the sample
// strokes' text or empty. Deterministic: the same input gives the same bytes.
[[nodiscard]] PackBuild buildPack(const RulePack& pack, std::string_view profilesJson, std::string_view samplesJson,
                                  const PackExportOptions& options = {});
// The same, reading the pack's profiles and samples files from its paths,
// and its folder's licence texts (when options.licenceFiles is empty).
[[nodiscard]] PackBuild buildPack(const RulePack& pack, const PackExportOptions& options = {});

struct PackVerifyOptions {
  PackLimits limits;
  // The probe run (a character of one segment per phase-1 code through the
  // rules in a sandboxed rule session) stops after this many firings; a
  // compiled grid fires about one rule a segment.
  long maxFirings = 1000;
};

struct PackVerification {
  // "bifa-pack/2", or the legacy format the pack was migrated from
  // ("bifa-style-pack/1" folder, "bifa-pack/1" bundle).
  std::string sourceFormat;
  PackTree tree;      // the verified (or migrated) tree
  Manifest manifest;
  // name, description, version (pack_version), master (calligrapher),
  // gridCsv and grid; the paths are empty (a tree is not a folder).
  RulePack pack;
  // Errors (the pack must not be used), each with the file and, where there
  // is one, the line, the JSON pointer or the entry name:
  //   pack.* / manifest.*      the tree and the manifest (pack_archive.h, pack_manifest.h)
  //   pack.missing-manifest    neither manifest.json nor a legacy pack.json / bundle
  //   pack.missing-file        a file the manifest lists is absent, or rules.clp,
  //                            grid.csv or profiles.json is missing
  //   pack.unlisted-file       a file the manifest does not list
  //   pack.checksum            a file whose SHA-256 or size differs from the manifest
  //   csv.* / condition.* / grid.*  the grid
  //   clips.* / rules.*        rules.clp against the allowlist (rules_allowlist.h),
  //                            then in the sandboxed session (engine/rule_session.h)
  //   pack.rules-mismatch      rules.clp is not the grid compiled (CLIPS would answer
  //                            otherwise than Bifa)
  //   pack.run-limit           the probe run hit PackVerifyOptions::maxFirings
  //   pack.missing-profile     a style code the grid concludes has no profile
  //   pack.bad-profiles / pack.bad-samples  profiles.json / samples.json not JSON objects
  // Info: pack.migrated (read from a legacy format). Warning: pack.no-readme.
  Diagnostics diagnostics;
  [[nodiscard]] bool ok() const { return !hasErrors(diagnostics); }
};

// Verifies a tree read from `source` (named in the diagnostics). Legacy
// trees (pack.json, no manifest.json) are migrated first. Never throws
// (std::bad_alloc aside), never prints, writes nothing.
[[nodiscard]] PackVerification verifyPackTree(const PackTree& tree, const std::string& source,
                                              const PackVerifyOptions& options = {});

// Reads and verifies `path`: a bifa-pack/2 folder or .zip, a
// bifa-style-pack/1 folder, or a bifa-pack/1 bundle (a .json file). A legacy
// folder is read with loadStylePack (its grid may live outside it,
// "../yan/grid.csv"), the others through readPackTree.
[[nodiscard]] PackVerification verifyPack(const std::filesystem::path& path, const PackVerifyOptions& options = {});

struct PackImport {
  PackVerification verification;
  std::filesystem::path directory;  // the folder written; empty when nothing was
  Diagnostics diagnostics;          // the verification's, then pack.exists / pack.write-failed
  [[nodiscard]] bool ok() const { return !hasErrors(diagnostics); }
};

// Verifies `source` (verifyPack) and, only if it passes, writes the
// bifa-pack/2 tree as the folder `targetDir` (writePackFolder: the folder
// must not exist; a failed write removes it again; nothing is written
// outside it). A legacy source is written migrated.
[[nodiscard]] PackImport importPack(const std::filesystem::path& source, const std::filesystem::path& targetDir,
                                    const PackVerifyOptions& options = {});

}  // namespace bifa::inference
