#include "bifa/project/project.h"

#include "schema_p.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <utility>

#include "bifa/json/reader.h"
#include <sqlite3.h>

namespace bifa::project {

namespace {

constexpr int kBusyTimeoutMs = 2000;

Diagnostic error(std::string code, std::string message, const std::string& file) {
  return {Severity::Error, std::move(code), std::move(message), {file, -1, -1, -1, {}}};
}

// A prepared statement, finalized on scope exit.
class Statement {
 public:
  Statement(sqlite3* db, const char* sql) {
    if (sqlite3_prepare_v2(db, sql, -1, &m_stmt, nullptr) != SQLITE_OK) m_stmt = nullptr;
  }
  ~Statement() { sqlite3_finalize(m_stmt); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  bool ok() const { return m_stmt != nullptr; }
  Statement& bind(int i, std::string_view text) {
    sqlite3_bind_text(m_stmt, i, text.data(), int(text.size()), SQLITE_TRANSIENT);
    return *this;
  }
  Statement& bind(int i, std::int64_t value) {
    sqlite3_bind_int64(m_stmt, i, value);
    return *this;
  }
  Statement& bindNull(int i) {
    sqlite3_bind_null(m_stmt, i);
    return *this;
  }
  Statement& bindBlob(int i, const std::vector<std::uint8_t>& data) {
    // A zero-length blob still binds as a blob, not NULL (NOT NULL column).
    if (data.empty())
      sqlite3_bind_zeroblob(m_stmt, i, 0);
    else
      sqlite3_bind_blob(m_stmt, i, data.data(), int(data.size()), SQLITE_TRANSIENT);
    return *this;
  }
  // SQLITE_ROW, SQLITE_DONE or an error code.
  int step() { return m_stmt ? sqlite3_step(m_stmt) : SQLITE_ERROR; }
  void reset() {
    sqlite3_reset(m_stmt);
    sqlite3_clear_bindings(m_stmt);
  }
  std::int64_t integer(int column) const { return sqlite3_column_int64(m_stmt, column); }
  std::string text(int column) const {
    const auto* p = reinterpret_cast<const char*>(sqlite3_column_text(m_stmt, column));
    return p ? std::string(p, std::size_t(sqlite3_column_bytes(m_stmt, column))) : std::string();
  }
  std::vector<std::uint8_t> blob(int column) const {
    const auto* p = static_cast<const std::uint8_t*>(sqlite3_column_blob(m_stmt, column));
    return p ? std::vector<std::uint8_t>(p, p + sqlite3_column_bytes(m_stmt, column))
             : std::vector<std::uint8_t>();
  }
  bool isNull(int column) const { return sqlite3_column_type(m_stmt, column) == SQLITE_NULL; }

 private:
  sqlite3_stmt* m_stmt = nullptr;
};

// sqlite3_exec with the failure turned into a diagnostic (when diags is set).
bool execSql(sqlite3* db, const std::string& path, const char* sql, Diagnostics* diags,
             std::string_view what) {
  char* message = nullptr;
  const int rc = sqlite3_exec(db, sql, nullptr, nullptr, &message);
  if (rc != SQLITE_OK && diags != nullptr) {
    diags->push_back(error((rc & 0xff) == SQLITE_CONSTRAINT ? "project.constraint" : "project.io",
                           std::string(what) + ": " + (message ? message : sqlite3_errstr(rc)), path));
  }
  sqlite3_free(message);
  return rc == SQLITE_OK;
}

const char* blobTable(BlobKind kind) {
  return kind == BlobKind::Profile ? "profiles" : "copybook_images";
}

// The first column of every row of a query, in order (the name lists).
std::vector<std::string> firstColumn(sqlite3* db, const std::string& sql) {
  std::vector<std::string> out;
  Statement s(db, sql.c_str());
  while (s.step() == SQLITE_ROW) out.push_back(s.text(0));
  return out;
}

}  // namespace

struct Project::Impl {
  sqlite3* db = nullptr;
  std::string path;
  int version = 0;

  ~Impl() {
    // sqlite3_close_v2 defers the close if a statement is still alive;
    // none outlives a method, so this closes now.
    if (db != nullptr) sqlite3_close_v2(db);
  }

  // Error diagnostic from the connection's last failure.
  Diagnostic fail(std::string_view what) const {
    const int code = sqlite3_extended_errcode(db);
    const int primary = code & 0xff;
    std::string kind = primary == SQLITE_CONSTRAINT ? "project.constraint"
                       : primary == SQLITE_CORRUPT || primary == SQLITE_NOTADB ? "project.corrupt"
                                                                               : "project.io";
    return error(std::move(kind), std::string(what) + ": " + sqlite3_errmsg(db), path);
  }

  // Runs `sql` (a DELETE with ?1 = name); `noun` names the thing for the
  // diagnostics ("grid" -> "project.unknown-grid" when no row matched).
  bool removeByName(const char* sql, const std::string& noun, std::string_view name, Diagnostics& diags) const {
    Statement s(db, sql);
    s.bind(1, name);
    if (s.step() != SQLITE_DONE) {
      diags.push_back(fail("remove " + noun));
      return false;
    }
    if (sqlite3_changes(db) == 0) {
      std::string code = "project.unknown-" + noun;
      std::replace(code.begin(), code.end(), ' ', '-');
      diags.push_back(error(std::move(code), "no " + noun + " named '" + std::string(name) + "'", path));
      return false;
    }
    return true;
  }

  bool exec(const char* sql, Diagnostics* diags, std::string_view what) {
    return execSql(db, path, sql, diags, what);
  }

  // A single-integer query (PRAGMA user_version, ...). On failure returns
  // nullopt and the SQLite result code in *rc.
  std::optional<std::int64_t> scalar(const char* sql, int* rc = nullptr) {
    Statement s(db, sql);
    const int r = s.step();
    if (rc != nullptr) *rc = s.ok() ? r : sqlite3_errcode(db);
    if (r != SQLITE_ROW) return std::nullopt;
    return s.integer(0);
  }

  std::optional<std::int64_t> gridId(std::string_view name) {
    Statement s(db, "SELECT id FROM grids WHERE name = ?1");
    s.bind(1, name);
    if (s.step() != SQLITE_ROW) return std::nullopt;
    return s.integer(0);
  }
  std::optional<std::int64_t> stylePackId(std::string_view name) {
    Statement s(db, "SELECT id FROM style_packs WHERE name = ?1");
    s.bind(1, name);
    if (s.step() != SQLITE_ROW) return std::nullopt;
    return s.integer(0);
  }

  bool insertCells(std::int64_t grid, std::int64_t row, const GridRow& r, Diagnostics& diags) {
    Statement s(db, "INSERT INTO cells (grid_id, row_id, column_name, condition) VALUES (?1, ?2, ?3, ?4)");
    for (const Cell& c : r.cells) {
      s.reset();
      s.bind(1, grid).bind(2, row).bind(3, c.column).bind(4, c.condition);
      if (s.step() != SQLITE_DONE) {
        diags.push_back(fail("row '" + r.id + "', cell '" + c.column + "'"));
        return false;
      }
    }
    return true;
  }
  bool insertRow(std::int64_t grid, std::int64_t position, const GridRow& r, Diagnostics& diags) {
    Statement s(db, "INSERT INTO grid_rows (grid_id, row_key, position) VALUES (?1, ?2, ?3)");
    s.bind(1, grid).bind(2, r.id).bind(3, position);
    if (s.step() != SQLITE_DONE) {
      diags.push_back(fail("row '" + r.id + "'"));
      return false;
    }
    return insertCells(grid, sqlite3_last_insert_rowid(db), r, diags);
  }

  // Runs every migration step above the file's version, each in its own
  // transaction, so an interrupted upgrade leaves a consistent older file.
  bool migrate(Diagnostics& diags) {
    for (const detail::Migration& m : detail::kMigrations) {
      if (m.to <= version) continue;
      if (!exec("BEGIN IMMEDIATE", &diags, "migration")) return false;
      std::string sql = m.sql;
      if (m.to == 1) sql += "PRAGMA application_id = " + std::to_string(kApplicationId) + ";";
      sql += "PRAGMA user_version = " + std::to_string(m.to) + ";";
      if (!exec(sql.c_str(), &diags, "migration to schema " + std::to_string(m.to))) {
        exec("ROLLBACK", nullptr, {});
        return false;
      }
      // Foreign keys are checked per statement; a step that rewrote tables
      // must still leave every reference valid.
      if (scalar("SELECT count(*) FROM pragma_foreign_key_check").value_or(1) != 0) {
        diags.push_back(error("project.corrupt",
                              "migration to schema " + std::to_string(m.to) +
                                  " left dangling references", path));
        exec("ROLLBACK", nullptr, {});
        return false;
      }
      if (!exec("COMMIT", &diags, "migration")) {
        exec("ROLLBACK", nullptr, {});
        return false;
      }
      version = m.to;
    }
    return true;
  }
};

namespace {

// A nested unit of work: SAVEPOINT ... RELEASE, or ROLLBACK TO on scope exit.
// Outside any transaction a savepoint opens one, so every public edit is
// atomic on its own and composes inside a Transaction.
class Savepoint {
 public:
  Savepoint(sqlite3* db, const std::string& path, Diagnostics& diags) : m_db(db), m_path(path) {
    m_active = execSql(db, path, "SAVEPOINT bifa_edit", &diags, "begin edit");
  }
  ~Savepoint() {
    if (m_active) execSql(m_db, m_path, "ROLLBACK TO bifa_edit; RELEASE bifa_edit", nullptr, {});
  }
  Savepoint(const Savepoint&) = delete;
  Savepoint& operator=(const Savepoint&) = delete;
  bool active() const { return m_active; }
  bool release(Diagnostics& diags) {
    if (!m_active) return false;
    if (!execSql(m_db, m_path, "RELEASE bifa_edit", &diags, "commit edit")) return false;
    m_active = false;
    return true;
  }

 private:
  sqlite3* m_db;
  const std::string& m_path;
  bool m_active = false;
};

// "SQLite format 3\0": the first 16 bytes of every SQLite database.
constexpr std::array<char, 16> kSqliteMagic = {'S', 'Q', 'L', 'i', 't', 'e', ' ', 'f',
                                               'o', 'r', 'm', 'a', 't', ' ', '3', '\0'};

// Checks the file header ourselves before SQLite touches the file. Returns
// false with a diagnostic for a non-empty file that is not SQLite.
bool looksLikeSqlite(const std::string& path, Diagnostics& diags) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (ec || size == 0) return true;  // missing or empty: SQLite's own rules apply
  std::ifstream in(path, std::ios::binary);
  std::array<char, 16> head{};
  in.read(head.data(), head.size());
  if (in.gcount() != std::streamsize(head.size()) || head != kSqliteMagic) {
    diags.push_back(error("project.not-sqlite", "not a Bifa project: the file is not an SQLite database",
                          path));
    return false;
  }
  return true;
}

bool validTraces(const std::string& text) {
  const bifa::json::Parsed parsed = bifa::json::parse(text);
  return parsed.ok() && parsed.value.is_object();
}

}  // namespace

std::optional<Project> Project::open(const std::string& path, Diagnostics& diags, OpenMode mode) {
  const bool memory = path == ":memory:";
  if (!memory) {
    std::error_code ec;
    const bool exists = std::filesystem::exists(path, ec);
    if (!exists && mode != OpenMode::OpenOrCreate) {
      diags.push_back(error("project.io", "no such project file", path));
      return std::nullopt;
    }
    if (exists && !looksLikeSqlite(path, diags)) return std::nullopt;
  }

  auto impl = std::make_unique<Impl>();
  impl->path = path;
  int flags = mode == OpenMode::ReadOnly ? SQLITE_OPEN_READONLY : SQLITE_OPEN_READWRITE;
  if (mode == OpenMode::OpenOrCreate) flags |= SQLITE_OPEN_CREATE;
  if (sqlite3_open_v2(path.c_str(), &impl->db, flags, nullptr) != SQLITE_OK) {
    diags.push_back(error("project.io", std::string("cannot open: ") +
                                            (impl->db ? sqlite3_errmsg(impl->db) : "out of memory"),
                          path));
    return std::nullopt;
  }
  sqlite3_extended_result_codes(impl->db, 1);
  sqlite3_busy_timeout(impl->db, kBusyTimeoutMs);

  // Read-only checks first: nothing below writes until the file is known to
  // be a healthy Bifa project of a version we understand.
  int rc = SQLITE_OK;
  const auto appId = impl->scalar("PRAGMA application_id", &rc);
  const auto userVersion = impl->scalar("PRAGMA user_version", &rc);
  if (!appId || !userVersion) {
    const int primary = rc & 0xff;
    diags.push_back(error(primary == SQLITE_NOTADB || primary == SQLITE_CORRUPT ? "project.corrupt"
                                                                                 : "project.io",
                          std::string("cannot read the file: ") + sqlite3_errmsg(impl->db), path));
    return std::nullopt;
  }
  const auto objects = impl->scalar("SELECT count(*) FROM sqlite_schema", &rc);
  if (!objects) {
    diags.push_back(error("project.corrupt",
                          std::string("cannot read the schema: ") + sqlite3_errmsg(impl->db), path));
    return std::nullopt;
  }
  const bool fresh = *appId == 0 && *userVersion == 0 && *objects == 0;
  if (!fresh && *appId != kApplicationId) {
    diags.push_back(error("project.not-bifa",
                          "not a Bifa project: an SQLite database of another application", path));
    return std::nullopt;
  }
  if (*userVersion > kSchemaVersion) {
    diags.push_back(error("project.newer-version",
                          "made by a newer Bifa (schema " + std::to_string(*userVersion) +
                              "; this build reads up to " + std::to_string(kSchemaVersion) + ")",
                          path));
    return std::nullopt;
  }
  if (!fresh) {
    Statement check(impl->db, "PRAGMA quick_check");
    std::string problems;
    int r = SQLITE_ROW;
    while ((r = check.step()) == SQLITE_ROW) {
      const std::string line = check.text(0);
      if (line != "ok") problems += (problems.empty() ? "" : "; ") + line;
    }
    if (r != SQLITE_DONE && problems.empty()) problems = sqlite3_errmsg(impl->db);
    if (!problems.empty()) {
      diags.push_back(error("project.corrupt", "the file is damaged: " + problems, path));
      return std::nullopt;
    }
  }
  impl->version = int(*userVersion);
  if (mode == OpenMode::ReadOnly && impl->version < kSchemaVersion) {
    diags.push_back(error("project.old-version",
                          "schema " + std::to_string(impl->version) +
                              " needs migrating, which a read-only open cannot do",
                          path));
    return std::nullopt;
  }

  // Rollback journal, fully synchronous: the project stays one file (WAL
  // would add -wal and -shm files beside it), and a commit is on disk when
  // it returns, so a killed writer loses only the transaction in flight.
  if (!impl->exec("PRAGMA foreign_keys = ON; PRAGMA synchronous = FULL", &diags, "configure"))
    return std::nullopt;
  if (mode != OpenMode::ReadOnly && !memory &&
      !impl->exec("PRAGMA journal_mode = DELETE", &diags, "configure"))
    return std::nullopt;
  if (!impl->migrate(diags)) return std::nullopt;
  return Project(std::move(impl));
}

Project::Project(std::unique_ptr<Impl> impl) : m_impl(std::move(impl)) {}
Project::~Project() = default;
Project::Project(Project&&) noexcept = default;
Project& Project::operator=(Project&&) noexcept = default;

const std::string& Project::path() const { return m_impl->path; }
int Project::schemaVersion() const { return m_impl->version; }

bool Project::integrityCheck(Diagnostics& diags) const {
  Statement s(m_impl->db, "PRAGMA integrity_check");
  bool ok = true;
  int r = SQLITE_ROW;
  while ((r = s.step()) == SQLITE_ROW) {
    const std::string line = s.text(0);
    if (line == "ok") continue;
    ok = false;
    diags.push_back(error("project.corrupt", line, m_impl->path));
  }
  if (r != SQLITE_DONE) {
    diags.push_back(m_impl->fail("integrity check"));
    ok = false;
  }
  return ok;
}

// --- grids -----------------------------------------------------------------

std::vector<std::string> Project::gridNames() const {
  return firstColumn(m_impl->db, "SELECT name FROM grids ORDER BY name");
}

std::optional<Grid> Project::grid(std::string_view name, Diagnostics& diags) const {
  Impl& p = *m_impl;
  Statement g(p.db,
              "SELECT g.id, coalesce(s.name, '') FROM grids g "
              "LEFT JOIN style_packs s ON s.id = g.style_pack_id WHERE g.name = ?1");
  g.bind(1, name);
  if (g.step() != SQLITE_ROW) {
    diags.push_back(error("project.unknown-grid", "no grid named '" + std::string(name) + "'", p.path));
    return std::nullopt;
  }
  Grid out;
  out.name = std::string(name);
  const std::int64_t id = g.integer(0);
  out.stylePack = g.text(1);
  Statement cols(p.db, "SELECT name FROM grid_columns WHERE grid_id = ?1 ORDER BY position");
  cols.bind(1, id);
  while (cols.step() == SQLITE_ROW) out.columns.push_back(cols.text(0));
  // One pass over rows and their cells, in row order then column order.
  Statement rows(p.db,
                 "SELECT r.row_key, c.column_name, c.condition FROM grid_rows r "
                 "LEFT JOIN cells c ON c.row_id = r.id "
                 "LEFT JOIN grid_columns k ON k.grid_id = r.grid_id AND k.name = c.column_name "
                 "WHERE r.grid_id = ?1 ORDER BY r.position, r.id, k.position");
  rows.bind(1, id);
  while (rows.step() == SQLITE_ROW) {
    const std::string key = rows.text(0);
    if (out.rows.empty() || out.rows.back().id != key) out.rows.push_back({key, {}});
    if (!rows.isNull(1)) out.rows.back().cells.push_back({rows.text(1), rows.text(2)});
  }
  return out;
}

bool Project::saveGrid(const Grid& grid, Diagnostics& diags) {
  Impl& p = *m_impl;
  if (grid.name.empty()) {
    diags.push_back(error("project.invalid", "a grid needs a name", p.path));
    return false;
  }
  Savepoint sp(p.db, p.path, diags);
  if (!sp.active()) return false;
  std::optional<std::int64_t> pack;
  if (!grid.stylePack.empty()) {
    pack = p.stylePackId(grid.stylePack);
    if (!pack) {
      diags.push_back(error("project.unknown-style-pack",
                            "grid '" + grid.name + "' names unknown style pack '" + grid.stylePack + "'",
                            p.path));
      return false;
    }
  }
  // Replace wholesale: the cascade removes the old columns, rows and cells.
  {
    Statement del(p.db, "DELETE FROM grids WHERE name = ?1");
    del.bind(1, grid.name);
    if (del.step() != SQLITE_DONE) {
      diags.push_back(p.fail("grid '" + grid.name + "'"));
      return false;
    }
  }
  Statement ins(p.db, "INSERT INTO grids (name, style_pack_id) VALUES (?1, ?2)");
  ins.bind(1, grid.name);
  if (pack)
    ins.bind(2, *pack);
  else
    ins.bindNull(2);
  if (ins.step() != SQLITE_DONE) {
    diags.push_back(p.fail("grid '" + grid.name + "'"));
    return false;
  }
  const std::int64_t id = sqlite3_last_insert_rowid(p.db);
  Statement col(p.db, "INSERT INTO grid_columns (grid_id, position, name) VALUES (?1, ?2, ?3)");
  for (std::size_t i = 0; i < grid.columns.size(); ++i) {
    col.reset();
    col.bind(1, id).bind(2, std::int64_t(i)).bind(3, grid.columns[i]);
    if (col.step() != SQLITE_DONE) {
      diags.push_back(p.fail("grid '" + grid.name + "', column '" + grid.columns[i] + "'"));
      return false;
    }
  }
  for (std::size_t i = 0; i < grid.rows.size(); ++i)
    if (!p.insertRow(id, std::int64_t(i), grid.rows[i], diags)) return false;
  return sp.release(diags);
}

bool Project::removeGrid(std::string_view name, Diagnostics& diags) {
  return m_impl->removeByName("DELETE FROM grids WHERE name = ?1", "grid", name, diags);
}

bool Project::setCell(std::string_view grid, std::string_view rowId, std::string_view column,
                      std::string_view condition, Diagnostics& diags) {
  Impl& p = *m_impl;
  const auto id = p.gridId(grid);
  if (!id) {
    diags.push_back(error("project.unknown-grid", "no grid named '" + std::string(grid) + "'", p.path));
    return false;
  }
  Statement row(p.db, "SELECT id FROM grid_rows WHERE grid_id = ?1 AND row_key = ?2");
  row.bind(1, *id).bind(2, rowId);
  if (row.step() != SQLITE_ROW) {
    diags.push_back(error("project.unknown-row",
                          "grid '" + std::string(grid) + "' has no row '" + std::string(rowId) + "'",
                          p.path));
    return false;
  }
  const std::int64_t rid = row.integer(0);
  Statement s(p.db, condition.empty()
                        ? "DELETE FROM cells WHERE row_id = ?2 AND column_name = ?3 AND grid_id = ?1"
                        : "INSERT INTO cells (grid_id, row_id, column_name, condition) "
                          "VALUES (?1, ?2, ?3, ?4) ON CONFLICT (row_id, column_name) "
                          "DO UPDATE SET condition = excluded.condition");
  s.bind(1, *id).bind(2, rid).bind(3, column);
  if (!condition.empty()) s.bind(4, condition);
  if (s.step() != SQLITE_DONE) {
    // A column that is not in the grid fails the cells -> grid_columns key.
    diags.push_back(p.fail("cell '" + std::string(column) + "' of row '" + std::string(rowId) + "'"));
    return false;
  }
  return true;
}

bool Project::insertRow(std::string_view grid, int position, const GridRow& row, Diagnostics& diags) {
  Impl& p = *m_impl;
  const auto id = p.gridId(grid);
  if (!id) {
    diags.push_back(error("project.unknown-grid", "no grid named '" + std::string(grid) + "'", p.path));
    return false;
  }
  Savepoint sp(p.db, p.path, diags);
  if (!sp.active()) return false;
  const std::int64_t count = [&] {
    Statement c(p.db, "SELECT count(*) FROM grid_rows WHERE grid_id = ?1");
    c.bind(1, *id);
    return c.step() == SQLITE_ROW ? c.integer(0) : 0;
  }();
  const std::int64_t at = std::clamp<std::int64_t>(position, 0, count);
  Statement shift(p.db, "UPDATE grid_rows SET position = position + 1 WHERE grid_id = ?1 AND position >= ?2");
  shift.bind(1, *id).bind(2, at);
  if (shift.step() != SQLITE_DONE) {
    diags.push_back(p.fail("insert row"));
    return false;
  }
  if (!p.insertRow(*id, at, row, diags)) return false;
  return sp.release(diags);
}

bool Project::removeRow(std::string_view grid, std::string_view rowId, Diagnostics& diags) {
  Impl& p = *m_impl;
  const auto id = p.gridId(grid);
  if (!id) {
    diags.push_back(error("project.unknown-grid", "no grid named '" + std::string(grid) + "'", p.path));
    return false;
  }
  Savepoint sp(p.db, p.path, diags);
  if (!sp.active()) return false;
  Statement find(p.db, "SELECT position FROM grid_rows WHERE grid_id = ?1 AND row_key = ?2");
  find.bind(1, *id).bind(2, rowId);
  if (find.step() != SQLITE_ROW) {
    diags.push_back(error("project.unknown-row",
                          "grid '" + std::string(grid) + "' has no row '" + std::string(rowId) + "'",
                          p.path));
    return false;
  }
  const std::int64_t at = find.integer(0);
  Statement del(p.db, "DELETE FROM grid_rows WHERE grid_id = ?1 AND row_key = ?2");
  del.bind(1, *id).bind(2, rowId);
  Statement shift(p.db, "UPDATE grid_rows SET position = position - 1 WHERE grid_id = ?1 AND position > ?2");
  shift.bind(1, *id).bind(2, at);
  if (del.step() != SQLITE_DONE || shift.step() != SQLITE_DONE) {
    diags.push_back(p.fail("remove row"));
    return false;
  }
  return sp.release(diags);
}

// --- style packs -----------------------------------------------------------

std::vector<StoredPack> Project::stylePacks() const {
  std::vector<StoredPack> out;
  Statement s(m_impl->db, "SELECT name, description, version FROM style_packs ORDER BY name");
  while (s.step() == SQLITE_ROW) out.push_back({s.text(0), s.text(1), s.text(2)});
  return out;
}

bool Project::saveStylePack(const StoredPack& pack, Diagnostics& diags) {
  Impl& p = *m_impl;
  // An upsert keeps the pack's id, so grids that belong to it stay attached.
  Statement s(p.db,
              "INSERT INTO style_packs (name, description, version) VALUES (?1, ?2, ?3) "
              "ON CONFLICT (name) DO UPDATE SET description = excluded.description, "
              "version = excluded.version");
  s.bind(1, pack.name).bind(2, pack.description).bind(3, pack.version);
  if (pack.name.empty() || s.step() != SQLITE_DONE) {
    diags.push_back(pack.name.empty() ? error("project.invalid", "a style pack needs a name", p.path)
                                      : p.fail("style pack '" + pack.name + "'"));
    return false;
  }
  return true;
}

bool Project::removeStylePack(std::string_view name, Diagnostics& diags) {
  return m_impl->removeByName("DELETE FROM style_packs WHERE name = ?1", "style pack", name, diags);
}

// --- traced characters -----------------------------------------------------

std::vector<std::string> Project::characterLabels() const {
  return firstColumn(m_impl->db, "SELECT label FROM characters ORDER BY label");
}

std::optional<TracedCharacter> Project::character(std::string_view label) const {
  Statement s(m_impl->db, "SELECT traces FROM characters WHERE label = ?1");
  s.bind(1, label);
  if (s.step() != SQLITE_ROW) return std::nullopt;
  return TracedCharacter{std::string(label), s.text(0)};
}

bool Project::saveCharacter(const TracedCharacter& c, Diagnostics& diags) {
  Impl& p = *m_impl;
  if (c.label.empty() || !validTraces(c.traces)) {
    diags.push_back(error("project.invalid",
                          c.label.empty() ? "a traced character needs a label"
                                          : "traces of '" + c.label + "' are not a JSON object",
                          p.path));
    return false;
  }
  Statement s(p.db,
              "INSERT INTO characters (label, traces) VALUES (?1, ?2) "
              "ON CONFLICT (label) DO UPDATE SET traces = excluded.traces");
  s.bind(1, c.label).bind(2, c.traces);
  if (s.step() != SQLITE_DONE) {
    diags.push_back(p.fail("character '" + c.label + "'"));
    return false;
  }
  return true;
}

bool Project::removeCharacter(std::string_view label, Diagnostics& diags) {
  Impl& p = *m_impl;
  Statement s(p.db, "DELETE FROM characters WHERE label = ?1");
  s.bind(1, label);
  if (s.step() != SQLITE_DONE || sqlite3_changes(p.db) == 0) {
    diags.push_back(error("project.unknown-character", "no character labelled '" + std::string(label) + "'",
                          p.path));
    return false;
  }
  return true;
}

// --- labelled examples -----------------------------------------------------

namespace {

// The shape the labels table's CHECKs require, as a diagnostic rather than
// SQLite's constraint text.
std::string labelProblem(const StoredLabel& l) {
  if (l.character.empty()) return "a label needs a character";
  if (l.segment < 1) return "label of '" + l.character + "': the segment must be 1 or more";
  if (l.stroke < 0) return "label of '" + l.character + "': the stroke must be 0 (unknown) or more";
  if (l.style.empty()) return "label of " + l.character + "#" + std::to_string(l.segment) + " has no style";
  if (!validTraces(l.attributes))
    return "label of " + l.character + "#" + std::to_string(l.segment) + ": the attributes are not a JSON object";
  return {};
}

// The rows a Bifa can have written (the table's CHECKs, and int-sized keys):
// a damaged or hand-made file's other rows are not offered as labels.
#define BIFA_VALID_LABEL_ROW                                                                                      \
  "typeof(segment) = 'integer' AND segment BETWEEN 1 AND 2147483647 AND typeof(stroke) = 'integer' AND " \
  "stroke BETWEEN 0 AND 2147483647 AND typeof(char_label) = 'text' AND typeof(style) = 'text'"

constexpr const char* kUpsertLabel =
    "INSERT INTO labels (char_label, segment, stroke, attributes, style, labeller, labelled_at) "
    "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7) ON CONFLICT (char_label, segment) DO UPDATE SET "
    "stroke = excluded.stroke, attributes = excluded.attributes, style = excluded.style, "
    "labeller = excluded.labeller, labelled_at = excluded.labelled_at";

StoredLabel labelRow(const Statement& s) {
  StoredLabel l;
  l.character = s.text(0);
  l.segment = int(s.integer(1));
  l.stroke = int(s.integer(2));
  l.attributes = s.text(3);
  l.style = s.text(4);
  l.labeller = s.text(5);
  l.labelledAt = s.text(6);
  return l;
}

}  // namespace

std::vector<StoredLabel> Project::labels() const {
  std::vector<StoredLabel> out;
  Statement s(m_impl->db,
              "SELECT char_label, segment, stroke, attributes, style, labeller, labelled_at FROM labels "
              "WHERE " BIFA_VALID_LABEL_ROW " ORDER BY char_label, segment");
  while (s.step() == SQLITE_ROW) out.push_back(labelRow(s));
  return out;
}

std::size_t Project::labelCount() const {
  return std::size_t(m_impl->scalar("SELECT count(*) FROM labels WHERE " BIFA_VALID_LABEL_ROW).value_or(0));
}

std::optional<StoredLabel> Project::label(std::string_view character, int segment) const {
  Statement s(m_impl->db,
              "SELECT char_label, segment, stroke, attributes, style, labeller, labelled_at FROM labels "
              "WHERE char_label = ?1 AND segment = ?2 AND " BIFA_VALID_LABEL_ROW);
  s.bind(1, character).bind(2, std::int64_t(segment));
  if (s.step() != SQLITE_ROW) return std::nullopt;
  return labelRow(s);
}

bool Project::saveLabel(const StoredLabel& l, Diagnostics& diags) {
  Impl& p = *m_impl;
  if (const std::string problem = labelProblem(l); !problem.empty()) {
    diags.push_back(error("project.invalid", problem, p.path));
    return false;
  }
  Statement s(p.db, kUpsertLabel);
  s.bind(1, l.character).bind(2, std::int64_t(l.segment)).bind(3, std::int64_t(l.stroke)).bind(4, l.attributes);
  s.bind(5, l.style).bind(6, l.labeller).bind(7, l.labelledAt);
  if (s.step() != SQLITE_DONE) {
    diags.push_back(p.fail("label of " + l.character + "#" + std::to_string(l.segment)));
    return false;
  }
  return true;
}

bool Project::removeLabel(std::string_view character, int segment, Diagnostics& diags) {
  Impl& p = *m_impl;
  Statement s(p.db, "DELETE FROM labels WHERE char_label = ?1 AND segment = ?2");
  s.bind(1, character).bind(2, std::int64_t(segment));
  if (s.step() != SQLITE_DONE) {
    diags.push_back(p.fail("remove label"));
    return false;
  }
  if (sqlite3_changes(p.db) == 0) {
    diags.push_back(error("project.unknown-label",
                          "segment " + std::string(character) + "#" + std::to_string(segment) + " has no label", p.path));
    return false;
  }
  return true;
}

bool Project::replaceLabels(const std::vector<StoredLabel>& labels, Diagnostics& diags) {
  Impl& p = *m_impl;
  Savepoint sp(p.db, p.path, diags);
  if (!sp.active()) return false;
  if (!p.exec("DELETE FROM labels", &diags, "replace labels")) return false;
  // A plain INSERT: a key named twice in the set is refused, not merged.
  Statement s(p.db,
              "INSERT INTO labels (char_label, segment, stroke, attributes, style, labeller, labelled_at) "
              "VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7)");
  for (const StoredLabel& l : labels) {
    if (const std::string problem = labelProblem(l); !problem.empty()) {
      diags.push_back(error("project.invalid", problem, p.path));
      return false;
    }
    s.reset();
    s.bind(1, l.character).bind(2, std::int64_t(l.segment)).bind(3, std::int64_t(l.stroke)).bind(4, l.attributes);
    s.bind(5, l.style).bind(6, l.labeller).bind(7, l.labelledAt);
    if (s.step() != SQLITE_DONE) {
      diags.push_back(p.fail("label of " + l.character + "#" + std::to_string(l.segment)));
      return false;
    }
  }
  return sp.release(diags);
}

// --- blobs -----------------------------------------------------------------

std::vector<std::string> Project::blobNames(BlobKind kind) const {
  return firstColumn(m_impl->db, std::string("SELECT name FROM ") + blobTable(kind) + " ORDER BY name");
}

std::optional<Blob> Project::blob(BlobKind kind, std::string_view name) const {
  Statement s(m_impl->db,
              (std::string("SELECT media_type, data FROM ") + blobTable(kind) + " WHERE name = ?1").c_str());
  s.bind(1, name);
  if (s.step() != SQLITE_ROW) return std::nullopt;
  return Blob{std::string(name), s.text(0), s.blob(1)};
}

bool Project::saveBlob(BlobKind kind, const Blob& b, Diagnostics& diags) {
  Impl& p = *m_impl;
  if (b.name.empty()) {
    diags.push_back(error("project.invalid", "a blob needs a name", p.path));
    return false;
  }
  const std::string sql = std::string("INSERT INTO ") + blobTable(kind) +
                          " (name, media_type, data) VALUES (?1, ?2, ?3) ON CONFLICT (name) DO UPDATE "
                          "SET media_type = excluded.media_type, data = excluded.data";
  Statement s(p.db, sql.c_str());
  s.bind(1, b.name).bind(2, b.mediaType).bindBlob(3, b.data);
  if (s.step() != SQLITE_DONE) {
    diags.push_back(p.fail("blob '" + b.name + "'"));
    return false;
  }
  return true;
}

bool Project::removeBlob(BlobKind kind, std::string_view name, Diagnostics& diags) {
  Impl& p = *m_impl;
  Statement s(p.db, (std::string("DELETE FROM ") + blobTable(kind) + " WHERE name = ?1").c_str());
  s.bind(1, name);
  if (s.step() != SQLITE_DONE || sqlite3_changes(p.db) == 0) {
    diags.push_back(error("project.unknown-blob", "no blob named '" + std::string(name) + "'", p.path));
    return false;
  }
  return true;
}

// --- Transaction -----------------------------------------------------------

Transaction::Transaction(Project& project) : m_project(&project) {
  m_active = project.m_impl && project.m_impl->exec("SAVEPOINT bifa_tx", nullptr, {});
}

Transaction::~Transaction() {
  if (m_active) m_project->m_impl->exec("ROLLBACK TO bifa_tx; RELEASE bifa_tx", nullptr, {});
}

bool Transaction::commit(Diagnostics& diags) {
  if (!m_active) {
    diags.push_back(error("project.io", "the transaction is not active", m_project->path()));
    return false;
  }
  if (!m_project->m_impl->exec("RELEASE bifa_tx", &diags, "commit")) return false;
  m_active = false;
  return true;
}

}  // namespace bifa::project
