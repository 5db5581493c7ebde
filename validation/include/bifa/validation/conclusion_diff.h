#pragma once
// Where two grids conclude differently (issue 15, `bifa pack diff`): the
// regions of attribute space whose conclusion changed, computed exactly with
// the validation engine. Per INPUT group the old and the new grid's rows go
// into one table over the validator's domain (validate.h: gridColumns), and
// partitionTable (table.h) cuts it until every cell has one set of old rows
// and one set of new rows applying at each of its points. A cell changes
// when the old styles there differ from the new ones; neighbouring cells
// with the same change merge into boxes.
//
// A point's conclusion is the set of distinct styles of the rows matching it,
// as the reference evaluator (grids/evaluator.h) has it: empty is a gap,
// two or more a conflict. So a change from {A1a} to {A1a, A1b} (a new
// overlap) or to {} (a new gap) is a change too.
//
// Each change's witness is a concrete segment in its box, checked with the
// reference evaluator on both grids. Where a row has a relational atom on a
// Real column (HEADX `<TAILX`; validate.h reads it as true), the box may be
// larger than the truth: such changes are marked `approximate`, and one
// whose witness the evaluator does not confirm is `unconfirmed`.
#include "bifa/engine/attributes.h"
#include "bifa/geometry/diagnostic.h"
#include "bifa/grids/grid.h"
#include "bifa/validation/table.h"
#include "bifa/validation/validate.h"

#include <string>
#include <vector>

namespace bifa::validation {

struct ConclusionChange {
  engine::SegmentCode group = engine::SegmentCode::A1;  // the INPUT group
  std::vector<std::string> before, after;  // the styles concluded in the box, sorted; empty = no style
  std::vector<std::string> beforeRows, afterRows;  // Row::id of the rows matching at the witness, row order
  Box region;                        // group-table space (gridColumns)
  std::string regionText;            // e.g. "LENGX (100..120] HEAD {NULL}"
  engine::SegmentAttributes witness;  // a segment in `region`, INPUT = group
  bool approximate = false;  // a row of the box has an approximated relational atom
  bool unconfirmed = false;  // the reference evaluator does not give `before` / `after` at the witness
};

struct ConclusionDiff {
  // By group, then by (before, after), then by witness. At most one change
  // per region box; a (before, after) pair may take several boxes.
  std::vector<ConclusionChange> changes;
  bool truncated = false;  // a group hit the region cap: the list is incomplete
  // Info validation.approximated (rows with relational atoms on Real
  // columns, per grid); Warning validation.diff-truncated.
  Diagnostics diagnostics;
};

struct DiffOptions {
  ValidationOptions validation;   // the domain (NTH <= STRKN)
  std::size_t maxRegions = 20000;  // per group
};

[[nodiscard]] ConclusionDiff diffConclusions(const grids::Grid& before, const grids::Grid& after,
                                             const DiffOptions& options = {});

// The same change seen on real segments: which of `vectors` conclude
// otherwise under `after` (reference evaluator), counted per pair of
// conclusions (conclusionText of each side).
struct CorpusChange {
  std::string before, after;  // conclusionText: "A1a", "(none)", "A1a|A1b"
  std::size_t segments = 0;
};
struct CorpusDiff {
  std::size_t segments = 0;            // vectors looked at
  std::vector<CorpusChange> pairs;     // by segments, descending; ties by (before, after)
  std::vector<std::size_t> changed;    // indices into `vectors` whose conclusion changed, ascending
  std::vector<std::string> before, after;  // per changed vector, its two conclusions (conclusionText)
};
[[nodiscard]] CorpusDiff diffOnCorpus(const grids::Grid& before, const grids::Grid& after,
                                      const std::vector<LabeledVector>& vectors);

// "{A1a}" -> "A1a", "{}" -> "(none)", "{A1a, A1b}" -> "A1a|A1b".
[[nodiscard]] std::string conclusionText(const std::vector<std::string>& styles);

}  // namespace bifa::validation
