#include "bifa/engine/traces_io.h"

#include "bifa/engine/clips_contract.h"

#include "bifa/geometry/path.h"
#include "bifa/json/reader.h"

#include <algorithm>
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

// The document's optional "frame" into `frame`: false (a diagnostic
// appended) when it is there but not [width, height] within [kMinFrame,
// kMaxFrame].
bool readFrame(const json& doc, const std::string& fileName, std::array<double, 2>& frame, Diagnostics& diagnostics) {
  const auto it = doc.find("frame");
  if (it == doc.end()) return true;
  // A frame is a size in the source's units: a tablet's counts, a scan's
  // pixels. Outside [kMinFrame, kMaxFrame] the scale into the 400 frame
  // would overflow or lose every digit (a frame of 4.9e-324 scaled points to inf).
  double w = 0, h = 0;
  if (it->is_array() && it->size() == 2) {
    w = bifa::json::number((*it)[0]).value_or(0.0);
    h = bifa::json::number((*it)[1]).value_or(0.0);
  }
  if (!(w >= kMinFrame && h >= kMinFrame && w <= kMaxFrame && h <= kMaxFrame)) {
    diagnostics.push_back(problem(fileName, "traces.frame", "frame must be [width, height], each in [1e-3, 1e9]", "/frame"));
    return false;
  }
  frame = {w, h};
  return true;
}

// An outline's coordinates, once in the 400 frame, must lie within one
// frame of it: this bounds how finely a curve is flattened (geometry::flatten
// splits a curve by its size), so that a short path cannot become millions
// of points, and nothing a stroke's shape can be lies farther out.
constexpr double kOutlineMin = -400.0, kOutlineMax = 800.0;
// A curve in that range flattens at 0.25 px into at most 101 pieces (a cubic
// whose second difference is 2 x 1200 x sqrt 2); a curve counts this many
// points against maxPoints, so the flattened points stay within 1.6 x it.
constexpr std::size_t kPointsPerCurve = 64;

bool inOutlineRange(geometry::Point p) {
  return p.x >= kOutlineMin && p.x <= kOutlineMax && p.y >= kOutlineMin && p.y <= kOutlineMax;
}

// The stroke's optional "outline", an SVG path in the file's frame, into
// t.outline: closed polygons in the 400 frame. False (one diagnostic
// appended) when it is refused, which drops the character.
bool readOutline(const json& v, const std::string& path, const std::string& fileName, double sx, double sy,
                 const TracesLimits& limits, Trajectory& t, Diagnostics& diagnostics) {
  if (!v.is_string()) {
    diagnostics.push_back(problem(fileName, "traces.outline", "outline must be an SVG path string such as \"M 10 10 L 90 10 L 90 30 Z\"", path));
    return false;
  }
  const geometry::PathParseResult parsed = geometry::parsePath(v.get<std::string>());
  if (!parsed.ok()) {
    const auto bad = std::find_if(parsed.diagnostics.begin(), parsed.diagnostics.end(),
                                  [](const Diagnostic& d) { return d.severity == Severity::Error; });
    diagnostics.push_back(problem(fileName, "traces.outline",
                                  "outline: " + bad->message + " (at character " + std::to_string(bad->where.offset) +
                                      " of the path) [" + bad->code + "]",
                                  path));
    return false;
  }
  const geometry::Path scaled = geometry::transformed(parsed.path, geometry::Affine::scale(sx, sy));
  std::size_t lines = 0, curves = 0;
  for (const geometry::Contour& c : scaled) {
    bool inside = inOutlineRange(c.start);
    for (const geometry::PathSegment& s : c.segments) {
      inside = inside && inOutlineRange(s.to);
      if (s.kind == geometry::SegmentKind::Line) {
        ++lines;
      } else {
        ++curves;
        inside = inside && inOutlineRange(s.c1) && (s.kind == geometry::SegmentKind::Quad || inOutlineRange(s.c2));
      }
    }
    if (!inside) {
      diagnostics.push_back(problem(fileName, "traces.outline-range",
                                    "outline: a point lies more than one frame outside the frame", path));
      return false;
    }
  }
  if (lines + curves * kPointsPerCurve > limits.maxPoints) {
    diagnostics.push_back(problem(fileName, "traces.too-many-points",
                                  "outline: " + std::to_string(lines) + " lines and " + std::to_string(curves) +
                                      " curves (a curve counts " + std::to_string(kPointsPerCurve) +
                                      "); the limit is " + std::to_string(limits.maxPoints),
                                  path));
    return false;
  }
  for (geometry::Polyline& poly : geometry::flatten(scaled))
    if (poly.size() >= 3) t.outline.push_back(std::move(poly));
  return true;
}

// Stroke `js` at JSON pointer `path` into t, its points scaled by (sx, sy)
// into the 400 frame: false (one diagnostic appended) when the stroke is
// refused, which drops its character.
bool readStroke(const json& js, const std::string& path, const std::string& fileName, double sx, double sy,
                const TracesLimits& limits, Trajectory& t, Diagnostics& diagnostics) {
  if (!js.is_object() || !js.contains("points") || !js["points"].is_array()) {
    diagnostics.push_back(problem(fileName, "traces.stroke", "a stroke needs an array \"points\"", path));
    return false;
  }
  const std::size_t points = js["points"].size();
  if (points > limits.maxPoints) {
    diagnostics.push_back(problem(fileName, "traces.too-many-points",
                                  std::to_string(points) + " points; the limit is " + std::to_string(limits.maxPoints),
                                  path + "/points"));
    return false;
  }
  for (std::size_t p = 0; p < js["points"].size(); ++p) {
    geometry::Point pt;
    if (!readPoint(js["points"][p], pt)) {
      diagnostics.push_back(
          problem(fileName, "traces.point", "a point must be [x, y] numbers", path + "/points/" + std::to_string(p)));
      return false;
    }
    const geometry::Point scaled{pt.x * sx, pt.y * sy};
    if (!std::isfinite(scaled.x) || !std::isfinite(scaled.y)) {
      diagnostics.push_back(problem(fileName, "traces.point", "a point is out of range once scaled into the 400 frame",
                                    path + "/points/" + std::to_string(p)));
      return false;
    }
    t.points.push_back(scaled);
  }
  if (const auto pr = js.find("pressure"); pr != js.end()) {
    if (!pr->is_array()) {
      diagnostics.push_back(problem(fileName, "traces.pressure", "pressure must be an array of numbers", path + "/pressure"));
      return false;
    }
    for (const json& v : *pr) {
      if (!bifa::json::number(v)) {
        diagnostics.push_back(problem(fileName, "traces.pressure", "pressure must be an array of numbers", path + "/pressure"));
        return false;
      }
      t.pressure.push_back(v.get<double>());
    }
  }
  if (const auto nm = js.find("name"); nm != js.end() && !nm->is_null()) {
    const auto stated = nm->is_string() ? strokeClassFromName(nm->get<std::string>()) : std::nullopt;
    if (!stated) {
      diagnostics.push_back(problem(fileName, "traces.name",
                                    "name must be a standard stroke name such as \"横折钩\" (docs/phase1.md)",
                                    path + "/name"));
      return false;
    }
    t.statedName = stated;
  }
  if (const auto ol = js.find("outline"); ol != js.end() && !ol->is_null())
    return readOutline(*ol, path + "/outline", fileName, sx, sy, limits, t, diagnostics);
  return true;
}

// Character c (`jc`) into ch: false (one diagnostic appended) when it is
// refused, and the document leaves it out.
bool readCharacter(const json& jc, std::size_t c, const std::string& fileName, double sx, double sy,
                   const TracesLimits& limits, CharacterTraces& ch, Diagnostics& diagnostics) {
  const std::string base = "/characters/" + std::to_string(c);
  if (!jc.is_object() || !jc.contains("strokes") || !jc["strokes"].is_array()) {
    diagnostics.push_back(problem(fileName, "traces.character", "a character needs an array \"strokes\"", base));
    return false;
  }
  if (const auto id = jc.find("id"); id != jc.end()) ch.id = id->is_string() ? id->get<std::string>() : id->dump();
  else ch.id = std::to_string(c);
  if (jc["strokes"].size() > limits.maxStrokes) {
    diagnostics.push_back(problem(fileName, "traces.too-many-strokes",
                                  std::to_string(jc["strokes"].size()) + " strokes; the limit is " +
                                      std::to_string(limits.maxStrokes),
                                  base + "/strokes"));
    return false;
  }
  for (std::size_t s = 0; s < jc["strokes"].size(); ++s) {
    Trajectory t;
    if (!readStroke(jc["strokes"][s], base + "/strokes/" + std::to_string(s), fileName, sx, sy, limits, t, diagnostics))
      return false;
    ch.strokes.push_back(std::move(t));
  }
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
  if (!readFrame(doc, fileName, result.document.frame, result.diagnostics)) return result;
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
    CharacterTraces ch;
    if (readCharacter((*chars)[c], c, fileName, sx, sy, limits, ch, result.diagnostics))
      result.document.characters.push_back(std::move(ch));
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
      if (!t.outline.empty()) {
        out += ", \"outline\": \"";
        bool first = true;
        for (const geometry::Polyline& poly : t.outline) {
          for (std::size_t p = 0; p < poly.size(); ++p) {
            out += first ? "" : " ";
            first = false;
            out += (p ? "L " : "M ") + shortestNumber(poly[p].x) + " " + shortestNumber(poly[p].y);
          }
          out += " Z";
        }
        out += "\"";
      }
      out += "}";
    }
    out += "]}";
  }
  out += "\n]}\n";
  return out;
}

}  // namespace bifa::engine
