#pragma once
// A repertory grid (seed 000 §2.3, Appendix): columns are the attributes of
// engine::kAttributeSchema (INPUT ... NEXT2) plus the conclusion STYLE; rows
// are rules. Columns are derived from the schema, never listed by hand.
#include "bifa/codes/style_code_list.h"
#include "bifa/grids/condition.h"

#include <array>
#include <string>
#include <string_view>
#include <vector>

namespace bifa::grids {

inline constexpr int kColumnCount = engine::kAttributeCount + 1;  // attributes + STYLE
inline constexpr int kStyleColumn = engine::kAttributeCount;      // 0-based index of STYLE
inline constexpr std::string_view kStyleColumnName = "STYLE";
// An optional last CSV column after STYLE: the expert's note on a row. It
// is free text, never a condition; the compiler writes it as a CLIPS
// comment above the row's rule.
inline constexpr std::string_view kCommentColumnName = "COMMENT";

// Name of a 0-based column: the schema's names, then "STYLE".
// Precondition: 0 <= column < kColumnCount.
std::string_view columnName(int column);

// The style codes a grid may conclude are its pack's list
// (codes::StyleCodeList, bifa/codes/style_code_list.h); a pack that
// declares none has seed Figure 4.5's (the one table,
// bifa/codes/style_codes.h), which the overloads without a list use.
// True for "A1a" ... "H1b" exactly as listed in Figure 4.5 (case-sensitive).
[[nodiscard]] bool isStyleCode(std::string_view text);
// True for a code of `codes` (case-sensitive).
[[nodiscard]] bool isStyleCode(std::string_view text, const codes::StyleCodeList& codes);
// All style codes of Figure 4.5 in table order (A1a, A1b, ..., H1b).
[[nodiscard]] std::vector<std::string> allStyleCodes();

// One cell: the text as written (kept verbatim for byte-exact export) and its
// parsed condition. `valid` is false when the text did not parse; such a cell
// never holds.
struct Cell {
  std::string text;
  Condition condition;
  bool valid = true;
  bool operator==(const Cell&) const = default;
};

// One rule. `id` is "r<N>", N the 1-based data-row number in the grid (the
// CSV header is row 0), assigned on import; stable as long as rows are not
// reordered. `style` is the conclusion, a style code such as "A1a".
struct Row {
  std::string id;
  std::array<Cell, engine::kAttributeCount> cells;  // indexed by engine::Attr
  std::string style;
  std::string comment;  // the COMMENT column; "" when none
  const Cell& cell(engine::Attr a) const { return cells[std::size_t(a)]; }
  Cell& cell(engine::Attr a) { return cells[std::size_t(a)]; }
  bool operator==(const Row&) const = default;
};

struct Grid {
  std::string name;        // e.g. "yan"; used to name compiled rules
  std::vector<Row> rows;   // rule order = row order
  // The CSV has a COMMENT column (kept so that a file whose comments are
  // all empty still round-trips byte for byte). exportCsv writes the column
  // when this is set or any row has a comment.
  bool commentColumn = false;
  bool operator==(const Grid&) const = default;
};

// Builds a cell by parsing `text` for column `a`; appends the parser's
// diagnostics to `diagnostics`.
Cell makeCell(std::string text, engine::Attr a, const CellPosition& at, Diagnostics& diagnostics);

// The row id for 1-based data row `n`: "r<n>".
[[nodiscard]] std::string rowIdFor(int n);

}  // namespace bifa::grids
