// bifa pack diff's rows (issue 15): rows matched by content, not position.
#include "test_support.h"

#include "bifa/grids/csv.h"
#include "bifa/inference/grid_diff.h"

namespace bifa::inference {
namespace {

grids::Grid yanGrid() {
  const StylePackLoad yan = loadStylePack("yan", test::stylesDir());
  EXPECT_TRUE(yan.ok());
  return yan.pack.grid;
}

// The Yan grid with its CSV lines edited by `edit` (line 0 is the header).
grids::Grid edited(const std::function<void(std::vector<std::string>&)>& edit) {
  const StylePackLoad yan = loadStylePack("yan", test::stylesDir());
  std::vector<std::string> lines;
  std::istringstream in(yan.pack.gridCsv);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  edit(lines);
  std::string csv;
  for (const std::string& l : lines) csv += l + "\n";
  grids::CsvImport r = grids::importCsv(csv, "edited.csv", "yan");
  EXPECT_TRUE(r.ok());
  return r.grid;
}

TEST(GridDiff, SameGridIsEmpty) {
  const GridDiff d = diffGrids(yanGrid(), yanGrid());
  EXPECT_TRUE(d.empty());
  EXPECT_EQ(d.unchanged, yanGrid().rows.size());
}

TEST(GridDiff, AnInsertedRowDoesNotShiftTheOthers) {
  const grids::Grid after = edited([](auto& l) { l.insert(l.begin() + 5, "A1,,,,,,,,,>=150,,,,,,,,A1a"); });
  const GridDiff d = diffGrids(yanGrid(), after);
  EXPECT_EQ(d.added, std::vector<std::string>{"r5"});
  EXPECT_TRUE(d.removed.empty());
  EXPECT_TRUE(d.changed.empty());
  EXPECT_EQ(d.unchanged, yanGrid().rows.size());
}

TEST(GridDiff, ChangedRemovedAndCommentedRows) {
  const grids::Grid after = edited([](auto& l) {
    l[1].replace(l[1].find("<50"), 3, "<60");
    l.erase(l.begin() + 9);  // r9 (A1 -> A1i): another A1 row is not there to pair it with
  });
  const GridDiff d = diffGrids(yanGrid(), after);
  ASSERT_EQ(d.changed.size(), 1u);
  EXPECT_EQ(d.changed[0], (RowChange{"r1", "r1", {{"LENGX", "<50", "<60"}}}));
  EXPECT_EQ(d.removed, std::vector<std::string>{"r9"});
  EXPECT_TRUE(d.added.empty());
  EXPECT_EQ(d.unchanged, yanGrid().rows.size() - 2);
  const std::string text = formatGridDiff(d, yanGrid(), after);
  EXPECT_NE(text.find("changed r1 -> r1: LENGX \"<50\" -> \"<60\""), std::string::npos) << text;
  EXPECT_NE(text.find("0 rows added, 1 removed, 1 changed, 85 unchanged"), std::string::npos) << text;

  grids::Grid commented = yanGrid();
  commented.rows[3].comment = "checked against the Appendix";
  const GridDiff c = diffGrids(yanGrid(), commented);
  ASSERT_EQ(c.changed.size(), 1u);
  EXPECT_EQ(c.changed[0].cells, (std::vector<CellChange>{{"COMMENT", "", "checked against the Appendix"}}));
}

TEST(GridDiff, AStyleChangeIsAChangeOfTheSameRow) {
  grids::Grid after = yanGrid();
  after.rows[10].style = "A1b";
  const GridDiff d = diffGrids(yanGrid(), after);
  ASSERT_EQ(d.changed.size(), 1u);
  EXPECT_EQ(d.changed[0].before, after.rows[10].id);
  EXPECT_EQ(d.changed[0].cells.back().column, "STYLE");
}

}  // namespace
}  // namespace bifa::inference
