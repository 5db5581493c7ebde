// Style packs: loading a styles/<name>/ folder and exporting it (issue 3;
// seed 000 §6: a new master is new stroke profiles plus new inference rules).
#include "bifa/inference/style_pack.h"

#include "bifa/inference/pack.h"

#include "bifa/geometry/file_io.h"

#include "bifa/grids/compiler.h"
#include "bifa/grids/csv.h"
#include "bifa/grids/style_codes_csv.h"

#include "bifa/json/reader.h"

#include <fstream>
#include <sstream>
#include <system_error>

namespace bifa::inference {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

Diagnostic make(Severity severity, std::string code, std::string message, const fs::path& file = {},
                std::string path = {}) {
  Diagnostic d;
  d.severity = severity;
  d.code = std::move(code);
  d.message = std::move(message);
  d.where.file = file.string();
  d.where.path = std::move(path);
  return d;
}

bool readFile(const fs::path& file, std::string& out) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return false;
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) return false;
  out = ss.str();
  return true;
}

bool writeFile(const fs::path& file, const std::string& text, Diagnostics& diagnostics) {
  const Diagnostics written = geometry::writeFileAtomic(file, text);
  for (const Diagnostic& d : written)
    diagnostics.push_back(make(Severity::Error, "pack.write-failed", d.message, file));
  return written.empty();
}

// The string fields pack.json defines; "format" and "grid"/"profiles" are
// handled apart. Unknown keys are tolerated with a warning (libmypaint loads
// brushes with unknown settings), a wrong type is fatal.
constexpr std::string_view kTextFields[] = {"name", "description", "version", "master"};

// pack.json is a handful of strings; anything near this size is not one.
constexpr std::size_t kMaxMetadataBytes = std::size_t(1) << 20;

struct Metadata {
  std::string gridFile = "grid.csv";
  std::string profilesFile = "profiles.json";
  std::string samplesFile = "samples/samples.json";
  bool samplesStated = false;  // "samples" is in pack.json: the file must exist
  std::string codesFile = std::string(grids::kStyleCodesFile);
  bool codesStated = false;    // "codes" is in pack.json: the file must exist
  bool ok = true;
};

Metadata readMetadata(const bifa::json::Parsed& parsed, const fs::path& file, RulePack& pack,
                      Diagnostics& diagnostics) {
  Metadata meta;
  if (!parsed.ok()) {
    diagnostics.insert(diagnostics.end(), parsed.diagnostics.begin(), parsed.diagnostics.end());
    meta.ok = false;
    return meta;
  }
  const json& j = parsed.value;
  const auto bad = [&](const std::string& key, const std::string& message) {
    diagnostics.push_back(make(Severity::Error, "pack.bad-field", message, file, "/" + bifa::json::pointerToken(key)));
    meta.ok = false;
  };
  if (!j.is_object()) {
    bad("", "pack.json must hold one JSON object");
    return meta;
  }
  if (!j.contains("format")) bad("format", "pack.json has no \"format\" (expected \"bifa-style-pack/1\")");
  else if (!j["format"].is_string() || j["format"].get<std::string>() != kPackFormat)
    bad("format", "unsupported \"format\": expected \"bifa-style-pack/1\", found " + j["format"].dump());
  for (const auto& [key, value] : j.items()) {
    bool known = key == "format";
    for (std::string_view f : kTextFields) known = known || key == f;
    if (key == "grid" || key == "profiles" || key == "samples" || key == "codes") {
      known = true;
      if (!value.is_string() || value.get<std::string>().empty()) {
        bad(key, "\"" + key + "\" must be a non-empty string (a path relative to the pack folder)");
        continue;
      }
      (key == "grid"       ? meta.gridFile
       : key == "profiles" ? meta.profilesFile
       : key == "samples"  ? meta.samplesFile
                           : meta.codesFile) = value.get<std::string>();
      if (key == "samples") meta.samplesStated = true;
      if (key == "codes") meta.codesStated = true;
      continue;
    }
    if (!known) {
      diagnostics.push_back(make(Severity::Warning, "pack.unknown-field", "unknown key \"" + key + "\" ignored", file,
                                 "/" + bifa::json::pointerToken(key)));
      continue;
    }
    if (key == "format") continue;
    if (!value.is_string()) {
      bad(key, "\"" + key + "\" must be a string, found " + std::string(value.type_name()));
      continue;
    }
    std::string& target = key == "name" ? pack.name
                          : key == "description" ? pack.description
                          : key == "version" ? pack.version
                                             : pack.master;
    target = value.get<std::string>();
  }
  if (pack.name.empty() && j.contains("name")) bad("name", "\"name\" must not be empty");
  return meta;
}

// A string member of the bundle, required or optional.
bool bundleText(const json& j, const char* key, std::string& out, bool required, const fs::path& file,
                Diagnostics& diags, const std::string& at = {}) {
  const auto it = j.find(key);
  if (it == j.end() && !required) return true;
  if (it == j.end() || !it->is_string()) {
    diags.push_back(make(Severity::Error, "pack.bad-field",
                         std::string("\"") + key + "\" must be a string" + (required ? " (required)" : ""), file,
                         at + "/" + key));
    return false;
  }
  out = it->get<std::string>();
  return true;
}

}  // namespace

grids::CompileOptions compileOptionsFor(const RulePack& pack) {
  grids::CompileOptions o;
  o.codes = pack.codes;
  return o;
}

bool readPackCodes(RulePack& pack, const std::string& fileName, Diagnostics& diagnostics) {
  if (pack.codesCsv.empty()) {
    pack.codes = codes::StyleCodeList::figure45();
    return true;
  }
  // Messages name the list by its pack and file name; the diagnostics keep the whole path.
  const std::string shortName = fs::path(fileName).filename().string();
  grids::StyleCodesRead read = grids::readStyleCodes(pack.codesCsv, fileName, "pack " + pack.name + " (" + shortName + ")");
  diagnostics.insert(diagnostics.end(), read.diagnostics.begin(), read.diagnostics.end());
  if (!read.ok()) {
    pack.codes = codes::StyleCodeList::figure45();
    return false;
  }
  pack.codes = std::move(read.codes);
  return true;
}

PackMetadataParse parsePackMetadata(std::string_view text, const std::string& fileName) {
  PackMetadataParse out;
  const Metadata meta = readMetadata(bifa::json::parse(text, fileName, {kMaxMetadataBytes, bifa::json::Limits{}.maxDepth}),
                                     fileName, out.pack, out.diagnostics);
  out.gridFile = meta.gridFile;
  out.profilesFile = meta.profilesFile;
  out.samplesFile = meta.samplesStated ? meta.samplesFile : "";
  out.codesFile = meta.codesStated ? meta.codesFile : "";
  return out;
}

BundleLoad parseBundle(std::string_view text, const std::string& fileName) {
  BundleLoad out;
  Diagnostics& diags = out.diagnostics;
  bifa::json::Parsed parsed = bifa::json::parse(text, fileName);
  if (!parsed.ok()) {
    diags = std::move(parsed.diagnostics);
    return out;
  }
  const json& j = parsed.value;
  if (!j.is_object()) {
    diags.push_back(make(Severity::Error, "pack.bad-field", "a bundle must hold one JSON object", fileName, "/"));
    return out;
  }
  const auto format = j.find("format");
  if (format == j.end() || !format->is_string() || format->get<std::string>() != kBundleFormat) {
    diags.push_back(make(Severity::Error, "pack.bad-field",
                         std::string("expected \"format\": \"") + std::string(kBundleFormat) + "\"", fileName,
                         "/format"));
    return out;
  }
  RulePack& pack = out.pack;
  bool ok = bundleText(j, "name", pack.name, true, fileName, diags);
  ok = bundleText(j, "description", pack.description, false, fileName, diags) && ok;
  ok = bundleText(j, "version", pack.version, false, fileName, diags) && ok;
  ok = bundleText(j, "master", pack.master, false, fileName, diags) && ok;
  if (ok && pack.name.empty()) {
    diags.push_back(make(Severity::Error, "pack.bad-field", "\"name\" must not be empty", fileName, "/name"));
    ok = false;
  }
  const auto grid = j.find("grid");
  if (grid == j.end() || !grid->is_object()) {
    diags.push_back(make(Severity::Error, "pack.bad-field", "\"grid\" must be an object {\"file\", \"csv\"}",
                         fileName, "/grid"));
    return out;
  }
  ok = bundleText(*grid, "csv", pack.gridCsv, true, fileName, diags, "/grid") && ok;
  if (const auto codes = j.find("codes"); codes != j.end()) {
    if (!codes->is_object()) {
      diags.push_back(make(Severity::Error, "pack.bad-field", "\"codes\" must be an object {\"file\", \"csv\"}",
                           fileName, "/codes"));
      ok = false;
    } else {
      ok = bundleText(*codes, "csv", pack.codesCsv, true, fileName, diags, "/codes") && ok;
    }
  }
  if (const auto rules = j.find("rules"); rules != j.end()) {
    if (!rules->is_object()) {
      diags.push_back(make(Severity::Error, "pack.bad-field", "\"rules\" must be an object {\"file\", \"clips\"}",
                           fileName, "/rules"));
      ok = false;
    } else {
      ok = bundleText(*rules, "clips", out.clips, true, fileName, diags, "/rules") && ok;
    }
  }
  if (const auto profiles = j.find("profiles"); profiles != j.end() && !profiles->is_null()) {
    if (!profiles->is_object()) {
      diags.push_back(make(Severity::Error, "pack.bad-field", "\"profiles\" must be an object or null", fileName,
                           "/profiles"));
      ok = false;
    } else {
      out.profilesJson = profiles->dump(1) + "\n";
    }
  }
  for (const auto& [key, value] : j.items()) {
    static_cast<void>(value);
    if (key != "format" && key != "name" && key != "description" && key != "version" && key != "master" &&
        key != "grid" && key != "rules" && key != "profiles" && key != "codes")
      diags.push_back(make(Severity::Warning, "pack.unknown-field", "unknown key \"" + key + "\" ignored", fileName,
                           "/" + bifa::json::pointerToken(key)));
  }
  if (!ok) return out;
  if (!readPackCodes(pack, fileName + "#/codes/csv", diags)) return out;
  grids::CsvImport imported = grids::importCsv(pack.gridCsv, fileName + "#/grid/csv", pack.name, pack.codes);
  for (Diagnostic& d : imported.diagnostics) diags.push_back(std::move(d));
  pack.grid = std::move(imported.grid);
  pack.grid.name = pack.name;
  return out;
}

namespace {

// A bifa-pack/2 folder (manifest.json): verified as a whole before use
// (issue 15: loading a pack always verifies it), then read like a folder.
StylePackLoad loadVerifiedPack(const fs::path& dir) {
  StylePackLoad out;
  PackVerification v = verifyPack(dir);
  out.diagnostics = std::move(v.diagnostics);
  if (hasErrors(out.diagnostics)) return out;
  out.pack = std::move(v.pack);
  RulePack& pack = out.pack;
  pack.directory = dir;
  pack.gridPath = dir / "grid.csv";
  pack.profilesPath = dir / "profiles.json";
  if (pack.declaresCodes()) pack.codesPath = dir / std::string(grids::kStyleCodesFile);
  std::error_code ec;
  if (fs::is_regular_file(dir / "samples" / "samples.json", ec)) pack.samplesPath = dir / "samples" / "samples.json";
  return out;
}

}  // namespace

StylePackLoad loadStylePack(const fs::path& dir) {
  StylePackLoad out;
  RulePack& pack = out.pack;
  Diagnostics& diags = out.diagnostics;
  std::error_code ec;
  if (fs::is_regular_file(dir, ec) && dir.extension() == ".zip") {
    diags.push_back(make(Severity::Error, "pack.zip-needs-import",
                         "a .zip pack is used once imported: bifa pack import " + dir.string(), dir));
    return out;
  }
  if (!fs::is_directory(dir, ec)) {
    diags.push_back(make(Severity::Error, "pack.not-found", "no style pack folder here", dir));
    return out;
  }
  if (fs::exists(dir / kManifestFile, ec)) return loadVerifiedPack(dir);
  pack.directory = dir;
  Metadata meta;
  const fs::path metaFile = dir / "pack.json";
  if (fs::exists(metaFile, ec)) {
    meta = readMetadata(bifa::json::readFile(metaFile, {kMaxMetadataBytes, bifa::json::Limits{}.maxDepth}), metaFile,
                        pack, diags);
    if (!meta.ok) return out;
  } else {
    diags.push_back(make(Severity::Info, "pack.no-metadata", "no pack.json: the pack is named after its folder", dir));
  }
  if (pack.name.empty()) {
    // "styles/yan/" has an empty filename(); its parent path's name is "yan".
    fs::path d = dir;
    if (d.filename().empty()) d = d.parent_path();
    pack.name = d.filename().string();
  }

  // A relative grid path is relative to the pack folder, so Liu can reuse
  // Yan's grid with "grid": "../yan/grid.csv".
  pack.gridPath = fs::path(meta.gridFile).is_absolute() ? fs::path(meta.gridFile) : dir / meta.gridFile;
  if (!fs::is_regular_file(pack.gridPath, ec) || !readFile(pack.gridPath, pack.gridCsv)) {
    diags.push_back(make(Severity::Error, "pack.missing-grid", "the pack's grid file is missing or unreadable",
                         pack.gridPath, "/grid"));
    return out;
  }
  // The codes before the grid: the grid's STYLE column is read against them.
  const fs::path codesFile = fs::path(meta.codesFile).is_absolute() ? fs::path(meta.codesFile) : dir / meta.codesFile;
  if (fs::is_regular_file(codesFile, ec)) {
    pack.codesPath = codesFile;
    if (!readFile(codesFile, pack.codesCsv)) {
      diags.push_back(make(Severity::Error, "codes.io", "cannot read the codes file", codesFile));
      return out;
    }
    if (pack.codesCsv.empty()) {
      diags.push_back(make(Severity::Error, "codes.empty", "the codes file is empty: it declares no style code", codesFile));
      return out;
    }
    if (!readPackCodes(pack, codesFile.string(), diags)) return out;
  } else if (meta.codesStated) {
    diags.push_back(make(Severity::Error, "pack.missing-codes",
                         "pack.json names a codes file that is missing or not a file", codesFile, "/codes"));
    return out;
  }
  grids::CsvImport grid = grids::importCsv(pack.gridCsv, pack.gridPath.string(), pack.name, pack.codes);
  for (Diagnostic& d : grid.diagnostics) diags.push_back(std::move(d));
  pack.grid = std::move(grid.grid);
  pack.grid.name = pack.name;

  const fs::path profiles =
      fs::path(meta.profilesFile).is_absolute() ? fs::path(meta.profilesFile) : dir / meta.profilesFile;
  if (fs::is_regular_file(profiles, ec)) pack.profilesPath = profiles;
  else diags.push_back(make(Severity::Warning, "pack.no-profiles", "the pack has no profiles file", profiles));

  // Sample strokes (issue 17): optional. Stated in pack.json, the file must
  // exist; not stated, samples/samples.json is used when it exists.
  const fs::path samples =
      fs::path(meta.samplesFile).is_absolute() ? fs::path(meta.samplesFile) : dir / meta.samplesFile;
  if (fs::is_regular_file(samples, ec)) pack.samplesPath = samples;
  else if (meta.samplesStated)
    diags.push_back(make(Severity::Error, "pack.missing-samples",
                         "pack.json names a samples file that is missing or not a file", samples, "/samples"));
  return out;
}

StylePackLoad loadStylePack(std::string_view nameOrDir, const fs::path& stylesDir) {
  const fs::path asGiven{std::string(nameOrDir)};
  std::error_code ec;
  if (nameOrDir.find('/') != std::string_view::npos || (fs::is_directory(asGiven, ec) && !stylesDir.empty() &&
                                                        !fs::is_directory(stylesDir / asGiven, ec)))
    return loadStylePack(asGiven);
  return loadStylePack(stylesDir / asGiven);
}

PackExport exportBundle(const RulePack& pack) {
  PackExport out;
  grids::CompileResult compiled = grids::compileToClips(pack.grid, compileOptionsFor(pack));
  out.diagnostics = std::move(compiled.diagnostics);
  json profiles = nullptr;
  if (!pack.profilesPath.empty()) {
    bifa::json::Parsed parsed = bifa::json::readFile(pack.profilesPath);
    if (!parsed.ok()) out.diagnostics.insert(out.diagnostics.end(), parsed.diagnostics.begin(), parsed.diagnostics.end());
    else profiles = std::move(parsed.value);
  }
  if (hasErrors(out.diagnostics)) return out;
  // nlohmann::json's default object type is a std::map: keys come out sorted,
  // so the same pack always gives the same bytes.
  json j = {{"format", kBundleFormat},
            {"name", pack.name},
            {"description", pack.description},
            {"version", pack.version},
            {"master", pack.master},
            {"grid", {{"file", "grid.csv"}, {"csv", pack.gridCsv}}},
            {"rules", {{"file", pack.name + ".clp"}, {"clips", compiled.clips}}},
            {"profiles", profiles}};
  if (pack.declaresCodes()) j["codes"] = {{"file", std::string(grids::kStyleCodesFile)}, {"csv", pack.codesCsv}};
  out.text = j.dump(1) + "\n";
  return out;
}

std::string packMetadataJson(const RulePack& pack, const std::string& gridFile, const std::string& profilesFile,
                             const std::string& codesFile) {
  nlohmann::ordered_json meta;
  meta["format"] = kPackFormat;
  meta["name"] = pack.name;
  meta["description"] = pack.description;
  meta["version"] = pack.version;
  meta["master"] = pack.master;
  meta["grid"] = gridFile;
  if (!profilesFile.empty()) meta["profiles"] = profilesFile;
  if (pack.declaresCodes()) meta["codes"] = codesFile.empty() ? std::string(grids::kStyleCodesFile) : codesFile;
  return meta.dump(1) + "\n";
}

Diagnostics exportFolder(const RulePack& pack, const fs::path& dir) {
  Diagnostics diags;
  grids::CompileResult compiled = grids::compileToClips(pack.grid, compileOptionsFor(pack));
  diags = std::move(compiled.diagnostics);
  if (hasErrors(diags)) return diags;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) {
    diags.push_back(make(Severity::Error, "pack.write-failed", "cannot create the folder: " + ec.message(), dir));
    return diags;
  }
  const std::string meta = packMetadataJson(pack, "grid.csv", pack.profilesPath.empty() ? "" : "profiles.json");
  if (!writeFile(dir / "pack.json", meta, diags)) return diags;
  if (!writeFile(dir / "grid.csv", pack.gridCsv, diags)) return diags;
  if (!writeFile(dir / (pack.name + ".clp"), compiled.clips, diags)) return diags;
  if (!pack.profilesPath.empty()) {
    std::string text;
    if (!readFile(pack.profilesPath, text)) {
      diags.push_back(make(Severity::Error, "pack.bad-profiles", "cannot read the profiles file", pack.profilesPath));
      return diags;
    }
    if (!writeFile(dir / "profiles.json", text, diags)) return diags;
  }
  if (pack.declaresCodes()) writeFile(dir / std::string(grids::kStyleCodesFile), pack.codesCsv, diags);
  return diags;
}

}  // namespace bifa::inference
