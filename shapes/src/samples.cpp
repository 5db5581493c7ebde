#include "bifa/shapes/samples.h"

#include "bifa/json/reader.h"
#include "json_locate_p.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>

namespace bifa::shapes {

namespace {

using bifa::json::Value;

// Builds diagnostics that point into the text (file, line, column, offset
// and the JSON pointer), so an author can go straight to the value at fault.
class Reporter {
 public:
  Reporter(std::string_view text, std::string file, Diagnostics& out) : m_text(text), m_file(std::move(file)), m_out(out) {}
  void add(Severity severity, std::string code, std::string message, const std::string& pointer) {
    Diagnostic d{severity, std::move(code), std::move(message), {}};
    d.where.file = m_file;
    d.where.path = pointer;
    const std::size_t at = detail::offsetOfPointer(m_text, pointer);
    if (at != std::string_view::npos) bifa::json::locate(m_text, at, d.where);
    m_out.push_back(std::move(d));
  }
  void error(std::string code, std::string message, const std::string& pointer) {
    add(Severity::Error, std::move(code), std::move(message), pointer);
  }

 private:
  std::string_view m_text;
  std::string m_file;
  Diagnostics& m_out;
};

// [[x, y], ...] of finite numbers, at least `minPoints`, scaled by (sx, sy).
bool readPoints(const Value& v, std::size_t minPoints, double sx, double sy, const SamplesLimits& limits,
                const std::string& pointer, Reporter& report, Polyline& out) {
  if (!v.is_array()) {
    report.error("samples.points", "expected an array of [x, y] points", pointer);
    return false;
  }
  if (v.size() > limits.maxPoints) {
    report.error("samples.too-many-points",
                 std::to_string(v.size()) + " points; the limit is " + std::to_string(limits.maxPoints), pointer);
    return false;
  }
  for (std::size_t p = 0; p < v.size(); ++p) {
    const Value& q = v[p];
    const double nan = std::nan("");
    const bool pair = q.is_array() && q.size() == 2;
    const double x = (pair ? bifa::json::number(q[0]).value_or(nan) : nan) * sx;
    const double y = (pair ? bifa::json::number(q[1]).value_or(nan) : nan) * sy;
    if (!std::isfinite(x) || !std::isfinite(y)) {
      report.error("samples.points", "a point must be [x, y], two finite numbers", pointer + "/" + std::to_string(p));
      return false;
    }
    out.push_back({x, y});
  }
  if (out.size() < minPoints) {
    report.error("samples.points", "needs at least " + std::to_string(minPoints) + " points", pointer);
    return false;
  }
  return true;
}

bool readSample(const Value& js, const std::string& base, double sx, double sy, const SamplesLimits& limits,
                Reporter& report, SampleEntry& entry) {
  if (!js.is_object()) {
    report.error("samples.sample", "a sample must be an object with \"outline\" and \"axis\"", base);
    return false;
  }
  constexpr const char* kKeys[] = {"code", "id", "outline", "axis"};
  for (const auto& item : js.items()) {
    bool known = false;
    for (const char* k : kKeys) known |= item.key() == k;
    if (!known)
      report.add(Severity::Warning, "samples.unknown-key", "unknown key \"" + item.key() + "\" ignored",
                 base + "/" + bifa::json::pointerToken(item.key()));
  }
  if (const auto c = js.find("code"); c != js.end()) {
    if (!c->is_string() || c->get<std::string>().empty()) {
      report.error("samples.code", "code must be a non-empty string (a style code such as \"A1\")", base + "/code");
      return false;
    }
    entry.code = c->get<std::string>();
  }
  if (const auto id = js.find("id"); id != js.end()) entry.id = id->is_string() ? id->get<std::string>() : id->dump();
  const auto outline = js.find("outline");
  const auto axis = js.find("axis");
  if (outline == js.end() || axis == js.end()) {
    report.error("samples.points", "a sample needs \"outline\" and \"axis\"", base);
    return false;
  }
  if (!readPoints(*outline, 3, sx, sy, limits, base + "/outline", report, entry.stroke.outline)) return false;
  if (!readPoints(*axis, 2, sx, sy, limits, base + "/axis", report, entry.stroke.axis)) return false;
  // The shape itself (seed 001 §3.4 needs a simple contour and an axis inside it).
  bool fine = true;
  for (Diagnostic& d : checkSample(entry.stroke)) {
    const bool onAxis = d.code == "shapes.degenerate-axis" || d.code.rfind("shapes.axis-", 0) == 0;
    report.add(d.severity, d.code, d.message, base + (onAxis ? "/axis" : "/outline"));
    fine &= d.severity != Severity::Error;
  }
  return fine;
}

}  // namespace

SamplesLoad parseSamples(std::string_view text, const std::string& file, const SamplesLimits& limits) {
  SamplesLoad r;
  bifa::json::Parsed parsed = bifa::json::parse(text, file, {limits.maxBytes, bifa::json::Limits{}.maxDepth});
  if (!parsed.ok()) {
    r.diagnostics = std::move(parsed.diagnostics);
    return r;
  }
  Reporter report(text, file, r.diagnostics);
  const Value& doc = parsed.value;
  if (!doc.is_object()) {
    report.error("samples.not-object", "the top level must be a JSON object", "");
    return r;
  }
  const auto format = doc.find("format");
  if (format == doc.end() || !format->is_string() || *format != "bifa-samples/1") {
    report.error("samples.format", "expected \"format\": \"bifa-samples/1\"", format == doc.end() ? "" : "/format");
    return r;
  }
  double frame[2] = {400, 400};
  if (const auto f = doc.find("frame"); f != doc.end()) {
    // NaN stands for "not a number here" (value_or keeps GCC 12's
    // -Wmaybe-uninitialized quiet about std::optional).
    const double nan = std::nan("");
    const bool pair = f->is_array() && f->size() == 2;
    const double w = pair ? bifa::json::number((*f)[0]).value_or(nan) : nan;
    const double h = pair ? bifa::json::number((*f)[1]).value_or(nan) : nan;
    if (!(w >= 0.001 && w <= 1e9 && h >= 0.001 && h <= 1e9)) {
      report.error("samples.frame", "frame must be [width, height], each in [0.001, 1e9]", "/frame");
      return r;
    }
    frame[0] = w;
    frame[1] = h;
  }
  for (const auto& item : doc.items())
    if (item.key() != "format" && item.key() != "frame" && item.key() != "source" && item.key() != "samples")
      report.add(Severity::Warning, "samples.unknown-key", "unknown key \"" + item.key() + "\" ignored",
                 "/" + bifa::json::pointerToken(item.key()));
  if (const auto s = doc.find("source"); s != doc.end() && s->is_string()) r.document.source = s->get<std::string>();
  const auto samples = doc.find("samples");
  if (samples == doc.end() || !samples->is_array()) {
    report.error("samples.samples", "expected an array \"samples\"", samples == doc.end() ? "" : "/samples");
    return r;
  }
  if (samples->size() > limits.maxSamples) {
    report.error("samples.too-many-samples",
                 std::to_string(samples->size()) + " samples; the limit is " + std::to_string(limits.maxSamples),
                 "/samples");
    return r;
  }
  const double sx = 400.0 / frame[0], sy = 400.0 / frame[1];
  for (std::size_t i = 0; i < samples->size(); ++i) {
    SampleEntry entry;
    if (readSample((*samples)[i], "/samples/" + std::to_string(i), sx, sy, limits, report, entry))
      r.document.samples.push_back(std::move(entry));
    else
      ++r.dropped;
  }
  return r;
}

SamplesLoad readSamples(const std::filesystem::path& file, const SamplesLimits& limits) {
  SamplesLoad r;
  auto fail = [&](std::string code, std::string message) {
    Diagnostic d{Severity::Error, std::move(code), std::move(message), {}};
    d.where.file = file.string();
    r.diagnostics.push_back(std::move(d));
    return r;
  };
  std::error_code ec;
  const auto size = std::filesystem::file_size(file, ec);
  if (ec) return fail("json.io", "cannot read the file: " + ec.message());
  if (size > limits.maxBytes)
    return fail("json.too-large",
                "the file is " + std::to_string(size) + " bytes; the limit is " + std::to_string(limits.maxBytes));
  std::ifstream in(file, std::ios::binary);
  std::string text(static_cast<std::size_t>(size), '\0');
  if (!in || !in.read(text.data(), std::streamsize(text.size()))) return fail("json.io", "cannot read the file");
  return parseSamples(text, file.string(), limits);
}

namespace {

void appendNumber(std::string& out, double v) {
  char buf[32];
  const double r = std::round(v * 100.0) / 100.0;
  std::snprintf(buf, sizeof buf, "%.2f", r == 0.0 ? 0.0 : r);  // no "-0.00"
  std::string s(buf);
  while (s.back() == '0') s.pop_back();  // 12.50 -> 12.5, 3.00 -> 3.
  if (s.back() == '.') s.pop_back();
  out += s;
}

void appendPoints(std::string& out, const Polyline& points) {
  out += '[';
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (i) out += ',';
    out += '[';
    appendNumber(out, points[i].x);
    out += ',';
    appendNumber(out, points[i].y);
    out += ']';
  }
  out += ']';
}

// Invalid UTF-8 in a label becomes U+FFFD instead of throwing.
std::string quoted(const std::string& s) { return Value(s).dump(-1, ' ', false, Value::error_handler_t::replace); }

}  // namespace

std::string writeSamples(const SamplesDocument& document) {
  // One sample a line, so that a diff of a rebuilt pack shows which moved.
  std::string out = "{\"format\": \"bifa-samples/1\",\n \"frame\": [400, 400],\n";
  if (!document.source.empty()) out += " \"source\": " + quoted(document.source) + ",\n";
  out += " \"samples\": [";
  for (std::size_t i = 0; i < document.samples.size(); ++i) {
    const SampleEntry& e = document.samples[i];
    out += i ? ",\n  " : "\n  ";
    out += '{';
    if (!e.code.empty()) out += "\"code\": " + quoted(e.code) + ", ";
    if (!e.id.empty()) out += "\"id\": " + quoted(e.id) + ", ";
    out += "\"outline\": ";
    appendPoints(out, e.stroke.outline);
    out += ", \"axis\": ";
    appendPoints(out, e.stroke.axis);
    out += '}';
  }
  out += document.samples.empty() ? "]}\n" : "\n ]}\n";
  return out;
}

}  // namespace bifa::shapes
