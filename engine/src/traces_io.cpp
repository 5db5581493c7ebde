#include "bifa/engine/traces_io.h"

#include "bifa/engine/clips_contract.h"

#include "bifa/json/reader.h"

#include <cmath>
#include <fstream>
#include <sstream>

namespace bifa::engine {
namespace {

using nlohmann::json;

Diagnostic problem(const std::string& file, std::string code, std::string message, std::string path,
                   Severity severity = Severity::Error) {
  Diagnostic d;
  d.severity = severity;
  d.code = std::move(code);
  d.message = std::move(message);
  d.where.file = file;
  d.where.path = std::move(path);
  return d;
}

bool readPoint(const json& p, geometry::Point& out) {
  if (!p.is_array() || p.size() != 2) return false;
  const auto x = bifa::json::number(p[0]), y = bifa::json::number(p[1]);
  if (!x || !y) return false;
  out = {*x, *y};
  return true;
}

}  // namespace

TracesLoad parseTraces(std::string_view text, const std::string& fileName, const TracesLimits& limits) {
  TracesLoad result;
  bifa::json::Parsed parsed = bifa::json::parse(text, fileName, {limits.maxBytes, bifa::json::Limits{}.maxDepth});
  if (!parsed.ok()) {
    result.diagnostics = std::move(parsed.diagnostics);
    return result;
  }
  const json& doc = parsed.value;
  if (!doc.is_object()) {
    result.diagnostics.push_back(problem(fileName, "traces.not-object", "the top level must be a JSON object", "/"));
    return result;
  }
  const auto format = doc.find("format");
  if (format == doc.end() || !format->is_string() || *format != "bifa-traces/1") {
    result.diagnostics.push_back(
        problem(fileName, "traces.format", "expected \"format\": \"bifa-traces/1\"", "/format"));
    return result;
  }
  if (const auto frame = doc.find("frame"); frame != doc.end()) {
    // A frame is a size in the source's units: a tablet's counts, a scan's
    // pixels. Outside [kMinFrame, kMaxFrame] the scale into the 400 frame
    // would overflow or lose every digit (a frame of 4.9e-324 scaled points to inf).
    double w = 0, h = 0;
    if (frame->is_array() && frame->size() == 2) {
      w = bifa::json::number((*frame)[0]).value_or(0.0);
      h = bifa::json::number((*frame)[1]).value_or(0.0);
    }
    if (!(w >= kMinFrame && h >= kMinFrame && w <= kMaxFrame && h <= kMaxFrame)) {
      result.diagnostics.push_back(problem(fileName, "traces.frame",
                                           "frame must be [width, height], each in [1e-3, 1e9]", "/frame"));
      return result;
    }
    result.document.frame = {w, h};
  }
  const double sx = 400.0 / result.document.frame[0], sy = 400.0 / result.document.frame[1];
  const auto chars = doc.find("characters");
  if (chars == doc.end() || !chars->is_array()) {
    result.diagnostics.push_back(problem(fileName, "traces.characters", "expected an array \"characters\"", "/characters"));
    return result;
  }
  if (chars->size() > limits.maxCharacters) {
    result.diagnostics.push_back(problem(fileName, "traces.too-many-characters",
                                         std::to_string(chars->size()) + " characters; the limit is " +
                                             std::to_string(limits.maxCharacters),
                                         "/characters"));
    return result;
  }
  for (std::size_t c = 0; c < chars->size(); ++c) {
    const json& jc = (*chars)[c];
    const std::string base = "/characters/" + std::to_string(c);
    if (!jc.is_object() || !jc.contains("strokes") || !jc["strokes"].is_array()) {
      result.diagnostics.push_back(problem(fileName, "traces.character", "a character needs an array \"strokes\"", base));
      continue;
    }
    CharacterTraces ch;
    if (const auto id = jc.find("id"); id != jc.end()) ch.id = id->is_string() ? id->get<std::string>() : id->dump();
    else ch.id = std::to_string(c);
    if (jc["strokes"].size() > limits.maxStrokes) {
      result.diagnostics.push_back(problem(fileName, "traces.too-many-strokes",
                                           std::to_string(jc["strokes"].size()) + " strokes; the limit is " +
                                               std::to_string(limits.maxStrokes),
                                           base + "/strokes"));
      continue;
    }
    bool ok = true;
    for (std::size_t s = 0; s < jc["strokes"].size() && ok; ++s) {
      const json& js = jc["strokes"][s];
      const std::string path = base + "/strokes/" + std::to_string(s);
      if (!js.is_object() || !js.contains("points") || !js["points"].is_array()) {
        result.diagnostics.push_back(problem(fileName, "traces.stroke", "a stroke needs an array \"points\"", path));
        ok = false;
        break;
      }
      const std::size_t points = js["points"].size();
      if (points > limits.maxPoints) {
        result.diagnostics.push_back(problem(fileName, "traces.too-many-points",
                                             std::to_string(points) + " points; the limit is " +
                                                 std::to_string(limits.maxPoints),
                                             path + "/points"));
        ok = false;
        break;
      }
      Trajectory t;
      for (std::size_t p = 0; p < js["points"].size(); ++p) {
        geometry::Point pt;
        if (!readPoint(js["points"][p], pt)) {
          result.diagnostics.push_back(
              problem(fileName, "traces.point", "a point must be [x, y] numbers", path + "/points/" + std::to_string(p)));
          ok = false;
          break;
        }
        const geometry::Point scaled{pt.x * sx, pt.y * sy};
        if (!std::isfinite(scaled.x) || !std::isfinite(scaled.y)) {
          result.diagnostics.push_back(problem(fileName, "traces.point",
                                               "a point is out of range once scaled into the 400 frame",
                                               path + "/points/" + std::to_string(p)));
          ok = false;
          break;
        }
        t.points.push_back(scaled);
      }
      if (const auto pr = js.find("pressure"); ok && pr != js.end()) {
        if (!pr->is_array()) {
          result.diagnostics.push_back(problem(fileName, "traces.pressure", "pressure must be an array of numbers", path + "/pressure"));
          ok = false;
          break;
        }
        for (const json& v : *pr) {
          if (!bifa::json::number(v)) {
            result.diagnostics.push_back(problem(fileName, "traces.pressure", "pressure must be an array of numbers", path + "/pressure"));
            ok = false;
            break;
          }
          t.pressure.push_back(v.get<double>());
        }
      }
      if (const auto nm = js.find("name"); ok && nm != js.end() && !nm->is_null()) {
        const auto stated = nm->is_string() ? strokeClassFromName(nm->get<std::string>()) : std::nullopt;
        if (!stated) {
          result.diagnostics.push_back(problem(fileName, "traces.name",
                                               "name must be a standard stroke name such as \"横折钩\" (docs/phase1.md)",
                                               path + "/name"));
          ok = false;
          break;
        }
        t.statedName = stated;
      }
      ch.strokes.push_back(std::move(t));
    }
    if (ok) result.document.characters.push_back(std::move(ch));
  }
  return result;
}

TracesLoad readTraces(const std::filesystem::path& file, const TracesLimits& limits) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(file, ec);
  TracesLoad r;
  if (ec) {
    r.diagnostics.push_back(problem(file.string(), "json.io", "cannot read the file: " + ec.message(), {}));
    return r;
  }
  if (size > limits.maxBytes) {
    r.diagnostics.push_back(problem(file.string(), "json.too-large",
                                    "the file is " + std::to_string(size) + " bytes; the limit is " +
                                        std::to_string(limits.maxBytes),
                                    {}));
    return r;
  }
  std::ifstream in(file, std::ios::binary);
  std::string text(static_cast<std::size_t>(size), '\0');
  if (!in || !in.read(text.data(), std::streamsize(text.size()))) {
    r.diagnostics.push_back(problem(file.string(), "json.io", "cannot read the file", {}));
    return r;
  }
  return parseTraces(text, file.string(), limits);
}

std::string writeTraces(const std::vector<CharacterTraces>& characters) {
  // Written by hand, not through json::dump, to keep the shortest round-trip
  // numbers and one stroke per line (diffable goldens).
  std::string out = "{\"format\": \"bifa-traces/1\", \"frame\": [400, 400], \"characters\": [";
  for (std::size_t c = 0; c < characters.size(); ++c) {
    out += c ? ",\n  " : "\n  ";
    out += "{\"id\": " + json(characters[c].id).dump(-1, ' ', false, json::error_handler_t::replace) + ", \"strokes\": [";
    for (std::size_t s = 0; s < characters[c].strokes.size(); ++s) {
      const Trajectory& t = characters[c].strokes[s];
      out += s ? ",\n    " : "\n    ";
      out += "{\"points\": [";
      for (std::size_t p = 0; p < t.points.size(); ++p) {
        if (p) out += ", ";
        out += "[" + shortestNumber(t.points[p].x) + ", " + shortestNumber(t.points[p].y) + "]";
      }
      out += "]";
      if (!t.pressure.empty()) {
        out += ", \"pressure\": [";
        for (std::size_t p = 0; p < t.pressure.size(); ++p) out += (p ? ", " : "") + shortestNumber(t.pressure[p]);
        out += "]";
      }
      if (t.statedName) out += ", \"name\": " + json(std::string(name(*t.statedName))).dump();
      out += "}";
    }
    out += "]}";
  }
  out += "\n]}\n";
  return out;
}

}  // namespace bifa::engine
