#pragma once
// The .bifa project file (issue 3, "The project file"): one SQLite file that
// holds repertory grids (as raw cell text), style packs' metadata, traced
// characters, labelled examples (issue 19), and blobs for profiles and
// copybook images. Schema, versions
// and durability are described in docs/project-file.md.
//
// Failure contract: a file that is not SQLite, is corrupt, belongs to another
// application, or comes from a newer Bifa (PRAGMA user_version above
// kSchemaVersion) is refused by open() with an Error diagnostic naming the
// path, and nothing is written to it. Every edit is atomic: on failure (or
// without commit, for Transaction) the file is left as it was.
//
// Threads: a Project is one SQLite connection; use it from one thread at a
// time. Qt-free; no SQLite type appears in this header.
#include "bifa/geometry/diagnostic.h"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace bifa::project {

// The schema version this build writes. Older files are migrated forward on
// open (in one transaction per step); newer ones are refused.
inline constexpr int kSchemaVersion = 3;
// PRAGMA application_id of every .bifa file: "BIFA" in ASCII.
inline constexpr std::int32_t kApplicationId = 0x42494641;

// One cell: the raw condition text of the condition language, unparsed.
struct Cell {
  std::string column;     // a grid column name, e.g. "HEADX" or "STYLE"
  std::string condition;  // e.g. ">=100 <150"; empty = don't care
  bool operator==(const Cell&) const = default;
};

// A grid row (a rule). Its position in Grid::rows is its order.
struct GridRow {
  std::string id;            // stable across edits and reordering; unique in its grid
  std::vector<Cell> cells;   // only the columns that have a cell, any order on input;
                             // read back in the grid's column order
  bool operator==(const GridRow&) const = default;
};

struct Grid {
  std::string name;                  // unique in the project
  std::vector<std::string> columns;  // in order; unique
  std::vector<GridRow> rows;         // in order
  std::string stylePack;             // owning style pack's name, or empty (schema 2)
  bool operator==(const Grid&) const = default;
};

// A style pack as the project file records it (name, description,
// version); the pack's rules and brush are inference::RulePack and
// brush::ProfileSet.
struct StoredPack {
  std::string name;  // unique
  std::string description;
  std::string version;
  bool operator==(const StoredPack&) const = default;
};

// A traced character: `traces` is a complete "bifa-traces/1" JSON document
// holding this one character (engine::parseTraces reads it back). The
// project checks only that it is a JSON object; its content is the caller's.
struct TracedCharacter {
  std::string label;   // unique; opaque to the project
  std::string traces;  // JSON text
  bool operator==(const TracedCharacter&) const = default;
};

// A labelled example (issue 19, "Labelled examples"): one segment of a
// character, the attributes phase 1 gave it when it was labelled (a
// snapshot: a later phase-1 model does not change what the expert saw), and
// the expert's style code. The key is (character, segment): labelling a
// segment again replaces its label. The project checks only the shape
// (non-empty character and style, segment >= 1, stroke >= 0, attributes a
// JSON object); the attributes' meaning belongs to bifa::induction
// (induction::attributesJson / attributesFromJson, schema 3).
struct StoredLabel {
  std::string character;   // the character's text ("永") or a traced character's label
  int segment = 1;         // 1-based segment in the character's writing order
  int stroke = 0;          // 1-based stroke; 0 = unknown
  std::string attributes = "{}";  // JSON object: attribute name -> value
  std::string style;       // the style code, e.g. "A1a"
  std::string labeller;    // who labelled it; optional
  std::string labelledAt;  // when (ISO 8601, UTC); optional
  bool operator==(const StoredLabel&) const = default;
};

// A named binary: a style profile or a copybook image.
struct Blob {
  std::string name;  // unique within its kind
  std::string mediaType;  // e.g. "image/png", "application/json"
  std::vector<std::uint8_t> data;
  bool operator==(const Blob&) const = default;
};
enum class BlobKind : std::uint8_t { Profile, CopybookImage };

enum class OpenMode : std::uint8_t {
  OpenOrCreate,  // create an empty project if the file does not exist (or is empty)
  OpenExisting,  // the file must exist
  ReadOnly,      // existing file, never written; one that needs migrating is refused
};

// No member throws (std::bad_alloc aside) or prints: SQLite's errors and
// damaged files come back as diagnostics.
class Project {
 public:
  // Opens (and if needed creates or migrates) the project at `path`;
  // ":memory:" gives a private in-memory project. On failure returns nullopt
  // and appends Error diagnostics whose `where.file` is `path`, codes:
  //   project.not-sqlite    the file does not start with the SQLite header
  //   project.corrupt       SQLite refuses it or PRAGMA quick_check fails
  //   project.not-bifa      a SQLite file of another application
  //   project.newer-version user_version above kSchemaVersion
  //   project.old-version   ReadOnly open of a file that needs migration
  //   project.io            cannot open, lock or write
  [[nodiscard]] static std::optional<Project> open(const std::string& path, Diagnostics& diagnostics,
                                     OpenMode mode = OpenMode::OpenOrCreate);

  // Closing never fails visibly: every edit was committed or rolled back already.
  // A moved-from Project may only be destroyed or assigned to.
  ~Project();
  Project(Project&&) noexcept;
  Project& operator=(Project&&) noexcept;
  Project(const Project&) = delete;
  Project& operator=(const Project&) = delete;

  const std::string& path() const;
  [[nodiscard]] int schemaVersion() const;  // kSchemaVersion once open() succeeded
  // PRAGMA integrity_check; false with a "project.corrupt" diagnostic per problem.
  [[nodiscard]] bool integrityCheck(Diagnostics& diagnostics) const;

  // --- grids. Writes return false with diagnostics and change nothing on failure.
  [[nodiscard]] std::vector<std::string> gridNames() const;  // sorted
  std::optional<Grid> grid(std::string_view name, Diagnostics& diagnostics) const;
  // Inserts or replaces the whole grid named grid.name. Rows keep their ids;
  // cells must name a column of the grid; row ids must be unique and non-empty.
  [[nodiscard]] bool saveGrid(const Grid& grid, Diagnostics& diagnostics);
  bool removeGrid(std::string_view name, Diagnostics& diagnostics);
  // Sets (or, with empty text, clears) one cell. The row and column must exist.
  [[nodiscard]] bool setCell(std::string_view grid, std::string_view rowId, std::string_view column,
               std::string_view condition, Diagnostics& diagnostics);
  // Inserts `row` before index `position` (clamped to [0, rows]).
  [[nodiscard]] bool insertRow(std::string_view grid, int position, const GridRow& row, Diagnostics& diagnostics);
  bool removeRow(std::string_view grid, std::string_view rowId, Diagnostics& diagnostics);

  // --- style packs
  [[nodiscard]] std::vector<StoredPack> stylePacks() const;  // sorted by name
  bool saveStylePack(const StoredPack& pack, Diagnostics& diagnostics);  // insert or replace
  // Grids owned by the pack keep existing with an empty stylePack.
  [[nodiscard]] bool removeStylePack(std::string_view name, Diagnostics& diagnostics);

  // --- traced characters
  [[nodiscard]] std::vector<std::string> characterLabels() const;  // sorted
  std::optional<TracedCharacter> character(std::string_view label) const;
  [[nodiscard]] bool saveCharacter(const TracedCharacter& character, Diagnostics& diagnostics);
  bool removeCharacter(std::string_view label, Diagnostics& diagnostics);

  // --- labelled examples (schema 3)
  [[nodiscard]] std::vector<StoredLabel> labels() const;  // sorted by character, then segment
  [[nodiscard]] std::size_t labelCount() const;
  std::optional<StoredLabel> label(std::string_view character, int segment) const;
  // Inserts, or replaces the label of the same (character, segment).
  // project.invalid for a label of the wrong shape (see StoredLabel).
  [[nodiscard]] bool saveLabel(const StoredLabel& label, Diagnostics& diagnostics);
  // project.unknown-label when the segment has no label.
  bool removeLabel(std::string_view character, int segment, Diagnostics& diagnostics);
  // Replaces every label with `labels` in one transaction (an import); a
  // duplicate key or a label of the wrong shape refuses the whole set.
  [[nodiscard]] bool replaceLabels(const std::vector<StoredLabel>& labels, Diagnostics& diagnostics);

  // --- blobs (profiles, copybook images)
  [[nodiscard]] std::vector<std::string> blobNames(BlobKind kind) const;  // sorted
  std::optional<Blob> blob(BlobKind kind, std::string_view name) const;
  [[nodiscard]] bool saveBlob(BlobKind kind, const Blob& blob, Diagnostics& diagnostics);
  bool removeBlob(BlobKind kind, std::string_view name, Diagnostics& diagnostics);

 private:
  friend class Transaction;
  struct Impl;
  explicit Project(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> m_impl;
};

// Groups several edits into one atomic unit (a SQLite savepoint, so
// transactions nest). Rolls back on destruction unless commit() succeeded.
// The Project must outlive the Transaction.
class Transaction {
 public:
  explicit Transaction(Project& project);
  ~Transaction();
  Transaction(const Transaction&) = delete;
  Transaction& operator=(const Transaction&) = delete;
  // False (with diagnostics) if the savepoint could not be released; the
  // edits are then rolled back by the destructor.
  [[nodiscard]] bool commit(Diagnostics& diagnostics);
  bool active() const { return m_active; }

 private:
  Project* m_project;
  bool m_active = false;
};

}  // namespace bifa::project
