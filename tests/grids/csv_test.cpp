// CSV: byte-exact round trip of canonical files, the bad-input folder
// (tests/data/grids/bad/MANIFEST.tsv), and the shipped Yan grid.
#include "bifa/grids/csv.h"

#include "bad_manifest.h"
#include "test_files.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace fs = std::filesystem;
using bifa::grids::exportCsv;
using bifa::grids::importCsv;

namespace {

using bifa::test::readBytes;

const fs::path kData = fs::path(BIFA_TEST_DATA) / "grids";
const fs::path kYan = fs::path(BIFA_SOURCE_DIR) / "styles" / "yan" / "grid.csv";  // the fixed grid (FIXES.md)
// The faithful transcription of the Appendix (GRID_NOTES.md).
const fs::path kYanAppendix = fs::path(BIFA_SOURCE_DIR) / "styles" / "yan" / "grid.appendix.csv";

std::string header() {
  std::string h;
  for (int c = 0; c < bifa::grids::kColumnCount; ++c) {
    if (c) h += ',';
    h += bifa::grids::columnName(c);
  }
  return h + "\n";
}

TEST(Csv, HeaderDerivesFromSchema) {
  ASSERT_EQ(bifa::grids::kColumnCount, 18);
  EXPECT_EQ(bifa::grids::columnName(0), "INPUT");
  EXPECT_EQ(bifa::grids::columnName(16), "NEXT2");
  EXPECT_EQ(bifa::grids::columnName(17), "STYLE");
  bifa::grids::Grid empty;
  EXPECT_EQ(exportCsv(empty), header());
}

TEST(Csv, RoundTripIsByteExact) {
  std::vector<std::string> texts = {
      header(),
      header() + "A1,,,,,,,,,>=100 <150,,NULL,NULL,,,,,A1a\n",
      // Quoting: commas, quotes and line breaks inside cells survive.
      header() + "A1,-,  -  ,,,\"=1\nor =2\",,,,,,\"B1B,\"\"x\"\"\",,,,,,A1a\n",
  };
  for (const auto& entry : fs::directory_iterator(kData / "golden"))
    texts.push_back(readBytes(entry.path() / "grid.csv"));
  texts.push_back(readBytes(kYan));
  texts.push_back(readBytes(kYanAppendix));
  for (const std::string& text : texts) {
    const auto imported = importCsv(text, "t.csv");
    for (const auto& d : imported.diagnostics)
      EXPECT_NE(d.code, "csv.non-canonical") << bifa::format(d);
    EXPECT_EQ(exportCsv(imported.grid), text);
  }
}

TEST(Csv, QuotedCellsAreDecoded) {
  const auto r = importCsv(header() + "A1,,,,,,,,,\">=100 <150\",,\"NULL or E1B\",,,,,,A1a\n");
  ASSERT_EQ(r.grid.rows.size(), 1u);
  EXPECT_EQ(r.grid.rows[0].cell(bifa::engine::Attr::LENGX).text, ">=100 <150");
  EXPECT_EQ(r.grid.rows[0].cell(bifa::engine::Attr::HEAD).text, "NULL or E1B");
  // Needless quotes are reported, and export drops them.
  bool reported = false;
  for (const auto& d : r.diagnostics) reported = reported || d.code == "csv.non-canonical";
  EXPECT_TRUE(reported);
  EXPECT_EQ(exportCsv(r.grid), header() + "A1,,,,,,,,,>=100 <150,,NULL or E1B,,,,,,A1a\n");
}

TEST(Csv, CrlfInputLoadsLossFreeAndExportsLf) {
  const std::string lf = header() + "A1,,,,,>15,,,,>=150,,NULL,NULL,,,,,A1a\n";
  std::string crlf;
  for (char c : lf) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  const auto a = importCsv(lf);
  const auto b = importCsv(crlf);
  ASSERT_TRUE(b.ok());
  EXPECT_EQ(a.grid, b.grid);
  EXPECT_EQ(exportCsv(b.grid), lf);
}

using bifa::test::ManifestEntry;

std::vector<ManifestEntry> manifest() { return bifa::test::readManifest(kData / "bad" / "MANIFEST.tsv"); }

TEST(Csv, BadInputFolder) {
  const auto entries = manifest();
  ASSERT_GE(entries.size(), 20u);
  std::set<std::string> listed;
  for (const ManifestEntry& e : entries) {
    SCOPED_TRACE(e.file);
    listed.insert(e.file);
    bifa::grids::CsvImport r;
    EXPECT_NO_THROW(r = importCsv(readBytes(kData / "bad" / e.file), e.file));
    const bifa::Diagnostic* hit = nullptr;
    if (e.expect == "should-fail") {
      ASSERT_FALSE(r.ok());
      for (const auto& d : r.diagnostics)
        if (d.severity == bifa::Severity::Error) {
          hit = &d;
          break;
        }
    } else {
      ASSERT_EQ(e.expect, "should-load");
      EXPECT_TRUE(r.ok());
      EXPECT_EQ(r.grid.rows.size(), 1u);
      for (const auto& d : r.diagnostics)
        if (d.code == e.code) {
          hit = &d;
          break;
        }
    }
    ASSERT_NE(hit, nullptr);
    EXPECT_EQ(hit->code, e.code) << bifa::format(*hit);
    EXPECT_EQ(hit->where.file, e.file);
    EXPECT_EQ(hit->where.line, e.line) << bifa::format(*hit);
    EXPECT_EQ(hit->where.column, e.column) << bifa::format(*hit);
    EXPECT_GE(hit->where.offset, 0);
  }
  // Every file of the folder is in the manifest.
  for (const auto& entry : fs::directory_iterator(kData / "bad")) {
    if (entry.path().extension() == ".csv") {
      EXPECT_TRUE(listed.count(entry.path().filename().string())) << entry.path();
    }
  }
}

TEST(Csv, CellDiagnosticNamesRowColumnAndCellOffset) {
  const auto r = importCsv(readBytes(kData / "bad" / "trailing-or.csv"), "trailing-or.csv");
  ASSERT_FALSE(r.ok());
  const auto& d = r.diagnostics.front();
  EXPECT_EQ(d.where.path, "r1.TAIL[6]");
  EXPECT_NE(d.message.find("expected a code, NULL or '!' after 'or'"), std::string::npos) << d.message;
  EXPECT_NE(d.message.find("row 1, column TAIL"), std::string::npos) << d.message;
  ASSERT_EQ(r.grid.rows.size(), 1u);
  EXPECT_FALSE(r.grid.rows[0].cell(bifa::engine::Attr::TAIL).valid);
  // The bad cell is kept verbatim, so the file still round-trips.
  EXPECT_EQ(exportCsv(r.grid), readBytes(kData / "bad" / "trailing-or.csv"));
}

TEST(Csv, Utf8Validator) {
  EXPECT_EQ(bifa::grids::firstInvalidUtf8("abc"), -1);
  EXPECT_EQ(bifa::grids::firstInvalidUtf8("\xe6\xb0\xb8"), -1);          // 永
  EXPECT_EQ(bifa::grids::firstInvalidUtf8("\xf0\x9f\x98\x80"), -1);      // U+1F600
  EXPECT_EQ(bifa::grids::firstInvalidUtf8("a\xe6\xb0"), 1);              // truncated
  EXPECT_EQ(bifa::grids::firstInvalidUtf8("ab\xed\xa0\x80"), 2);         // surrogate
  EXPECT_EQ(bifa::grids::firstInvalidUtf8("\xe0\x80\xaf"), 0);           // overlong
  EXPECT_EQ(bifa::grids::firstInvalidUtf8("\xf4\x90\x80\x80"), 0);       // > U+10FFFF
  EXPECT_EQ(bifa::grids::firstInvalidUtf8("\x80"), 0);
}

TEST(YanGrid, ParsesCleanlyWithEveryAppendixRow) {
  const auto r = importCsv(readBytes(kYanAppendix), kYanAppendix.string(), "yan");
  for (const auto& d : r.diagnostics) ADD_FAILURE() << bifa::format(d);
  ASSERT_EQ(r.grid.rows.size(), 70u);  // the Appendix prints 70 rows
  EXPECT_EQ(r.grid.name, "yan");
  EXPECT_EQ(r.grid.rows.front().id, "r1");
  EXPECT_EQ(r.grid.rows.back().id, "r70");
  // Spot checks against styles/yan/GRID_NOTES.md.
  auto cell = [&](int n, bifa::engine::Attr a) { return r.grid.rows[std::size_t(n - 1)].cell(a).text; };
  EXPECT_EQ(cell(3, bifa::engine::Attr::HEAD), "NULL");          // TINN
  EXPECT_EQ(cell(18, bifa::engine::Attr::HEADX), ">=250 or <150");
  EXPECT_EQ(cell(19, bifa::engine::Attr::BEFORE1), "!C1 !C2");   // iC1 iC2
  EXPECT_EQ(cell(30, bifa::engine::Attr::TAIL), "!NULL !A1H !A1T");
  EXPECT_EQ(cell(56, bifa::engine::Attr::NTH), "!=1 !=STRKN");   // !=] !=STRKN
  EXPECT_EQ(r.grid.rows[41].style, "C2a");
  EXPECT_EQ(r.grid.rows[66].style, "F5a");
}

TEST(YanGrid, StylesWithoutRows) {
  const auto r = importCsv(readBytes(kYanAppendix), "grid.appendix.csv");
  std::set<std::string> used;
  for (const auto& row : r.grid.rows) used.insert(row.style);
  std::vector<std::string> missing;
  for (const auto& s : bifa::grids::allStyleCodes())
    if (!used.count(s)) missing.push_back(s);
  EXPECT_EQ(bifa::grids::allStyleCodes().size(), 58u);
  EXPECT_EQ(missing, (std::vector<std::string>{"C2b", "F5b"}));
}

}  // namespace

// The documented grid limits (csv.h), at the limit and one above.
TEST(Csv, LimitsAtTheLimitAndOneAbove) {
  std::string rows = header();
  const std::string row = "A1,,,,,,,,,,,,,,,,,A1a\n";
  rows.reserve(rows.size() + row.size() * (bifa::grids::kMaxGridRows + 1));
  for (std::size_t i = 0; i < bifa::grids::kMaxGridRows; ++i) rows += row;
  const auto at = importCsv(rows, "big.csv");
  EXPECT_TRUE(at.ok());
  EXPECT_EQ(at.grid.rows.size(), bifa::grids::kMaxGridRows);
  rows += row;
  const auto above = importCsv(rows, "big.csv");
  ASSERT_FALSE(above.ok());
  EXPECT_EQ(above.diagnostics.back().code, "csv.too-many-rows");
  EXPECT_EQ(above.diagnostics.back().where.line, int(bifa::grids::kMaxGridRows) + 2);
  EXPECT_TRUE(above.grid.rows.empty());

  std::string text(bifa::grids::kMaxCsvBytes - 1, 'a');
  text += '\n';
  EXPECT_TRUE(bifa::grids::readCsv(text, "t.csv").diagnostics.empty());
  text += '\n';
  const auto big = bifa::grids::readCsv(text, "t.csv");
  ASSERT_EQ(big.diagnostics.size(), 1u);
  EXPECT_EQ(big.diagnostics[0].code, "csv.too-large");
  EXPECT_EQ(big.diagnostics[0].where.file, "t.csv");
  EXPECT_TRUE(big.records.empty());
}
