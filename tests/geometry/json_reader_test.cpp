// bifa/json/reader.h: every way a text can fail to be JSON, with the code,
// the place (line, column, offset) and the JSON pointer each must report.
#include "bifa/json/reader.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

using namespace bifa;

namespace {

struct Case {
  const char* name;
  std::string text;
  const char* code;  // "" = parses
  int line, column;
  std::int64_t offset;
  const char* path;
};

std::string nested(int depth) { return std::string(std::size_t(depth), '[') + std::string(std::size_t(depth), ']'); }

}  // namespace

TEST(JsonReader, TableOfCases) {
  const std::vector<Case> cases = {
      {"object", R"({"a": [1, 2.5, "x", true, null]})", "", 0, 0, 0, ""},
      {"byte-order mark", "\xEF\xBB\xBF{\"a\": 1}", "", 0, 0, 0, ""},
      {"overflow (issue 18)", R"({"format":"bifa-traces/1","characters":[{"id":"a","strokes":[{"points":[[1e400,2],[3,4]]}]}]})",
       "json.number-range", 1, 74, 73, "/characters/0/strokes/0/points/0/0"},
      {"negative overflow", "[0, -1e308205]", "json.number-range", 1, 5, 4, "/1"},
      {"long integer overflows a double", "[" + std::string(400, '9') + "]", "json.number-range", 1, 2, 1, "/0"},
      {"underflow is zero, not an error", "[1e-400]", "", 0, 0, 0, ""},
      {"NaN", "{\"a\": NaN}", "json.syntax", 1, 7, 6, "/a"},
      {"trailing comma", "[1, 2,]", "json.syntax", 1, 7, 6, "/2"},
      {"unterminated", "{\"a\": [1,\n 2", "json.syntax", 2, 3, 12, "/a/2"},
      {"missing key after comma", "{\"a\": 1,\n}", "json.syntax", 2, 1, 9, ""},
      {"comment", "// no\n[1]", "json.syntax", 1, 1, 0, ""},
      {"empty", "", "json.syntax", 1, 1, 0, ""},
      {"two documents", "[1] [2]", "json.syntax", 1, 5, 4, ""},
      {"bad UTF-8 in a string", "[\"a\xFF\"]", "json.utf8", 1, 4, 3, ""},
      {"overlong UTF-8", "[\"\xC0\xAF\"]", "json.utf8", 1, 3, 2, ""},
      {"UTF-8 surrogate", "[\"\xED\xA0\x80\"]", "json.utf8", 1, 3, 2, ""},
      {"truncated UTF-8", "[\"\xE6\xB0", "json.utf8", 1, 3, 2, ""},
      {"column counts code points", "{\"永\": x}", "json.syntax", 1, 7, 8, "/永"},
      {"depth 64 is the limit", nested(64), "", 0, 0, 0, ""},
      {"depth 65 is too deep", nested(65), "json.too-deep", 1, 65, 64, ""},
      {"duplicate key", "{\"a\": 1,\n \"a\": 2}", "json.duplicate-key", 2, 2, 10, "/a"},
      {"pointer escapes", "{\"a/b~\": [x]}", "json.syntax", 1, 11, 10, "/a~1b~0/0"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const json::Parsed p = json::parse(c.text, "t.json");
    if (std::string(c.code).empty()) {
      EXPECT_TRUE(p.ok()) << (p.diagnostics.empty() ? "" : format(p.diagnostics[0]));
      EXPECT_FALSE(p.value.is_null());
      continue;
    }
    ASSERT_EQ(p.diagnostics.size(), 1u);
    const Diagnostic& d = p.diagnostics[0];
    EXPECT_EQ(d.code, c.code) << format(d);
    EXPECT_EQ(d.severity, Severity::Error);
    EXPECT_EQ(d.where.file, "t.json");
    EXPECT_EQ(d.where.line, c.line) << format(d);
    EXPECT_EQ(d.where.column, c.column) << format(d);
    EXPECT_EQ(d.where.offset, c.offset) << format(d);
    if (c.path[0] != '\0') {
      EXPECT_EQ(d.where.path, c.path) << format(d);
    }
    EXPECT_TRUE(p.value.is_null()) << "no half documents";
  }
}

TEST(JsonReader, DepthLimitIsAParameter) {
  EXPECT_TRUE(json::parse(nested(3), {}, {1024, 3}).ok());
  const json::Parsed p = json::parse(nested(4), {}, {1024, 3});
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(p.diagnostics[0].code, "json.too-deep");
}

TEST(JsonReader, SizeLimitAtLimitAndAbove) {
  const std::string text = "[" + std::string(98, ' ') + "]";  // 100 bytes
  EXPECT_TRUE(json::parse(text, {}, {100, 64}).ok());
  const json::Parsed p = json::parse(text, {}, {99, 64});
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(p.diagnostics[0].code, "json.too-large");

  const auto file = std::filesystem::temp_directory_path() / ("bifa-json-" + std::to_string(getpid()) + ".json");
  { std::ofstream(file, std::ios::binary) << text; }
  EXPECT_TRUE(json::readFile(file, {100, 64}).ok());
  const json::Parsed big = json::readFile(file, {99, 64});
  ASSERT_FALSE(big.ok());
  EXPECT_EQ(big.diagnostics[0].code, "json.too-large");
  EXPECT_EQ(big.diagnostics[0].where.file, file.string());
  std::filesystem::remove(file);

  const json::Parsed missing = json::readFile("/no/such/file.json");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.diagnostics[0].code, "json.io");
}

TEST(JsonReader, DefaultsAreTheDocumentedOnes) {
  const json::Limits limits;
  EXPECT_EQ(limits.maxBytes, std::size_t(256) << 20);
  EXPECT_EQ(limits.maxDepth, 64);
}

TEST(JsonReader, CheckedAccessors) {
  const json::Value v = json::parse(R"([1, -2, 2.5, 3.0, "4", 18446744073709551615, 1e300, true])").value;
  EXPECT_EQ(json::number(v[0]), 1.0);
  EXPECT_EQ(json::number(v[2]), 2.5);
  EXPECT_FALSE(json::number(v[4]));
  EXPECT_FALSE(json::number(v[7]));
  EXPECT_EQ(json::integer(v[0], 0, 10), 1);
  EXPECT_FALSE(json::integer(v[1], 0, 10));
  EXPECT_FALSE(json::integer(v[2], 0, 10)) << "a fraction is not an integer";
  EXPECT_EQ(json::integer(v[3], 0, 10), 3);
  EXPECT_FALSE(json::integer(v[5], 0, INT64_MAX)) << "above int64";
  EXPECT_FALSE(json::integer(v[6], INT64_MIN, INT64_MAX)) << "a double beyond int64 is not converted";
}

// Issue 18: no other code calls the JSON library's parser. Every reader
// goes through bifa/json/reader.h, so its checks cannot be bypassed.
TEST(JsonReader, IsTheOnlyCallerOfTheParser) {
  namespace fs = std::filesystem;
  const fs::path root = BIFA_SOURCE_DIR;
  const fs::path self = root / "geometry" / "src" / "json_reader.cpp";
  const std::vector<std::string> banned = {"json::parse(", "json::sax_parse(", "json::accept(", "::from_cbor(",
                                           "::from_msgpack(", "::from_bson(", "::from_ubjson(", "::from_bjdata("};
  std::size_t files = 0;
  for (const char* top : {"geometry", "engine", "grids", "validation", "inference", "project", "brush", "corpus",
                          "pipeline", "shapes", "workbench", "bench", "tests", "grids/fuzz"}) {
    const fs::path dir = root / top;
    if (!fs::is_directory(dir)) continue;
    for (const auto& e : fs::recursive_directory_iterator(dir)) {
      const auto ext = e.path().extension();
      if (!e.is_regular_file() || (ext != ".cpp" && ext != ".h")) continue;
      // io_bench.cpp times the library's parser as the entry point's baseline.
      if (e.path() == self || e.path() == fs::path(__FILE__) || e.path() == root / "bench" / "io_bench.cpp") continue;
      std::ifstream in(e.path());
      std::string line;
      int n = 0;
      while (std::getline(in, line)) {
        ++n;
        for (const std::string& b : banned) {
          // bifa::json::parse( is the entry point itself; any other spelling is the library's.
          for (auto at = line.find(b); at != std::string::npos; at = line.find(b, at + 1))
            EXPECT_TRUE(at >= 6 && line.compare(at - 6, 6, "bifa::") == 0 && line.compare(at, 6, "json::") == 0 &&
                        (at < 8 || line.compare(at - 8, 8, "nlohmann") != 0))
                << e.path() << ":" << n << " calls " << b;
        }
        // `in >> someJson` is the library's stream parser (a space before
        // the operator: `vector<vector<int>> joins` closes two templates).
        EXPECT_EQ(line.find(" >> j"), std::string::npos) << e.path() << ":" << n;
      }
      ++files;
    }
  }
  EXPECT_GT(files, 100u);
}
