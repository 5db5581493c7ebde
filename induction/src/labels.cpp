// The bifa-labels reader and writer (issue 19, "Labelled examples"). The
// CSV layer is grids::readCsv, so quoting, UTF-8 and locations behave as
// for grids; this file maps the header to the schema and each field to an
// attribute.
#include "bifa/induction/labels.h"

#include "bifa/grids/csv.h"
#include "bifa/grids/grid.h"
#include "bifa/json/reader.h"

#include "features_p.h"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>

namespace bifa::induction {
namespace {

// Header columns beyond the schema's attributes.
enum class Extra : std::uint8_t { Char, Stroke, Segment, Style };
constexpr int kExtraBase = engine::kAttributeCount;  // column kinds: attributes 0..16, then the extras
constexpr std::array<std::string_view, 4> kExtraNames = {"CHAR", "STROKE", "SEGMENT", "STYLE"};

std::optional<int> columnKind(std::string_view name) {
  if (const auto a = engine::parseAttr(name)) return int(*a);
  for (std::size_t i = 0; i < kExtraNames.size(); ++i)
    if (name == kExtraNames[i]) return kExtraBase + int(i);
  return std::nullopt;
}
std::string kindName(int kind) {
  return std::string(kind < kExtraBase ? engine::kAttributeSchema[std::size_t(kind)].name
                                        : kExtraNames[std::size_t(kind - kExtraBase)]);
}

Location at(const grids::CsvField& f, std::string_view file, const std::string& column) {
  Location w;
  w.file = std::string(file);
  w.line = f.line;
  w.column = f.column;
  w.offset = f.offset;
  w.path = std::to_string(f.line) + "." + column;
  return w;
}

Diagnostic diag(Severity s, std::string code, std::string message, Location where) {
  return Diagnostic{s, std::move(code), std::move(message), std::move(where)};
}

// Maps header fields to column kinds; fatal diagnostics leave `kinds` empty.
std::vector<int> readHeader(const grids::CsvRecord& header, std::string_view file, Diagnostics& out) {
  std::vector<int> kinds;
  std::vector<bool> seen(kExtraBase + kExtraNames.size(), false);
  bool fatal = false;
  for (const grids::CsvField& f : header.fields) {
    const auto kind = columnKind(f.text);
    if (!kind) {
      out.push_back(diag(Severity::Error, "labels.unknown-column",
                         "unknown column \"" + f.text + "\"; expected CHAR, STROKE, SEGMENT, INPUT ... NEXT2, STYLE",
                         at(f, file, f.text)));
      fatal = true;
      continue;
    }
    if (seen[std::size_t(*kind)]) {
      out.push_back(diag(Severity::Error, "labels.duplicate-column", "column " + f.text + " appears twice", at(f, file, f.text)));
      fatal = true;
    }
    seen[std::size_t(*kind)] = true;
    kinds.push_back(*kind);
  }
  for (int k = 0; k < kExtraBase + int(kExtraNames.size()); ++k) {
    const bool required = k < kExtraBase || k == kExtraBase + int(Extra::Style);
    if (required && !seen[std::size_t(k)]) {
      Location w = header.fields.empty() ? Location{} : at(header.fields.front(), file, kindName(k));
      w.file = std::string(file);
      out.push_back(diag(Severity::Error, "labels.missing-column", "the header has no " + kindName(k) + " column", w));
      fatal = true;
    }
  }
  if (fatal) kinds.clear();
  return kinds;
}

bool parsePositive(const std::string& text, int& value) {
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return ec == std::errc() && end == text.data() + text.size() && value >= 1;
}

// One data record -> an example; false (with a diagnostic) when it is skipped.
bool readRecord(const grids::CsvRecord& r, const std::vector<int>& kinds, std::string_view file,
                const codes::StyleCodeList& codes, Example& ex, Diagnostics& out) {
  std::string character;
  int segment = 0;
  for (std::size_t i = 0; i < kinds.size(); ++i) {
    const grids::CsvField& f = r.fields[i];
    const int kind = kinds[i];
    const std::string name = kindName(kind);
    bool good = true;
    if (kind < kExtraBase) good = detail::setAttribute(ex.attributes, engine::Attr(kind), f.text);
    else if (kind == kExtraBase + int(Extra::Char)) character = f.text;
    else if (kind == kExtraBase + int(Extra::Stroke)) good = f.text.empty() || parsePositive(f.text, ex.stroke);
    else if (kind == kExtraBase + int(Extra::Segment)) good = f.text.empty() || parsePositive(f.text, segment);
    else {
      ex.style = f.text;
      if (!codes.contains(f.text)) {
        out.push_back(diag(Severity::Error, "labels.unknown-style",
                           "\"" + f.text + "\" is not a style code of " + codes.source(), at(f, file, name)));
        return false;
      }
    }
    if (!good) {
      out.push_back(diag(Severity::Error, "labels.bad-value", "\"" + f.text + "\" is not a valid " + name + " value",
                         at(f, file, name)));
      return false;
    }
  }
  ex.line = r.line;
  if (!character.empty() || segment > 0) ex.label = character + "#" + (segment > 0 ? std::to_string(segment) : "?");
  if (const codes::StyleCode* declared = codes.find(ex.style);
      declared != nullptr && declared->input != engine::name(ex.attributes.input)) {
    const auto styleAt = std::find(kinds.begin(), kinds.end(), kExtraBase + int(Extra::Style)) - kinds.begin();
    out.push_back(diag(Severity::Warning, "labels.style-input-mismatch",
                       "style " + ex.style + " is not a variant of INPUT " + std::string(engine::name(ex.attributes.input)),
                       at(r.fields[std::size_t(styleAt)], file, "STYLE")));
  }
  return true;
}

void reportContradictions(const LabelSet& set, std::string_view file, Diagnostics& out) {
  for (const Contradiction& c : set.contradictions) {
    std::string lines, styles;
    for (std::size_t i : c.examples) {
      const Example& e = set.examples[i];
      lines += (lines.empty() ? "" : ", ") + (e.line > 0 ? std::to_string(e.line) : "#" + std::to_string(i)) + " (" +
               e.style + ")";
    }
    for (const std::string& s : c.styles) styles += (styles.empty() ? "" : " and ") + s;
    Location w;
    w.file = std::string(file);
    w.line = set.examples[c.examples.front()].line;
    out.push_back(diag(Severity::Error, "labels.contradiction",
                       "identical attributes labelled " + styles + " on lines " + lines +
                           "; induction will not choose between them",
                       w));
  }
}

}  // namespace

std::vector<Contradiction> findContradictions(const std::vector<Example>& examples) {
  // Group by the exact attribute vector (INPUT included): a map keeps it
  // deterministic and O(n log n).
  std::map<std::pair<int, detail::FeatureVector>, std::vector<std::size_t>> groups;
  for (std::size_t i = 0; i < examples.size(); ++i)
    groups[{int(examples[i].attributes.input), detail::featuresOf(examples[i].attributes)}].push_back(i);
  std::vector<Contradiction> out;
  for (const auto& [key, members] : groups) {
    std::vector<std::string> styles;
    for (std::size_t i : members) styles.push_back(examples[i].style);
    std::sort(styles.begin(), styles.end());
    styles.erase(std::unique(styles.begin(), styles.end()), styles.end());
    if (styles.size() > 1) out.push_back({members, styles});
  }
  std::sort(out.begin(), out.end(), [](const Contradiction& a, const Contradiction& b) { return a.examples < b.examples; });
  return out;
}

LabelSet readLabels(std::string_view text, std::string_view fileName, const codes::StyleCodeList& codes) {
  LabelSet set;
  grids::CsvTable table = grids::readCsv(text, fileName);
  for (Diagnostic& d : table.diagnostics)
    if (d.severity != Severity::Info) set.diagnostics.push_back(std::move(d));
  if (!table.records.empty()) {
    const std::vector<int> kinds = readHeader(table.records.front(), fileName, set.diagnostics);
    for (std::size_t r = 1; r < table.records.size() && !kinds.empty(); ++r) {
      const grids::CsvRecord& rec = table.records[r];
      if (rec.fields.size() != kinds.size()) {
        set.diagnostics.push_back(diag(Severity::Error, "labels.field-count",
                                       "the row has " + std::to_string(rec.fields.size()) + " fields; the header has " +
                                           std::to_string(kinds.size()),
                                       at(rec.fields.front(), fileName, "*")));
        continue;
      }
      Example ex;
      if (readRecord(rec, kinds, fileName, codes, ex, set.diagnostics)) set.examples.push_back(std::move(ex));
    }
  }
  set.contradictions = findContradictions(set.examples);
  reportContradictions(set, fileName, set.diagnostics);
  Location file;
  file.file = std::string(fileName);
  if (set.examples.empty() && !hasErrors(set.diagnostics))
    set.diagnostics.push_back(diag(Severity::Error, "labels.empty", "no labelled examples", file));
  else if (set.examples.empty())
    set.diagnostics.push_back(diag(Severity::Error, "labels.empty", "no labelled example could be read", file));
  else if (set.examples.size() == 1)
    set.diagnostics.push_back(diag(Severity::Warning, "labels.one-example",
                                   "one example only: the proposal is a single row with every cell don't care", file));
  return set;
}

LabelSet readLabelsFile(const std::filesystem::path& path, const codes::StyleCodeList& codes) {
  LabelSet set;
  Location where;
  where.file = path.string();
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec && size > kMaxLabelBytes) {
    set.diagnostics.push_back(diag(Severity::Error, "csv.too-large",
                                   "the file is " + std::to_string(size) + " bytes; the limit is " +
                                       std::to_string(kMaxLabelBytes),
                                   where));
    return set;
  }
  std::ifstream in(path, std::ios::binary);
  if (ec || !in) {
    set.diagnostics.push_back(diag(Severity::Error, "labels.io", "cannot read the file", where));
    return set;
  }
  // Not `stream << rdbuf()`: that fails on an empty file, which is csv.empty.
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (in.bad()) {
    set.diagnostics.push_back(diag(Severity::Error, "labels.io", "cannot read the file", where));
    return set;
  }
  return readLabels(text, path.string(), codes);
}

std::vector<Example> examplesOf(const engine::CharacterAnalysis& analysis, const std::string& label) {
  std::vector<Example> out;
  for (std::size_t k = 0; k < analysis.segments.size(); ++k) {
    const engine::Segment& s = analysis.segments[k];
    out.push_back({s.attributes, "", label + "#" + std::to_string(k + 1), s.stroke + 1, -1});
  }
  return out;
}

std::string writeLabels(const std::vector<Example>& examples) {
  std::string out = "CHAR,STROKE,SEGMENT";
  for (const engine::AttributeSpec& s : engine::kAttributeSchema) out += "," + std::string(s.name);
  out += ",STYLE\n";
  for (const Example& e : examples) {
    const auto hash = e.label.rfind('#');
    const std::string character = hash == std::string::npos ? e.label : e.label.substr(0, hash);
    const std::string segment = hash == std::string::npos ? "" : e.label.substr(hash + 1);
    out += grids::csvField(character) + "," + (e.stroke > 0 ? std::to_string(e.stroke) : "") + "," +
           (segment == "?" ? "" : grids::csvField(segment));
    for (const engine::AttributeSpec& s : engine::kAttributeSchema) {
      out += ",";
      if (engine::isNumeric(s.type)) {
        char buf[32];
        const auto r = std::to_chars(buf, buf + sizeof buf, e.attributes.number(s.id));
        out.append(buf, r.ptr);
      } else {
        out += e.attributes.symbol(s.id);
      }
    }
    out += "," + grids::csvField(e.style) + "\n";
  }
  return out;
}

namespace {

std::string shortest(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

}  // namespace

std::string attributesJson(const engine::SegmentAttributes& a) {
  std::string out = "{";
  for (const engine::AttributeSpec& s : engine::kAttributeSchema) {
    if (out.size() > 1) out += ",";
    // Names and symbols are plain ASCII (the schema's and the codes'): no escaping needed.
    out += "\"" + std::string(s.name) + "\":";
    // + 0.0: -0 is written 0, as JSON readers read "-0" (an integer) back.
    out += engine::isNumeric(s.type) ? shortest(a.number(s.id) + 0.0) : "\"" + a.symbol(s.id) + "\"";
  }
  return out + "}";
}

bool attributesFromJson(std::string_view json, engine::SegmentAttributes& attributes, std::string& error) {
  const json::Parsed parsed = json::parse(json);
  if (!parsed.ok()) {
    error = "not JSON" + (parsed.diagnostics.empty() ? std::string() : ": " + parsed.diagnostics.front().message);
    return false;
  }
  if (!parsed.value.is_object()) {
    error = "the attributes are not a JSON object";
    return false;
  }
  for (const auto& [key, value] : parsed.value.items())
    if (!engine::parseAttr(key)) {
      error = "\"" + key + "\" is not an attribute";
      return false;
    }
  engine::SegmentAttributes out;
  for (const engine::AttributeSpec& s : engine::kAttributeSchema) {
    const auto at = parsed.value.find(std::string(s.name));
    if (at == parsed.value.end()) {
      error = "no " + std::string(s.name);
      return false;
    }
    std::string text;
    if (engine::isNumeric(s.type)) {
      const std::optional<double> v = json::number(*at);
      if (!v) {
        error = std::string(s.name) + " is not a number";
        return false;
      }
      text = shortest(*v);
    } else if (at->is_string()) {
      text = at->get<std::string>();
    } else {
      error = std::string(s.name) + " is not a string";
      return false;
    }
    if (!detail::setAttribute(out, s.id, text)) {
      error = "\"" + text + "\" is not a valid " + std::string(s.name) + " value";
      return false;
    }
  }
  attributes = out;
  return true;
}

}  // namespace bifa::induction
