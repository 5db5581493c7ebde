#pragma once
// What the corpus and the KanjiVG loader share: cnchar-order's tables,
// exported once by scripts/setup from its JS bundle into
// <data>/cnchar-order.json, and reading a whole file.
#include "bifa/geometry/diagnostic.h"

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace bifa::corpus {

struct StrokeTables {
  std::vector<std::pair<std::string, std::string>> orders;  // character (UTF-8) -> stroke letters a..z
};

// False, with a corpus.missing-data or json.* diagnostic, when the file is
// missing or is not the expected JSON.
bool loadTables(const std::filesystem::path& dataDir, StrokeTables& tables, Diagnostics& diags);

// The file's bytes; nullopt when it cannot be opened.
std::optional<std::string> readFile(const std::filesystem::path& file);

}  // namespace bifa::corpus
