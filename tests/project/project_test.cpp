// The .bifa project file (project/include/bifa/project/project.h).
#include "bifa/project/project.h"

#include "schema_p.h"

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace bifa::project {
namespace {

namespace fs = std::filesystem;

std::string all(const Diagnostics& diags) {
  std::string out;
  for (const Diagnostic& d : diags) out += format(d) + "\n";
  return out;
}

bool hasCode(const Diagnostics& diags, std::string_view code) {
  for (const Diagnostic& d : diags)
    if (d.code == code) return true;
  return false;
}

std::string readBytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A scratch folder removed at the end of the test.
struct TempDir {
  fs::path path;
  TempDir() {
    path = fs::temp_directory_path() /
           ("bifa-project-" + std::to_string(::getpid()) + "-" +
            testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
};

Grid sampleGrid() {
  Grid g;
  g.name = "yan";
  g.columns = {"INPUT", "HEADX", "LENGX", "STYLE"};
  g.rows = {{"r1", {{"INPUT", "A1"}, {"LENGX", ">=100 <150"}, {"STYLE", "A1a"}}},
            {"r2", {{"INPUT", "B1 or B2"}, {"STYLE", "B1a"}}},
            {"r3", {}}};
  return g;
}

Project openMemory() {
  Diagnostics d;
  auto p = Project::open(":memory:", d);
  EXPECT_TRUE(p.has_value()) << all(d);
  return std::move(*p);
}

TEST(Project, NewInMemoryProjectHasCurrentSchema) {
  Project p = openMemory();
  EXPECT_EQ(p.schemaVersion(), kSchemaVersion);
  Diagnostics d;
  EXPECT_TRUE(p.integrityCheck(d)) << all(d);
  EXPECT_TRUE(p.gridNames().empty());
}

TEST(Project, GridRoundTrip) {
  Project p = openMemory();
  Diagnostics d;
  ASSERT_TRUE(p.saveStylePack({"yan", "Yan Zhenqing regular script", "0.1"}, d)) << all(d);
  Grid g = sampleGrid();
  g.stylePack = "yan";
  ASSERT_TRUE(p.saveGrid(g, d)) << all(d);
  const auto back = p.grid("yan", d);
  ASSERT_TRUE(back.has_value()) << all(d);
  EXPECT_EQ(*back, g);
  EXPECT_EQ(p.gridNames(), std::vector<std::string>{"yan"});

  // Cells come back in column order whatever order they were given in.
  Grid shuffled = sampleGrid();
  shuffled.rows[0].cells = {{"STYLE", "A1a"}, {"INPUT", "A1"}, {"LENGX", ">=100 <150"}};
  ASSERT_TRUE(p.saveGrid(shuffled, d));
  EXPECT_EQ(p.grid("yan", d)->rows[0], sampleGrid().rows[0]);
  EXPECT_EQ(p.grid("yan", d)->stylePack, "");  // replaced wholesale
}

TEST(Project, CellAndRowEdits) {
  Project p = openMemory();
  Diagnostics d;
  ASSERT_TRUE(p.saveGrid(sampleGrid(), d));
  ASSERT_TRUE(p.setCell("yan", "r3", "HEADX", "<200", d)) << all(d);
  ASSERT_TRUE(p.setCell("yan", "r1", "LENGX", ">15", d)) << all(d);
  ASSERT_TRUE(p.setCell("yan", "r1", "INPUT", "", d)) << all(d);  // clear
  ASSERT_TRUE(p.insertRow("yan", 1, {"new", {{"STYLE", "C1a"}}}, d)) << all(d);
  ASSERT_TRUE(p.insertRow("yan", 99, {"last", {}}, d)) << all(d);
  ASSERT_TRUE(p.removeRow("yan", "r2", d)) << all(d);
  const Grid g = *p.grid("yan", d);
  std::vector<std::string> ids;
  for (const GridRow& r : g.rows) ids.push_back(r.id);
  EXPECT_EQ(ids, (std::vector<std::string>{"r1", "new", "r3", "last"}));
  EXPECT_EQ(g.rows[0].cells, (std::vector<Cell>{{"LENGX", ">15"}, {"STYLE", "A1a"}}));
  EXPECT_EQ(g.rows[2].cells, (std::vector<Cell>{{"HEADX", "<200"}}));

  // Failures change nothing and say why.
  Diagnostics bad;
  EXPECT_FALSE(p.setCell("yan", "r1", "NOPE", "=1", bad));  // not a column of the grid
  EXPECT_TRUE(hasCode(bad, "project.constraint")) << all(bad);
  EXPECT_FALSE(p.setCell("yan", "zz", "INPUT", "A1", bad));
  EXPECT_TRUE(hasCode(bad, "project.unknown-row"));
  EXPECT_FALSE(p.insertRow("yan", 0, {"r1", {}}, bad));  // duplicate id
  EXPECT_FALSE(p.insertRow("yan", 0, {"dup-col", {{"NOPE", "1"}}}, bad));
  EXPECT_FALSE(p.setCell("other", "r1", "INPUT", "A1", bad));
  EXPECT_TRUE(hasCode(bad, "project.unknown-grid"));
  EXPECT_EQ(*p.grid("yan", d), g);
}

TEST(Project, SaveGridIsAtomic) {
  Project p = openMemory();
  Diagnostics d;
  ASSERT_TRUE(p.saveGrid(sampleGrid(), d));
  Grid broken = sampleGrid();
  broken.rows.push_back({"r1", {}});  // duplicate row id, fails late
  Diagnostics bad;
  EXPECT_FALSE(p.saveGrid(broken, bad));
  EXPECT_TRUE(hasCode(bad, "project.constraint")) << all(bad);
  EXPECT_EQ(*p.grid("yan", d), sampleGrid());
  Grid unknownPack = sampleGrid();
  unknownPack.stylePack = "missing";
  EXPECT_FALSE(p.saveGrid(unknownPack, bad));
  EXPECT_TRUE(hasCode(bad, "project.unknown-style-pack"));
}

TEST(Project, TransactionRollsBackUnlessCommitted) {
  Project p = openMemory();
  Diagnostics d;
  {
    Transaction t(p);
    ASSERT_TRUE(t.active());
    ASSERT_TRUE(p.saveGrid(sampleGrid(), d));
    ASSERT_TRUE(p.saveStylePack({"yan", "", "1"}, d));
  }  // no commit
  EXPECT_TRUE(p.gridNames().empty());
  EXPECT_TRUE(p.stylePacks().empty());
  {
    Transaction t(p);
    ASSERT_TRUE(p.saveGrid(sampleGrid(), d));
    {
      Transaction inner(p);  // nests
      ASSERT_TRUE(p.saveStylePack({"inner", "", ""}, d));
    }
    EXPECT_TRUE(t.commit(d)) << all(d);
    EXPECT_FALSE(t.active());
  }
  EXPECT_EQ(p.gridNames(), std::vector<std::string>{"yan"});
  EXPECT_TRUE(p.stylePacks().empty());  // the inner one was rolled back
}

TEST(Project, StylePacksCharactersAndBlobs) {
  Project p = openMemory();
  Diagnostics d;
  ASSERT_TRUE(p.saveStylePack({"yan", "Yan", "1"}, d));
  Grid g = sampleGrid();
  g.stylePack = "yan";
  ASSERT_TRUE(p.saveGrid(g, d));
  ASSERT_TRUE(p.saveStylePack({"yan", "Yan Zhenqing", "2"}, d));  // update keeps the link
  EXPECT_EQ(p.grid("yan", d)->stylePack, "yan");
  EXPECT_EQ(p.stylePacks(), (std::vector<StoredPack>{{"yan", "Yan Zhenqing", "2"}}));
  ASSERT_TRUE(p.removeStylePack("yan", d));
  EXPECT_EQ(p.grid("yan", d)->stylePack, "");  // ON DELETE SET NULL
  {
    // Removing what is not there names it and changes nothing.
    Diagnostics gone;
    EXPECT_FALSE(p.removeStylePack("yan", gone));
    EXPECT_TRUE(hasCode(gone, "project.unknown-style-pack"));
    EXPECT_FALSE(p.removeGrid("no-such-grid", gone));
    EXPECT_TRUE(hasCode(gone, "project.unknown-grid"));
    EXPECT_TRUE(p.grid("yan", d).has_value());
  }

  const std::string traces =
      R"({"format": "bifa-traces/1", "frame": [400, 400], "characters": [{"id": "yong", "strokes": []}]})";
  ASSERT_TRUE(p.saveCharacter({"yong", traces}, d)) << all(d);
  EXPECT_EQ(p.character("yong")->traces, traces);
  EXPECT_EQ(p.characterLabels(), std::vector<std::string>{"yong"});
  Diagnostics bad;
  EXPECT_FALSE(p.saveCharacter({"broken", "{not json"}, bad));
  EXPECT_TRUE(hasCode(bad, "project.invalid"));
  EXPECT_FALSE(p.character("broken").has_value());
  ASSERT_TRUE(p.removeCharacter("yong", d));

  const Blob image{"page-1", "image/png", {0x89, 'P', 'N', 'G', 0, 1, 2}};
  ASSERT_TRUE(p.saveBlob(BlobKind::CopybookImage, image, d)) << all(d);
  ASSERT_TRUE(p.saveBlob(BlobKind::Profile, {"empty", "application/json", {}}, d)) << all(d);
  EXPECT_EQ(*p.blob(BlobKind::CopybookImage, "page-1"), image);
  EXPECT_TRUE(p.blob(BlobKind::Profile, "empty")->data.empty());
  EXPECT_FALSE(p.blob(BlobKind::Profile, "page-1").has_value());  // kinds are separate
  EXPECT_EQ(p.blobNames(BlobKind::Profile), std::vector<std::string>{"empty"});
  ASSERT_TRUE(p.removeBlob(BlobKind::Profile, "empty", d));
}

TEST(Project, FileRoundTripAndReadOnly) {
  TempDir dir;
  const std::string path = (dir.path / "a.bifa").string();
  Diagnostics d;
  {
    auto p = Project::open(path, d);
    ASSERT_TRUE(p) << all(d);
    ASSERT_TRUE(p->saveGrid(sampleGrid(), d));
  }
  // One file: no journal or WAL files are left beside it.
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path), fs::directory_iterator()), 1);
  auto ro = Project::open(path, d, OpenMode::ReadOnly);
  ASSERT_TRUE(ro) << all(d);
  EXPECT_EQ(*ro->grid("yan", d), sampleGrid());
  Diagnostics bad;
  EXPECT_FALSE(ro->saveStylePack({"x", "", ""}, bad));
  EXPECT_FALSE(bad.empty());

  EXPECT_FALSE(Project::open((dir.path / "missing.bifa").string(), bad, OpenMode::OpenExisting));
  EXPECT_TRUE(hasCode(bad, "project.io"));
}

// A v1 file, as the first release wrote it, opens migrated to the current schema.
TEST(Project, MigratesVersionOneFiles) {
  TempDir dir;
  const std::string path = (dir.path / "v1.bifa").string();
  {
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
    std::string sql = detail::kMigrations[0].sql;
    sql += "PRAGMA application_id = " + std::to_string(kApplicationId) + "; PRAGMA user_version = 1;"
           "INSERT INTO grids (id, name) VALUES (1, 'old');"
           "INSERT INTO grid_columns VALUES (1, 0, 'INPUT');"
           "INSERT INTO grid_rows (id, grid_id, row_key, position) VALUES (7, 1, 'r1', 0);"
           "INSERT INTO cells VALUES (1, 7, 'INPUT', 'A1');";
    ASSERT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr), SQLITE_OK) << sqlite3_errmsg(db);
    sqlite3_close(db);
  }
  Diagnostics d;
  EXPECT_FALSE(Project::open(path, d, OpenMode::ReadOnly));  // would need a write
  EXPECT_TRUE(hasCode(d, "project.old-version"));
  d.clear();
  auto p = Project::open(path, d);
  ASSERT_TRUE(p) << all(d);
  EXPECT_EQ(p->schemaVersion(), kSchemaVersion);
  const auto g = p->grid("old", d);
  ASSERT_TRUE(g) << all(d);
  EXPECT_EQ(g->rows, (std::vector<GridRow>{{"r1", {{"INPUT", "A1"}}}}));
  // The v2 column works.
  ASSERT_TRUE(p->saveStylePack({"yan", "", ""}, d));
  Grid owned = *g;
  owned.stylePack = "yan";
  ASSERT_TRUE(p->saveGrid(owned, d)) << all(d);
  p.reset();
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  sqlite3_stmt* s = nullptr;
  sqlite3_prepare_v2(db, "PRAGMA user_version", -1, &s, nullptr);
  ASSERT_EQ(sqlite3_step(s), SQLITE_ROW);
  EXPECT_EQ(sqlite3_column_int(s, 0), kSchemaVersion);
  sqlite3_finalize(s);
  sqlite3_close(db);
}

StoredLabel sampleLabel(std::string character, int segment, std::string style) {
  StoredLabel l;
  l.character = std::move(character);
  l.segment = segment;
  l.stroke = segment;
  l.attributes = R"({"INPUT":"A1","HEADX":100})";
  l.style = std::move(style);
  return l;
}

// Issue 19: labelled examples keep everything they were given, replace by
// (character, segment), and survive a reopen.
TEST(Project, LabelsRoundTrip) {
  TempDir dir;
  const std::string path = (dir.path / "labels.bifa").string();
  Diagnostics d;
  {
    auto p = Project::open(path, d);
    ASSERT_TRUE(p) << all(d);
    EXPECT_TRUE(p->labels().empty());
    StoredLabel a = sampleLabel("永", 1, "A1a");
    a.labeller = "expert";
    a.labelledAt = "2026-12-18T05:20:00Z";
    ASSERT_TRUE(p->saveLabel(a, d)) << all(d);
    ASSERT_TRUE(p->saveLabel(sampleLabel("永", 3, "B1g"), d)) << all(d);
    ASSERT_TRUE(p->saveLabel(sampleLabel("一", 1, "A1b"), d)) << all(d);
    // Again on segment 3: replaced, not added.
    ASSERT_TRUE(p->saveLabel(sampleLabel("永", 3, "B1a"), d)) << all(d);
    EXPECT_EQ(p->labelCount(), 3u);
  }
  auto p = Project::open(path, d, OpenMode::ReadOnly);
  ASSERT_TRUE(p) << all(d);
  const std::vector<StoredLabel> got = p->labels();
  ASSERT_EQ(got.size(), 3u);
  EXPECT_EQ(got[0], sampleLabel("一", 1, "A1b"));  // sorted by character, then segment
  EXPECT_EQ(got[1].labeller, "expert");
  EXPECT_EQ(got[1].labelledAt, "2026-12-18T05:20:00Z");
  EXPECT_EQ(got[1].attributes, R"({"INPUT":"A1","HEADX":100})");
  EXPECT_EQ(got[2], sampleLabel("永", 3, "B1a"));
  EXPECT_EQ(p->label("永", 3), got[2]);
  EXPECT_FALSE(p->label("永", 2));
}

TEST(Project, LabelEditsAreCheckedAndAtomic) {
  Diagnostics d;
  auto p = Project::open(":memory:", d);
  ASSERT_TRUE(p) << all(d);
  ASSERT_TRUE(p->saveLabel(sampleLabel("永", 1, "A1a"), d));
  for (StoredLabel bad : {sampleLabel("", 1, "A1a"), sampleLabel("永", 0, "A1a"), sampleLabel("永", 2, "")}) {
    Diagnostics e;
    EXPECT_FALSE(p->saveLabel(bad, e));
    EXPECT_TRUE(hasCode(e, "project.invalid")) << all(e);
  }
  StoredLabel notObject = sampleLabel("永", 2, "A1a");
  notObject.attributes = "[1, 2]";
  Diagnostics e;
  EXPECT_FALSE(p->saveLabel(notObject, e));
  EXPECT_TRUE(hasCode(e, "project.invalid"));
  EXPECT_EQ(p->labelCount(), 1u);

  EXPECT_FALSE(p->removeLabel("永", 9, e));
  EXPECT_TRUE(hasCode(e, "project.unknown-label"));
  // A set with a key twice is refused whole, and the old labels stay.
  e.clear();
  EXPECT_FALSE(p->replaceLabels({sampleLabel("一", 1, "A1a"), sampleLabel("一", 1, "A1b")}, e));
  EXPECT_TRUE(hasCode(e, "project.constraint")) << all(e);
  ASSERT_EQ(p->labels(), (std::vector<StoredLabel>{sampleLabel("永", 1, "A1a")}));
  ASSERT_TRUE(p->replaceLabels({sampleLabel("一", 1, "A1a"), sampleLabel("一", 2, "A1b")}, e)) << all(e);
  EXPECT_EQ(p->labelCount(), 2u);
  EXPECT_TRUE(p->removeLabel("一", 1, e));
  EXPECT_EQ(p->labels(), (std::vector<StoredLabel>{sampleLabel("一", 2, "A1b")}));
}

// A v2 file (before labels) opens migrated to v3: its grid kept, an empty
// labels table that takes labels; read-only opens refuse to migrate it.
TEST(Project, MigratesVersionTwoFilesToLabels) {
  TempDir dir;
  const std::string path = (dir.path / "v2.bifa").string();
  {
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
    std::string sql = std::string(detail::kMigrations[0].sql) + detail::kMigrations[1].sql;
    sql += "PRAGMA application_id = " + std::to_string(kApplicationId) + "; PRAGMA user_version = 2;"
           "INSERT INTO style_packs (id, name) VALUES (1, 'yan');"
           "INSERT INTO grids (id, name, style_pack_id) VALUES (1, 'g', 1);"
           "INSERT INTO grid_columns VALUES (1, 0, 'INPUT');"
           "INSERT INTO grid_rows (id, grid_id, row_key, position) VALUES (3, 1, 'r1', 0);"
           "INSERT INTO cells VALUES (1, 3, 'INPUT', 'A1');";
    ASSERT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, nullptr), SQLITE_OK) << sqlite3_errmsg(db);
    sqlite3_close(db);
  }
  const std::string before = readBytes(path);
  Diagnostics d;
  EXPECT_FALSE(Project::open(path, d, OpenMode::ReadOnly));
  EXPECT_TRUE(hasCode(d, "project.old-version"));
  EXPECT_EQ(readBytes(path), before);
  d.clear();
  {
    auto p = Project::open(path, d, OpenMode::OpenExisting);
    ASSERT_TRUE(p) << all(d);
    EXPECT_EQ(p->schemaVersion(), 3);
    const auto g = p->grid("g", d);
    ASSERT_TRUE(g) << all(d);
    EXPECT_EQ(g->stylePack, "yan");
    EXPECT_EQ(g->rows, (std::vector<GridRow>{{"r1", {{"INPUT", "A1"}}}}));
    EXPECT_EQ(p->labelCount(), 0u);
    ASSERT_TRUE(p->saveLabel(sampleLabel("永", 1, "A1a"), d)) << all(d);
    EXPECT_TRUE(p->integrityCheck(d)) << all(d);
  }
  auto p = Project::open(path, d, OpenMode::ReadOnly);
  ASSERT_TRUE(p) << all(d);
  EXPECT_EQ(p->labels(), (std::vector<StoredLabel>{sampleLabel("永", 1, "A1a")}));
}

// tests/data/project/bad: every file fails with its expected code, names the
// path, and is byte-for-byte unchanged afterwards (opened from a copy so a
// bug cannot damage the committed files).
TEST(Project, BadFilesAreRefusedAndNeverWritten) {
  const fs::path bad = fs::path(BIFA_TEST_DATA) / "project" / "bad";
  std::ifstream list(bad / "expected.txt");
  ASSERT_TRUE(list) << bad;
  TempDir dir;
  int checked = 0;
  std::string line;
  while (std::getline(list, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    std::string file, code;
    fields >> file >> code;
    const fs::path copy = dir.path / file;
    fs::copy_file(bad / file, copy);
    const std::string before = readBytes(copy);
    for (OpenMode mode : {OpenMode::OpenOrCreate, OpenMode::OpenExisting, OpenMode::ReadOnly}) {
      Diagnostics d;
      EXPECT_FALSE(Project::open(copy.string(), d, mode).has_value()) << file;
      ASSERT_FALSE(d.empty()) << file;
      EXPECT_EQ(d.front().code, code) << file << ": " << all(d);
      EXPECT_EQ(d.front().where.file, copy.string());
      EXPECT_EQ(d.front().severity, Severity::Error);
    }
    EXPECT_EQ(readBytes(copy), before) << file << " was modified";
    EXPECT_EQ(std::distance(fs::directory_iterator(dir.path), fs::directory_iterator()), checked + 1)
        << "a journal or WAL file was left beside " << file;
    ++checked;
  }
  EXPECT_EQ(checked, 6);
}

// A writer killed with SIGKILL mid-save loses at most the edit in flight.
// The child saves characters c0, c1, ... (each about 64 KB, so a kill lands
// inside a write most of the time) and reports each committed index on a
// pipe; the parent kills it at varying moments, then checks the file.
TEST(Project, KilledWriterLosesAtMostTheEditInFlight) {
  TempDir dir;
  const std::string path = (dir.path / "killed.bifa").string();
  const std::string payload(64 * 1024, 'x');
  int lastCommitted = -1;
  for (int round = 0; round < 4; ++round) {
    int fds[2];
    ASSERT_EQ(::pipe(fds), 0);
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      ::close(fds[0]);
      Diagnostics d;
      auto p = Project::open(path, d);
      if (!p) ::_exit(2);
      for (int i = lastCommitted + 1;; ++i) {
        const std::string traces = "{\"n\": " + std::to_string(i) + ", \"pad\": \"" + payload + "\"}";
        if (!p->saveCharacter({"c" + std::to_string(i), traces}, d)) ::_exit(3);
        if (::write(fds[1], &i, sizeof i) != sizeof i) ::_exit(4);
      }
    }
    ::close(fds[1]);
    // Wait for a few commits, then kill at a moment that varies per round.
    int got = 0;
    int value = 0;
    while (got < 5 + round * 3 && ::read(fds[0], &value, sizeof value) == sizeof value) {
      lastCommitted = value;
      ++got;
    }
    ::usleep(useconds_t(500 + round * 1700));
    ::kill(child, SIGKILL);
    int status = 0;
    ::waitpid(child, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status)) << "child exited with " << WEXITSTATUS(status);
    while (::read(fds[0], &value, sizeof value) == sizeof value) lastCommitted = value;
    ::close(fds[0]);

    Diagnostics d;
    auto p = Project::open(path, d, OpenMode::OpenExisting);  // rolls back a hot journal
    ASSERT_TRUE(p) << all(d);
    EXPECT_TRUE(p->integrityCheck(d)) << all(d);
    const std::vector<std::string> labels = p->characterLabels();
    const std::set<std::string> present(labels.begin(), labels.end());
    for (int i = 0; i <= lastCommitted; ++i) {
      std::string label = "c";  // appended, not "c" + ...: GCC 12 warns falsely (-Wrestrict)
      label += std::to_string(i);
      ASSERT_TRUE(present.count(label)) << "lost committed edit " << i;
    }
    // Nothing beyond the one edit in flight.
    EXPECT_LE(int(labels.size()), lastCommitted + 2);
    const auto c = p->character("c" + std::to_string(lastCommitted));
    ASSERT_TRUE(c);
    EXPECT_EQ(c->traces,
              "{\"n\": " + std::to_string(lastCommitted) + ", \"pad\": \"" + payload + "\"}");
    lastCommitted = int(labels.size()) - 1;  // the in-flight edit may have landed
  }
}

}  // namespace
}  // namespace bifa::project
