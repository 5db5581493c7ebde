#pragma once
// The reference evaluator: a plain interpreter of a grid's semantics, the
// yardstick the compiled CLIPS rules are checked against (issue 3).
//
// Semantics. A row matches a segment when every cell's condition holds for
// that segment's attributes (INPUT included; a don't-care cell always holds;
// a cell that failed to parse never holds). Numeric cells compare the
// segment's value exactly; `=STRKN` compares it with the same segment's STRKN.
// Touch cells: "B1T" = touches a B1 on its tail part, a bare "B1" = touches a
// B1 on any part, NULL = touches nothing. Neighbour cells: a code or NULL (no
// such neighbour). "!X" negates X. Rows are independent: every matching row
// counts, in row order (the seed wants exactly one per segment, §2.3).
#include "bifa/grids/grid.h"

#include <optional>
#include <string>
#include <vector>

namespace bifa::grids {

struct SegmentMatch {
  std::vector<int> rows;             // 0-based indices of matching rows, in row order
  std::vector<std::string> ruleIds;  // their Row::id, same order
  std::vector<std::string> styles;   // their distinct styles, in order of first match
  // The one style when exactly one is concluded, else nullopt (none or a conflict).
  [[nodiscard]] std::optional<std::string> style() const {
    return styles.size() == 1 ? std::optional<std::string>(styles[0]) : std::nullopt;
  }
};

[[nodiscard]] bool rowMatches(const Row& row, const engine::SegmentAttributes& segment);

// One SegmentMatch per segment, in input order.
[[nodiscard]] std::vector<SegmentMatch> evaluate(const Grid& grid, const std::vector<engine::SegmentAttributes>& segments);

// Explanation of one cell of a row for one segment.
struct CellExplanation {
  engine::Attr attribute = engine::Attr::INPUT;
  std::string condition;  // the cell text as written, trimmed; "" = don't care
  std::string value;      // the segment's value: "123.5", "B1T", "NULL"
  // For relational cells, the values of the other attributes, e.g. "STRKN=5".
  std::string related;
  bool dontCare = true;
  bool holds = true;
};

struct RowExplanation {
  std::string ruleId;
  std::string style;
  bool matches = false;
  std::vector<CellExplanation> cells;  // every non-don't-care cell, in column order
};

// Per cell of `row`, its condition and the value that met (or failed) it.
RowExplanation explain(const Row& row, const engine::SegmentAttributes& segment);

// A near miss: a row of the same INPUT that did not match.
struct NearMiss {
  int row = 0;  // 0-based row index
  std::string ruleId;
  std::string style;
  CellExplanation firstFailure;  // the first failing cell in column order
  // For a numeric cell: how far the value is from satisfying the condition, in
  // the attribute's unit (0 = on a strict boundary). For a conjunction this is
  // the largest single-atom distance (exact for intervals), for `or` the
  // smallest over alternatives. nullopt for symbolic cells.
  std::optional<double> distance;
  int failingCells = 0;  // how many cells fail in total
};

// The rows whose INPUT cell holds for `segment` but that do not match, in row order.
[[nodiscard]] std::vector<NearMiss> whyNot(const Grid& grid, const engine::SegmentAttributes& segment);

// Distance from `segment`'s value to the set where the numeric condition holds
// (0 if it holds). nullopt for non-numeric columns or invalid cells.
[[nodiscard]] std::optional<double> numericDistance(const Condition& condition, engine::Attr column,
                                      const engine::SegmentAttributes& segment);

}  // namespace bifa::grids
