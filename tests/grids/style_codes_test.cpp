// A pack's style codes (issue 19): the list type, codes.csv and its
// bad-input folder (tests/data/grids/codes/bad/MANIFEST.tsv, written by its
// generate.py), the shipped Yan list, and the grid and compiler reading a
// declared list.
#include "bifa/codes/style_code_list.h"
#include "bifa/codes/style_codes.h"
#include "bifa/grids/compiler.h"
#include "bifa/grids/csv.h"
#include "bifa/grids/style_codes_csv.h"

#include "bad_manifest.h"
#include "test_files.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <sstream>

namespace fs = std::filesystem;
using bifa::codes::StyleCode;
using bifa::codes::StyleCodeList;

namespace {

const fs::path kBad = fs::path(BIFA_TEST_DATA) / "grids" / "codes" / "bad";

std::string header() {
  std::string h;
  for (int c = 0; c < bifa::grids::kColumnCount; ++c) h += (c ? "," : "") + std::string(bifa::grids::columnName(c));
  return h;
}

// One data row: INPUT, LENGX as given, every other cell don't care.
std::string row(const std::string& input, const std::string& style) {
  std::string r = input;
  for (int c = 1; c < bifa::grids::kStyleColumn; ++c) r += ",-";
  return r + "," + style;
}

bool has(const bifa::Diagnostics& ds, const std::string& code) {
  for (const bifa::Diagnostic& d : ds)
    if (d.code == code) return true;
  return false;
}

StyleCodeList liuLike() {
  StyleCodeList list;  // Figure 4.5 ...
  EXPECT_FALSE(list.add({"A1x", "A1", "wedge head", "a variant Yan lacks", "永:2"}));  // ... plus A1x
  list.setSource("pack liu-x (codes.csv)");
  return list;
}

}  // namespace

TEST(StyleCodeList, DefaultIsFigure45) {
  const StyleCodeList list;
  ASSERT_EQ(list.size(), bifa::codes::kStyleCodes.size());
  EXPECT_TRUE(list.isFigure45());
  EXPECT_EQ(list.source(), "seed Figure 4.5");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const StyleCode& e = list.entries()[i];
    EXPECT_EQ(e.code, bifa::codes::kStyleCodes[i]);
    EXPECT_EQ(e.input, e.code.substr(0, 2));
    EXPECT_FALSE(e.name.empty()) << e.code;
    EXPECT_FALSE(bifa::codes::checkStyleCode(e).has_value()) << e.code;
  }
  EXPECT_TRUE(list.contains("H1b"));
  EXPECT_FALSE(list.contains("A1x"));
  EXPECT_FALSE(list.contains("A1"));
}

TEST(StyleCodeList, RulesOfOneEntry) {
  const auto problem = [](StyleCode e) { return std::string(bifa::codes::styleCodeProblem(e)); };
  EXPECT_EQ(problem({"A1x", "A1", "n", "", ""}), "");
  EXPECT_EQ(problem({"A1x2", "A1", "n", "", "永:12.3"}), "");
  EXPECT_EQ(problem({"A1", "A1", "n", "", ""}), "bad-code");
  EXPECT_EQ(problem({"A1abcdefghi", "A1", "n", "", ""}), "bad-code");  // 9 letters
  EXPECT_EQ(problem({"A1-", "A1", "n", "", ""}), "bad-code");
  EXPECT_EQ(problem({"A1x", "Z1", "n", "", ""}), "bad-input");
  EXPECT_EQ(problem({"B1x", "A1", "n", "", ""}), "input-mismatch");
  EXPECT_EQ(problem({"A1x", "A1", "", "", ""}), "empty-name");
  EXPECT_EQ(problem({"A1x", "A1", "a\tb", "", ""}), "bad-name");
  EXPECT_EQ(problem({"A1x", "A1", "n", "", "永2"}), "bad-example");
  EXPECT_EQ(problem({"A1x", "A1", "n", "", "永:0"}), "bad-example");
  EXPECT_EQ(problem({"A1x", "A1", "n", "", "永:2."}), "bad-example");
}

TEST(StyleCodeList, EditsAreTransactional) {
  StyleCodeList list;
  const StyleCodeList before = list;
  EXPECT_TRUE(list.add({"A1a", "A1", "again", "", ""}).has_value());       // listed already
  EXPECT_TRUE(list.add({"A1x", "B1", "wrong input", "", ""}).has_value());  // refused by the rules
  EXPECT_TRUE(list.rename("A1a", "A1b").has_value());                        // onto an existing code
  EXPECT_TRUE(list.rename("A1a", "B1z").has_value());                        // into another INPUT
  EXPECT_TRUE(list.rename("Q1a", "A1z").has_value());                        // not listed
  EXPECT_EQ(list, before);

  EXPECT_FALSE(list.add({"A1x", "A1", "wedge", "", ""}, 11));
  EXPECT_EQ(list.entries()[11].code, "A1x");
  EXPECT_FALSE(list.rename("A1x", "A1y"));
  EXPECT_EQ(list.indexOf("A1y"), std::optional<std::size_t>(11));
  EXPECT_EQ(list.find("A1y")->name, "wedge");
  EXPECT_EQ(list.retire("A1y"), std::optional<std::size_t>(11));
  EXPECT_FALSE(list.retire("A1y").has_value());
  EXPECT_EQ(list, before);
}

TEST(StyleCodesCsv, RoundTripsAndShipsYan) {
  const StyleCodeList figure;
  const std::string text = bifa::grids::writeStyleCodes(figure);
  const bifa::grids::StyleCodesRead back = bifa::grids::readStyleCodes(text, "codes.csv", "figure");
  ASSERT_TRUE(back.ok()) << (back.diagnostics.empty() ? "" : back.diagnostics[0].message);
  EXPECT_EQ(back.codes.entries(), figure.entries());
  EXPECT_EQ(back.codes.source(), "figure");
  // styles/yan/codes.csv is Figure 4.5 written out (bifa codes export figure-4.5).
  EXPECT_EQ(bifa::test::readBytes(fs::path(BIFA_SOURCE_DIR) / "styles" / "yan" / "codes.csv"), text);

  const StyleCodeList liu = liuLike();
  const bifa::grids::StyleCodesRead liuBack = bifa::grids::readStyleCodes(bifa::grids::writeStyleCodes(liu));
  ASSERT_TRUE(liuBack.ok());
  EXPECT_EQ(liuBack.codes.entries(), liu.entries());
  EXPECT_FALSE(liuBack.codes.isFigure45());
}

TEST(StyleCodesCsv, BadInputFolder) {
  std::set<std::string> listed;
  int cases = 0;
  for (const bifa::test::ManifestEntry& row : bifa::test::readManifest(kBad / "MANIFEST.tsv")) {
    const std::string& file = row.file;
    const std::string& code = row.code;
    listed.insert(file);
    ++cases;
    const bifa::grids::StyleCodesRead r = bifa::grids::readStyleCodesFile(kBad / file);
    if (row.expect == "should-load") {
      EXPECT_TRUE(r.ok()) << file << ": " << (r.diagnostics.empty() ? "" : bifa::format(r.diagnostics[0]));
      EXPECT_FALSE(r.codes.empty()) << file;
      continue;
    }
    EXPECT_FALSE(r.ok()) << file;
    bool found = false;
    for (const bifa::Diagnostic& d : r.diagnostics)
      if (d.code == code) {
        found = true;
        EXPECT_EQ(d.where.line, row.line) << file;
        EXPECT_EQ(d.where.column, row.column) << file;
        EXPECT_NE(d.where.file.find(file), std::string::npos) << file;
      }
    EXPECT_TRUE(found) << file << " should report " << code;
  }
  EXPECT_GE(cases, 15);
  // Every file of the folder is a listed case.
  for (const auto& e : fs::directory_iterator(kBad))
    if (e.path().extension() == ".csv") {
      EXPECT_TRUE(listed.count(e.path().filename().string())) << e.path();
    }
}

TEST(StyleCodesCsv, GridReadsTheDeclaredList) {
  const std::string grid = header() + "\n" + row("A1", "A1a") + "\n" + row("A1", "A1x") + "\n";
  // Figure 4.5 refuses A1x, and says whose list it is.
  const bifa::grids::CsvImport yan = bifa::grids::importCsv(grid, "grid.csv");
  ASSERT_TRUE(has(yan.diagnostics, "grid.unknown-style"));
  EXPECT_NE(yan.diagnostics.back().message.find("seed Figure 4.5"), std::string::npos);
  // The Liu-like list accepts it; the compiler too.
  const StyleCodeList liu = liuLike();
  const bifa::grids::CsvImport withA1x = bifa::grids::importCsv(grid, "grid.csv", "liu-x", liu);
  EXPECT_TRUE(withA1x.ok());
  EXPECT_TRUE(withA1x.diagnostics.empty());
  bifa::grids::CompileOptions options;
  EXPECT_FALSE(bifa::grids::compileToClips(withA1x.grid, options).ok());  // Figure 4.5 by default
  options.codes = liu;
  const bifa::grids::CompileResult compiled = bifa::grids::compileToClips(withA1x.grid, options);
  ASSERT_TRUE(compiled.ok());
  EXPECT_NE(compiled.clips.find("(style A1x)"), std::string::npos);
  // A code of neither list: refused, naming the pack's list.
  const bifa::grids::CsvImport unknown =
      bifa::grids::importCsv(header() + "\n" + row("A1", "A1q") + "\n", "grid.csv", "liu-x", liu);
  ASSERT_TRUE(has(unknown.diagnostics, "grid.unknown-style"));
  EXPECT_NE(unknown.diagnostics.back().message.find("pack liu-x (codes.csv)"), std::string::npos);
  // STYLE's declared INPUT against the row's INPUT.
  const bifa::grids::CsvImport mismatch =
      bifa::grids::importCsv(header() + "\n" + row("B1", "A1x") + "\n", "grid.csv", "liu-x", liu);
  ASSERT_TRUE(has(mismatch.diagnostics, "grid.style-input-mismatch"));
  EXPECT_NE(mismatch.diagnostics.back().message.find("refines INPUT A1, not INPUT B1"), std::string::npos);
}
