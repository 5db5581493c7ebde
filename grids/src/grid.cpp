#include "bifa/grids/grid.h"

namespace bifa::grids {

std::string_view columnName(int column) {
  if (column == kStyleColumn) return kStyleColumnName;
  return engine::kAttributeSchema[std::size_t(column)].name;
}

bool isStyleCode(std::string_view text) {
  if (text.size() != 3) return false;
  const auto code = engine::parseSegmentCode(text.substr(0, 2));
  if (!code) return false;
  for (const StyleFamily& f : kStyleFamilies)
    if (f.code == *code) return text[2] >= 'a' && text[2] <= f.last;
  return false;
}

std::vector<std::string> allStyleCodes() {
  std::vector<std::string> out;
  for (const StyleFamily& f : kStyleFamilies)
    for (char c = 'a'; c <= f.last; ++c) out.push_back(std::string(engine::name(f.code)) + c);
  return out;
}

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
