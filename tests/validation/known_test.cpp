// Known cases (issue 5): folders tests/data/validation/known/<case>/ with
// grid.csv and expected.txt (formatReport's output). BIFA_UPDATE_GOLDEN=1
// rewrites the expected files.
#include "bifa/grids/csv.h"
#include "bifa/validation/validate.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace bifa::validation {
namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(Known, Cases) {
  const std::filesystem::path root = std::filesystem::path(BIFA_TEST_DATA) / "validation" / "known";
  std::vector<std::filesystem::path> dirs;
  for (const auto& e : std::filesystem::directory_iterator(root))
    if (e.is_directory()) dirs.push_back(e.path());
  std::sort(dirs.begin(), dirs.end());
  ASSERT_GE(dirs.size(), 5u);
  for (const auto& d : dirs) {
    SCOPED_TRACE(d.filename().string());
    const auto imp = grids::importCsv(slurp(d / "grid.csv"), "grid.csv", d.filename().string());
    const std::string got = formatReport(validateGrid(imp.grid));
    if (std::getenv("BIFA_UPDATE_GOLDEN")) {
      std::ofstream(d / "expected.txt", std::ios::binary) << got;
      continue;
    }
    EXPECT_EQ(got, slurp(d / "expected.txt"));
  }
}

// The faithful transcription of the Appendix (styles/yan/GRID_NOTES.md).
TEST(Known, YanAppendixGridFindsOverlapsAndGaps) {
  const auto imp = grids::importCsv(slurp(std::filesystem::path(BIFA_SOURCE_DIR) / "styles/yan/grid.appendix.csv"),
                                    "grid.appendix.csv", "yan");
  const ValidationReport r = validateGrid(imp.grid);
  EXPECT_FALSE(r.ok());
  EXPECT_GT(r.count(FindingKind::Overlap), 0u);
  EXPECT_GT(r.count(FindingKind::Gap), 0u);
  // Applying the proposals repeatedly leaves no errors.
  const grids::Grid fixed = fixUntilClean(imp.grid);
  EXPECT_TRUE(validateGrid(fixed).ok()) << formatReport(validateGrid(fixed));
}

// The shipped grid, fixed by hand (styles/yan/FIXES.md): exclusive and
// complete, small, and without same-style overlaps or redundant rows.
TEST(Known, ShippedYanGridIsExclusiveAndComplete) {
  const auto imp = grids::importCsv(slurp(std::filesystem::path(BIFA_SOURCE_DIR) / "styles/yan/grid.csv"), "grid.csv", "yan");
  ASSERT_FALSE(imp.grid.rows.empty());
  EXPECT_LT(imp.grid.rows.size(), 120u);
  const ValidationReport r = validateGrid(imp.grid);
  EXPECT_TRUE(r.ok()) << formatReport(r);
  EXPECT_EQ(r.count(FindingKind::Overlap), 0u);
  EXPECT_EQ(r.count(FindingKind::Gap), 0u);
  EXPECT_EQ(r.count(Severity::Warning), 0u) << formatReport(r);
}

TEST(Known, FixesCloseGapsAndSplitConflicts) {
  const std::string csv =
      "INPUT,HEADX,HEADY,TAILX,TAILY,STRKN,MAXX,MAXY,NTH,LENGX,LENGY,HEAD,TAIL,BEFORE1,NEXT1,BEFORE2,NEXT2,STYLE\n"
      "A1,,,,,,,,,>=100,,NULL,,,,,,A1a\n"
      "A1,,,,,>=10,,,,>=150,,,,,,,,A1b\n";
  const auto imp = grids::importCsv(csv, "g.csv", "g");
  const grids::Grid fixed = fixUntilClean(imp.grid);
  const ValidationReport r = validateGrid(fixed);
  EXPECT_TRUE(r.ok()) << formatReport(r) << grids::exportCsv(fixed);
}

}  // namespace
}  // namespace bifa::validation
