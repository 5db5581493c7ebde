#pragma once
// Grid -> CLIPS text (issue 3, "The compiler"). The output is
//   a header comment, engine::clipsTemplates() (the contract of
//   engine/clips_contract.h), then one defrule per row, in row order:
//
//   ; r12: grid yan, row 12 -> A1a
//   (defrule yan-r12
//     (segment (id ?id) (INPUT A1) (LENGX ?LENGX&:(and (>= ?LENGX 100) (< ?LENGX 150))) (HEAD NULL))
//     =>
//     (assert (conclusion (segment ?id) (style A1a) (rule "r12"))))
//
// Relational cells (`=STRKN`) bind the other slot of the same fact and test
// in one (test (and ...)) CE after the pattern. Output is deterministic: same grid,
// same bytes.
#include "bifa/grids/grid.h"

#include <string>

namespace bifa::grids {

struct CompileOptions {
  bool includeTemplates = true;  // emit engine::clipsTemplates() first
  // The style codes a row may conclude: the pack's list (Figure 4.5 when
  // the pack declares none). A row concluding another is compile.unknown-style.
  codes::StyleCodeList codes;
};

struct CompileResult {
  std::string clips;        // empty when !ok(): nothing is emitted for a broken grid
  Diagnostics diagnostics;  // compile.invalid-cell / compile.unknown-style (errors)
  [[nodiscard]] bool ok() const { return !hasErrors(diagnostics); }
};

[[nodiscard]] CompileResult compileToClips(const Grid& grid, const CompileOptions& options = {});

// The CLIPS defrule name of a row: "<grid>-<row id>", characters outside
// [A-Za-z0-9_-] replaced by '_', prefixed with "g" if it would not start
// with a letter.
[[nodiscard]] std::string clipsRuleName(const Grid& grid, const Row& row);

}  // namespace bifa::grids
