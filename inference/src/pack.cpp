// bifa-pack/2: export, verification, migration and import (issue 15).
// Verification is the one gate every pack from outside passes through: the
// tree (names, sizes), the manifest, the checksums, the grid, the rules
// against the allowlist, the rules in a sandboxed session with a firing
// limit, and the profiles against the grid's conclusions.
#include "bifa/inference/pack.h"

#include "bifa/engine/clips_contract.h"
#include "bifa/engine/rule_session.h"
#include "bifa/grids/compiler.h"
#include "bifa/grids/csv.h"
#include "bifa/grids/style_codes_csv.h"
#include "bifa/inference/rules_allowlist.h"
#include "bifa/json/reader.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <map>
#include <set>
#include <system_error>

namespace bifa::inference {

namespace {

namespace fs = std::filesystem;

constexpr std::string_view kRulesFile = "rules.clp";
constexpr std::string_view kGridFile = "grid.csv";
constexpr std::string_view kProfilesFile = "profiles.json";
constexpr std::string_view kSamplesFile = "samples/samples.json";
constexpr std::string_view kReadmeFile = "README.md";
constexpr std::string_view kCodesFile = grids::kStyleCodesFile;  // optional: the pack's own style codes

Diagnostic make(Severity s, std::string code, std::string message, const std::string& file, std::string path = {}) {
  return {s, std::move(code), std::move(message), {file, -1, -1, -1, std::move(path)}};
}

bool readText(const fs::path& file, std::string& out, std::uint64_t limit) {
  std::error_code ec;
  const auto size = fs::file_size(file, ec);
  if (ec || size > limit) return false;
  std::ifstream in(file, std::ios::binary);
  if (!in) return false;
  out.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return !in.bad();
}

std::string readmeText(const Manifest& m, const PackExportOptions& o, std::size_t rules) {
  std::string t = "# " + m.name + ": a Bifa style pack (bifa-pack/2)\n\n";
  if (!m.description.empty()) t += m.description + "\n\n";
  t += "- calligrapher: " + (m.calligrapher.empty() ? std::string("(not stated)") : m.calligrapher) + "\n";
  t += "- script: " + m.script + "\n- pack version: " + (m.packVersion) + "\n";
  t += "- license: " + m.license + "\n- author: " + (m.author.empty() ? std::string("(not stated)") : m.author) + "\n";
  t += "- rules: " + std::to_string(rules) + " (one per row of grid.csv), for CLIPS " + m.clipsVersion + "\n\n";
  t += "## Files\n\n"
       "- `manifest.json`: what the pack is, the attribute schema and frame, and the SHA-256 of every other file\n"
       "- `rules.clp`: the grid compiled to plain CLIPS; load it, assert `segment` facts, `(run)`, read the "
       "`conclusion` facts\n"
       "- `grid.csv`: the repertory grid the rules come from\n"
       "- `profiles.json`: the brush profile of every style code\n";
  const bool codes = std::any_of(m.files.begin(), m.files.end(), [](const ManifestFile& f) { return f.path == kCodesFile; });
  if (codes) t += "- `codes.csv`: the pack's style codes (code, INPUT, name, description, example)\n";
  const bool samples = std::any_of(m.files.begin(), m.files.end(), [](const ManifestFile& f) { return f.path == kSamplesFile; });
  if (samples) t += "- `samples/samples.json`: sample strokes for the sample brush\n";
  for (const ManifestFile& f : m.files)
    if (isLicenceFile(f.path)) t += "- `" + f.path + "`: a licence text, as the pack's source carried it\n";
  t += "\n";
  t += "## Validation at export (`bifa validate`)\n\n";
  t += o.validationSummary.empty() ? std::string("(not run)\n") : "```\n" + o.validationSummary + "```\n";
  return t;
}

// Every style code the grid can conclude, with the rows that conclude it.
std::map<std::string, std::vector<std::string>> concludedStyles(const grids::Grid& grid) {
  std::map<std::string, std::vector<std::string>> out;
  for (const grids::Row& row : grid.rows) out[row.style].push_back(row.id);
  return out;
}

// The legacy bifa-style-pack/1 tree (pack.json beside its files) as a RulePack.
bool migrateStyleTree(const PackTree& tree, const std::string& source, RulePack& pack, std::string& profiles,
                      std::string& samples, Diagnostics& diags) {
  const std::string* meta = tree.find("pack.json");
  PackMetadataParse parsed = parsePackMetadata(*meta, source + "/pack.json");
  diags.insert(diags.end(), parsed.diagnostics.begin(), parsed.diagnostics.end());
  if (!parsed.ok()) return false;
  pack = parsed.pack;
  if (pack.name.empty()) pack.name = "pack";
  const std::string* grid = tree.find(parsed.gridFile);
  if (grid == nullptr) {
    diags.push_back(make(Severity::Error, "pack.missing-file",
                         "the grid \"" + parsed.gridFile + "\" is not inside the pack (a legacy folder's grid may be "
                         "elsewhere: export the folder with bifa pack export)", source, "/grid"));
    return false;
  }
  pack.gridCsv = *grid;
  if (const std::string* p = tree.find(parsed.profilesFile)) profiles = *p;
  const std::string samplesFile = parsed.samplesFile.empty() ? std::string(kSamplesFile) : parsed.samplesFile;
  if (const std::string* s = tree.find(samplesFile)) samples = *s;
  const std::string codesFile = parsed.codesFile.empty() ? std::string(kCodesFile) : parsed.codesFile;
  if (const std::string* c = tree.find(codesFile)) pack.codesCsv = *c;
  else if (!parsed.codesFile.empty()) {
    diags.push_back(make(Severity::Error, "pack.missing-codes", "pack.json names a codes file the pack lacks", source, "/codes"));
    return false;
  }
  if (!readPackCodes(pack, source + "/" + codesFile, diags)) return false;
  grids::CsvImport imported = grids::importCsv(pack.gridCsv, source + "/" + parsed.gridFile, pack.name, pack.codes);
  diags.insert(diags.end(), imported.diagnostics.begin(), imported.diagnostics.end());
  pack.grid = std::move(imported.grid);
  pack.grid.name = pack.name;
  return !hasErrors(imported.diagnostics);
}

void checkChecksums(const PackTree& tree, const Manifest& m, const std::string& source, Diagnostics& diags) {
  std::set<std::string> listed;
  for (const ManifestFile& f : m.files) {
    listed.insert(f.path);
    const std::string* bytes = tree.find(f.path);
    if (bytes == nullptr) {
      diags.push_back(make(Severity::Error, "pack.missing-file", "the manifest lists a file the pack lacks", source, f.path));
      continue;
    }
    if (bytes->size() != f.size || sha256Hex(*bytes) != f.sha256)
      diags.push_back(make(Severity::Error, "pack.checksum",
                           "the file's SHA-256 or size differs from the manifest (changed after export?)", source, f.path));
  }
  for (const PackFile& f : tree.files)
    if (f.path != kManifestFile && !listed.count(f.path))
      diags.push_back(make(Severity::Error, "pack.unlisted-file", "a file the manifest does not list", source, f.path));
  for (std::string_view required : {kRulesFile, kGridFile, kProfilesFile})
    if (tree.find(required) == nullptr)
      diags.push_back(make(Severity::Error, "pack.missing-file", "a bifa-pack/2 pack must hold this file", source,
                           std::string(required)));
  if (tree.find(kReadmeFile) == nullptr)
    diags.push_back(make(Severity::Warning, "pack.no-readme", "the pack has no README.md", source, "README.md"));
}

// profiles.json's codes against the grid's conclusions.
void checkProfiles(const std::string& text, const grids::Grid& grid, const std::string& file, Diagnostics& diags) {
  bifa::json::Parsed parsed = bifa::json::parse(text, file, {std::size_t(64) << 20, 64});
  if (!parsed.ok()) {
    diags.insert(diags.end(), parsed.diagnostics.begin(), parsed.diagnostics.end());
    return;
  }
  const auto profiles = parsed.value.is_object() ? parsed.value.find("profiles") : parsed.value.end();
  if (!parsed.value.is_object() || profiles == parsed.value.end() || !profiles->is_object()) {
    diags.push_back(make(Severity::Error, "pack.bad-profiles", "profiles.json has no \"profiles\" object", file, "/profiles"));
    return;
  }
  for (const auto& [style, rows] : concludedStyles(grid)) {
    if (profiles->contains(style)) continue;
    std::string list;
    for (const std::string& r : rows) list += (list.empty() ? "" : ", ") + r;
    diags.push_back(make(Severity::Error, "pack.missing-profile",
                         "style code " + style + " (concluded by " + list + ") has no profile", file,
                         "/profiles/" + bifa::json::pointerToken(style)));
  }
}

// The second wall: the rules in a sandboxed session, one probe character
// with a segment of every phase-1 code, under a firing limit.
void probeRules(const std::string& rules, const std::string& file, long maxFirings, Diagnostics& diags) {
  engine::RuleSessionOptions options;
  options.maxFiringsPerCharacter = maxFirings;
  engine::RuleSession session(options);
  Diagnostics loaded = session.load(rules, file);
  for (Diagnostic& d : loaded)
    if (d.severity == Severity::Error) diags.push_back(std::move(d));
  if (!session.isLoaded()) return;
  std::vector<engine::SegmentAttributes> probe;
  for (int k = 0; k < engine::kSegmentCodeCount; ++k) {
    engine::SegmentAttributes a;
    a.input = engine::SegmentCode(k);
    a.headX = a.headY = 100;
    a.tailX = a.tailY = 300;
    a.maxX = a.maxY = a.lengX = a.lengY = 200;
    a.strkn = engine::kSegmentCodeCount;
    a.nth = k + 1;
    probe.push_back(a);
  }
  const engine::CharacterConclusions r = session.classify(probe);
  for (const Diagnostic& d : r.diagnostics) {
    if (d.code == "rules.run-limit")
      diags.push_back(make(Severity::Error, "pack.run-limit",
                           "the rules fired more than " + std::to_string(maxFirings) +
                               " times on one probe character and were stopped: a rule loops", file));
    else if (d.severity == Severity::Error)
      diags.push_back(d);
  }
}

void checkRulesFile(const PackTree& tree, const RulePack& pack, const std::string& source, long maxFirings,
                    Diagnostics& diags) {
  const std::string* rules = tree.find(kRulesFile);
  if (rules == nullptr) return;
  const std::string file = source + "/" + std::string(kRulesFile);
  const RulesCheck check = checkRules(*rules, file);
  diags.insert(diags.end(), check.diagnostics.begin(), check.diagnostics.end());
  if (!check.ok()) return;  // nothing refused by the first wall reaches CLIPS
  probeRules(*rules, file, maxFirings, diags);
  const grids::CompileResult compiled = grids::compileToClips(pack.grid, compileOptionsFor(pack));
  if (!hasErrors(compiled.diagnostics) && compiled.clips != *rules)
    diags.push_back(make(Severity::Error, "pack.rules-mismatch",
                         "rules.clp is not grid.csv compiled: another CLIPS would answer otherwise than Bifa", file));
}

PackVerification verifyV2(const PackTree& tree, const std::string& source, const PackVerifyOptions& o) {
  PackVerification out;
  out.sourceFormat = std::string(kManifestFormat);
  out.tree = tree;
  Diagnostics& diags = out.diagnostics;
  ManifestParse mp = parseManifest(*tree.find(kManifestFile), source + "/manifest.json", o.limits);
  diags = std::move(mp.diagnostics);
  if (hasErrors(diags)) return out;
  out.manifest = mp.manifest;
  checkChecksums(tree, out.manifest, source, diags);
  if (hasErrors(diags)) return out;
  RulePack& pack = out.pack;
  pack.name = out.manifest.name;
  pack.description = out.manifest.description;
  pack.version = out.manifest.packVersion;
  pack.master = out.manifest.calligrapher;
  pack.gridCsv = *tree.find(kGridFile);
  // The pack's own codes (issue 19), before the grid, whose every STYLE must
  // be one of them; a pack without codes.csv concludes Figure 4.5's.
  if (const std::string* c = tree.find(kCodesFile)) {
    pack.codesCsv = *c;
    if (c->empty()) {
      diags.push_back(make(Severity::Error, "codes.empty", "codes.csv is empty: it declares no style code", source,
                           std::string(kCodesFile)));
      return out;
    }
  }
  if (!readPackCodes(pack, source + "/" + std::string(kCodesFile), diags)) return out;
  grids::CsvImport grid = grids::importCsv(pack.gridCsv, source + "/grid.csv", pack.name, pack.codes);
  diags.insert(diags.end(), grid.diagnostics.begin(), grid.diagnostics.end());
  pack.grid = std::move(grid.grid);
  pack.grid.name = pack.name;
  if (hasErrors(diags)) return out;
  checkRulesFile(tree, pack, source, o.maxFirings, diags);
  checkProfiles(*tree.find(kProfilesFile), pack.grid, source + "/profiles.json", diags);
  if (const std::string* samples = tree.find(kSamplesFile)) {
    bifa::json::Parsed s = bifa::json::parse(*samples, source + "/" + std::string(kSamplesFile));
    if (!s.ok() || !s.value.is_object())
      diags.push_back(make(Severity::Error, "pack.bad-samples", "samples/samples.json is not a JSON object", source,
                           std::string(kSamplesFile)));
  }
  return out;
}

// A legacy pack, built as a bifa-pack/2 tree: verify that tree.
PackVerification verifyMigrated(PackBuild built, const std::string& source, std::string_view format, Diagnostics before,
                                const PackVerifyOptions& o) {
  before.insert(before.end(), built.diagnostics.begin(), built.diagnostics.end());
  if (!built.ok()) {
    PackVerification out;
    out.sourceFormat = std::string(format);
    out.diagnostics = std::move(before);
    return out;
  }
  PackVerification out = verifyV2(built.tree, source, o);
  out.sourceFormat = std::string(format);
  before.push_back(make(Severity::Info, "pack.migrated",
                        "read as " + std::string(format) + " and migrated to bifa-pack/2 (docs/style-pack.md)", source));
  out.diagnostics.insert(out.diagnostics.begin(), before.begin(), before.end());
  return out;
}

// The profiles and samples read from the pack's paths.
PackBuild buildPackFromPaths(const RulePack& pack, const PackExportOptions& options) {
  std::string profiles, samples;
  const std::uint64_t limit = PackLimits{}.maxFileBytes;
  if (!pack.profilesPath.empty() && !readText(pack.profilesPath, profiles, limit)) {
    PackBuild out;
    out.diagnostics.push_back(make(Severity::Error, "pack.bad-profiles", "cannot read the profiles file",
                                   pack.profilesPath.string()));
    return out;
  }
  if (!pack.samplesPath.empty() && !readText(pack.samplesPath, samples, limit)) {
    PackBuild out;
    out.diagnostics.push_back(make(Severity::Error, "pack.bad-samples", "cannot read the samples file",
                                   pack.samplesPath.string()));
    return out;
  }
  return buildPack(pack, profiles, samples, options);
}

}  // namespace

PackBuild buildPack(const RulePack& pack, std::string_view profilesJson, std::string_view samplesJson,
                    const PackExportOptions& options) {
  PackBuild out;
  if (!isSafePackName(pack.name))
    out.diagnostics.push_back(make(Severity::Error, "manifest.bad-name",
                                   "the pack's name \"" + pack.name + "\" is not a safe folder name", pack.name));
  if (profilesJson.empty())
    out.diagnostics.push_back(make(Severity::Error, "pack.no-profiles",
                                   "a bifa-pack/2 pack needs profiles.json (a profile for every style code)", pack.name));
  grids::CompileResult compiled = grids::compileToClips(pack.grid, compileOptionsFor(pack));
  out.diagnostics.insert(out.diagnostics.end(), compiled.diagnostics.begin(), compiled.diagnostics.end());
  if (hasErrors(out.diagnostics)) return out;
  Manifest& m = out.manifest;
  m.name = pack.name;
  m.description = pack.description;
  m.calligrapher = pack.master;
  m.script = options.script;
  m.packVersion = pack.version.empty() ? "0.0.0" : pack.version;
  m.license = options.license;
  m.author = options.author;
  m.attributes = currentAttributeSchema();
  PackTree& tree = out.tree;
  tree.put(std::string(kRulesFile), std::move(compiled.clips));
  tree.put(std::string(kGridFile), pack.gridCsv);
  tree.put(std::string(kProfilesFile), std::string(profilesJson));
  if (pack.declaresCodes()) tree.put(std::string(kCodesFile), pack.codesCsv);
  if (!samplesJson.empty()) tree.put(std::string(kSamplesFile), std::string(samplesJson));
  for (const PackFile& f : options.licenceFiles) {
    if (!isLicenceFile(f.path) || tree.find(f.path) != nullptr) {
      out.diagnostics.push_back(make(Severity::Error, "pack.bad-name",
                                     "\"" + f.path + "\" is not a licence file name a pack can carry", pack.name));
      return {{}, {}, std::move(out.diagnostics)};
    }
    tree.put(f.path, f.bytes);
  }
  for (const PackFile& f : tree.files) m.files.push_back({f.path, sha256Hex(f.bytes), f.bytes.size()});
  const std::string readme = readmeText(m, options, pack.grid.rows.size());
  m.files.push_back({std::string(kReadmeFile), sha256Hex(readme), readme.size()});
  std::sort(m.files.begin(), m.files.end(), [](const ManifestFile& a, const ManifestFile& b) { return a.path < b.path; });
  tree.put(std::string(kReadmeFile), readme);
  tree.put(std::string(kManifestFile), manifestJson(m));
  return out;
}

bool isLicenceFile(std::string_view name) {
  if (name.find('/') != std::string_view::npos || name.empty()) return false;
  const auto starts = [&](std::string_view p) { return name.substr(0, p.size()) == p; };
  const bool upperTxt = name.size() > 4 && name.substr(name.size() - 4) == ".TXT";
  return starts("LICENSE") || starts("LICENCE") || starts("COPYING") || upperTxt;
}

PackBuild buildPack(const RulePack& pack, const PackExportOptions& options) {
  PackExportOptions withLicences = options;
  if (!pack.directory.empty() && withLicences.licenceFiles.empty()) {
    // A folder's licence texts travel with it (kai-samples: LICENSE.md and
    // the Arphic Public License, ARPHICPL.TXT).
    std::error_code ec;
    std::vector<fs::path> found;
    for (const auto& e : fs::directory_iterator(pack.directory, ec))
      if (e.is_regular_file(ec) && !e.is_symlink(ec) && isLicenceFile(e.path().filename().string())) found.push_back(e.path());
    std::sort(found.begin(), found.end());
    for (const fs::path& f : found) {
      std::string bytes;
      if (readText(f, bytes, PackLimits{}.maxFileBytes)) withLicences.licenceFiles.push_back({f.filename().string(), std::move(bytes)});
    }
  }
  return buildPackFromPaths(pack, withLicences);
}

PackVerification verifyPackTree(const PackTree& tree, const std::string& source, const PackVerifyOptions& options) {
  if (tree.find(kManifestFile) != nullptr) return verifyV2(tree, source, options);
  if (tree.find("pack.json") != nullptr || tree.find(kGridFile) != nullptr) {
    RulePack pack;
    std::string profiles, samples;
    Diagnostics diags;
    if (tree.find("pack.json") == nullptr) {
      // bifa-style-pack/1 allows a folder without pack.json: grid.csv, named "pack".
      PackTree withMeta = tree;
      withMeta.put("pack.json", "{\"format\": \"bifa-style-pack/1\", \"name\": \"pack\"}");
      return verifyPackTree(withMeta, source, options);
    }
    if (!migrateStyleTree(tree, source, pack, profiles, samples, diags)) {
      PackVerification out;
      out.sourceFormat = std::string(kPackFormat);
      out.diagnostics = std::move(diags);
      return out;
    }
    PackExportOptions carry;
    for (const PackFile& f : tree.files)
      if (isLicenceFile(f.path)) carry.licenceFiles.push_back(f);
    return verifyMigrated(buildPack(pack, profiles, samples, carry), source, kPackFormat, std::move(diags), options);
  }
  PackVerification out;
  out.diagnostics.push_back(make(Severity::Error, "pack.missing-manifest",
                                 "no manifest.json (nor a legacy pack.json or grid.csv): not a pack", source));
  return out;
}

PackVerification verifyPack(const fs::path& path, const PackVerifyOptions& options) {
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(path, ec);
  const std::string source = path.string();
  // A legacy folder: loadStylePack knows its relative grid and profiles paths.
  if (fs::is_directory(st) && !fs::exists(path / kManifestFile, ec) && fs::exists(path / "pack.json", ec)) {
    PackTreeRead check = readPackFolder(path, options.limits);  // still refuse links and odd names inside
    StylePackLoad legacy = loadStylePack(path);
    Diagnostics diags = std::move(check.diagnostics);
    diags.insert(diags.end(), legacy.diagnostics.begin(), legacy.diagnostics.end());
    if (hasErrors(diags)) {
      PackVerification out;
      out.sourceFormat = std::string(kPackFormat);
      out.diagnostics = std::move(diags);
      return out;
    }
    return verifyMigrated(buildPack(legacy.pack), source, kPackFormat, std::move(diags), options);
  }
  // A bifa-pack/1 bundle: one JSON file.
  if (fs::is_regular_file(st) && path.extension() == ".json") {
    std::string text;
    PackVerification out;
    out.sourceFormat = std::string(kBundleFormat);
    if (!readText(path, text, options.limits.maxFileBytes)) {
      out.diagnostics.push_back(make(Severity::Error, "pack.too-large", "cannot read the bundle, or it is above the size limit", source));
      return out;
    }
    BundleLoad bundle = parseBundle(text, source);
    if (!bundle.ok()) {
      out.diagnostics = std::move(bundle.diagnostics);
      return out;
    }
    return verifyMigrated(buildPack(bundle.pack, bundle.profilesJson, ""), source, kBundleFormat,
                          std::move(bundle.diagnostics), options);
  }
  PackTreeRead read = readPackTree(path, options.limits);
  if (!read.ok()) {
    PackVerification out;
    out.diagnostics = std::move(read.diagnostics);
    return out;
  }
  return verifyPackTree(read.tree, source, options);
}

PackImport importPack(const fs::path& source, const fs::path& targetDir, const PackVerifyOptions& options) {
  PackImport out;
  out.verification = verifyPack(source, options);
  out.diagnostics = out.verification.diagnostics;
  if (!out.verification.ok()) return out;
  const Diagnostics written = writePackFolder(out.verification.tree, targetDir);
  out.diagnostics.insert(out.diagnostics.end(), written.begin(), written.end());
  if (!hasErrors(written)) out.directory = targetDir;
  return out;
}

}  // namespace bifa::inference
