// The workbench's code editor (issue 19), in-process and offscreen: a code
// added, renamed and retired through the grid's undo stack, the grid rows
// and profiles following a rename, a retire refused while a row concludes
// the code, and the edited list saved to a project and an exported pack.
#include "codes_panel.h"
#include "grid_table_model.h"
#include "main_window.h"

#include "bifa/inference/style_pack.h"

#include <QAbstractItemModelTester>
#include <QApplication>
#include <QStandardPaths>
#include <QTableWidget>
#include <QUndoStack>

#include <gtest/gtest.h>

#include <filesystem>

using namespace bifa;
using workbench::MainWindow;

namespace {

workbench::WorkbenchPaths paths() {
  return {BIFA_DATA_DIR, std::string(BIFA_SOURCE_DIR) + "/styles",
          std::string(BIFA_SOURCE_DIR) + "/engine/models/phase1_mlp.txt"};
}

std::vector<std::string> stylesOf(const grids::Grid& g) {
  std::vector<std::string> out;
  for (const grids::Row& r : g.rows) out.push_back(r.style);
  return out;
}

int styleColumn() { return grids::kStyleColumn; }

}  // namespace

class CodesEditorTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    qputenv("QT_QPA_PLATFORM", "offscreen");
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName("bifa-test");
    s_app = new QApplication(s_argc, s_argv);
  }
  static void TearDownTestSuite() { delete s_app; }
  void SetUp() override {
    window = std::make_unique<MainWindow>(paths());
    window->resize(1600, 1000);
    window->show();
    QString error;
    ASSERT_TRUE(window->openPack("yan", &error)) << error.toStdString();
    window->showCharacter(QStringLiteral("永"));
    ASSERT_TRUE(window->settle());
  }
  std::unique_ptr<MainWindow> window;
  static inline int s_argc = 1;
  static inline char s_name[] = "codes_editor_test";
  static inline char* s_argv[] = {s_name, nullptr};
  static inline QApplication* s_app = nullptr;
};

TEST_F(CodesEditorTest, AddRenameRetireAndUndo) {
  QAbstractItemModelTester tester(window->model(), QAbstractItemModelTester::FailureReportingMode::Fatal);
  const codes::StyleCodeList yan = window->styleCodes();
  const grids::Grid grid = window->model()->grid();
  const brush::ProfileSet profiles = window->profiles();
  ASSERT_EQ(yan.size(), 58u);
  EXPECT_EQ(window->codesPanel()->table()->rowCount(), 58);

  // Add: listed after A1k, with A1's profile as its own.
  QString error;
  ASSERT_TRUE(window->addCode({"A1x", "A1", "wedge head", "", ""}, &error)) << error.toStdString();
  EXPECT_EQ(window->styleCodes().indexOf("A1x"), std::optional<std::size_t>(11));
  ASSERT_NE(window->profiles().find("A1x"), nullptr);
  ASSERT_EQ(window->profiles().find("A1x")->ranges.size(), window->profiles().find("A1")->ranges.size());
  EXPECT_EQ(window->profiles().find("A1x")->ranges[0].major, window->profiles().find("A1")->ranges[0].major);
  EXPECT_EQ(window->codesPanel()->table()->rowCount(), 59);
  // A row may now conclude it, with no STYLE problem.
  const int r = window->model()->rowOf("r4");
  ASSERT_TRUE(window->setCell("r4", "STYLE", "A1x"));
  EXPECT_TRUE(window->model()->cellProblem(r, styleColumn()).isEmpty()) << window->model()->cellProblem(r, styleColumn()).toStdString();
  // An unknown code still has one, naming the list.
  ASSERT_TRUE(window->setCell("r5", "STYLE", "A1q"));
  EXPECT_TRUE(window->model()->cellProblem(window->model()->rowOf("r5"), styleColumn()).contains("not a style code of"));
  window->undoStack()->undo();

  // Refused, changing nothing: a code of another INPUT, a duplicate, a retire while concluded.
  const int steps = window->undoStack()->index();
  EXPECT_FALSE(window->addCode({"B1x", "A1", "wrong", "", ""}, &error));
  EXPECT_FALSE(window->addCode({"A1x", "A1", "again", "", ""}, &error));
  EXPECT_FALSE(window->renameCode("A1x", "A1a", &error));
  EXPECT_FALSE(window->retireCode("A1x", &error));
  EXPECT_TRUE(error.contains("r4")) << error.toStdString();
  EXPECT_EQ(window->undoStack()->index(), steps);

  // Rename: the list, the row and the profile follow, in one step.
  ASSERT_TRUE(window->renameCode("A1x", "A1y", &error)) << error.toStdString();
  EXPECT_EQ(window->undoStack()->index(), steps + 1);
  EXPECT_FALSE(window->styleCodes().contains("A1x"));
  EXPECT_EQ(window->styleCodes().indexOf("A1y"), std::optional<std::size_t>(11));
  EXPECT_EQ(window->model()->grid().rows[std::size_t(r)].style, "A1y");
  EXPECT_EQ(window->profiles().find("A1x"), nullptr);
  ASSERT_NE(window->profiles().find("A1y"), nullptr);
  EXPECT_EQ(window->profiles().find("A1y")->code, "A1y");
  ASSERT_TRUE(window->settle());
  window->undoStack()->undo();
  EXPECT_EQ(window->model()->grid().rows[std::size_t(r)].style, "A1x");
  EXPECT_TRUE(window->styleCodes().contains("A1x"));
  window->undoStack()->redo();
  EXPECT_EQ(window->model()->grid().rows[std::size_t(r)].style, "A1y");

  // Retire once no row concludes it; undo brings code and profile back.
  window->undoStack()->undo();  // the rename
  window->undoStack()->undo();  // r4 back to A1a
  ASSERT_TRUE(window->retireCode("A1x", &error)) << error.toStdString();
  EXPECT_FALSE(window->styleCodes().contains("A1x"));
  EXPECT_EQ(window->profiles().find("A1x"), nullptr);
  window->undoStack()->undo();
  EXPECT_TRUE(window->styleCodes().contains("A1x"));
  EXPECT_NE(window->profiles().find("A1x"), nullptr);

  // Undo to the start: the pack as it was opened.
  while (window->undoStack()->canUndo()) window->undoStack()->undo();
  ASSERT_TRUE(window->settle());
  EXPECT_EQ(window->styleCodes(), yan);
  EXPECT_EQ(window->model()->grid(), grid);
  EXPECT_EQ(window->profiles().profiles.size(), profiles.profiles.size());
}

// A name typed into the table is one undoable edit of the list.
TEST_F(CodesEditorTest, ANameEditedInTheTableIsUndoable) {
  QTableWidget* table = window->codesPanel()->table();
  ASSERT_TRUE(window->codesPanel()->selectCode(QStringLiteral("B1c")));
  QTableWidgetItem* name = table->item(table->currentRow(), workbench::CodesPanel::kName);
  ASSERT_NE(name, nullptr);
  const std::string before = window->styleCodes().find("B1c")->name;
  name->setText(QStringLiteral("heavy vertical"));
  QCoreApplication::processEvents();  // the edit is queued
  EXPECT_EQ(window->styleCodes().find("B1c")->name, "heavy vertical");
  window->undoStack()->undo();
  EXPECT_EQ(window->styleCodes().find("B1c")->name, before);
  // A name the rules refuse changes nothing.
  QString error;
  EXPECT_FALSE(window->editCode(QStringLiteral("B1c"), workbench::CodesPanel::kName, QString(), &error));
  EXPECT_EQ(window->styleCodes().find("B1c")->name, before);
}

// Renaming a code of the shipped list renames every row that concludes it.
TEST_F(CodesEditorTest, RenamingAShippedCodeRenamesItsRows) {
  const std::vector<std::string> before = stylesOf(window->model()->grid());
  const auto a1a = std::count(before.begin(), before.end(), "A1a");
  ASSERT_EQ(a1a, 3);
  QString error;
  ASSERT_TRUE(window->renameCode("A1a", "A1z", &error)) << error.toStdString();
  const std::vector<std::string> after = stylesOf(window->model()->grid());
  EXPECT_EQ(std::count(after.begin(), after.end(), "A1z"), 3);
  EXPECT_EQ(std::count(after.begin(), after.end(), "A1a"), 0);
  ASSERT_TRUE(window->settle());
  window->undoStack()->undo();
  EXPECT_EQ(stylesOf(window->model()->grid()), before);
}

// The edited list is saved with the project and with an exported pack, and
// both load back with the new code.
TEST_F(CodesEditorTest, TheEditedListIsSavedAndLoadsBack) {
  const std::string project = ::testing::TempDir() + "/codes_editor_test.bifa";
  const std::filesystem::path packDir = ::testing::TempDir() + "/codes_editor_pack";
  std::filesystem::remove(project);
  std::filesystem::remove_all(packDir);
  QString error;
  ASSERT_TRUE(window->saveProjectAs(QString::fromStdString(project), &error)) << error.toStdString();
  ASSERT_TRUE(window->addCode({"A1x", "A1", "wedge head", "a Liu variant", "永:1"}, &error)) << error.toStdString();
  ASSERT_TRUE(window->setCell("r4", "STYLE", "A1x"));
  ASSERT_TRUE(window->settle());

  MainWindow other(paths());
  ASSERT_TRUE(other.openProject(QString::fromStdString(project), &error)) << error.toStdString();
  EXPECT_TRUE(other.styleCodes().contains("A1x"));
  EXPECT_EQ(other.styleCodes().find("A1x")->example, "永:1");
  EXPECT_EQ(other.model()->grid(), window->model()->grid());
  EXPECT_TRUE(other.model()->cellProblem(other.model()->rowOf("r4"), styleColumn()).isEmpty());
  EXPECT_NE(other.profiles().find("A1x"), nullptr);

  ASSERT_TRUE(window->exportPack(QString::fromStdString(packDir.string()), &error)) << error.toStdString();
  ASSERT_TRUE(std::filesystem::exists(packDir / "codes.csv"));
  const inference::StylePackLoad back = inference::loadStylePack(packDir);
  ASSERT_TRUE(back.ok()) << (back.diagnostics.empty() ? "" : format(back.diagnostics[0]));
  EXPECT_TRUE(back.pack.codes.contains("A1x"));
  EXPECT_EQ(back.pack.grid.rows[3].style, "A1x");
  std::filesystem::remove(project);
  std::filesystem::remove_all(packDir);
}

// A pack that declares its own codes opens with them.
TEST_F(CodesEditorTest, APackDeclaringItsCodesOpensWithThem) {
  QString error;
  ASSERT_TRUE(window->openPack(QString::fromStdString(std::string(BIFA_TEST_DATA) + "/packs/liu-x"), &error))
      << error.toStdString();
  ASSERT_TRUE(window->settle());
  EXPECT_TRUE(window->styleCodes().contains("A1x"));
  const int r = window->model()->rowOf("r4");
  EXPECT_EQ(window->model()->grid().rows[std::size_t(r)].style, "A1x");
  EXPECT_TRUE(window->model()->cellProblem(r, styleColumn()).isEmpty());
  EXPECT_TRUE(window->codesPanel()->selectCode(QStringLiteral("A1x")));
}
