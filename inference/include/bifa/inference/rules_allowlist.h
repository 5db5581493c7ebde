#pragma once
// The static check of a pack's rules.clp (issue 15, `bifa pack verify`):
// the text is tokenized (clips_lexer.h) and parsed into nested forms, and
// every form must be on a short allowlist. This is the first wall; the
// rule session's sandbox (engine/rule_session.h) is the second.
//
// Allowed, and nothing else:
//   constructs   deftemplate, defrule, deffacts
//   deftemplate  (slot|multislot NAME (type ...) (default ...) (default-dynamic ...)
//                 (allowed-* ...) (range ...) (cardinality ...))
//   defrule      NAME ["comment"] [(declare (salience INTEGER))] CE... => ACTION...
//   CEs          patterns on the pack's own templates (slot constraints with
//                literals, variables, & | ~, :(expr) and =(expr)), ?f <- pattern,
//                (test expr), and not / and / or / exists over those
//   actions      (assert (own-template (slot value)...)...), (modify ?f (slot value)...),
//                (retract ?f...)
//   deffacts     NAME ["comment"] (own-template (slot value)...)...
//   functions    comparison  eq neq = <> < > <= >=
//                boolean     and or not
//                arithmetic  + - * / div mod abs min max integer float
//                type tests  numberp integerp floatp symbolp stringp lexemep evenp oddp
//   values       literals, ?x, $?x, ?, $?, and calls of the functions above
// Refused, with the construct or call and its line: every other construct
// (deffunction, defglobal, defmodule, defgeneric, defclass, ...), every other
// function (system, open, load, batch, eval, build, str-cat, funcall, exit, ...),
// global variables ?*x*, module-qualified names (A::b), a template the pack
// does not define, a slot its template lacks.
#include "bifa/geometry/diagnostic.h"
#include "bifa/inference/clips_lexer.h"

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace bifa::inference {

struct RulesCheck {
  std::vector<std::string> templates;  // deftemplate names, in order
  std::vector<std::string> rules;      // defrule names, in order
  std::vector<std::string> factSets;   // deffacts names, in order
  // Errors (nothing here may be loaded) with file, line, column, offset and
  // the enclosing construct as path ("defrule yan-r3"):
  //   clips.*                       the tokenizer's (clips_lexer.h)
  //   rules.unbalanced              a '(' never closed or a ')' never opened
  //   rules.too-deep                forms nested deeper than 128
  //   rules.not-a-form              text outside any construct
  //   rules.forbidden-construct     a construct not on the list
  //   rules.forbidden-function      a call of a function not on the list, or an
  //                                 action other than assert, modify, retract
  //   rules.global-variable         a ?*global* variable
  //   rules.module-name             a module-qualified symbol (MAIN::x)
  //   rules.foreign-template        a pattern, assert or fact of a template the text does not define
  //   rules.unknown-slot            a slot its template does not have
  //   rules.bad-form                a form whose shape is not what the construct allows
  Diagnostics diagnostics;
  [[nodiscard]] bool ok() const { return !hasErrors(diagnostics); }
};

// Never throws (std::bad_alloc aside), never prints. Reports every refused
// form, not only the first.
[[nodiscard]] RulesCheck checkRules(std::string_view text, const std::string& file = {});

// The functions a pack's rules may call, sorted (docs/style-pack.md).
[[nodiscard]] std::span<const std::string_view> allowedRuleFunctions();

}  // namespace bifa::inference
