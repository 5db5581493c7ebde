#pragma once
// The MANIFEST.tsv of a bad-input folder: one row per file, tab-separated,
// `# ...` lines and blank lines skipped:
//   file  expect (should-load | should-fail)  diagnostic code  line  column  [note]
// Line and column are 1-based (the column in bytes); 0 when a cell is not a
// number. One reader for every folder's table test.
#include "test_files.h"

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

namespace bifa::test {

struct ManifestEntry {
  std::string file, expect, code;
  int line = 0, column = 0;
  std::string note;
};

inline int manifestNumber(const std::string& cell) {
  try {
    return std::stoi(cell);
  } catch (...) {
    return 0;
  }
}

inline std::vector<ManifestEntry> readManifest(const std::filesystem::path& file) {
  std::vector<ManifestEntry> out;
  std::istringstream in(readBytes(file));
  std::string row;
  while (std::getline(in, row)) {
    if (row.empty() || row[0] == '#') continue;
    std::istringstream cells(row);
    ManifestEntry e;
    std::string line, column;
    std::getline(cells, e.file, '\t');
    std::getline(cells, e.expect, '\t');
    std::getline(cells, e.code, '\t');
    std::getline(cells, line, '\t');
    std::getline(cells, column, '\t');
    std::getline(cells, e.note);
    e.line = manifestNumber(line);
    e.column = manifestNumber(column);
    out.push_back(std::move(e));
  }
  return out;
}

}  // namespace bifa::test
