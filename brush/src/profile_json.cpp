// Style packs in their file format (docs/stroke-profile.md,
// docs/stroke-profile.schema.json): parseStylePack, loadStylePack and
// toJson of profile.h. The model they read into is in profile.cpp.
#include "bifa/brush/profile.h"

#include "profile_p.h"

#include "bifa/brush/style_codes.h"

#include "bifa/json/reader.h"

#include <algorithm>
#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

namespace bifa::brush {

using detail::diag;
using nlohmann::json;

namespace {

// One parsing pass; collects diagnostics with JSON pointers (seed 000 §4.1
// gives the format's content; HOUSE_STYLE "Errors and bad input" its rules).
class PackParser {
public:
  PackParser(std::string_view file, Diagnostics& out, const codes::StyleCodeList& codes)
      : m_file(file), m_out(out), m_codes(codes) {}

  void add(Severity s, std::string code, std::string message, std::string path) {
    m_out.push_back(diag(s, std::move(code), std::move(message), std::move(path), m_file));
  }

  void checkKeys(const json& obj, std::initializer_list<std::string_view> allowed, const std::string& path) {
    for (auto it = obj.begin(); it != obj.end(); ++it)
      if (std::find(allowed.begin(), allowed.end(), it.key()) == allowed.end())
        add(Severity::Warning, "profile.unknown-key", "unknown key '" + it.key() + "' ignored", path + "/" + bifa::json::pointerToken(it.key()));
  }

  // Reads an optional number; a wrong type is an Error.
  bool number(const json& obj, const char* key, double& out, const std::string& path, bool required) {
    const auto it = obj.find(key);
    if (it == obj.end()) {
      if (required) add(Severity::Error, "profile.missing-key", std::string("missing '") + key + "'", path + "/" + key);
      return !required;
    }
    const auto value = bifa::json::number(*it);
    if (!value) {
      add(Severity::Error, "profile.bad-type", std::string("'") + key + "' must be a number", path + "/" + key);
      return false;
    }
    out = *value;
    return true;
  }

  bool parseRange(const json& j, const std::string& path, const BrushParams& brush, ProfileRange& r) {
    if (!j.is_object()) {
      add(Severity::Error, "profile.bad-type", "a range must be an object", path);
      return false;
    }
    checkKeys(j, {"from", "to", "deviation", "major", "minor", "angle", "press", "aspect", "note", "byLength", "byStrokes",
                  "joinedStart", "joinedEnd", "byRoomRight", "byRoomLeft", "byTouchGap",
                  "whenTouched", "byPlaceX", "byPlaceY", "byCos2", "bySin2"},
              path);
    bool ok = number(j, "from", r.from, path, true);
    std::vector<std::pair<std::string, ProfileRange::Slopes*>> sets = {
        {"byLength", &r.byLength}, {"byStrokes", &r.byStrokes}, {"joinedStart", &r.joinedStart},
        {"joinedEnd", &r.joinedEnd}};
    for (std::size_t k = 0; k < kContextTerms; ++k) sets.push_back({std::string(kContextKeys[k]), &r.byContext[k]});
    for (const auto& [key, slopes] : sets) {
      const auto it = j.find(key);
      if (it == j.end()) continue;
      const std::string sp = path + "/" + key;
      if (!it->is_object()) {
        add(Severity::Error, "profile.bad-type", std::string("'") + key + "' must be an object", sp);
        ok = false;
        continue;
      }
      checkKeys(*it, {"deviation", "major", "minor", "angle"}, sp);
      ok = number(*it, "deviation", slopes->deviation, sp, false) && ok;
      ok = number(*it, "major", slopes->major, sp, false) && ok;
      ok = number(*it, "minor", slopes->minor, sp, false) && ok;
      ok = number(*it, "angle", slopes->angle, sp, false) && ok;
    }
    ok = number(j, "to", r.to, path, true) && ok;
    ok = number(j, "deviation", r.deviation, path, false) && ok;
    ok = number(j, "angle", r.angle, path, false) && ok;
    const bool hasPress = j.contains("press"), hasMajor = j.contains("major");
    if (hasPress && hasMajor) {
      add(Severity::Error, "profile.ambiguous-radius", "give either 'press' or 'major'/'minor', not both", path);
      return false;
    }
    if (hasPress) {
      double press = 0.0, aspect = 1.0;
      ok = number(j, "press", press, path, true) && ok;
      ok = number(j, "aspect", aspect, path, false) && ok;
      if (ok && !(press > 0.0 && press <= 1.0)) {
        add(Severity::Error, "profile.bad-radius", "press must be in (0, 1]", path + "/press");
        return false;
      }
      if (ok && !(aspect > 0.0)) {
        add(Severity::Error, "profile.bad-radius", "aspect must be > 0", path + "/aspect");
        return false;
      }
      r.major = brush.contactRadius(press);
      r.minor = r.major * aspect;
    } else {
      if (j.contains("aspect")) add(Severity::Warning, "profile.unknown-key", "'aspect' is only used with 'press'", path + "/aspect");
      ok = number(j, "major", r.major, path, true) && ok;
      r.minor = r.major;
      ok = number(j, "minor", r.minor, path, false) && ok;
    }
    return ok;
  }

  bool parseProfile(const json& j, const std::string& path, const BrushParams& brush, StrokeProfile& p) {
    if (!j.is_object()) {
      add(Severity::Error, "profile.bad-type", "a profile must be an object", path);
      return false;
    }
    checkKeys(j, {"description", "orientation", "interpolation", "ranges", "lengthReference", "strokesReference",
                  "anchoredEnds", "roomReference", "touchGapReference"}, path);
    bool ok = number(j, "lengthReference", p.lengthReference, path, false);
    ok = number(j, "anchoredEnds", p.anchoredEnds, path, false) && ok;
    ok = number(j, "roomReference", p.roomReference, path, false) && ok;
    ok = number(j, "touchGapReference", p.touchGapReference, path, false) && ok;
    ok = number(j, "strokesReference", p.strokesReference, path, false) && ok;
    if (const auto it = j.find("description"); it != j.end() && it->is_string()) p.description = it->get<std::string>();
    if (const auto it = j.find("orientation"); it != j.end()) {
      if (*it == "relative") p.orientation = OrientationMode::Relative;
      else if (*it == "absolute") p.orientation = OrientationMode::Absolute;
      else {
        add(Severity::Error, "profile.bad-enum", "orientation must be \"relative\" or \"absolute\"", path + "/orientation");
        ok = false;
      }
    }
    if (const auto it = j.find("interpolation"); it != j.end()) {
      if (*it == "linear") p.interpolation = Interpolation::Linear;
      else if (*it == "smoothstep") p.interpolation = Interpolation::Smoothstep;
      else if (*it == "step") p.interpolation = Interpolation::Step;
      else {
        add(Severity::Error, "profile.bad-enum", "interpolation must be \"linear\", \"smoothstep\" or \"step\"",
            path + "/interpolation");
        ok = false;
      }
    }
    const auto it = j.find("ranges");
    if (it == j.end() || !it->is_array()) {
      add(Severity::Error, "profile.no-ranges", "'ranges' must be an array of ranges", path + "/ranges");
      return false;
    }
    for (std::size_t k = 0; k < it->size(); ++k) {
      ProfileRange r;
      ok = parseRange((*it)[k], path + "/ranges/" + std::to_string(k), brush, r) && ok;
      p.ranges.push_back(r);
    }
    if (!ok) return false;
    Diagnostics v = validate(p, path);
    for (Diagnostic& d : v) d.where.file = m_file;
    const bool valid = !hasErrors(v);
    m_out.insert(m_out.end(), v.begin(), v.end());
    return valid;
  }

  void parse(const json& root, ProfileSet& pack) {
    if (!root.is_object()) {
      add(Severity::Error, "profile.bad-type", "a style pack must be a JSON object", "");
      return;
    }
    checkKeys(root, {"$schema", "version", "pack", "description", "brush", "profiles"}, "");
    const auto v = root.find("version");
    if (v == root.end()) {
      add(Severity::Error, "profile.missing-version", "missing 'version' (expected 1)", "/version");
      return;
    }
    if (!v->is_number_integer() || v->get<long long>() != 1) {
      add(Severity::Error, "profile.unsupported-version", "unsupported version " + v->dump() + " (expected 1)", "/version");
      return;
    }
    if (const auto it = root.find("pack"); it != root.end() && it->is_string()) pack.name = it->get<std::string>();
    if (const auto it = root.find("description"); it != root.end() && it->is_string())
      pack.description = it->get<std::string>();
    if (const auto it = root.find("brush"); it != root.end()) {
      if (!it->is_object()) {
        add(Severity::Error, "profile.bad-type", "'brush' must be an object", "/brush");
      } else {
        checkKeys(*it, {"stemRadius", "bundleLength", "minRadius"}, "/brush");
        BrushParams b;
        bool ok = number(*it, "stemRadius", b.stemRadius, "/brush", false);
        ok = number(*it, "bundleLength", b.bundleLength, "/brush", false) && ok;
        ok = number(*it, "minRadius", b.minRadius, "/brush", false) && ok;
        if (ok && (!(b.stemRadius > 0) || !(b.bundleLength > 0) || !(b.minRadius > 0))) {
          add(Severity::Error, "profile.bad-radius", "brush stemRadius, bundleLength and minRadius must be > 0", "/brush");
          ok = false;
        }
        if (ok) pack.brush = b;
      }
    }
    const auto ps = root.find("profiles");
    if (ps == root.end() || !ps->is_object()) {
      add(Severity::Error, "profile.no-profiles", "'profiles' must be an object mapping style codes to profiles", "/profiles");
      return;
    }
    for (auto it = ps->begin(); it != ps->end(); ++it) {
      const std::string path = "/profiles/" + bifa::json::pointerToken(it.key());
      if (!isKnownCode(it.key(), m_codes))
        add(Severity::Warning, "profile.unknown-code",
            "'" + it.key() + "' is not a style code of " + m_codes.source() + " nor a base code", path);
      StrokeProfile p;
      p.code = it.key();
      if (parseProfile(it.value(), path, pack.brush, p)) pack.profiles.emplace(it.key(), std::move(p));
    }
  }

private:
  std::string m_file;
  Diagnostics& m_out;
  const codes::StyleCodeList& m_codes;
};

}  // namespace

StylePackParseResult parseStylePack(std::string_view jsonText, std::string_view fileName,
                                    const codes::StyleCodeList& codes) {
  StylePackParseResult result;
  bifa::json::Parsed parsed = bifa::json::parse(jsonText, std::string(fileName));
  if (!parsed.ok()) {
    result.diagnostics = std::move(parsed.diagnostics);
    return result;
  }
  PackParser(fileName, result.diagnostics, codes).parse(parsed.value, result.pack);
  return result;
}

StylePackParseResult loadStylePack(const std::string& path, const codes::StyleCodeList& codes) {
  StylePackParseResult result;
  bifa::json::Parsed parsed = bifa::json::readFile(path);
  if (!parsed.ok()) {
    result.diagnostics = std::move(parsed.diagnostics);
    return result;
  }
  PackParser(path, result.diagnostics, codes).parse(parsed.value, result.pack);
  return result;
}

std::string toJson(const ProfileSet& pack) {
  json root;
  root["version"] = 1;
  root["pack"] = pack.name;
  if (!pack.description.empty()) root["description"] = pack.description;
  root["brush"] = {{"stemRadius", pack.brush.stemRadius},
                   {"bundleLength", pack.brush.bundleLength},
                   {"minRadius", pack.brush.minRadius}};
  json profiles = json::object();
  for (const auto& [code, p] : pack.profiles) {
    json jp;
    if (!p.description.empty()) jp["description"] = p.description;
    jp["orientation"] = p.orientation == OrientationMode::Absolute ? "absolute" : "relative";
    jp["interpolation"] = p.interpolation == Interpolation::Step         ? "step"
                          : p.interpolation == Interpolation::Smoothstep ? "smoothstep"
                                                                         : "linear";
    if (p.adaptive()) {
      jp["lengthReference"] = p.lengthReference;
      jp["strokesReference"] = p.strokesReference;
    }
    if (p.anchoredEnds > 0.0) jp["anchoredEnds"] = p.anchoredEnds;
    if (p.usesContext()) {
      jp["roomReference"] = p.roomReference;
      jp["touchGapReference"] = p.touchGapReference;
    }
    json rs = json::array();
    const auto slopes = [](const ProfileRange::Slopes& s) {
      json o = json::object();
      if (s.deviation != 0.0) o["deviation"] = s.deviation;
      if (s.major != 0.0) o["major"] = s.major;
      if (s.minor != 0.0) o["minor"] = s.minor;
      if (s.angle != 0.0) o["angle"] = s.angle;
      return o;
    };
    for (const ProfileRange& r : p.ranges) {
      json jr = {{"from", r.from}, {"to", r.to}, {"deviation", r.deviation},
                 {"major", r.major}, {"minor", r.minor}, {"angle", r.angle}};
      if (!r.byLength.zero()) jr["byLength"] = slopes(r.byLength);
      if (!r.byStrokes.zero()) jr["byStrokes"] = slopes(r.byStrokes);
      if (!r.joinedStart.zero()) jr["joinedStart"] = slopes(r.joinedStart);
      if (!r.joinedEnd.zero()) jr["joinedEnd"] = slopes(r.joinedEnd);
      for (std::size_t k = 0; k < kContextTerms; ++k)
        if (!r.byContext[k].zero()) jr[std::string(kContextKeys[k])] = slopes(r.byContext[k]);
      rs.push_back(jr);
    }
    jp["ranges"] = rs;
    profiles[code] = jp;
  }
  root["profiles"] = profiles;
  return root.dump(2) + "\n";
}

}  // namespace bifa::brush
