#pragma once
// A repertory grid (bifa::grids) as the project file stores it (rows of
// cell texts by column name, docs/project-file.md), and back. The only
// converter between the two: the CLI, the workbench and the fuzzers use it.
#include "bifa/grids/csv.h"
#include "bifa/grids/grid.h"
#include "bifa/project/project.h"

#include <string>

namespace bifa::project {

// The grid's rows as stored rows: one cell per non-empty condition (and the
// STYLE), by canonical column name. Lossless: every cell's text is kept
// verbatim, so toGrid(fromGrid(g)).grid == g for an imported grid g.
[[nodiscard]] Grid fromGrid(const grids::Grid& grid);

// The CSV text of a stored grid, as a file of it would hold it (the
// canonical columns; a stored cell's text verbatim). toGrid parses this
// text: the line, column and offset of its diagnostics are in it.
[[nodiscard]] std::string gridCsv(const Grid& stored);

// Parses a stored grid exactly as grids::importCsv parses a file of it, so a
// stored grid gets the same diagnostics a file would; `where` is the file
// name the diagnostics give (e.g. "p.bifa:yan"). A cell whose column is not
// a grid column is not dropped silently: Error "project.unknown-column".
// `codes` are the style codes the rows may conclude (the pack's list;
// Figure 4.5 by default).
[[nodiscard]] grids::CsvImport toGrid(const Grid& stored, const std::string& where,
                                      const codes::StyleCodeList& codes = {});

}  // namespace bifa::project
