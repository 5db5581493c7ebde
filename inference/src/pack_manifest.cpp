// manifest.json of bifa-pack/2 (issue 15). Strict on purpose: the manifest
// is what a stranger's pack claims about itself, so a key this Bifa does not
// know is refused rather than ignored (a newer format says so in "format").
#include "bifa/inference/pack_manifest.h"

#include "bifa/engine/attributes.h"
#include "bifa/json/reader.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>

namespace bifa::inference {

namespace {

using nlohmann::json;

constexpr std::size_t kMaxManifestBytes = std::size_t(1) << 20;
constexpr int kMaxManifestDepth = 16;

// The top-level keys, in the order manifestJson writes them ("$schema" is
// read, for editors that validate against docs/pack-manifest.schema.json,
// and not written).
constexpr std::array<std::string_view, 13> kKeys = {
    "$schema", "format", "name", "description", "calligrapher", "script", "pack_version",
    "license", "author", "clips_version", "frame", "attributes", "files"};

const char* typeName(engine::AttrType t) {
  switch (t) {
    case engine::AttrType::Code: return "code";
    case engine::AttrType::Real: return "real";
    case engine::AttrType::Integer: return "integer";
    case engine::AttrType::Touch: return "touch";
    case engine::AttrType::Neighbour: return "neighbour";
  }
  return "?";
}

class Reader {
 public:
  Reader(const std::string& file, const PackLimits& limits, ManifestParse& out)
      : m_file(file), m_limits(limits), m_out(out) {}

  void run(const json& j) {
    if (!j.is_object()) return fail("manifest.bad-field", "the manifest must be one JSON object", "");
    if (!format(j)) return;
    for (const auto& [key, value] : j.items()) {
      static_cast<void>(value);
      if (std::find(kKeys.begin(), kKeys.end(), key) == kKeys.end())
        fail("manifest.unknown-key", "unknown key \"" + key + "\" (format 2 defines no such key)",
             "/" + bifa::json::pointerToken(key));
    }
    Manifest& m = m_out.manifest;
    text(j, "name", m.name, true);
    if (!m.name.empty() && !isSafePackName(m.name))
      fail("manifest.bad-name", "\"name\" must be 1-64 of A-Z a-z 0-9 . _ - and not start with '.'", "/name");
    text(j, "description", m.description, false);
    text(j, "calligrapher", m.calligrapher, false);
    text(j, "script", m.script, true);
    text(j, "pack_version", m.packVersion, true);
    text(j, "license", m.license, true);
    text(j, "author", m.author, false);
    if (text(j, "clips_version", m.clipsVersion, true) && !clipsVersionOk(m.clipsVersion))
      fail("manifest.clips-version", "the rules need CLIPS " + m.clipsVersion + "; this Bifa runs CLIPS 6.3x",
           "/clips_version");
    if (const auto s = j.find("$schema"); s != j.end() && !s->is_string())
      fail("manifest.bad-field", "\"$schema\" must be a string", "/$schema");
    frame(j);
    attributes(j);
    files(j);
  }

 private:
  void fail(const char* code, std::string message, std::string pointer) {
    m_out.diagnostics.push_back({Severity::Error, code, std::move(message), {m_file, -1, -1, -1, std::move(pointer)}});
  }

  bool format(const json& j) {
    const auto f = j.find("format");
    if (f == j.end() || !f->is_string()) {
      fail("manifest.bad-format", "\"format\" must be the string \"bifa-pack/2\"", "/format");
      return false;
    }
    const std::string s = f->get<std::string>();
    constexpr std::string_view prefix = "bifa-pack/";
    int version = 0;
    if (s.rfind(prefix, 0) == 0) {
      const char* first = s.data() + prefix.size();
      const auto r = std::from_chars(first, s.data() + s.size(), version);
      if (r.ec != std::errc{} || r.ptr != s.data() + s.size()) version = 0;
    }
    if (version > kManifestFormatVersion) {
      fail("manifest.newer-format",
           "the pack is format " + s + ", newer than this Bifa reads (bifa-pack/2); update Bifa", "/format");
      return false;
    }
    if (version != kManifestFormatVersion) {
      fail("manifest.bad-format", "unsupported \"format\" " + f->dump() + " (expected \"bifa-pack/2\")", "/format");
      return false;
    }
    return true;
  }

  bool text(const json& j, const char* key, std::string& out, bool nonEmpty, const std::string& at = {}) {
    const auto it = j.find(key);
    const std::string pointer = at + "/" + key;
    if (it == j.end()) {
      fail("manifest.missing-field", std::string("\"") + key + "\" is required", pointer);
      return false;
    }
    if (!it->is_string() || (nonEmpty && it->get<std::string>().empty())) {
      fail("manifest.bad-field", std::string("\"") + key + "\" must be a" + (nonEmpty ? " non-empty" : "") + " string",
           pointer);
      return false;
    }
    out = it->get<std::string>();
    return true;
  }

  bool number(const json& j, const char* key, double& out, const std::string& at) {
    const auto it = j.find(key);
    if (it == j.end() || !it->is_number()) {
      fail(it == j.end() ? "manifest.missing-field" : "manifest.bad-field",
           std::string("\"") + key + "\" must be a number", at + "/" + key);
      return false;
    }
    out = it->get<double>();
    return true;
  }

  // Unknown keys of a nested object, against its list.
  void onlyKeys(const json& j, std::initializer_list<std::string_view> keys, const std::string& at) {
    for (const auto& [key, value] : j.items()) {
      static_cast<void>(value);
      if (std::find(keys.begin(), keys.end(), key) == keys.end())
        fail("manifest.unknown-key", "unknown key \"" + key + "\"", at + "/" + bifa::json::pointerToken(key));
    }
  }

  static bool clipsVersionOk(const std::string& v) { return v == "6.3" || (v.size() == 4 && v.rfind("6.3", 0) == 0 && std::isdigit(static_cast<unsigned char>(v[3]))); }

  void frame(const json& j) {
    const auto it = j.find("frame");
    if (it == j.end() || !it->is_object()) {
      fail(it == j.end() ? "manifest.missing-field" : "manifest.bad-field", "\"frame\" must be an object", "/frame");
      return;
    }
    onlyKeys(*it, {"width", "height", "unit", "origin", "y_axis"}, "/frame");
    ManifestFrame& f = m_out.manifest.frame;
    bool ok = number(*it, "width", f.width, "/frame") && number(*it, "height", f.height, "/frame");
    ok = text(*it, "unit", f.unit, true, "/frame") && ok;
    ok = text(*it, "origin", f.origin, true, "/frame") && ok;
    ok = text(*it, "y_axis", f.yAxis, true, "/frame") && ok;
    if (ok && !(f == ManifestFrame{}))
      fail("manifest.frame-mismatch", "the rules read attributes in another frame than 400 x 400 px, top-left, y down",
           "/frame");
  }

  void attributes(const json& j) {
    const auto it = j.find("attributes");
    if (it == j.end() || !it->is_array()) {
      fail(it == j.end() ? "manifest.missing-field" : "manifest.bad-field", "\"attributes\" must be an array",
           "/attributes");
      return;
    }
    std::vector<ManifestAttribute>& attrs = m_out.manifest.attributes;
    for (std::size_t k = 0; k < it->size(); ++k) {
      const json& a = (*it)[k];
      const std::string at = "/attributes/" + std::to_string(k);
      if (!a.is_object()) {
        fail("manifest.bad-field", "an attribute is an object", at);
        return;
      }
      onlyKeys(a, {"name", "type", "unit", "min", "max", "description"}, at);
      ManifestAttribute x;
      bool ok = text(a, "name", x.name, true, at) && text(a, "type", x.type, true, at);
      ok = text(a, "unit", x.unit, false, at) && ok;
      ok = text(a, "description", x.description, false, at) && ok;
      ok = number(a, "min", x.min, at) && number(a, "max", x.max, at) && ok;
      if (!ok) return;
      attrs.push_back(std::move(x));
    }
    // The rules are written against this schema: another one means other facts.
    const std::vector<ManifestAttribute> mine = currentAttributeSchema();
    for (std::size_t k = 0; k < std::max(mine.size(), attrs.size()); ++k) {
      if (k < mine.size() && k < attrs.size()) {
        const ManifestAttribute& a = attrs[k];
        const ManifestAttribute& b = mine[k];
        if (a.name == b.name && a.type == b.type && a.unit == b.unit && a.min == b.min && a.max == b.max) continue;
      }
      fail("manifest.schema-mismatch",
           k < mine.size() ? "attribute " + std::to_string(k) + " should be " + mine[k].name + " (" + mine[k].type +
                                 ", " + (mine[k].unit.empty() ? "no unit" : mine[k].unit) + ") as this Bifa computes it"
                           : "an attribute this Bifa does not compute",
           "/attributes/" + std::to_string(k));
      return;
    }
  }

  void files(const json& j) {
    const auto it = j.find("files");
    if (it == j.end() || !it->is_object()) {
      fail(it == j.end() ? "manifest.missing-field" : "manifest.bad-field", "\"files\" must be an object", "/files");
      return;
    }
    std::uint64_t total = 0;
    for (const auto& [path, entry] : it->items()) {
      const std::string at = "/files/" + bifa::json::pointerToken(path);
      if (const std::string code = checkPackPath(path, m_limits); !code.empty()) {
        fail(code.c_str(), "the manifest lists an unsafe path", at);
        continue;
      }
      if (path == kManifestFile) {
        fail("manifest.bad-field", "the manifest cannot list itself", at);
        continue;
      }
      if (!entry.is_object()) {
        fail("manifest.bad-field", "a file entry is {\"sha256\", \"size\"}", at);
        continue;
      }
      onlyKeys(entry, {"sha256", "size"}, at);
      ManifestFile f;
      f.path = path;
      if (!text(entry, "sha256", f.sha256, true, at)) continue;
      if (f.sha256.size() != 64 || f.sha256.find_first_not_of("0123456789abcdef") != std::string::npos) {
        fail("manifest.bad-checksum", "\"sha256\" must be 64 lower-case hex digits", at + "/sha256");
        continue;
      }
      const auto size = entry.find("size");
      if (size == entry.end() || !size->is_number_unsigned()) {
        fail(size == entry.end() ? "manifest.missing-field" : "manifest.bad-field",
             "\"size\" must be a non-negative integer", at + "/size");
        continue;
      }
      f.size = size->get<std::uint64_t>();
      if (f.size > m_limits.maxFileBytes || (total += f.size) > m_limits.maxTotalBytes) {
        fail("pack.too-large", "the manifest declares " + std::to_string(f.size) + " bytes for this file, above the limits",
             at + "/size");
        continue;
      }
      m_out.manifest.files.push_back(std::move(f));
    }
  }

  const std::string& m_file;
  const PackLimits& m_limits;
  ManifestParse& m_out;
};

}  // namespace

bool isSafePackName(std::string_view name) {
  if (name.empty() || name.size() > 64 || name.front() == '.') return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' || c == '_' ||
           c == '-';
  });
}

std::vector<ManifestAttribute> currentAttributeSchema() {
  std::vector<ManifestAttribute> out;
  for (const engine::AttributeSpec& s : engine::kAttributeSchema) {
    const bool numeric = engine::isNumeric(s.type);
    out.push_back({std::string(s.name), typeName(s.type), std::string(s.unit), std::string(s.description),
                   numeric ? s.min : 0, numeric ? s.max : 0});
  }
  return out;
}

ManifestParse parseManifest(std::string_view text, const std::string& fileName, const PackLimits& limits) {
  ManifestParse out;
  bifa::json::Parsed parsed = bifa::json::parse(text, fileName, {kMaxManifestBytes, kMaxManifestDepth});
  if (!parsed.ok()) {
    out.diagnostics = std::move(parsed.diagnostics);
    return out;
  }
  Reader(fileName, limits, out).run(parsed.value);
  return out;
}

std::string manifestJson(const Manifest& m) {
  nlohmann::ordered_json j;
  j["format"] = m.format;
  j["name"] = m.name;
  j["description"] = m.description;
  j["calligrapher"] = m.calligrapher;
  j["script"] = m.script;
  j["pack_version"] = m.packVersion;
  j["license"] = m.license;
  j["author"] = m.author;
  j["clips_version"] = m.clipsVersion;
  j["frame"] = {{"width", m.frame.width}, {"height", m.frame.height}, {"unit", m.frame.unit},
                {"origin", m.frame.origin}, {"y_axis", m.frame.yAxis}};
  nlohmann::ordered_json attrs = nlohmann::ordered_json::array();
  for (const ManifestAttribute& a : m.attributes)
    attrs.push_back({{"name", a.name}, {"type", a.type}, {"unit", a.unit}, {"min", a.min}, {"max", a.max},
                     {"description", a.description}});
  j["attributes"] = std::move(attrs);
  nlohmann::ordered_json files = nlohmann::ordered_json::object();
  std::vector<ManifestFile> sorted = m.files;
  std::sort(sorted.begin(), sorted.end(), [](const ManifestFile& a, const ManifestFile& b) { return a.path < b.path; });
  for (const ManifestFile& f : sorted) files[f.path] = {{"sha256", f.sha256}, {"size", f.size}};
  j["files"] = std::move(files);
  return j.dump(2) + "\n";
}

}  // namespace bifa::inference
