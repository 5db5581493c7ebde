// grids::importCsvFile: the file's size is checked before it is read.
#include "bifa/grids/csv.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace fs = std::filesystem;

namespace bifa::grids {
namespace {

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("bifa-csv-file-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

TEST(CsvFile, ReadsLikeImportCsvAndNamesTheGridAfterTheFile) {
  const fs::path p = scratch("mine.csv");
  const std::string text =
      "INPUT,HEADX,HEADY,TAILX,TAILY,STRKN,MAXX,MAXY,NTH,LENGX,LENGY,HEAD,TAIL,BEFORE1,NEXT1,BEFORE2,NEXT2,STYLE\n"
      "A1,>100,,,,,,,,,,,,,,,,A1a\n";
  std::ofstream(p, std::ios::binary) << text;
  const CsvImport f = importCsvFile(p);
  const CsvImport t = importCsv(text, p.string());
  ASSERT_TRUE(f.ok());
  EXPECT_EQ(f.grid, t.grid);
  EXPECT_EQ(f.grid.name, "mine");
  EXPECT_EQ(importCsvFile(p, "other").grid.name, "other");
}

TEST(CsvFile, MissingFilesAndFoldersAreCsvIo) {
  for (const fs::path& p : {scratch("none.csv"), fs::temp_directory_path()}) {
    const CsvImport r = importCsvFile(p);
    ASSERT_EQ(r.diagnostics.size(), 1u) << p;
    EXPECT_EQ(r.diagnostics[0].code, "csv.io");
    EXPECT_EQ(r.diagnostics[0].where.file, p.string());
  }
}

TEST(CsvFile, AtTheSizeLimitItIsReadAndOneByteAboveItIsNot) {
  // Sparse files: the limit is checked on the file's size, before reading.
  const fs::path at = scratch("at.csv"), above = scratch("above.csv");
  std::ofstream(at, std::ios::binary) << "INPUT";
  std::ofstream(above, std::ios::binary) << "INPUT";
  fs::resize_file(at, kMaxCsvBytes);
  fs::resize_file(above, kMaxCsvBytes + 1);
  const CsvImport a = importCsvFile(at);
  for (const Diagnostic& d : a.diagnostics) EXPECT_NE(d.code, "csv.too-large");
  const CsvImport b = importCsvFile(above);
  ASSERT_EQ(b.diagnostics.size(), 1u);
  EXPECT_EQ(b.diagnostics[0].code, "csv.too-large");
  EXPECT_NE(b.diagnostics[0].message.find(std::to_string(kMaxCsvBytes + 1)), std::string::npos);
  fs::remove(at);
  fs::remove(above);
}

}  // namespace
}  // namespace bifa::grids
