// bifa codes export | check, and the verbs that read a pack's own style
// codes (issue 19), run as a user would.
#include "run_command.h"
#include "test_files.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace {

using bifa::test::runBifa;
namespace fs = std::filesystem;

const std::string kData = BIFA_TEST_DATA;
const std::string kSource = BIFA_SOURCE_DIR;

TEST(CliCodes, ExportWritesYansListAndCheckReadsIt) {
  const std::string dir = ::testing::TempDir() + "/cli_codes";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const bifa::test::CommandResult yan = runBifa("codes export yan");
  ASSERT_EQ(yan.exitCode, 0);
  EXPECT_EQ(yan.out, bifa::test::readBytes(kSource + "/styles/yan/codes.csv"));
  // A pack that declares none concludes Figure 4.5: the same list.
  EXPECT_EQ(runBifa("codes export liu").out, yan.out);
  EXPECT_EQ(runBifa("codes export figure-4.5").out, yan.out);
  ASSERT_EQ(runBifa("codes export " + kData + "/packs/liu-x -o " + dir + "/liu-x.csv").exitCode, 0);
  EXPECT_EQ(bifa::test::readBytes(dir + "/liu-x.csv"), bifa::test::readBytes(kData + "/packs/liu-x/codes.csv"));
  const bifa::test::CommandResult ok = runBifa("codes check " + dir + "/liu-x.csv");
  EXPECT_EQ(ok.exitCode, 0);
  EXPECT_NE(ok.out.find("ok, 59 style codes"), std::string::npos) << ok.out;
  const std::string err = dir + "/err.txt";
  EXPECT_EQ(runBifa("codes check " + kData + "/grids/codes/bad/input-mismatch.csv", err).exitCode, 1);
  EXPECT_NE(bifa::test::readBytes(err).find("input-mismatch.csv:2:1"), std::string::npos) << bifa::test::readBytes(err);
  EXPECT_NE(bifa::test::readBytes(err).find("[codes.input-mismatch]"), std::string::npos);
  EXPECT_EQ(runBifa("codes export no-such-pack", err).exitCode, 2);
  fs::remove_all(dir);
}

TEST(CliCodes, AGridConcludingADeclaredCodeValidatesCompilesAndInfers) {
  const std::string dir = ::testing::TempDir() + "/cli_codes_grid";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string err = dir + "/err.txt";
  const std::string pack = kData + "/packs/liu-x";
  // A bare grid with A1x: refused against Figure 4.5, naming it; read with --codes.
  EXPECT_EQ(runBifa("compile " + pack + "/grid.csv", err).exitCode, 1);
  EXPECT_NE(bifa::test::readBytes(err).find("'A1x' is not a style code of seed Figure 4.5"), std::string::npos)
      << bifa::test::readBytes(err);
  const bifa::test::CommandResult compiled = runBifa("compile " + pack + "/grid.csv --codes " + pack + "/codes.csv");
  ASSERT_EQ(compiled.exitCode, 0);
  EXPECT_NE(compiled.out.find("(style A1x)"), std::string::npos);
  // The pack folder: its own codes.
  EXPECT_EQ(runBifa("validate " + pack).exitCode, 0);
  EXPECT_EQ(runBifa("validate " + pack + "/grid.csv --codes " + pack + "/codes.csv").exitCode, 0);
  // Validates the rows it kept, says what the import refused, and fails.
  EXPECT_EQ(runBifa("validate " + pack + "/grid.csv", err).exitCode, 1);
  EXPECT_NE(bifa::test::readBytes(err).find("[grid.unknown-style]"), std::string::npos) << bifa::test::readBytes(err);
  // bifa grid label --with: the pack folder prefills with its own codes; a
  // bare grid CSV is refused against Figure 4.5 and read with --codes.
  const bifa::test::CommandResult labelled = runBifa("grid label 三 --with " + pack);
  ASSERT_EQ(labelled.exitCode, 0);
  EXPECT_EQ(runBifa("grid label 三 --with " + pack + "/grid.csv --codes " + pack + "/codes.csv").out, labelled.out);
  EXPECT_EQ(runBifa("grid label 三 --with " + pack + "/grid.csv", err).exitCode, 1);
  EXPECT_NE(bifa::test::readBytes(err).find("'A1x' is not a style code of seed Figure 4.5"), std::string::npos);
  // bifa grid induce --with the pack folder keeps its rows, as with the CSV and its codes.
  const std::string labels = dir + "/labels.csv";
  ASSERT_EQ(runBifa("grid label 三 --with " + pack + " -o " + labels).exitCode, 0);
  const bifa::test::CommandResult merged =
      runBifa("grid induce " + labels + " --codes " + pack + "/codes.csv --with " + pack);
  ASSERT_EQ(merged.exitCode, 0);
  EXPECT_NE(merged.out.find("0 styled otherwise"), std::string::npos) << merged.out;
  EXPECT_NE(merged.out.find("A1x"), std::string::npos) << merged.out;
  // bifa-pack/2: exported with codes.csv in the manifest, verified, used.
  ASSERT_EQ(runBifa("pack export " + pack + " -o " + dir + "/liu-x.bifapack").exitCode, 0);
  EXPECT_NE(bifa::test::readBytes(dir + "/liu-x.bifapack/manifest.json").find("\"codes.csv\""), std::string::npos);
  const bifa::test::CommandResult verified = runBifa("pack verify " + dir + "/liu-x.bifapack");
  EXPECT_EQ(verified.exitCode, 0) << verified.out;
  const bifa::test::CommandResult inferred = runBifa("infer 三 --style " + dir + "/liu-x.bifapack --json");
  EXPECT_EQ(inferred.exitCode, 0);
  // Stored in a project and exported again: the list comes along.
  ASSERT_EQ(runBifa("pack import " + dir + "/liu-x.bifapack --project " + dir + "/p.bifa").exitCode, 0);
  ASSERT_EQ(runBifa("pack export " + dir + "/p.bifa -o " + dir + "/again.bifapack").exitCode, 0);
  EXPECT_EQ(bifa::test::readBytes(dir + "/again.bifapack/codes.csv"), bifa::test::readBytes(pack + "/codes.csv"));
  fs::remove_all(dir);
}

}  // namespace
