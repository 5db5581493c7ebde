// Autosave with crash recovery (issue 14, "Project and files"): the
// workbench runs on a project, takes two edits, and is killed with SIGKILL
// once they are in the file. Reopened, it shows both edits, and the file
// passes SQLite's integrity check. The kill is real: a child process.
#include "bifa/grids/csv.h"
#include "bifa/project/grid_rows.h"
#include "bifa/project/project.h"

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <spawn.h>
#include <string>
#include <sys/wait.h>
#include <thread>
#include <vector>

extern char** environ;

using namespace bifa;

namespace {

const std::string kDir = ::testing::TempDir() + "/crash_recovery";

// The stored cell of `row` in `column`, or "" when the row has none.
std::string storedCell(const project::Grid& grid, const std::string& row, const std::string& column) {
  for (const project::GridRow& r : grid.rows)
    if (r.id == row)
      for (const project::Cell& c : r.cells)
        if (c.column == column) return c.condition;
  return "";
}

bool editsStored(const std::string& path) {
  Diagnostics d;
  std::optional<project::Project> p = project::Project::open(path, d, project::OpenMode::ReadOnly);
  if (!p) return false;
  const std::optional<project::Grid> g = p->grid("yan", d);
  return g && storedCell(*g, "r74", "STYLE") == "E1a" && storedCell(*g, "r3", "HEADX") == ">=10";
}

}  // namespace

TEST(CrashRecovery, AKilledWorkbenchLosesNoCommittedEdit) {
  std::filesystem::remove_all(kDir);
  std::filesystem::create_directories(kDir);
  const std::string path = kDir + "/yan.bifa";
  {
    grids::CsvImport yan = grids::importCsvFile(std::string(BIFA_SOURCE_DIR) + "/styles/yan/grid.csv", "yan");
    ASSERT_FALSE(hasErrors(yan.diagnostics));
    Diagnostics d;
    std::optional<project::Project> p = project::Project::open(path, d);
    ASSERT_TRUE(p);
    project::Grid stored = project::fromGrid(yan.grid);
    stored.stylePack = "yan";  // a grid names a pack the project records
    ASSERT_TRUE(p->saveStylePack({"yan", "", ""}, d));
    ASSERT_TRUE(p->saveGrid(stored, d)) << (d.empty() ? "" : format(d[0]));
  }
  ASSERT_FALSE(editsStored(path));

  // The settings and autosave folders of the child are the test's own.
  setenv("XDG_CONFIG_HOME", kDir.c_str(), 1);
  setenv("XDG_DATA_HOME", kDir.c_str(), 1);
  setenv("QT_QPA_PLATFORM", "offscreen", 1);
  const std::string exe = std::string(BIFA_BIN_DIR) + "/bifa-workbench";
  std::vector<std::string> args = {exe, "--open", path, "--set-cell", "r74.STYLE=E1a", "--set-cell", "r3.HEADX=>=10"};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t child = 0;
  ASSERT_EQ(posix_spawn(&child, exe.c_str(), nullptr, nullptr, argv.data(), environ), 0);

  bool stored = false;
  for (int i = 0; i < 600 && !stored; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    stored = editsStored(path);
  }
  ASSERT_EQ(kill(child, SIGKILL), 0);
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the workbench exited by itself";
  EXPECT_EQ(WTERMSIG(status), SIGKILL);
  ASSERT_TRUE(stored) << "the edits did not reach " << path << " within 30 s";

  {
    Diagnostics d;
    std::optional<project::Project> p = project::Project::open(path, d, project::OpenMode::ReadOnly);
    ASSERT_TRUE(p);
    EXPECT_TRUE(p->integrityCheck(d));
  }
  // Reopened in the workbench, the grid it shows holds both edits.
  const std::string csv = kDir + "/reopened.csv";
  const std::string cmd = exe + " --open " + path + " --export-grid " + csv + " >/dev/null 2>&1";
  const int rc = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(rc));
  ASSERT_EQ(WEXITSTATUS(rc), 0);
  const grids::CsvImport reopened = grids::importCsvFile(csv, "yan");
  ASSERT_FALSE(hasErrors(reopened.diagnostics));
  bool styled = false, headx = false;
  for (const grids::Row& r : reopened.grid.rows) {
    styled |= r.id == "r74" && r.style == "E1a";
    headx |= r.id == "r3" && r.cell(engine::Attr::HEADX).text == ">=10";
  }
  EXPECT_TRUE(styled);
  EXPECT_TRUE(headx);
}
