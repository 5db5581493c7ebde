#pragma once
// The rows of two grids compared (issue 15, `bifa pack diff`): what an
// expert reviewing a colleague's change to a pack reads first.
//
// Row ids are positions ("r<N>"), so rows are matched by content, as a text
// diff matches lines: the longest common subsequence of rows equal in every
// cell and the style is "unchanged". Between two matched rows, an old and a
// new row of the same INPUT code are paired in order as "changed" (the
// columns that differ are listed); the rest are "removed" and "added".
// A comment-only change counts as changed, with the column COMMENT.
#include "bifa/grids/grid.h"

#include <string>
#include <vector>

namespace bifa::inference {

struct CellChange {
  std::string column;  // "LENGX", "STYLE", "COMMENT"
  std::string before, after;  // the cells' text
  bool operator==(const CellChange&) const = default;
};

struct RowChange {
  std::string before, after;  // row ids in the old and the new grid
  std::vector<CellChange> cells;  // column order
  bool operator==(const RowChange&) const = default;
};

struct GridDiff {
  std::vector<std::string> removed;  // ids in the old grid, in its order
  std::vector<std::string> added;    // ids in the new grid, in its order
  std::vector<RowChange> changed;    // in the new grid's order
  std::size_t unchanged = 0;
  [[nodiscard]] bool empty() const { return removed.empty() && added.empty() && changed.empty(); }
};

// Deterministic. Above 20,000,000 row pairs (e.g. 5,000 x 4,000 rows) the
// subsequence is not searched and rows are matched by id instead.
[[nodiscard]] GridDiff diffGrids(const grids::Grid& before, const grids::Grid& after);

// One line per row ("changed r12 -> r13: LENGX <50 -> <60"), then a summary line.
[[nodiscard]] std::string formatGridDiff(const GridDiff& diff, const grids::Grid& before, const grids::Grid& after);

}  // namespace bifa::inference
