// Grid -> CLIPS (seed 000 §3.2: the seed ran its grid in DRAMA; we target
// CLIPS 6.30 through the contract in engine/clips_contract.h).
#include "bifa/grids/compiler.h"

#include "bifa/engine/clips_contract.h"

#include <set>

namespace bifa::grids {

namespace {

using engine::Attr;
using engine::AttrType;

using engine::isNumeric;

std::string var(Attr a) {
  std::string out(1, '?');
  out += engine::spec(a).name;
  return out;
}

// CLIPS spells the comparisons as the condition language does
// (grids::toString), except inequality: `<>` instead of `!=`.
std::string clipsOp(CompareOp op) { return op == CompareOp::NotEqual ? "<>" : std::string(toString(op)); }

// The slot symbols a positive term stands for. A bare code in a Touch column
// covers its three parts (docs/condition-language.md, "Touch cells").
std::vector<std::string> literals(const SymbolTerm& t, Attr column) {
  if (t.isNull) return {"NULL"};
  const std::string code(engine::name(t.code));
  if (engine::spec(column).type != AttrType::Touch) return {code};
  if (t.part) return {code + engine::kPartLetters[std::size_t(*t.part)]};
  std::vector<std::string> out;
  for (char p : engine::kPartLetters) out.push_back(code + p);
  return out;
}

std::string andOf(const std::vector<std::string>& xs) {
  if (xs.size() == 1) return xs[0];
  std::string out = "(and";
  for (const auto& x : xs) out += " " + x;
  return out + ")";
}
std::string orOf(const std::vector<std::string>& xs) {
  if (xs.size() == 1) return xs[0];
  std::string out = "(or";
  for (const auto& x : xs) out += " " + x;
  return out + ")";
}

// A symbolic cell as a slot constraint. Two shapes compile to CLIPS
// connective constraints, which the Rete network indexes:
//   a set of positive terms   "B1B or B1T or C1H" -> B1B|B1T|C1H
//   a conjunction of negations "!C1T !C2T"        -> ~C1T&~C2T
// Anything else (mixed forms) becomes a predicate constraint
//   ?HEAD&:(or (and (eq ?HEAD X) (neq ?HEAD Y)) ...)
// because CLIPS has no parentheses inside connective constraints.
std::string symbolConstraint(const Condition& c, Attr column) {
  bool allPositiveSingles = true;
  for (const Conjunction& conj : c.alternatives)
    allPositiveSingles = allPositiveSingles && conj.atoms.size() == 1 &&
                         !std::get<SymbolTerm>(conj.atoms[0].term).negated;
  if (allPositiveSingles) {
    std::string out;
    std::set<std::string> seen;
    for (const Conjunction& conj : c.alternatives)
      for (const std::string& l : literals(std::get<SymbolTerm>(conj.atoms[0].term), column))
        if (seen.insert(l).second) out += (out.empty() ? "" : "|") + l;
    return out;
  }
  if (c.alternatives.size() == 1) {
    bool allNegated = true;
    for (const Atom& a : c.alternatives[0].atoms) allNegated = allNegated && std::get<SymbolTerm>(a.term).negated;
    if (allNegated) {
      std::string out;
      for (const Atom& a : c.alternatives[0].atoms)
        for (const std::string& l : literals(std::get<SymbolTerm>(a.term), column))
          out += (out.empty() ? "~" : "&~") + l;
      return out;
    }
  }
  const std::string v = var(column);
  std::vector<std::string> alts;
  for (const Conjunction& conj : c.alternatives) {
    std::vector<std::string> parts;
    for (const Atom& a : conj.atoms) {
      const auto& t = std::get<SymbolTerm>(a.term);
      std::vector<std::string> eqs;
      for (const std::string& l : literals(t, column)) eqs.push_back("(eq " + v + " " + l + ")");
      std::string e = orOf(eqs);
      parts.push_back(t.negated ? "(not " + e + ")" : e);
    }
    alts.push_back(andOf(parts));
  }
  return v + "&:" + orOf(alts);
}

// A numeric comparison as a CLIPS expression.
std::string comparisonExpr(const Comparison& cmp, Attr column) {
  const std::string rhs = cmp.attribute ? var(*cmp.attribute) : engine::shortestNumber(cmp.number);
  return std::string("(") + clipsOp(cmp.op) + " " + var(column) + " " + rhs + ")";
}

bool isRelational(const Condition& c) {
  for (const Conjunction& conj : c.alternatives)
    for (const Atom& a : conj.atoms)
      if (const auto* cmp = std::get_if<Comparison>(&a.term); cmp && cmp->attribute) return true;
  return false;
}

std::string numericExpr(const Condition& c, Attr column) {
  std::vector<std::string> alts;
  for (const Conjunction& conj : c.alternatives) {
    std::vector<std::string> parts;
    for (const Atom& a : conj.atoms) parts.push_back(comparisonExpr(std::get<Comparison>(a.term), column));
    alts.push_back(andOf(parts));
  }
  return orOf(alts);
}

std::string sanitize(std::string_view s) {
  std::string out;
  for (char c : s) {
    const bool ok = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
    out += ok ? c : '_';
  }
  return out;
}

// CLIPS strings: escape '\' and '"'.
std::string clipsString(std::string_view s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

// A comment line must not contain a newline.
std::string oneLine(std::string_view s) {
  std::string out(s);
  for (char& c : out)
    if (c == '\n' || c == '\r') c = ' ';
  return out;
}

}  // namespace

std::string clipsRuleName(const Grid& grid, const Row& row) {
  std::string name = sanitize(grid.name) + "-" + sanitize(row.id);
  const char c = name[0];
  if (!((c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z'))) name = "g" + name;
  return name;
}

CompileResult compileToClips(const Grid& grid, const CompileOptions& options) {
  CompileResult out;
  for (std::size_t r = 0; r < grid.rows.size(); ++r) {
    const Row& row = grid.rows[r];
    for (int c = 0; c < engine::kAttributeCount; ++c)
      if (!row.cells[std::size_t(c)].valid) {
        Diagnostic d;
        d.code = "compile.invalid-cell";
        d.message = "row " + row.id + " column " + std::string(engine::kAttributeSchema[std::size_t(c)].name) +
                    " does not parse: '" + row.cells[std::size_t(c)].text + "'";
        d.where.line = int(r) + 1;
        d.where.column = c + 1;
        d.where.path = row.id + "." + std::string(engine::kAttributeSchema[std::size_t(c)].name);
        out.diagnostics.push_back(std::move(d));
      }
    if (!options.codes.contains(row.style)) {
      Diagnostic d;
      d.code = "compile.unknown-style";
      d.message = "row " + row.id + ": '" + row.style + "' is not a style code of " + options.codes.source();
      d.where.line = int(r) + 1;
      d.where.column = kStyleColumn + 1;
      d.where.path = row.id + ".STYLE";
      out.diagnostics.push_back(std::move(d));
    }
  }
  if (!out.ok()) return out;

  std::string& s = out.clips;
  s += "; Bifa grid " + oneLine(grid.name) + ": " + std::to_string(grid.rows.size()) +
       " rules, compiled by bifa::grids::compileToClips. Do not edit.\n";
  if (options.includeTemplates) s += engine::clipsTemplates();
  for (std::size_t r = 0; r < grid.rows.size(); ++r) {
    const Row& row = grid.rows[r];
    // Which numeric slots must be bound to a variable: those with a condition
    // and those another cell of the row refers to (`=STRKN`).
    std::array<bool, engine::kAttributeCount> bind{};
    for (int c = 0; c < engine::kAttributeCount; ++c) {
      const Condition& cond = row.cells[std::size_t(c)].condition;
      for (const Conjunction& conj : cond.alternatives)
        for (const Atom& a : conj.atoms)
          if (const auto* cmp = std::get_if<Comparison>(&a.term); cmp && cmp->attribute)
            bind[std::size_t(*cmp->attribute)] = true;
    }
    std::string pattern = "(segment (id ?id)";
    std::vector<std::string> tests;
    for (int c = 0; c < engine::kAttributeCount; ++c) {
      const Attr a = Attr(c);
      const Condition& cond = row.cells[std::size_t(c)].condition;
      const std::string slot = std::string(engine::spec(a).name);
      if (isNumeric(a)) {
        if (cond.isDontCare()) {
          if (bind[std::size_t(c)]) pattern += " (" + slot + " " + var(a) + ")";
          continue;
        }
        if (isRelational(cond)) {
          // The other slot may come later in the pattern; a test CE sees all bindings.
          pattern += " (" + slot + " " + var(a) + ")";
          tests.push_back(numericExpr(cond, a));
        } else {
          pattern += " (" + slot + " " + var(a) + "&:" + numericExpr(cond, a) + ")";
        }
      } else if (!cond.isDontCare()) {
        pattern += " (" + slot + " " + symbolConstraint(cond, a) + ")";
      }
    }
    pattern += ")";
    s += "\n; " + oneLine(row.id) + ": grid " + oneLine(grid.name) + ", row " + std::to_string(r + 1) + " -> " +
         row.style + "\n";
    // The expert's note, as a CLIPS comment: oneLine keeps it on its line,
    // so no text in it can reach the rule.
    if (!row.comment.empty()) s += "; " + oneLine(row.comment) + "\n";
    s += "(defrule " + clipsRuleName(grid, row) + "\n  " + pattern + "\n";
    if (!tests.empty()) s += "  (test " + andOf(tests) + ")\n";
    s += "  =>\n  (assert (conclusion (segment ?id) (style " + row.style + ") (rule " + clipsString(row.id) +
         "))))\n";
  }
  return out;
}

}  // namespace bifa::grids
