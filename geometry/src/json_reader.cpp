#include "bifa/json/reader.h"

#include <cmath>
#include <fstream>
#include <system_error>
#include <vector>

namespace bifa::json {
namespace {

Diagnostic problem(const std::string& file, const char* code, std::string message) {
  Diagnostic d;
  d.severity = Severity::Error;
  d.code = code;
  d.message = std::move(message);
  d.where.file = file;
  return d;
}

// Offset of the first byte that does not belong to well-formed UTF-8
// (RFC 3629: no overlongs, no surrogates, nothing above U+10FFFF), or npos.
std::size_t firstBadUtf8(std::string_view s) {
  const auto* p = reinterpret_cast<const unsigned char*>(s.data());
  const std::size_t n = s.size();
  std::size_t i = 0;
  while (i < n) {
    const unsigned c = p[i];
    if (c < 0x80) { ++i; continue; }
    std::size_t len;
    unsigned lo = 0x80, hi = 0xBF;  // allowed range of the second byte
    if (c >= 0xC2 && c <= 0xDF) len = 2;
    else if (c == 0xE0) { len = 3; lo = 0xA0; }
    else if (c >= 0xE1 && c <= 0xEC) len = 3;
    else if (c == 0xED) { len = 3; hi = 0x9F; }
    else if (c >= 0xEE && c <= 0xEF) len = 3;
    else if (c == 0xF0) { len = 4; lo = 0x90; }
    else if (c >= 0xF1 && c <= 0xF3) len = 4;
    else if (c == 0xF4) { len = 4; hi = 0x8F; }
    else return i;
    if (i + len > n) return i;
    if (p[i + 1] < lo || p[i + 1] > hi) return i;
    for (std::size_t k = 2; k < len; ++k)
      if (p[i + k] < 0x80 || p[i + k] > 0xBF) return i;
    i += len;
  }
  return std::string_view::npos;
}

// Byte offset of the n-th (1-based) SAX event in `text`: the events are
// counted in the parser's order (a start, a key, a value, an end each count
// one). Used to place errors that the SAX interface reports without a
// position (depth, duplicate keys); the text up to that event has already
// been read by the parser, so it is well-formed JSON.
std::size_t eventOffset(std::string_view text, std::size_t n) {
  std::size_t seen = 0;
  std::size_t i = text.substr(0, 3) == "\xEF\xBB\xBF" ? 3 : 0;  // the parser skips a byte-order mark
  while (i < text.size()) {
    const char c = text[i];
    if (c == '{' || c == '[' || c == '}' || c == ']') {
      if (++seen == n) return i;
      ++i;
    } else if (c == '"') {
      const std::size_t start = i++;
      while (i < text.size() && text[i] != '"') i += text[i] == '\\' ? 2 : 1;
      ++i;
      if (++seen == n) return start;
    } else if (c == ',' || c == ':' || c == ' ' || c == '\t' || c == '\n' || c == '\r') {
      ++i;
    } else {  // a number or a literal
      const std::size_t start = i;
      while (i < text.size() && std::string_view(",:]} \t\n\r").find(text[i]) == std::string_view::npos) ++i;
      if (++seen == n) return start;
    }
  }
  return text.size();
}

// Builds the document from SAX events, like the library's own DOM builder,
// but keeps the JSON pointer of the value being read, counts the depth, and
// turns every error into a diagnostic instead of an exception.
class Builder final : public nlohmann::json_sax<Value> {
public:
  Builder(std::string_view text, const std::string& file, const Limits& limits)
      : m_text(text), m_file(file), m_limits(limits) {}

  bool null() override { return put(nullptr); }
  bool boolean(bool v) override { return put(v); }
  bool number_integer(number_integer_t v) override { return put(v); }
  bool number_unsigned(number_unsigned_t v) override { return put(v); }
  bool number_float(number_float_t v, const string_t&) override {
    if (!std::isfinite(v)) ++m_events;
    // The parser itself refuses infinities (error 406, below); this is the
    // second wall, for NaN or infinity from any other path.
    if (!std::isfinite(v)) return fail("json.number-range", "number is not a finite double", std::string_view::npos);
    return put(v);
  }
  bool string(string_t& v) override { return put(std::move(v)); }
  bool binary(binary_t&) override { return fail("json.syntax", "binary values are not JSON", std::string_view::npos); }

  bool start_object(std::size_t) override { return open(Value::object()); }
  bool key(string_t& k) override {
    ++m_events;
    Frame& f = m_frames.back();
    if (f.node->contains(k))
      return fail("json.duplicate-key", "the key \"" + k + "\" appears twice in this object", std::string_view::npos,
                  "/" + pointerToken(k));
    f.key = std::move(k);
    f.inValue = true;
    return true;
  }
  bool end_object() override { return close(); }
  bool start_array(std::size_t) override { return open(Value::array()); }
  bool end_array() override { return close(); }

  bool parse_error(std::size_t position, const std::string& lastToken, const nlohmann::detail::exception& ex) override {
    // `position` counts the bytes read, the offending one included.
    std::size_t at = position > 0 ? position - 1 : 0;
    if (ex.id == 406) {  // out_of_range: a number overflows a double
      at = position >= lastToken.size() ? position - lastToken.size() : 0;
      return fail("json.number-range", "number '" + lastToken + "' is out of the range of a double", at);
    }
    std::string what = ex.what();
    // "[json.exception.parse_error.101] parse error at line 1, column 7: syntax error while
    // parsing value - invalid literal; last read: 'NaN'": keep the part after the position,
    // since the diagnostic carries the position itself.
    if (const auto colon = what.find(": "); colon != std::string::npos) what = what.substr(colon + 2);
    return fail("json.syntax", what, at);
  }

  Value& root() { return m_root; }
  Diagnostics& diagnostics() { return m_diagnostics; }

private:
  struct Frame {
    Value* node;
    std::size_t index = 0;  // arrays: elements read so far
    std::string key;        // objects: the key of the value being read
    bool inValue = false;   // objects: between a key and the end of its value
  };

  std::string pointer(const std::string& extra = {}) const {
    std::string out;
    for (const Frame& f : m_frames) {
      if (f.node->is_array()) out += "/" + std::to_string(f.index);
      else if (f.inValue) out += "/" + pointerToken(f.key);
    }
    return out + extra;
  }

  Value* slot() {
    if (m_frames.empty()) return &m_root;
    Frame& f = m_frames.back();
    if (f.node->is_array()) {
      f.node->push_back(nullptr);
      return &f.node->back();
    }
    return &(*f.node)[f.key];
  }

  // A value of the innermost container is complete.
  void done() {
    if (m_frames.empty()) return;
    Frame& f = m_frames.back();
    if (f.node->is_array()) ++f.index;
    else f.inValue = false;
  }

  template <class T>
  bool put(T&& v) {
    ++m_events;
    *slot() = Value(std::forward<T>(v));
    done();
    return true;
  }

  bool open(Value&& container) {
    ++m_events;
    if (int(m_frames.size()) >= m_limits.maxDepth)
      return fail("json.too-deep", "nesting deeper than " + std::to_string(m_limits.maxDepth) + " levels",
                  std::string_view::npos);
    Value* at = slot();
    *at = std::move(container);
    m_frames.push_back({at, 0, {}, false});
    return true;
  }

  bool close() {
    ++m_events;
    m_frames.pop_back();
    done();
    return true;
  }

  // offset npos = the parser's current place is not known here: the caller
  // (parse) fills it from the parser's own error.
  bool fail(const char* code, std::string message, std::size_t offset, const std::string& extra = {}) {
    if (!m_diagnostics.empty()) return false;
    Diagnostic d = problem(m_file, code, std::move(message));
    d.where.path = pointer(extra);
    if (d.where.path.empty()) d.where.path = "/";
    locate(m_text, offset != std::string_view::npos ? offset : eventOffset(m_text, m_events), d.where);
    m_diagnostics.push_back(std::move(d));
    return false;
  }

  std::string_view m_text;
  const std::string& m_file;
  const Limits& m_limits;
  Value m_root;
  std::vector<Frame> m_frames;
  std::size_t m_events = 0;  // SAX events seen, for eventOffset()
  Diagnostics m_diagnostics;
};

}  // namespace

void locate(std::string_view text, std::size_t offset, Location& where) {
  offset = std::min(offset, text.size());
  int line = 1, column = 1;
  for (std::size_t i = 0; i < offset; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c == '\n') { ++line; column = 1; }
    else if ((c & 0xC0) != 0x80) ++column;  // continuation bytes are part of the previous code point
  }
  where.line = line;
  where.column = column;
  where.offset = std::int64_t(offset);
}

std::string pointerToken(std::string_view key) {
  std::string out;
  out.reserve(key.size());
  for (char c : key) {
    if (c == '~') out += "~0";
    else if (c == '/') out += "~1";
    else out += c;
  }
  return out;
}

Parsed parse(std::string_view text, const std::string& file, const Limits& limits) {
  Parsed out;
  if (text.size() > limits.maxBytes) {
    out.diagnostics.push_back(problem(file, "json.too-large",
                                      "the text is " + std::to_string(text.size()) + " bytes; the limit is " +
                                          std::to_string(limits.maxBytes)));
    return out;
  }
  if (const std::size_t bad = firstBadUtf8(text); bad != std::string_view::npos) {
    Diagnostic d = problem(file, "json.utf8", "the text is not valid UTF-8");
    locate(text, bad, d.where);
    out.diagnostics.push_back(std::move(d));
    return out;
  }
  Builder builder(text, file, limits);
  bool ok = false;
  try {
    ok = Value::sax_parse(text.begin(), text.end(), &builder, nlohmann::json::input_format_t::json,
                          /*strict=*/true, /*ignore_comments=*/false);
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const std::exception& e) {
    // The SAX parser reports its errors through parse_error(); this is the
    // wall for anything else the library might throw.
    if (builder.diagnostics().empty()) builder.diagnostics().push_back(problem(file, "json.syntax", e.what()));
    ok = false;
  }
  if (!ok || !builder.diagnostics().empty()) {
    out.diagnostics = std::move(builder.diagnostics());
    if (out.diagnostics.empty()) out.diagnostics.push_back(problem(file, "json.syntax", "not JSON"));
    return out;
  }
  out.value = std::move(builder.root());
  return out;
}

Parsed readFile(const std::filesystem::path& path, const Limits& limits) {
  Parsed out;
  const std::string file = path.string();
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) {
    out.diagnostics.push_back(problem(file, "json.io", "cannot read the file: " + ec.message()));
    return out;
  }
  if (size > limits.maxBytes) {
    out.diagnostics.push_back(problem(file, "json.too-large",
                                      "the file is " + std::to_string(size) + " bytes; the limit is " +
                                          std::to_string(limits.maxBytes)));
    return out;
  }
  std::ifstream in(path, std::ios::binary);
  std::string text(static_cast<std::size_t>(size), '\0');
  if (!in || !in.read(text.data(), std::streamsize(text.size()))) {
    out.diagnostics.push_back(problem(file, "json.io", "cannot read the file"));
    return out;
  }
  return parse(text, file, limits);
}

std::optional<double> number(const Value& v) {
  if (!v.is_number()) return std::nullopt;
  const double d = v.get<double>();
  if (!std::isfinite(d)) return std::nullopt;
  return d;
}

std::optional<std::int64_t> integer(const Value& v, std::int64_t lo, std::int64_t hi) {
  if (v.is_number_integer()) {
    if (v.is_number_unsigned()) {
      const auto u = v.get<std::uint64_t>();
      if (u > std::uint64_t(INT64_MAX)) return std::nullopt;
      const auto i = std::int64_t(u);
      return i < lo || i > hi ? std::nullopt : std::optional<std::int64_t>(i);
    }
    const auto i = v.get<std::int64_t>();
    return i < lo || i > hi ? std::nullopt : std::optional<std::int64_t>(i);
  }
  if (!v.is_number_float()) return std::nullopt;
  const double d = v.get<double>();
  // Compare as doubles first: converting a double outside int64's range is undefined.
  if (!std::isfinite(d) || d != std::floor(d) || d < double(lo) || d > double(hi)) return std::nullopt;
  return std::int64_t(d);
}

}  // namespace bifa::json
