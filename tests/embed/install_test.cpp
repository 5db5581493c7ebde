// issue 15: the embedding API proved with a real program. `cmake --install`
// of this build to a temporary prefix, then examples/embed configured with
// find_package(Bifa) against that prefix alone, built, and run on TEST
// characters; its styles must equal the installed `bifa infer --json`'s.
#include "bifa/corpus/corpus.h"
#include "bifa/engine/traces_io.h"
#include "bifa/geometry/file_io.h"
#include "bifa/json/reader.h"

#include "run_command.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace fs = std::filesystem;

namespace {

using RunResult = bifa::test::CommandResult;

// Runs a shell command; stdout captured, stderr into `log` (shown on failure).
RunResult run(const std::string& command, const fs::path& log) {
  return bifa::test::runCommand(command + " 2>>" + log.string());
}

std::string readAll(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string quoted(const fs::path& p) { return "'" + p.string() + "'"; }

TEST(EmbedInstall, ExampleBuiltAgainstTheInstalledPackageAnswersAsBifaInfer) {
  const fs::path root = fs::temp_directory_path() / ("bifa-install-" + std::to_string(::getpid()));
  fs::remove_all(root);
  fs::create_directories(root);
  const fs::path prefix = root / "prefix", build = root / "example-build", log = root / "log.txt";
  const std::string cmake = quoted(BIFA_CMAKE_COMMAND);

  ASSERT_EQ(run(cmake + " --install " + quoted(BIFA_BUILD_DIR) + " --prefix " + quoted(prefix), log).exitCode, 0)
      << readAll(log);
  for (const char* f : {"include/bifa/bifa.h", "include/bifa/bifa.hpp", "bin/bifa", "share/bifa/styles/yan/grid.csv"})
    EXPECT_TRUE(fs::exists(prefix / f)) << f;
  const fs::path libdir = fs::exists(prefix / "lib64") && !fs::exists(prefix / "lib/cmake") ? prefix / "lib64" : prefix / "lib";
  EXPECT_TRUE(fs::exists(libdir / "cmake/Bifa/BifaConfig.cmake"));
  EXPECT_TRUE(fs::exists(libdir / "cmake/Bifa/BifaConfigVersion.cmake"));

  // The example sees the prefix only: no path into this source or build tree.
  const std::string configure = cmake + " -S " + quoted(fs::path(BIFA_SOURCE_DIR) / "examples/embed") + " -B " +
                                quoted(build) + " -G " + quoted(BIFA_CMAKE_GENERATOR) + " -DCMAKE_BUILD_TYPE=Release" +
                                " -DCMAKE_C_COMPILER=" + quoted(BIFA_C_COMPILER) + " -DCMAKE_PREFIX_PATH=" +
                                quoted(prefix) + " -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF";
  ASSERT_EQ(run(configure, log).exitCode, 0) << readAll(log);
  ASSERT_EQ(run(cmake + " --build " + quoted(build), log).exitCode, 0) << readAll(log);
  const fs::path example = build / "bifa-embed-example";
  ASSERT_TRUE(fs::exists(example));

  // TEST characters (code point mod 5 == 0) and 永, as bifa-traces/1.
  const std::vector<std::string> texts = {"永", "南", "水", "心"};
  std::vector<bifa::engine::CharacterTraces> traces;
  for (const bifa::corpus::CharacterLoad& l : bifa::corpus::loadCharacters(BIFA_DATA_DIR, texts)) {
    ASSERT_TRUE(l.character);
    traces.push_back(bifa::corpus::tracesOf(*l.character));
  }
  const fs::path tracesFile = root / "traces.json";
  ASSERT_TRUE(bifa::geometry::writeFileAtomic(tracesFile, bifa::engine::writeTraces(traces)).empty());
  const fs::path pack = prefix / "share/bifa/styles/yan";

  // In the asan preset libbifa.so carries the ASan runtime while the
  // example (built plainly, as a consumer would) does not: ASan must then be
  // told not to insist on coming first (added to the caller's options,
  // which scripts/test --asan sets). Harmless in other builds.
  const std::string asan = "ASAN_OPTIONS=\"${ASAN_OPTIONS:+$ASAN_OPTIONS:}verify_asan_link_order=0\" ";
  const RunResult out = run(asan + quoted(example) + " " + quoted(pack) + " " + quoted(tracesFile) + " " +
                                quoted(root / "out-") + " 200",
                            log);
  ASSERT_EQ(out.exitCode, 0) << readAll(log);
  const RunResult infer = run(quoted(prefix / "bin/bifa") + " infer " + quoted(tracesFile) + " --style " +
                                  quoted(pack) + " --json", log);
  ASSERT_EQ(infer.exitCode, 0) << readAll(log);
  const bifa::json::Parsed doc = bifa::json::parse(infer.out);
  ASSERT_TRUE(doc.ok());
  // The installed tool reads the prefix's packs and model, not this tree's.
  EXPECT_TRUE(fs::exists(prefix / "share/bifa/models/phase1_mlp.txt"));
  const RunResult verify = run("env -u BIFA_STYLES " + quoted(prefix / "bin/bifa") + " pack verify yan", log);
  EXPECT_EQ(verify.exitCode, 0) << readAll(log);
  EXPECT_NE(verify.out.find((prefix / "share/bifa/styles/yan").string()), std::string::npos) << verify.out;

  // The example's "segment k stroke s CODE STYLE RULE" lines against
  // bifa infer's segments ("-" for a null style, rules joined with '+').
  std::vector<std::string> expected;
  for (const auto& c : doc.value["characters"]) {
    expected.push_back("character " + c["id"].get<std::string>());
    std::size_t k = 0;
    for (std::size_t s = 0; s < c["strokes"].size(); ++s) {
      const auto& stroke = c["strokes"][s];
      expected.push_back("stroke " + std::to_string(s) + " " + stroke["name"].get<std::string>() + " " +
                         stroke["named_by"].get<std::string>());
    }
    for (std::size_t s = 0; s < c["strokes"].size(); ++s)
      for (const auto& seg : c["strokes"][s]["segments"]) {
        std::string rules;
        for (const auto& r : seg["rules"]) rules += (rules.empty() ? "" : "+") + r.get<std::string>();
        const bool styled = !seg["style"].is_null();
        expected.push_back("segment " + std::to_string(k++) + " stroke " + std::to_string(s) + " " +
                           seg["code"].get<std::string>() + " " + (styled ? seg["style"].get<std::string>() : "-") +
                           " " + (styled && !rules.empty() ? rules : "-"));
      }
  }
  std::vector<std::string> lines;
  std::istringstream in(out.out);
  for (std::string line; std::getline(in, line);)
    if (line.rfind("pack ", 0) != 0) lines.push_back(line);
  EXPECT_EQ(lines, expected) << out.out;
  EXPECT_GE(lines.size(), 30u);

  // The renderings: an 8-bit PGM of the asked size with ink, and an SVG.
  for (std::size_t i = 0; i < texts.size(); ++i) {
    const std::string pgm = readAll(root / ("out-" + std::to_string(i) + ".pgm"));
    const std::string header = "P5\n200 200\n255\n";
    ASSERT_EQ(pgm.size(), header.size() + 200 * 200) << i;
    EXPECT_EQ(pgm.substr(0, header.size()), header);
    EXPECT_NE(pgm.find_first_not_of('\0', header.size()), std::string::npos) << i;
    EXPECT_NE(readAll(root / ("out-" + std::to_string(i) + ".svg")).find("<path"), std::string::npos) << i;
  }
  fs::remove_all(root);
}

}  // namespace
