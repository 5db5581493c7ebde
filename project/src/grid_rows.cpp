#include "bifa/project/grid_rows.h"

#include <algorithm>
#include <optional>

namespace bifa::project {

namespace {

// The grid column of `name`: 0 .. kColumnCount - 1, or kColumnCount for
// COMMENT.
std::optional<int> columnIndex(const std::string& name) {
  for (int c = 0; c < grids::kColumnCount; ++c)
    if (grids::columnName(c) == name) return c;
  if (name == grids::kCommentColumnName) return grids::kColumnCount;
  return std::nullopt;
}

}  // namespace

Grid fromGrid(const grids::Grid& g) {
  Grid out;
  out.name = g.name;
  for (int c = 0; c < grids::kColumnCount; ++c) out.columns.emplace_back(grids::columnName(c));
  const bool comments = g.commentColumn || std::any_of(g.rows.begin(), g.rows.end(),
                                                       [](const grids::Row& r) { return !r.comment.empty(); });
  if (comments) out.columns.emplace_back(grids::kCommentColumnName);
  for (const grids::Row& r : g.rows) {
    GridRow row;
    row.id = r.id;
    for (int c = 0; c < engine::kAttributeCount; ++c)
      if (!r.cells[std::size_t(c)].text.empty())
        row.cells.push_back({std::string(grids::columnName(c)), r.cells[std::size_t(c)].text});
    if (!r.style.empty()) row.cells.push_back({std::string(grids::kStyleColumnName), r.style});
    if (!r.comment.empty()) row.cells.push_back({std::string(grids::kCommentColumnName), r.comment});
    out.rows.push_back(std::move(row));
  }
  return out;
}

std::string gridCsv(const Grid& stored) {
  // The cell texts go into a grid unparsed, and exportCsv writes them as a
  // file would hold them.
  grids::Grid texts;
  texts.name = stored.name;
  texts.commentColumn =
      std::find(stored.columns.begin(), stored.columns.end(), grids::kCommentColumnName) != stored.columns.end();
  for (const GridRow& r : stored.rows) {
    grids::Row row;
    for (const Cell& cell : r.cells) {
      const std::optional<int> c = columnIndex(cell.column);
      if (!c) continue;  // reported by toGrid
      if (*c == grids::kColumnCount) row.comment = cell.condition;
      else if (*c == grids::kStyleColumn) row.style = cell.condition;
      else row.cells[std::size_t(*c)].text = cell.condition;
    }
    texts.rows.push_back(std::move(row));
  }
  return grids::exportCsv(texts);
}

grids::CsvImport toGrid(const Grid& stored, const std::string& where, const codes::StyleCodeList& codes) {
  grids::CsvImport out = grids::importCsv(gridCsv(stored), where, stored.name, codes);
  for (std::size_t i = 0; i < stored.rows.size(); ++i)
    for (const Cell& cell : stored.rows[i].cells) {
      if (columnIndex(cell.column)) continue;
      Diagnostic d;
      d.code = "project.unknown-column";
      d.message = "row " + std::to_string(i + 1) + " has a cell in column '" + cell.column +
                  "', which is not a grid column; it is not part of the grid";
      d.where.file = where;
      d.where.line = int(i) + 2;  // as in the CSV: the header is line 1
      out.diagnostics.push_back(std::move(d));
    }
  return out;
}

}  // namespace bifa::project
