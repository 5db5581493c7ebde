#pragma once
// The .bifa schema as a list of forward migrations (docs/project-file.md).
// Step k takes a file from user_version k-1 to k; a new file runs them all
// from 0. Never edit a released step: add a new one and bump kSchemaVersion.
#include "bifa/project/project.h"

#include <array>

namespace bifa::project::detail {

struct Migration {
  int to;           // user_version after the step
  const char* sql;  // run inside the step's transaction
};

inline constexpr std::array<Migration, kSchemaVersion> kMigrations = {{
    {1, R"sql(
CREATE TABLE grids (
  id   INTEGER PRIMARY KEY,
  name TEXT NOT NULL UNIQUE
);
CREATE TABLE grid_columns (
  grid_id  INTEGER NOT NULL REFERENCES grids(id) ON DELETE CASCADE,
  position INTEGER NOT NULL,
  name     TEXT NOT NULL,
  PRIMARY KEY (grid_id, position),
  UNIQUE (grid_id, name)
);
CREATE TABLE grid_rows (
  id       INTEGER PRIMARY KEY,
  grid_id  INTEGER NOT NULL REFERENCES grids(id) ON DELETE CASCADE,
  row_key  TEXT NOT NULL CHECK (row_key <> ''),
  position INTEGER NOT NULL,
  UNIQUE (grid_id, row_key),
  UNIQUE (grid_id, id)
);
CREATE INDEX grid_rows_order ON grid_rows (grid_id, position);
CREATE TABLE cells (
  grid_id     INTEGER NOT NULL,
  row_id      INTEGER NOT NULL,
  column_name TEXT NOT NULL,
  condition   TEXT NOT NULL,
  PRIMARY KEY (row_id, column_name),
  FOREIGN KEY (grid_id, row_id) REFERENCES grid_rows (grid_id, id) ON DELETE CASCADE,
  FOREIGN KEY (grid_id, column_name) REFERENCES grid_columns (grid_id, name)
    ON DELETE CASCADE ON UPDATE CASCADE
);
CREATE INDEX cells_by_column ON cells (grid_id, column_name);
CREATE TABLE style_packs (
  id          INTEGER PRIMARY KEY,
  name        TEXT NOT NULL UNIQUE,
  description TEXT NOT NULL DEFAULT '',
  version     TEXT NOT NULL DEFAULT ''
);
CREATE TABLE characters (
  id     INTEGER PRIMARY KEY,
  label  TEXT NOT NULL UNIQUE,
  traces TEXT NOT NULL CHECK (json_valid(traces))
);
CREATE TABLE profiles (
  id         INTEGER PRIMARY KEY,
  name       TEXT NOT NULL UNIQUE,
  media_type TEXT NOT NULL DEFAULT '',
  data       BLOB NOT NULL
);
CREATE TABLE copybook_images (
  id         INTEGER PRIMARY KEY,
  name       TEXT NOT NULL UNIQUE,
  media_type TEXT NOT NULL DEFAULT '',
  data       BLOB NOT NULL
);
)sql"},
    // 1 -> 2: a grid may belong to a style pack (the pack's rule grid).
    {2, R"sql(
ALTER TABLE grids ADD COLUMN style_pack_id INTEGER REFERENCES style_packs(id) ON DELETE SET NULL;
)sql"},
    // 2 -> 3: labelled examples (issue 19): a segment (character, segment),
    // its stroke, the attributes it had when labelled, the expert's code.
    {3, R"sql(
CREATE TABLE labels (
  id          INTEGER PRIMARY KEY,
  char_label  TEXT NOT NULL CHECK (char_label <> ''),
  segment     INTEGER NOT NULL CHECK (segment >= 1),
  stroke      INTEGER NOT NULL DEFAULT 0 CHECK (stroke >= 0),
  attributes  TEXT NOT NULL CHECK (json_valid(attributes) AND json_type(attributes) = 'object'),
  style       TEXT NOT NULL CHECK (style <> ''),
  labeller    TEXT NOT NULL DEFAULT '',
  labelled_at TEXT NOT NULL DEFAULT '',
  UNIQUE (char_label, segment)
);
)sql"},
}};

}  // namespace bifa::project::detail
