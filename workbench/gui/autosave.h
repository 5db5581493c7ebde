#pragma once
// Autosave of the grid being edited, so that an internal error or a crash
// loses no edit: the grid as canonical CSV (grids::exportCsv), written
// atomically (QSaveFile: a temporary file renamed over the old one).
#include "bifa/grids/grid.h"

#include <QString>

namespace bifa::workbench {

// "<dir>/<name>.autosave.csv", where `name` is the grid's name with any
// character outside [A-Za-z0-9_-] replaced by '_' ("grid" when empty).
QString autosavePath(const QString& dir, const grids::Grid& grid);

// Writes the grid to autosavePath(dir, grid), creating `dir` if needed.
// Returns the path written, or an empty string with `error` set; a failed
// write leaves the previous autosave as it was.
QString writeAutosave(const QString& dir, const grids::Grid& grid, QString* error = nullptr);

}  // namespace bifa::workbench
