#pragma once
// The condition language of a repertory-grid cell (seed 000 §2.3, Appendix).
// Grammar: docs/condition-language.md. One cell holds one Condition over the
// cell's own column (an attribute of kAttributeSchema).
//
//   ""  "-"                      don't care
//   ">=100 <150"  "<=80"        numeric comparisons; juxtaposition = and
//   "=1" "=STRKN" "!=1 !=STRKN"  (in)equality with a number or another
//                                numeric attribute of the same segment
//   ">=250 or <150"              `or` joins alternatives (and binds tighter)
//   "B1B or B1T or C1H"          code sets
//   "!A1T" "!NULL" "!C1 !C2"     negation, conjunction of negations
//   "NULL"                       absent touch / neighbour
//
// Value types only; parsing never throws and never crashes on any input.
#include "bifa/engine/attributes.h"
#include "bifa/engine/codes.h"
#include "bifa/geometry/diagnostic.h"

#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace bifa::grids {

enum class CompareOp : std::uint8_t { Less, LessEqual, Greater, GreaterEqual, Equal, NotEqual };
// "<", "<=", ">", ">=", "=", "!=".
std::string_view toString(CompareOp op);
// Does `lhs op rhs` hold? Exact double comparison (attribute values are exact).
[[nodiscard]] bool compare(double lhs, CompareOp op, double rhs);

// A comparison of a Real/Integer column's value with a number or with another
// numeric attribute of the same segment (`=STRKN`).
struct Comparison {
  CompareOp op = CompareOp::Equal;
  double number = 0;                      // the right-hand side when `attribute` is empty
  std::optional<engine::Attr> attribute;  // the right-hand side attribute, if relational
  bool operator==(const Comparison&) const = default;
};

// A symbolic term of a Code / Touch / Neighbour column.
//   isNull: NULL (no touch / no neighbour). Otherwise `code`, and for Touch
//   columns optionally `part`: "B1T" = code B1 part T; a bare "B1" in a Touch
//   column matches any part (H, B or T) of a B1.
struct SymbolTerm {
  bool negated = false;
  bool isNull = false;
  engine::SegmentCode code = engine::SegmentCode::A1;
  std::optional<engine::Part> part;
  bool operator==(const SymbolTerm&) const = default;
};

// One atom plus its byte span [offset, offset+length) in the cell text.
struct Atom {
  std::variant<Comparison, SymbolTerm> term;
  int offset = 0;
  int length = 0;
  bool operator==(const Atom&) const = default;
};

// All atoms must hold.
struct Conjunction {
  std::vector<Atom> atoms;
  bool operator==(const Conjunction&) const = default;
};

// At least one alternative must hold. No alternatives = don't care (always true).
struct Condition {
  std::vector<Conjunction> alternatives;
  [[nodiscard]] bool isDontCare() const { return alternatives.empty(); }
  bool operator==(const Condition&) const = default;
};

// Where a cell sits, for diagnostics. 1-based; -1 = unknown.
struct CellPosition {
  int row = -1;         // grid row (data row, header excluded)
  int column = -1;      // grid column (INPUT = 1 ... NEXT2 = 17, STYLE = 18)
  std::string rowId;    // e.g. "r12"; empty if unknown
};

struct ConditionParse {
  Condition condition;      // meaningful only when ok()
  Diagnostics diagnostics;  // see below
  [[nodiscard]] bool ok() const { return !hasErrors(diagnostics); }
};

// Parses `text` as a condition of column `column`.
// Diagnostics: where.line = grid row, where.column = grid column, where.offset =
// 0-based byte offset of the offending token inside `text`, where.path =
// "<rowId>.<COLUMN>[<offset>]". Messages of syntax errors read
// "expected <token>, found <token>". Codes (errors, unless marked):
//   condition.syntax            wrong token (message names the expected token)
//   condition.unknown-attribute `=FOO`
//   condition.attribute-type    `=HEAD` in a numeric column (operand not numeric)
//   condition.out-of-domain     number outside kAttributeSchema [min, max]
//   condition.not-integer       non-integer number in an Integer column (warning)
//   condition.unknown-code      not a SegmentCode (or code+part in Touch columns)
//   condition.part-not-allowed  `B1T` outside a Touch column
//   condition.null-not-allowed  `NULL` in the INPUT column
//   condition.bad-character     a byte outside printable ASCII
// On error the returned condition is unspecified (use ok()).
[[nodiscard]] ConditionParse parseCondition(std::string_view text, engine::Attr column, const CellPosition& at = {});

// Canonical text of a condition: atoms separated by one space, alternatives by
// " or ", numbers in shortest round-trip form, "" for don't care.
// parseCondition(toText(c), col).condition equals c up to atom offsets.
[[nodiscard]] std::string toText(const Condition& condition);

// Does the condition hold for `segment`'s value of `column`?
[[nodiscard]] bool holds(const Condition& condition, engine::Attr column, const engine::SegmentAttributes& segment);

}  // namespace bifa::grids
