#include "grid_table_model.h"

#include "bifa/grids/csv.h"

#include <QAbstractItemModelTester>
#include <QGuiApplication>

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

using namespace bifa;

namespace {

grids::Grid yanGrid() {
  std::ifstream in(std::string(BIFA_SOURCE_DIR) + "/styles/yan/grid.csv");
  std::stringstream ss;
  ss << in.rdbuf();
  grids::CsvImport import = grids::importCsv(ss.str(), "grid.csv", "yan");
  return import.grid;
}

}  // namespace

class GridModelTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    qputenv("QT_QPA_PLATFORM", "offscreen");
    s_app = new QGuiApplication(s_argc, s_argv);
  }
  static void TearDownTestSuite() { delete s_app; }
  // QGuiApplication keeps references to argc/argv for its lifetime.
  static inline int s_argc = 1;
  static inline char s_name[] = "grid_model_test";
  static inline char* s_argv[] = {s_name, nullptr};
  static inline QGuiApplication* s_app = nullptr;
};

TEST_F(GridModelTest, PassesTheModelTesterThroughEdits) {
  workbench::GridTableModel model;
  QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::Fatal);
  const grids::Grid grid = yanGrid();
  ASSERT_FALSE(grid.rows.empty());
  model.setGrid(grid);
  EXPECT_EQ(model.rowCount(), int(grid.rows.size()));
  EXPECT_EQ(model.columnCount(), grids::kColumnCount + 1);  // and the comment
  EXPECT_EQ(model.headerData(workbench::GridTableModel::kCommentColumn, Qt::Horizontal).toString(), "COMMENT");
  EXPECT_EQ(model.headerData(0, Qt::Horizontal).toString(), "INPUT");
  EXPECT_EQ(model.headerData(grids::kStyleColumn, Qt::Horizontal).toString(), "STYLE");
  EXPECT_EQ(model.headerData(0, Qt::Vertical).toString(), "r1");
  ASSERT_TRUE(model.insertRows(1, 2));
  EXPECT_EQ(model.rowCount(), int(grid.rows.size()) + 2);
  // New rows get fresh, unique ids.
  EXPECT_EQ(model.headerData(1, Qt::Vertical).toString(), QString("r%1").arg(grid.rows.size() + 1));
  ASSERT_TRUE(model.removeRows(1, 2));
  EXPECT_EQ(model.grid(), grid);
  EXPECT_FALSE(model.removeRows(0, model.rowCount() + 1));
}

TEST_F(GridModelTest, BadCellKeepsItsTextAndExplainsItself) {
  workbench::GridTableModel model;
  model.setGrid(yanGrid());
  const QModelIndex lengx = model.index(0, int(engine::Attr::LENGX));
  ASSERT_TRUE(model.setData(lengx, ">=200 <"));
  EXPECT_EQ(model.data(lengx).toString(), ">=200 <");  // nothing lost
  EXPECT_FALSE(model.grid().rows[0].cell(engine::Attr::LENGX).valid);
  EXPECT_TRUE(model.data(lengx, Qt::BackgroundRole).isValid());
  EXPECT_TRUE(model.data(lengx, Qt::ToolTipRole).toString().contains("condition."));
  ASSERT_TRUE(model.setData(lengx, ">=200 <300"));
  EXPECT_TRUE(model.grid().rows[0].cell(engine::Attr::LENGX).valid);
  EXPECT_FALSE(model.data(lengx, Qt::ToolTipRole).isValid());
  const QModelIndex style = model.index(0, grids::kStyleColumn);
  ASSERT_TRUE(model.setData(style, "Z9z"));
  EXPECT_FALSE(model.cellProblem(0, grids::kStyleColumn).isEmpty());
  ASSERT_TRUE(model.setData(style, "A1b"));
  EXPECT_TRUE(model.cellProblem(0, grids::kStyleColumn).isEmpty());
  EXPECT_EQ(model.grid().rows[0].style, "A1b");
}
