// The condition language parser and interpreter. Grammar and rationale:
// docs/condition-language.md; the forms come from the Appendix grid of seed 000.
#include "bifa/grids/condition.h"

#include "bifa/engine/clips_contract.h"

#include <charconv>
#include <cmath>

namespace bifa::grids {

std::string_view toString(CompareOp op) {
  switch (op) {
    case CompareOp::Less: return "<";
    case CompareOp::LessEqual: return "<=";
    case CompareOp::Greater: return ">";
    case CompareOp::GreaterEqual: return ">=";
    case CompareOp::Equal: return "=";
    case CompareOp::NotEqual: return "!=";
  }
  return "=";
}

bool compare(double lhs, CompareOp op, double rhs) {
  switch (op) {
    case CompareOp::Less: return lhs < rhs;
    case CompareOp::LessEqual: return lhs <= rhs;
    case CompareOp::Greater: return lhs > rhs;
    case CompareOp::GreaterEqual: return lhs >= rhs;
    case CompareOp::Equal: return lhs == rhs;
    case CompareOp::NotEqual: return lhs != rhs;
  }
  return false;
}

namespace {

using engine::Attr;
using engine::AttrType;

using engine::isNumeric;

enum class TokenKind { End, Op, Bang, Or, Word, Bad };

struct Token {
  TokenKind kind = TokenKind::End;
  std::string_view text;
  int offset = 0;
  CompareOp op = CompareOp::Equal;
};

bool isSpace(char c) { return c == ' ' || c == '\t'; }
bool isOpChar(char c) { return c == '<' || c == '>' || c == '=' || c == '!'; }
// Word characters: printable ASCII other than space and the operator characters.
bool isWordChar(char c) { return c > ' ' && c < 127 && !isOpChar(c); }

// A hand-written scanner: the language is tiny and diagnostics need exact
// byte offsets, which a regex would not give.
class Scanner {
 public:
  explicit Scanner(std::string_view text) : m_text(text) {}

  Token next() {
    while (m_pos < m_text.size() && isSpace(m_text[m_pos])) ++m_pos;
    Token t;
    t.offset = int(m_pos);
    if (m_pos >= m_text.size()) return t;
    const char c = m_text[m_pos];
    if (isOpChar(c)) {
      const bool eq = m_pos + 1 < m_text.size() && m_text[m_pos + 1] == '=';
      t.kind = TokenKind::Op;
      switch (c) {
        case '<': t.op = eq ? CompareOp::LessEqual : CompareOp::Less; break;
        case '>': t.op = eq ? CompareOp::GreaterEqual : CompareOp::Greater; break;
        case '=': t.op = CompareOp::Equal; break;
        default:
          if (eq) t.op = CompareOp::NotEqual;
          else t.kind = TokenKind::Bang;
          break;
      }
      const std::size_t len = (c != '=' && eq) ? 2 : 1;
      t.text = m_text.substr(m_pos, len);
      m_pos += len;
      return t;
    }
    if (!isWordChar(c)) {
      t.kind = TokenKind::Bad;
      t.text = m_text.substr(m_pos, 1);
      ++m_pos;
      return t;
    }
    const std::size_t start = m_pos;
    while (m_pos < m_text.size() && isWordChar(m_text[m_pos])) ++m_pos;
    t.text = m_text.substr(start, m_pos - start);
    t.kind = t.text == "or" ? TokenKind::Or : TokenKind::Word;
    return t;
  }

 private:
  std::string_view m_text;
  std::size_t m_pos = 0;
};

// '<text>' (built by appending: GCC 12 warns falsely on "lit" + string, PR 105329).
std::string quoted(std::string_view text) {
  std::string out(1, '\'');
  out += text;
  out += '\'';
  return out;
}

std::string describe(const Token& t) {
  switch (t.kind) {
    case TokenKind::End: return "end of cell";
    case TokenKind::Bad: {
      const auto b = static_cast<unsigned char>(t.text.empty() ? 0 : t.text[0]);
      if (b >= 0x20 && b < 0x7f) return quoted(t.text);
      const char* hex = "0123456789abcdef";
      std::string out = "byte 0x";
      out += hex[b >> 4];
      out += hex[b & 15];
      return out;
    }
    default: return quoted(t.text);
  }
}

class Parser {
 public:
  Parser(std::string_view text, Attr column, const CellPosition& at)
      : m_scanner(text), m_column(column), m_spec(engine::spec(column)), m_at(at) {
    advance();
  }

  ConditionParse run() {
    ConditionParse out;
    if (m_token.kind == TokenKind::End) return out;  // empty cell: don't care
    if (m_token.kind == TokenKind::Word && m_token.text == "-") {
      advance();
      if (m_token.kind == TokenKind::End) return out;  // "-": don't care
      syntax("end of cell after '-' (don't care stands alone)");
      out.diagnostics = std::move(m_diagnostics);
      return out;
    }
    while (!m_failed) {
      Conjunction conj;
      parseConjunction(conj);
      if (m_failed) break;
      out.condition.alternatives.push_back(std::move(conj));
      if (m_token.kind == TokenKind::End) break;
      if (m_token.kind != TokenKind::Or) {
        syntax("'or' or end of cell");
        break;
      }
      advance();
      if (m_token.kind == TokenKind::End || m_token.kind == TokenKind::Or) {
        syntax(isNumeric(m_spec.type) ? "a comparison after 'or'" : "a code, NULL or '!' after 'or'");
        break;
      }
    }
    out.diagnostics = std::move(m_diagnostics);
    return out;
  }

 private:
  void advance() { m_token = m_scanner.next(); }

  void report(Severity severity, const char* code, std::string message, int offset) {
    Diagnostic d;
    d.severity = severity;
    d.code = code;
    d.message = std::move(message);
    d.where.line = m_at.row;
    d.where.column = m_at.column;
    d.where.offset = offset;
    d.where.path = (m_at.rowId.empty() ? std::string() : m_at.rowId + ".") + std::string(m_spec.name) +
                   "[" + std::to_string(offset) + "]";
    m_diagnostics.push_back(std::move(d));
  }

  void syntax(const std::string& expected) {
    if (m_token.kind == TokenKind::Bad)
      report(Severity::Error, "condition.bad-character",
             "expected " + expected + ", found " + describe(m_token) + " (only printable ASCII is allowed)",
             m_token.offset);
    else
      report(Severity::Error, "condition.syntax", "expected " + expected + ", found " + describe(m_token),
             m_token.offset);
    m_failed = true;
  }

  // conjunction = atom { atom } ; ends at 'or' or end of cell.
  void parseConjunction(Conjunction& conj) {
    do {
      Atom atom;
      atom.offset = m_token.offset;
      if (isNumeric(m_spec.type)) parseComparison(atom);
      else parseSymbol(atom);
      if (m_failed) return;
      conj.atoms.push_back(atom);
    } while (m_token.kind != TokenKind::End && m_token.kind != TokenKind::Or);
  }

  // comparison = relop operand ; operand = number | attribute-name
  void parseComparison(Atom& atom) {
    if (m_token.kind != TokenKind::Op) {
      if (m_token.kind == TokenKind::Bang)
        syntax("'!=' (a numeric column negates with '!=')");
      else
        syntax("a comparison operator (<, <=, >, >=, =, !=)");
      return;
    }
    Comparison cmp;
    cmp.op = m_token.op;
    advance();
    if (m_token.kind != TokenKind::Word) {
      syntax("a number or a numeric attribute name after '" + std::string(toString(cmp.op)) + "'");
      return;
    }
    const std::string_view w = m_token.text;
    const int wordOffset = m_token.offset;
    const char c0 = w[0];
    if ((c0 >= '0' && c0 <= '9') || c0 == '.' || c0 == '-') {
      double v = 0;
      const auto r = std::from_chars(w.data(), w.data() + w.size(), v);
      if (r.ec != std::errc() || r.ptr != w.data() + w.size() || !std::isfinite(v)) {
        syntax("a number");
        return;
      }
      cmp.number = v;
      if (v < m_spec.min || v > m_spec.max)
        report(Severity::Error, "condition.out-of-domain",
               std::string(m_spec.name) + " takes values in [" + engine::shortestNumber(m_spec.min) + ", " +
                   engine::shortestNumber(m_spec.max) + "], found " + std::string(w),
               wordOffset);
      else if (m_spec.type == AttrType::Integer && v != std::floor(v))
        report(Severity::Warning, "condition.not-integer",
               std::string(m_spec.name) + " is an integer, found " + std::string(w), wordOffset);
    } else {
      const auto other = engine::parseAttr(w);
      if (!other) {
        report(Severity::Error, "condition.unknown-attribute",
               "expected a number or an attribute name, found unknown attribute '" + std::string(w) + "'",
               wordOffset);
        m_failed = true;
        return;
      }
      if (!isNumeric(engine::spec(*other).type)) {
        report(Severity::Error, "condition.attribute-type",
               "attribute " + std::string(w) + " is not numeric and cannot be compared with " +
                   std::string(m_spec.name),
               wordOffset);
        m_failed = true;
        return;
      }
      cmp.attribute = *other;
    }
    atom.term = cmp;
    atom.length = wordOffset + int(w.size()) - atom.offset;
    advance();
  }

  // symbol-term = [ "!" ] ( "NULL" | code [ part ] )
  void parseSymbol(Atom& atom) {
    SymbolTerm term;
    if (m_token.kind == TokenKind::Bang) {
      term.negated = true;
      advance();
    }
    if (m_token.kind != TokenKind::Word) {
      syntax(m_spec.type == AttrType::Code ? std::string("a segment code such as A1")
                                           : std::string("a code, NULL or '!'"));
      return;
    }
    const std::string_view w = m_token.text;
    const int wordOffset = m_token.offset;
    if (w == "NULL") {
      if (m_spec.type == AttrType::Code) {
        report(Severity::Error, "condition.null-not-allowed",
               std::string(m_spec.name) + " is never NULL; expected a segment code", wordOffset);
        m_failed = true;
        return;
      }
      term.isNull = true;
    } else {
      const auto code = engine::parseSegmentCode(w.substr(0, 2));
      std::optional<engine::Part> part;
      bool good = code.has_value() && (w.size() == 2 || w.size() == 3);
      if (good && w.size() == 3) {
        good = false;
        for (std::size_t i = 0; i < engine::kPartLetters.size(); ++i)
          if (engine::kPartLetters[i] == w[2]) {
            part = engine::Part(i);
            good = true;
          }
        if (good && m_spec.type != AttrType::Touch) {
          report(Severity::Error, "condition.part-not-allowed",
                 std::string(m_spec.name) + " holds a code without part; found '" + std::string(w) + "'",
                 wordOffset);
          m_failed = true;
          return;
        }
      }
      if (!good) {
        const char* expected = m_spec.type == AttrType::Touch
                                   ? "a segment code (A1 ... H1) optionally followed by a part H, B or T, or NULL"
                               : m_spec.type == AttrType::Code ? "a segment code (A1 ... H1)"
                                                                : "a segment code (A1 ... H1) or NULL";
        report(Severity::Error, "condition.unknown-code",
               std::string("expected ") + expected + ", found '" + std::string(w) + "'", wordOffset);
        m_failed = true;
        return;
      }
      term.code = *code;
      term.part = part;
    }
    atom.term = term;
    atom.length = wordOffset + int(w.size()) - atom.offset;
    advance();
  }

  Scanner m_scanner;
  Attr m_column;
  const engine::AttributeSpec& m_spec;
  CellPosition m_at;
  Token m_token;
  Diagnostics m_diagnostics;
  bool m_failed = false;
};

std::string atomText(const Atom& atom) {
  if (const auto* c = std::get_if<Comparison>(&atom.term)) {
    std::string out(toString(c->op));
    out += c->attribute ? std::string(engine::spec(*c->attribute).name) : engine::shortestNumber(c->number);
    return out;
  }
  const auto& s = std::get<SymbolTerm>(atom.term);
  std::string out = s.negated ? "!" : "";
  if (s.isNull) return out + "NULL";
  out += engine::name(s.code);
  if (s.part) out += engine::kPartLetters[std::size_t(*s.part)];
  return out;
}

bool termHolds(const SymbolTerm& t, Attr column, const engine::SegmentAttributes& seg) {
  bool match = false;
  switch (engine::spec(column).type) {
    case AttrType::Code: match = !t.isNull && seg.input == t.code; break;
    case AttrType::Touch: {
      const engine::Touch& v = seg.touch(column);
      if (t.isNull) match = !v.touches;
      else match = v.touches && v.code == t.code && (!t.part || *t.part == v.part);
      break;
    }
    case AttrType::Neighbour: {
      const auto v = seg.neighbour(column);
      match = t.isNull ? !v.has_value() : (v.has_value() && *v == t.code);
      break;
    }
    default: match = false; break;
  }
  return t.negated ? !match : match;
}

}  // namespace

ConditionParse parseCondition(std::string_view text, engine::Attr column, const CellPosition& at) {
  return Parser(text, column, at).run();
}

std::string toText(const Condition& condition) {
  std::string out;
  for (std::size_t i = 0; i < condition.alternatives.size(); ++i) {
    if (i) out += " or ";
    const auto& atoms = condition.alternatives[i].atoms;
    for (std::size_t j = 0; j < atoms.size(); ++j) {
      if (j) out += ' ';
      out += atomText(atoms[j]);
    }
  }
  return out;
}

bool holds(const Condition& condition, engine::Attr column, const engine::SegmentAttributes& segment) {
  if (condition.isDontCare()) return true;
  const bool numeric = isNumeric(engine::spec(column).type);
  for (const Conjunction& conj : condition.alternatives) {
    bool all = true;
    for (const Atom& atom : conj.atoms) {
      if (const auto* c = std::get_if<Comparison>(&atom.term)) {
        if (!numeric) { all = false; break; }
        const double rhs = c->attribute ? segment.number(*c->attribute) : c->number;
        all = compare(segment.number(column), c->op, rhs);
      } else {
        all = !numeric && termHolds(std::get<SymbolTerm>(atom.term), column, segment);
      }
      if (!all) break;
    }
    if (all) return true;
  }
  return false;
}

}  // namespace bifa::grids
