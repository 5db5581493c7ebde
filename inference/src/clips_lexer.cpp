// The CLIPS tokenizer behind `bifa pack verify` (issue 15). It follows the
// scanner rules of the CLIPS 6.30 Basic Programming Guide §2.3.1; where it
// is stricter than CLIPS (non-ASCII outside strings and comments, control
// characters), the header says so.
#include "bifa/inference/clips_lexer.h"

#include "utf8_p.h"

namespace bifa::inference {

namespace {

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

// §2.3.1: the characters that end a symbol. '<' ends a symbol but may start one.
bool isDelimiter(char c) {
  const auto u = static_cast<unsigned char>(c);
  return u <= 0x20 || u == 0x7F || c == '"' || c == '(' || c == ')' || c == '&' || c == '|' || c == '~' ||
         c == ';' || c == '<';
}

bool isDigit(char c) { return c >= '0' && c <= '9'; }

// CLIPS's number syntax: [+-] digits [. digits] [e [+-] digits], or [+-] . digits [...].
// Returns Integer, Float, or Symbol when the text is not a number.
ClipsTokenKind numberKind(std::string_view s) {
  std::size_t i = 0;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
  std::size_t intDigits = 0, fracDigits = 0;
  while (i < s.size() && isDigit(s[i])) ++i, ++intDigits;
  bool isFloat = false;
  if (i < s.size() && s[i] == '.') {
    isFloat = true;
    ++i;
    while (i < s.size() && isDigit(s[i])) ++i, ++fracDigits;
  }
  if (intDigits + fracDigits == 0) return ClipsTokenKind::Symbol;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    isFloat = true;
    ++i;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    std::size_t expDigits = 0;
    while (i < s.size() && isDigit(s[i])) ++i, ++expDigits;
    if (expDigits == 0) return ClipsTokenKind::Symbol;
  }
  if (i != s.size()) return ClipsTokenKind::Symbol;
  return isFloat ? ClipsTokenKind::Float : ClipsTokenKind::Integer;
}

class Lexer {
 public:
  Lexer(std::string_view text, const std::string& file, const ClipsLexLimits& limits, ClipsLex& out)
      : m_text(text), m_file(file), m_limits(limits), m_out(out) {}

  void run() {
    if (m_text.size() > m_limits.maxBytes)
      return fail("clips.too-large", "the rule text is above " + std::to_string(m_limits.maxBytes) + " bytes", 0);
    if (const std::size_t bad = detail::firstBadUtf8(m_text); bad != std::string_view::npos)
      return fail("clips.utf8", "the rule text is not valid UTF-8", bad);
    while (m_i < m_text.size() && !m_failed) step();
  }

 private:
  void step() {
    const char c = m_text[m_i];
    if (c == '\n') { advance(); return; }
    if (isBlank(c)) { advance(); return; }
    if (c == ';') {  // a comment runs to the end of the line
      while (m_i < m_text.size() && m_text[m_i] != '\n') advance();
      return;
    }
    const auto u = static_cast<unsigned char>(c);
    if (u >= 0x80) return fail("clips.non-ascii", "a non-ASCII byte outside a string or comment", m_i);
    if (u < 0x20 || u == 0x7F) return fail("clips.control-character", "a control character in the rule text", m_i);
    if (m_out.tokens.size() >= m_limits.maxTokens)
      return fail("clips.too-many-tokens", "more than " + std::to_string(m_limits.maxTokens) + " tokens", m_i);
    if (c == '(') return single(ClipsTokenKind::LParen);
    if (c == ')') return single(ClipsTokenKind::RParen);
    if (c == '&' || c == '|' || c == '~') return single(ClipsTokenKind::Connective);
    if (c == '"') return string();
    if (c == '?') return variable(1, ClipsTokenKind::Variable);
    if (c == '$' && m_i + 1 < m_text.size() && m_text[m_i + 1] == '?') return variable(2, ClipsTokenKind::MultiVariable);
    symbol();
  }

  void advance() {
    if (m_text[m_i] == '\n') { ++m_line; m_lineStart = m_i + 1; }
    ++m_i;
  }

  ClipsToken start(ClipsTokenKind kind) const {
    return {kind, {}, m_line, int(m_i - m_lineStart) + 1, std::int64_t(m_i)};
  }

  void single(ClipsTokenKind kind) {
    ClipsToken t = start(kind);
    t.text = std::string(1, m_text[m_i]);
    advance();
    m_out.tokens.push_back(std::move(t));
  }

  void string() {
    ClipsToken t = start(ClipsTokenKind::String);
    const std::size_t open = m_i;
    advance();
    while (m_i < m_text.size() && m_text[m_i] != '"') {
      if (m_text[m_i] == '\\' && m_i + 1 < m_text.size()) advance();
      t.text += m_text[m_i];
      advance();
    }
    if (m_i >= m_text.size()) return fail("clips.unterminated-string", "a string is not closed", open, t);
    advance();  // the closing quote
    m_out.tokens.push_back(std::move(t));
  }

  // ?x, $?x, ?, $?, ?*x*. `prefix` is 1 for '?', 2 for "$?".
  void variable(std::size_t prefix, ClipsTokenKind kind) {
    ClipsToken t = start(kind);
    for (std::size_t k = 0; k < prefix; ++k) advance();
    if (m_i < m_text.size() && m_text[m_i] == '*') {
      if (prefix == 2) return fail("clips.bad-variable", "\"$?*\" starts no kind of variable", std::size_t(t.offset), t);
      advance();
      const std::size_t from = m_i;
      while (m_i < m_text.size() && !isDelimiter(m_text[m_i])) advance();
      std::string_view name = m_text.substr(from, m_i - from);
      if (name.size() < 2 || name.back() != '*')
        return fail("clips.bad-variable", "a global variable \"?*name*\" lacks its closing '*'", std::size_t(t.offset), t);
      name.remove_suffix(1);
      t.kind = ClipsTokenKind::GlobalVariable;
      t.text = std::string(name);
      m_out.tokens.push_back(std::move(t));
      return;
    }
    const std::size_t from = m_i;
    while (m_i < m_text.size() && !isDelimiter(m_text[m_i])) advance();
    if (m_i == from) {
      t.kind = ClipsTokenKind::Wildcard;
      t.text = prefix == 1 ? "?" : "$?";
    } else {
      t.text = std::string(m_text.substr(from, m_i - from));
    }
    m_out.tokens.push_back(std::move(t));
  }

  void symbol() {
    ClipsToken t = start(ClipsTokenKind::Symbol);
    const std::size_t from = m_i;
    advance();  // the first character may be '<'
    while (m_i < m_text.size() && !isDelimiter(m_text[m_i])) advance();
    t.text = std::string(m_text.substr(from, m_i - from));
    t.kind = numberKind(t.text);
    m_out.tokens.push_back(std::move(t));
  }

  void fail(const char* code, std::string message, std::size_t offset, const ClipsToken& at) {
    m_out.diagnostics.push_back({Severity::Error, code, std::move(message), {m_file, at.line, at.column, std::int64_t(offset), {}}});
    m_failed = true;
  }
  void fail(const char* code, std::string message, std::size_t offset) {
    // The line and column of `offset`, counted from the start: errors are rare.
    int line = 1;
    std::size_t lineStart = 0;
    for (std::size_t k = 0; k < offset && k < m_text.size(); ++k)
      if (m_text[k] == '\n') { ++line; lineStart = k + 1; }
    m_out.diagnostics.push_back({Severity::Error, code, std::move(message),
                                 {m_file, line, int(offset - lineStart) + 1, std::int64_t(offset), {}}});
    m_failed = true;
  }

  std::string_view m_text;
  const std::string& m_file;
  const ClipsLexLimits& m_limits;
  ClipsLex& m_out;
  std::size_t m_i = 0;
  std::size_t m_lineStart = 0;
  int m_line = 1;
  bool m_failed = false;
};

}  // namespace

const char* tokenKindName(ClipsTokenKind kind) {
  switch (kind) {
    case ClipsTokenKind::LParen: return "'('";
    case ClipsTokenKind::RParen: return "')'";
    case ClipsTokenKind::Symbol: return "symbol";
    case ClipsTokenKind::String: return "string";
    case ClipsTokenKind::Integer: return "integer";
    case ClipsTokenKind::Float: return "float";
    case ClipsTokenKind::Variable: return "variable";
    case ClipsTokenKind::MultiVariable: return "multifield variable";
    case ClipsTokenKind::Wildcard: return "wildcard";
    case ClipsTokenKind::GlobalVariable: return "global variable";
    case ClipsTokenKind::Connective: return "connective";
  }
  return "?";
}

ClipsLex tokenizeClips(std::string_view text, const std::string& file, const ClipsLexLimits& limits) {
  ClipsLex out;
  Lexer(text, file, limits, out).run();
  return out;
}

}  // namespace bifa::inference
