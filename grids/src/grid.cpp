#include "bifa/grids/grid.h"

#include "bifa/codes/style_codes.h"

#include <algorithm>

namespace bifa::grids {

std::string_view columnName(int column) {
  if (column == kStyleColumn) return kStyleColumnName;
  return engine::kAttributeSchema[std::size_t(column)].name;
}

bool isStyleCode(std::string_view text) {
  return std::find(codes::kStyleCodes.begin(), codes::kStyleCodes.end(), text) != codes::kStyleCodes.end();
}

bool isStyleCode(std::string_view text, const codes::StyleCodeList& codes) { return codes.contains(text); }

std::vector<std::string> allStyleCodes() { return {codes::kStyleCodes.begin(), codes::kStyleCodes.end()}; }

Cell makeCell(std::string text, engine::Attr a, const CellPosition& at, Diagnostics& diagnostics) {
  ConditionParse parsed = parseCondition(text, a, at);
  Cell cell;
  cell.valid = parsed.ok();
  if (cell.valid) cell.condition = std::move(parsed.condition);
  cell.text = std::move(text);
  for (Diagnostic& d : parsed.diagnostics) diagnostics.push_back(std::move(d));
  return cell;
}

std::string rowIdFor(int n) {
  std::string out(1, 'r');
  out += std::to_string(n);
  return out;
}

}  // namespace bifa::grids
