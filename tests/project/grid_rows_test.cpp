// project::fromGrid / toGrid / gridCsv: the one converter between a grid
// and the project file's stored rows.
#include "bifa/grids/csv.h"
#include "bifa/project/grid_rows.h"

#include "test_files.h"

#include <gtest/gtest.h>


namespace bifa::project {
namespace {

std::string readGrid(const char* file) {
  return test::readBytes(std::string(BIFA_SOURCE_DIR) + "/styles/yan/" + file);
}

TEST(GridRows, ShippedGridsRoundTripThroughStoredRows) {
  for (const char* pack : {"grid.csv", "grid.appendix.csv"}) {
    const std::string csv = readGrid(pack);
    ASSERT_FALSE(csv.empty()) << pack;
    const grids::CsvImport original = grids::importCsv(csv, "grid.csv", pack);
    ASSERT_TRUE(original.ok()) << pack;
    const Grid stored = fromGrid(original.grid);
    EXPECT_EQ(stored.rows.size(), original.grid.rows.size());
    EXPECT_EQ(stored.columns.size(), std::size_t(grids::kColumnCount));
    // The stored CSV is the canonical export, and parses to the same grid.
    EXPECT_EQ(gridCsv(stored), grids::exportCsv(original.grid)) << pack;
    const grids::CsvImport back = toGrid(stored, "p.bifa:" + std::string(pack));
    ASSERT_TRUE(back.ok()) << pack;
    EXPECT_EQ(back.grid, original.grid) << pack;
  }
}

// A row's comment is stored as a cell of the COMMENT column, and comes back.
TEST(GridRows, CommentsAreStoredAndComeBack) {
  grids::CsvImport yan = grids::importCsv(readGrid("grid.csv"), "grid.csv", "yan");
  ASSERT_TRUE(yan.ok());
  yan.grid.rows[4].comment = "Yan's heavy head, as in 三";
  const Grid stored = fromGrid(yan.grid);
  EXPECT_EQ(stored.columns.back(), "COMMENT");
  EXPECT_EQ(stored.rows[4].cells.back().column, "COMMENT");
  const grids::CsvImport back = toGrid(stored, "p.bifa:yan");
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(back.grid.rows[4].comment, "Yan's heavy head, as in 三");
  EXPECT_EQ(grids::exportCsv(back.grid), grids::exportCsv(yan.grid));
}

TEST(GridRows, DontCareCellsAreNotStored) {
  const grids::CsvImport g = grids::importCsv(
      "INPUT,HEADX,HEADY,TAILX,TAILY,STRKN,MAXX,MAXY,NTH,LENGX,LENGY,HEAD,TAIL,BEFORE1,NEXT1,BEFORE2,NEXT2,STYLE\n"
      "A1,>100,,,,,,,,,,,,,,,,A1a\n",
      "t.csv");
  ASSERT_TRUE(g.ok());
  const Grid stored = fromGrid(g.grid);
  ASSERT_EQ(stored.rows.size(), 1u);
  ASSERT_EQ(stored.rows[0].cells.size(), 3u);  // INPUT, HEADX, STYLE
  EXPECT_EQ(stored.rows[0].cells[1].column, "HEADX");
  EXPECT_EQ(stored.rows[0].cells[1].condition, ">100");
  EXPECT_EQ(stored.rows[0].cells[2].column, "STYLE");
}

TEST(GridRows, ACellOfAnUnknownColumnIsAnErrorNotALoss) {
  Grid stored;
  stored.name = "t";
  stored.rows.push_back({"a", {{"INPUT", "A1"}, {"WIDTH", ">3"}, {"STYLE", "A1a"}}});
  const grids::CsvImport r = toGrid(stored, "p.bifa:t");
  ASSERT_FALSE(r.ok());
  const auto it = std::find_if(r.diagnostics.begin(), r.diagnostics.end(),
                               [](const Diagnostic& d) { return d.code == "project.unknown-column"; });
  ASSERT_NE(it, r.diagnostics.end());
  EXPECT_EQ(it->where.file, "p.bifa:t");
  EXPECT_EQ(it->where.line, 2);
  EXPECT_NE(it->message.find("WIDTH"), std::string::npos);
  // The known cells still parse, where a file of them would.
  ASSERT_EQ(r.grid.rows.size(), 1u);
  EXPECT_EQ(r.grid.rows[0].style, "A1a");
}

TEST(GridRows, StoredCellsGetTheDiagnosticsAFileWould) {
  Grid stored;
  stored.name = "t";
  stored.rows.push_back({"a", {{"INPUT", "A1"}, {"HEADX", ">>1"}, {"STYLE", "A1a"}}});
  const grids::CsvImport fromStore = toGrid(stored, "p.bifa:t");
  const grids::CsvImport fromFile = grids::importCsv(gridCsv(stored), "p.bifa:t", "t");
  ASSERT_FALSE(fromStore.ok());
  ASSERT_EQ(fromStore.diagnostics.size(), fromFile.diagnostics.size());
  for (std::size_t i = 0; i < fromFile.diagnostics.size(); ++i) {
    EXPECT_EQ(fromStore.diagnostics[i].code, fromFile.diagnostics[i].code);
    EXPECT_EQ(fromStore.diagnostics[i].where.offset, fromFile.diagnostics[i].where.offset);
  }
}

}  // namespace
}  // namespace bifa::project
