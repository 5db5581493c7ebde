// The CLIPS tokenizer and the allowlist behind `bifa pack verify` (issue 15).
#include "test_support.h"

#include "bifa/engine/clips_contract.h"
#include "bifa/grids/compiler.h"
#include "bifa/inference/clips_lexer.h"
#include "bifa/inference/rules_allowlist.h"

#include <algorithm>

namespace bifa::inference {
namespace {

using K = ClipsTokenKind;

std::string dump(const Diagnostics& diags) {
  std::string out;
  for (const Diagnostic& d : diags) out += format(d) + "\n";
  return out;
}

std::string kinds(const ClipsLex& lex) {
  std::string out;
  for (const ClipsToken& t : lex.tokens) out += std::string(out.empty() ? "" : " ") + tokenKindName(t.kind) + ":" + t.text;
  return out;
}

TEST(ClipsLexer, TokensOfACompiledPattern) {
  const ClipsLex lex = tokenizeClips("(segment (id ?id) (LENGX ?L&:(< ?L 50)) (BEFORE1 ~A1&~C1))");
  ASSERT_TRUE(lex.ok()) << dump(lex.diagnostics);
  EXPECT_EQ(kinds(lex),
            "'(':( symbol:segment '(':( symbol:id variable:id ')':) '(':( symbol:LENGX variable:L connective:& symbol:: "
            "'(':( symbol:< variable:L integer:50 ')':) ')':) '(':( symbol:BEFORE1 connective:~ symbol:A1 connective:& "
            "connective:~ symbol:C1 ')':) ')':)");
}

// Each row: text -> the tokens, as CLIPS 6.30's scanner reads them (BPG §2.3.1).
TEST(ClipsLexer, ScannerRulesTable) {
  const std::vector<std::pair<std::string, std::string>> table = {
      {"\"(system \\\"ls\\\")\"", "string:(system \"ls\")"},  // a call inside a string is text
      {"; (system \"ls\")\nx", "symbol:x"},                   // a comment runs to the end of the line
      {"\"a;b\" c", "string:a;b symbol:c"},                   // ';' inside a string is text
      {"a<b", "symbol:a symbol:<b"},                          // '<' ends a symbol and may start one
      {"<= <- =>", "symbol:<= symbol:<- symbol:=>"},
      {"?x $?y ? $? ?*g*", "variable:x multifield variable:y wildcard:? wildcard:$? global variable:g"},
      {"12 -3 +4 1.5 1e3 -.5 1e 1.2.3", "integer:12 integer:-3 integer:+4 float:1.5 float:1e3 float:-.5 symbol:1e symbol:1.2.3"},
      {"a|b&c~d", "symbol:a connective:| symbol:b connective:& symbol:c connective:~ symbol:d"},
      {"\"line\nbreak\" z", "string:line\nbreak symbol:z"},
      {"\"\\\\\" q", "string:\\ symbol:q"},
      {"sys\\tem", "symbol:sys\\tem"},  // a backslash outside a string is part of the symbol, not an escape
  };
  for (const auto& [text, expected] : table) {
    const ClipsLex lex = tokenizeClips(text);
    EXPECT_TRUE(lex.ok()) << text << "\n" << dump(lex.diagnostics);
    EXPECT_EQ(kinds(lex), expected) << text;
  }
}

TEST(ClipsLexer, PositionsAreLineColumnOffset) {
  const ClipsLex lex = tokenizeClips("(a\n  \"x\ny\" b)");
  ASSERT_TRUE(lex.ok());
  ASSERT_EQ(lex.tokens.size(), 5u);
  EXPECT_EQ(lex.tokens[2].line, 2);
  EXPECT_EQ(lex.tokens[2].column, 3);
  EXPECT_EQ(lex.tokens[2].offset, 5);
  EXPECT_EQ(lex.tokens[3].line, 3);  // after the string's line break
  EXPECT_EQ(lex.tokens[3].column, 4);
}

TEST(ClipsLexer, BadInputTable) {
  const std::vector<std::tuple<std::string, std::string, int, std::int64_t>> table = {
      {"(a \"open", "clips.unterminated-string", 1, 3},
      {"(a)\n(b \xff)", "clips.utf8", 2, 7},
      {"(a \xe4\xb8\xad)", "clips.non-ascii", 1, 3},
      {"(a \x01)", "clips.control-character", 1, 3},
      {"(a ?*g)", "clips.bad-variable", 1, 3},
      {"(a $?*g*)", "clips.bad-variable", 1, 3},
  };
  for (const auto& [text, code, line, offset] : table) {
    const ClipsLex lex = tokenizeClips(text, "t.clp");
    ASSERT_EQ(lex.diagnostics.size(), 1u) << text;
    EXPECT_EQ(lex.diagnostics[0].code, code) << text;
    EXPECT_EQ(lex.diagnostics[0].where.line, line) << text;
    EXPECT_EQ(lex.diagnostics[0].where.offset, offset) << text;
    EXPECT_EQ(lex.diagnostics[0].where.file, "t.clp");
  }
  // Non-ASCII is fine inside strings and comments.
  EXPECT_TRUE(tokenizeClips("; 永\n(a \"永\")").ok());
}

TEST(ClipsLexer, Limits) {
  EXPECT_EQ(tokenizeClips("(a b c)", {}, {4, 100}).diagnostics.at(0).code, "clips.too-large");
  EXPECT_EQ(tokenizeClips("(a b c)", {}, {100, 3}).diagnostics.at(0).code, "clips.too-many-tokens");
}

TEST(RulesAllowlist, CompiledShippedGridPasses) {
  const StylePackLoad yan = loadStylePack("yan", test::stylesDir());
  ASSERT_TRUE(yan.ok());
  const grids::CompileResult compiled = grids::compileToClips(yan.pack.grid);
  const RulesCheck check = checkRules(compiled.clips, "yan.clp");
  EXPECT_TRUE(check.ok()) << dump(check.diagnostics);
  EXPECT_EQ(check.templates, (std::vector<std::string>{"segment", "conclusion"}));
  EXPECT_EQ(check.rules.size(), yan.pack.grid.rows.size());
}

std::string templates() { return engine::clipsTemplates(); }

// Each row: rules appended to the contract templates -> the code and the
// line (counted in the appended text) of the first refusal.
TEST(RulesAllowlist, RefusalsNameTheConstructAndItsLine) {
  const std::string t = templates();
  const int base = int(std::count(t.begin(), t.end(), '\n'));
  const std::vector<std::tuple<std::string, std::string, int>> table = {
      {"(defrule r (segment (id ?id)) => (system \"ls\"))", "rules.forbidden-function", 1},
      {"(defrule r (segment (id ?id))\n (test (open \"f\" f)) =>)", "rules.forbidden-function", 2},
      {"(defrule r (segment (id ?id)) =>\n\n (eval (str-cat \"(sys\" \"tem ls)\")))", "rules.forbidden-function", 3},
      {"(defrule r (segment (id ?id)) => (build \"(defrule x =>)\"))", "rules.forbidden-function", 1},
      {"(defrule r (segment (id ?id)) => (funcall system ls))", "rules.forbidden-function", 1},
      {"(defrule r (segment (id ?id) (HEADX ?x&:(> (str-length \"a\") 0))) =>)", "rules.forbidden-function", 1},
      {"(defrule r (segment (id ?id)) => (assert (conclusion (segment (exit)))))", "rules.forbidden-function", 1},
      {"(defrule r (segment (id ?id)) => (printout t hi))", "rules.forbidden-function", 1},
      {"(deffunction f () 1)", "rules.forbidden-construct", 1},
      {"(defglobal ?*x* = 1)", "rules.forbidden-construct", 1},
      {"(defmodule M)", "rules.forbidden-construct", 1},
      {"(defgeneric g)", "rules.forbidden-construct", 1},
      {"(defclass C (is-a USER))", "rules.forbidden-construct", 1},
      {"(defrule r (segment (id ?id&:(> ?*g* 1))) =>)", "rules.global-variable", 1},
      {"(defrule r (segment (id ?id)) => (MAIN::assert (conclusion)))", "rules.module-name", 1},
      {"(defrule r (other (id ?id)) =>)", "rules.foreign-template", 1},
      {"(defrule r (segment (id ?id)) => (assert (initial-fact)))", "rules.foreign-template", 1},
      {"(deffacts f (intruder 1))", "rules.foreign-template", 1},
      {"(defrule r (segment (colour red)) =>)", "rules.unknown-slot", 1},
      {"(deftemplate t (slot n))\n(defrule r ?f <- (t (n ?n)) => (modify ?f (w 1)))", "rules.unknown-slot", 2},
      {"(defrule r (segment (id ?id)) => (modify ?id (INPUT A1)))", "rules.bad-form", 1},
      {"(defrule r (segment (id ?id)))", "rules.bad-form", 1},
      {"(defrule r (declare (salience (+ 1 2))) (segment) =>)", "rules.bad-form", 1},
      {"(defrule r (segment (id (+ 1 2))) =>)", "rules.bad-form", 1},
      {"(defrule r (logical (segment)) =>)", "rules.bad-form", 1},
      {"(deftemplate t (slot a (default-dynamic (gensym))))", "rules.forbidden-function", 1},
      {"stray", "rules.not-a-form", 1},
      {"(defrule r (segment) =>", "rules.unbalanced", 1},
      {"(defrule r (segment) =>))", "rules.unbalanced", 1},
  };
  for (const auto& [rules, code, line] : table) {
    const RulesCheck check = checkRules(templates() + rules, "p.clp");
    ASSERT_FALSE(check.ok()) << rules;
    const Diagnostic& d = check.diagnostics.front();
    EXPECT_EQ(d.code, code) << rules << "\n" << dump(check.diagnostics);
    EXPECT_EQ(d.where.line, base + line) << rules;
    EXPECT_EQ(d.where.file, "p.clp");
    EXPECT_GE(d.where.offset, 0);
  }
}

TEST(RulesAllowlist, NamesTheEnclosingConstruct) {
  const RulesCheck check = checkRules(templates() + "(defrule sneaky (segment (id ?id)) => (system \"ls\"))");
  ASSERT_EQ(check.diagnostics.size(), 1u);
  EXPECT_EQ(check.diagnostics[0].where.path, "defrule sneaky");
  EXPECT_NE(check.diagnostics[0].message.find("'system'"), std::string::npos);
}

TEST(RulesAllowlist, DeeplyNestedFormsAreRefusedNotRecursed) {
  std::string text = templates() + "(defrule r (segment (id ?id)) (test ";
  for (int k = 0; k < 100000; ++k) text += "(+ 1 ";
  const RulesCheck check = checkRules(text);
  ASSERT_FALSE(check.ok());
  EXPECT_EQ(check.diagnostics[0].code, "rules.too-deep");
}

// What the allowlist lets through: own templates, tests, logical CEs,
// assert / modify / retract, strings and comments that only look like calls.
TEST(RulesAllowlist, AllowedFormsPass) {
  const std::string rules =
      "(deftemplate tick (slot n (type INTEGER) (default 0)) (multislot tags))\n"
      "; (system \"ls\") in a comment is not a call\n"
      "(deffacts start (tick (n 1)))\n"
      "(defrule a \"a comment string\" (declare (salience 10))\n"
      "  ?t <- (tick (n ?n&:(and (> ?n 0) (< ?n (* 2 (abs -5)))) | 0))\n"
      "  (segment (id ?id) (INPUT A1|B1) (HEADX ?x&=(+ 0 ?x)) (BEFORE1 ~NULL))\n"
      "  (not (conclusion (segment ?id)))\n"
      "  (test (or (eq ?n 1) (neq ?n 2) (integerp ?n)))\n"
      "  =>\n"
      "  (modify ?t (n (+ ?n 1)))\n"
      "  (assert (conclusion (segment ?id) (style A1a) (rule \")(system \\\"ls\\\")(\")))\n"
      "  (retract ?t))\n";
  const RulesCheck check = checkRules(templates() + rules);
  EXPECT_TRUE(check.ok()) << dump(check.diagnostics);
  EXPECT_EQ(check.factSets, std::vector<std::string>{"start"});
}

TEST(RulesAllowlist, AllowedFunctionsAreSortedAndHarmless) {
  const auto f = allowedRuleFunctions();
  EXPECT_TRUE(std::is_sorted(f.begin(), f.end()));
  for (std::string_view bad : {"eval", "build", "system", "open", "load", "batch", "exit", "str-cat", "funcall"})
    EXPECT_FALSE(std::binary_search(f.begin(), f.end(), bad)) << bad;
}

}  // namespace
}  // namespace bifa::inference
