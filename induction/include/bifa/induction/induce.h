#pragma once
// Induction of repertory-grid rows from labelled examples (issue 19). The
// seed built its Yan grid by eliciting rows from an expert (seed 000 §2.3,
// the Appendix); here the expert gives examples and Bifa proposes the rows.
//
// Algorithm (docs/induction.md): per INPUT code, a CART decision tree
// (Breiman et al. 1984) grown to purity with the Gini criterion, then
// cost-complexity pruned; each leaf becomes one row. Numeric splits are
// `< t` / `>= t` with t between the two nearest examples, snapped to the
// roundest number in that gap (an expert edits what they can read).
// Symbol splits are value sets (HEAD in {B1H, F5H}); values no example had
// go with the complement, so the explicit set is the one the labels saw.
// Because a tree partitions the whole domain, the rows of one INPUT are
// mutually exclusive and cover every point by construction; induce() still
// checks the grid with validation::validateGrid and reports any finding.
//
// Everything here is deterministic: same examples (same order), same grid.
#include "bifa/grids/grid.h"
#include "bifa/induction/labels.h"
#include "bifa/validation/validate.h"

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace bifa::induction {

struct InductionOptions {
  // Cost-complexity pruning: a subtree is kept only when it saves more than
  // `leafCost` training errors per row it adds. 3 = a row must be right about
  // more than three examples its parent got wrong, so a few mislabelled
  // examples (a tired expert) never get a row of their own. Chosen on a
  // holdout inside TRAIN (`bifa eval induce --split holdout`, docs/induction.md):
  // 1 gave 1.30x the Yan grid's cells there, 2 and 3 were within the size
  // goal at the same agreement (99.85%, 99.83%), and 3 leaves room for the
  // larger full TRAIN.
  double leafCost = 3.0;
  // With few examples each one is precious: below `fullPruningAt` examples
  // (all INPUT codes together) the cost shrinks in proportion, so 100 labels
  // prune at 0.03 and a row right about one example its parent got wrong is
  // kept. 0 = always the full leafCost.
  std::size_t fullPruningAt = 10'000;
  int maxDepth = 32;               // a guard; real trees are far shallower
  bool snapThresholds = true;      // false: the plain midpoint between examples
  std::optional<engine::SegmentCode> input;  // only this INPUT code's examples
  std::string gridName = "induced";
  bool explain = true;             // nearest counter-examples (RowReport)
};

// One node of a decision tree. A value type; node 0 is the root.
struct TreeNode {
  int feature = -1;           // -1 = leaf; else the attribute engine::Attr(feature + 1)
  double threshold = 0;       // numeric split: left `< threshold`, right `>= threshold`
  std::uint64_t leftSet = 0;  // symbol split: bit v = value v goes left (validator encoding)
  std::uint64_t seen = 0;     // symbol split: the values its examples had
  double below = 0, above = 0;  // numeric split: nearest example values below / at-or-above threshold
  int left = -1, right = -1;
  std::string style;          // majority style of its examples (ties: the first in code order)
  int examples = 0, errors = 0;
  int row = -1;               // a leaf's 0-based row in Induction::grid
};

struct DecisionTree {
  engine::SegmentCode input = engine::SegmentCode::A1;
  std::vector<TreeNode> nodes;
  // The leaf a segment falls in (a node index); the segment's INPUT is not checked.
  [[nodiscard]] int leafOf(const engine::SegmentAttributes& segment) const;
};

// How far one threshold of a row can move before an example crosses it:
// anywhere in (below, above] separates the same training examples.
struct Slack {
  engine::Attr attribute = engine::Attr::HEADX;
  bool upper = false;  // the row's `< threshold` (else its `>= threshold`)
  double threshold = 0, below = 0, above = 0;
};

// Why a proposed row is what it is.
struct RowReport {
  std::vector<std::size_t> covered;  // examples inside the row, ascending
  std::size_t agreeing = 0;          // of those, labelled with the row's style
  std::optional<std::size_t> nearestCounter;  // nearest example of another style outside the row
  double counterDistance = 0;        // its distance: sum of range-normalised numeric gaps + 1 per symbol cell
  std::vector<Slack> slack;          // one per threshold, in column order
};

struct Induction {
  grids::Grid grid;                    // the proposal, rows r1..rN, INPUT code order
  std::vector<DecisionTree> trees;     // one per INPUT code with examples, code order
  std::vector<RowReport> rows;         // parallel to grid.rows
  std::vector<std::size_t> suspicious; // examples the grid contradicts (label != row style), ascending
  validation::ValidationReport validation;  // validateGrid(grid): 0 overlaps and 0 gaps expected
  Diagnostics diagnostics;             // induction.* (see induce)
  [[nodiscard]] bool ok() const { return !hasErrors(diagnostics); }
  // The tree's own answer for a segment (nullopt: no tree for its INPUT).
  [[nodiscard]] std::optional<std::string> predict(const engine::SegmentAttributes& segment) const;
};

// Induces rows from `examples`. Diagnostics:
//   induction.no-examples   nothing to learn from (Error; empty grid)
//   induction.contradiction identical attributes, two styles (Error, one per
//                           group; the grid is still built, by majority, and
//                           those examples are suspicious)
//   induction.validation    the validator found an overlap or gap (Error:
//                           a bug, the tree makes neither)
//   induction.suspicious    Info: how many labels the grid contradicts
// The examples' labels and lines are for reports only.
[[nodiscard]] Induction induce(const std::vector<Example>& examples, const InductionOptions& options = {});

// Per row: its conditions, examples covered, nearest counter-example and the
// slack of each threshold. Human-readable, stable; `maxRows` = 0: all.
[[nodiscard]] std::string formatExplanation(const Induction& induction, const std::vector<Example>& examples,
                                            std::size_t maxRows = 0);

// Counts the non-don't-care cells of a grid (INPUT included): the size
// measure `bifa eval induce` compares with the Yan grid's.
[[nodiscard]] std::size_t cellCount(const grids::Grid& grid);

// Active learning (issue 19, `--ask`): which unlabelled segments would most
// change the proposal if labelled. Scores, highest first:
//   a segment whose INPUT has no rows (a gap);
//   a symbol value no example at that split had (the tree's side is a guess);
//   a value inside a threshold's slack (below, above): the label moves the
//   threshold; wider slack scores higher, and of one slack the segment
//   nearest its middle is asked (bisection);
//   rows covering many pool segments per example: a random member (explore).
// At most one pick per slack, unseen value or row per round; the rest of `n`
// by score. `seed` drives the exploration picks. Ties: pool order.
struct AskPick {
  std::size_t index = 0;  // into the pool
  double score = 0;
  std::string reason;     // e.g. "LENGX 149.2 inside r4's slack (148, 151.7]"
};
[[nodiscard]] std::vector<AskPick> ask(const Induction& induction, const std::vector<engine::SegmentAttributes>& pool,
                                       std::size_t n, std::uint64_t seed = 1);

// Merge with an expert grid (`--with grid.csv`): the expert's rows are kept
// as they are; rows are induced from all examples of the INPUT codes where the
// grid is wrong or silent, those it gets right relabelled kExpertKept, and
// only the rows that would fix one of the others are proposed, appended
// after the expert's rows.
inline constexpr std::string_view kExpertKept = "(expert)";
struct MergeResult {
  grids::Grid grid;                   // expert rows, then the proposals (ids renumbered r1..rN)
  std::vector<int> proposed;          // 0-based rows of `grid` that are proposals
  std::vector<std::size_t> wrong;     // examples the expert grid styles otherwise
  std::vector<std::size_t> uncovered; // examples no expert row (or several conflicting) covers
  std::vector<validation::Finding> findings;  // validateGrid(grid) findings that involve a proposal
  Induction induction;                // the induction the proposals come from; its rows styled
                                      // kExpertKept mark where the expert's rows are right
};
[[nodiscard]] MergeResult mergeWithGrid(const grids::Grid& expert, const std::vector<Example>& examples,
                                        const InductionOptions& options = {});

}  // namespace bifa::induction
