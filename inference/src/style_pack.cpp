// Style packs: loading a styles/<name>/ folder and exporting it (issue 3;
// seed 000 §6: a new master is new stroke profiles plus new inference rules).
#include "bifa/inference/style_pack.h"

#include "bifa/grids/compiler.h"
#include "bifa/grids/csv.h"

#include <nlohmann/json.hpp>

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
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  if (!out) {
    diagnostics.push_back(make(Severity::Error, "pack.write-failed", "cannot write the file", file));
    return false;
  }
  return true;
}

// 1-based line and column of byte `offset` in `text`, for JSON parse errors.
std::pair<int, int> lineColumn(const std::string& text, std::size_t offset) {
  int line = 1, column = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return {line, column};
}

// The string fields pack.json defines; "format" and "grid"/"profiles" are
// handled apart. Unknown keys are tolerated with a warning (libmypaint loads
// brushes with unknown settings), a wrong type is fatal.
constexpr std::string_view kTextFields[] = {"name", "description", "version", "master"};

struct Metadata {
  std::string gridFile = "grid.csv";
  std::string profilesFile = "profiles.json";
  bool ok = true;
};

Metadata readMetadata(const fs::path& file, StylePack& pack, Diagnostics& diagnostics) {
  Metadata meta;
  std::string text;
  if (!readFile(file, text)) {
    diagnostics.push_back(make(Severity::Error, "pack.bad-json", "cannot read pack.json", file));
    meta.ok = false;
    return meta;
  }
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    Diagnostic d = make(Severity::Error, "pack.bad-json", std::string("pack.json is not JSON: ") + e.what(), file);
    const auto [line, column] = lineColumn(text, e.byte > 0 ? e.byte - 1 : 0);
    d.where.line = line;
    d.where.column = column;
    d.where.offset = std::int64_t(e.byte > 0 ? e.byte - 1 : 0);
    diagnostics.push_back(std::move(d));
    meta.ok = false;
    return meta;
  }
  const auto bad = [&](const std::string& key, const std::string& message) {
    diagnostics.push_back(make(Severity::Error, "pack.bad-field", message, file, "/" + key));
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
    if (key == "grid" || key == "profiles") {
      known = true;
      if (!value.is_string() || value.get<std::string>().empty()) {
        bad(key, "\"" + key + "\" must be a non-empty string (a path relative to the pack folder)");
        continue;
      }
      (key == "grid" ? meta.gridFile : meta.profilesFile) = value.get<std::string>();
      continue;
    }
    if (!known) {
      diagnostics.push_back(make(Severity::Warning, "pack.unknown-field", "unknown key \"" + key + "\" ignored", file,
                                 "/" + key));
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

}  // namespace

StylePackLoad loadStylePack(const fs::path& dir) {
  StylePackLoad out;
  StylePack& pack = out.pack;
  Diagnostics& diags = out.diagnostics;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    diags.push_back(make(Severity::Error, "pack.not-found", "no style pack folder here", dir));
    return out;
  }
  pack.directory = dir;
  Metadata meta;
  const fs::path metaFile = dir / "pack.json";
  if (fs::exists(metaFile, ec)) {
    meta = readMetadata(metaFile, pack, diags);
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
  grids::CsvImport grid = grids::importCsv(pack.gridCsv, pack.gridPath.string(), pack.name);
  for (Diagnostic& d : grid.diagnostics) diags.push_back(std::move(d));
  pack.grid = std::move(grid.grid);
  pack.grid.name = pack.name;

  const fs::path profiles =
      fs::path(meta.profilesFile).is_absolute() ? fs::path(meta.profilesFile) : dir / meta.profilesFile;
  if (fs::is_regular_file(profiles, ec)) pack.profilesPath = profiles;
  else diags.push_back(make(Severity::Warning, "pack.no-profiles", "the pack has no profiles file", profiles));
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

PackExport exportBundle(const StylePack& pack) {
  PackExport out;
  grids::CompileResult compiled = grids::compileToClips(pack.grid);
  out.diagnostics = std::move(compiled.diagnostics);
  json profiles = nullptr;
  if (!pack.profilesPath.empty()) {
    std::string text;
    if (!readFile(pack.profilesPath, text)) {
      out.diagnostics.push_back(make(Severity::Error, "pack.bad-profiles", "cannot read the profiles file",
                                     pack.profilesPath));
    } else {
      try {
        profiles = json::parse(text);
      } catch (const json::parse_error& e) {
        out.diagnostics.push_back(make(Severity::Error, "pack.bad-profiles",
                                       std::string("the profiles file is not JSON: ") + e.what(), pack.profilesPath));
      }
    }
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
  out.text = j.dump(1) + "\n";
  return out;
}

Diagnostics exportFolder(const StylePack& pack, const fs::path& dir) {
  Diagnostics diags;
  grids::CompileResult compiled = grids::compileToClips(pack.grid);
  diags = std::move(compiled.diagnostics);
  if (hasErrors(diags)) return diags;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) {
    diags.push_back(make(Severity::Error, "pack.write-failed", "cannot create the folder: " + ec.message(), dir));
    return diags;
  }
  json meta = {{"format", kPackFormat}, {"name", pack.name},     {"description", pack.description},
               {"version", pack.version}, {"master", pack.master}, {"grid", "grid.csv"}};
  if (!pack.profilesPath.empty()) meta["profiles"] = "profiles.json";
  if (!writeFile(dir / "pack.json", meta.dump(1) + "\n", diags)) return diags;
  if (!writeFile(dir / "grid.csv", pack.gridCsv, diags)) return diags;
  if (!writeFile(dir / (pack.name + ".clp"), compiled.clips, diags)) return diags;
  if (!pack.profilesPath.empty()) {
    std::string text;
    if (!readFile(pack.profilesPath, text)) {
      diags.push_back(make(Severity::Error, "pack.bad-profiles", "cannot read the profiles file", pack.profilesPath));
      return diags;
    }
    writeFile(dir / "profiles.json", text, diags);
  }
  return diags;
}

}  // namespace bifa::inference
