// End to end: `bifa grid induce` and `bifa eval induce` run as a user would
// run them (the built binary, BIFA_BIN_DIR).
#include "bifa/induction/labels.h"

#include "test_files.h"

#include "run_command.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/wait.h>

namespace {

using RunResult = bifa::test::CommandResult;
using bifa::test::runBifa;

const std::filesystem::path kData = std::filesystem::path(BIFA_TEST_DATA) / "induction";

std::filesystem::path scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("bifa-induce-cli-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir / name;
}

TEST(InduceCli, WritesTheGoldenGridAndExplainsIt) {
  const std::string out = scratch("proposed.csv").string();
  const auto golden = kData / "golden" / "lengx-thresholds";
  const RunResult r = runBifa("grid induce " + (golden / "labels.csv").string() + " --explain -o " + out);
  ASSERT_EQ(r.exitCode, 0) << r.out;
  EXPECT_NE(r.out.find("22 examples -> 3 rows, 6 cells"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("validation: 0 overlaps, 0 gaps"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("covers 5 examples, 5 labelled A1g"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("can move within (45, 60]"), std::string::npos) << r.out;
  const std::string written = bifa::test::readBytes(out);
  // The grid is named after the output file; the golden one after "expected".
  EXPECT_EQ(written, bifa::test::readBytes(golden / "expected.csv"));
}

TEST(InduceCli, BadLabelsExitOneWithTheDiagnostic) {
  const std::string err = scratch("err.txt").string();
  EXPECT_EQ(runBifa("grid induce " + (kData / "bad" / "contradiction.csv").string(), err).exitCode, 1);
  const std::string text = bifa::test::readBytes(err);
  EXPECT_NE(text.find("labels.contradiction"), std::string::npos) << text;
  EXPECT_NE(text.find("lines 2 (A1a), 4 (A1b)"), std::string::npos) << text;
  EXPECT_EQ(runBifa("grid induce " + (kData / "bad" / "unknown-style.csv").string(), err).exitCode, 1);
  EXPECT_NE(bifa::test::readBytes(err).find("unknown-style.csv:2:72"), std::string::npos) << bifa::test::readBytes(err);
  EXPECT_EQ(runBifa("grid induce " + (kData / "bad" / "good.csv").string() + " --input Z9").exitCode, 2);
}

TEST(InduceCli, WithAGridProposesOnlyWhatItMisses) {
  const std::string expert = scratch("expert.csv").string();
  std::ofstream(expert) << "INPUT,HEADX,HEADY,TAILX,TAILY,STRKN,MAXX,MAXY,NTH,LENGX,LENGY,HEAD,TAIL,BEFORE1,NEXT1,BEFORE2,"
                           "NEXT2,STYLE\nA1,,,,,,,,,>=50,,,,,,,,A1a\n";
  const std::string out = scratch("merged.csv").string();
  const RunResult r = runBifa("grid induce " + (kData / "golden" / "lengx-thresholds" / "labels.csv").string() +
                              " --with " + expert + " -o " + out);
  ASSERT_EQ(r.exitCode, 0) << r.out;
  EXPECT_NE(r.out.find("8 styled otherwise, 5 not styled exactly once"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("2 proposed rows"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("validation.overlap.conflict"), std::string::npos) << r.out;  // A1c inside the expert's A1a
  EXPECT_NE(bifa::test::readBytes(out).find("A1,,,,,,,,,>=50,,,,,,,,A1a\n"), std::string::npos);
}

TEST(InduceCli, AskWritesAQueueOfLabelsToConfirm) {
  const std::string queue = scratch("queue.csv").string();
  const RunResult r = runBifa("grid induce " + (kData / "golden" / "two-inputs" / "labels.csv").string() +
                              " --ask 6 --ask-out " + queue + " -o " + scratch("p.csv").string());
  ASSERT_EQ(r.exitCode, 0) << r.out;
  EXPECT_NE(r.out.find("ask: 6 of"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("a gap"), std::string::npos) << r.out;  // B1, C1, ... have no rows
  // STYLE is the proposal's guess, empty for a gap pick (no row to guess
  // from): the expert fills it in, and the reader refuses it until then.
  const bifa::induction::LabelSet set = bifa::induction::readLabelsFile(queue);
  std::size_t empty = 0;
  for (const bifa::Diagnostic& d : set.diagnostics) empty += d.code == "labels.unknown-style" ? 1 : 0;
  EXPECT_EQ(set.examples.size() + empty, 6u);
  EXPECT_GT(empty, 0u);
}

TEST(InduceCli, LabelThenInduceClosesTheLoop) {
  const std::string labels = scratch("yong.csv").string();
  ASSERT_EQ(runBifa("grid label 永字 --with " + std::string(BIFA_SOURCE_DIR) + "/styles/yan/grid.csv -o " + labels).exitCode, 0);
  const bifa::induction::LabelSet set = bifa::induction::readLabelsFile(labels);
  ASSERT_TRUE(set.ok());
  EXPECT_EQ(set.examples.size(), 17u);  // 永 has 8 segments, 字 9
  EXPECT_EQ(set.examples[0].label, "永#1");
  EXPECT_EQ(set.examples[0].stroke, 1);
  const RunResult r = runBifa("grid induce " + labels + " -o " + scratch("yong-grid.csv").string());
  ASSERT_EQ(r.exitCode, 0) << r.out;
  EXPECT_EQ(r.out.find("suspicious"), std::string::npos) << r.out;  // every label is what its row says
  // Without --with, STYLE is empty: the reader refuses it until filled in.
  const RunResult blank = runBifa("grid label 永");
  ASSERT_EQ(blank.exitCode, 0);
  EXPECT_EQ(bifa::induction::readLabels(blank.out).examples.size(), 0u);
}

TEST(InduceCli, EvalInducePrintsTheRecoveryFigures) {
  const RunResult r = runBifa("eval induce --split test --no-curve");
  ASSERT_EQ(r.exitCode, 0) << r.out;
  for (const char* figure : {"agreement: ", "rows vs the expert's 87", "validation of the induced grid: 0 overlaps, 0 gaps",
                             "0 segments with no style, 0 with several", "differ on 0 TEST segments", "labels flipped"})
    EXPECT_NE(r.out.find(figure), std::string::npos) << figure << "\n" << r.out;
  EXPECT_EQ(runBifa("eval induce --split all").exitCode, 2);
}

// Issue 19: labels stored in a project. `bifa labels import` stores a CSV's
// examples, `bifa labels export` gives the canonical CSV back, and
// `bifa grid induce --project` proposes the same rows as from the CSV.
TEST(LabelsCli, ImportExportAndInduceFromAProject) {
  const auto golden = kData / "golden" / "lengx-thresholds";
  const std::string project = scratch("labels.bifa").string();
  std::filesystem::remove(project);
  const std::string err = scratch("labels-err.txt").string();
  RunResult r = runBifa("labels import " + (golden / "labels.csv").string() + " --project " + project, err);
  ASSERT_EQ(r.exitCode, 0) << bifa::test::readBytes(err);
  EXPECT_NE(bifa::test::readBytes(err).find("22 labels imported, 22 in the project"), std::string::npos)
      << bifa::test::readBytes(err);
  const std::string exported = scratch("exported.csv").string();
  ASSERT_EQ(runBifa("labels export --project " + project + " -o " + exported).exitCode, 0);
  // Export = import: the golden file is canonical, and the project keeps its order by segment.
  const bifa::induction::LabelSet a = bifa::induction::readLabelsFile(golden / "labels.csv");
  const bifa::induction::LabelSet b = bifa::induction::readLabelsFile(exported);
  ASSERT_TRUE(b.ok());
  ASSERT_EQ(a.examples.size(), b.examples.size());
  std::vector<std::string> left, right;
  for (const auto& e : a.examples) left.push_back(e.label + " " + e.style + " " + bifa::induction::attributesJson(e.attributes));
  for (const auto& e : b.examples) right.push_back(e.label + " " + e.style + " " + bifa::induction::attributesJson(e.attributes));
  std::sort(left.begin(), left.end());
  std::sort(right.begin(), right.end());
  EXPECT_EQ(left, right);

  const std::string fromCsv = scratch("from-csv.csv").string(), fromProject = scratch("from-project.csv").string();
  ASSERT_EQ(runBifa("grid induce " + (golden / "labels.csv").string() + " -o " + fromCsv).exitCode, 0);
  r = runBifa("grid induce --project " + project + " -o " + fromProject);
  ASSERT_EQ(r.exitCode, 0) << r.out;
  EXPECT_NE(r.out.find(project + ": 22 examples -> 3 rows, 6 cells"), std::string::npos) << r.out;
  std::string csvGrid = bifa::test::readBytes(fromCsv), projectGrid = bifa::test::readBytes(fromProject);
  // The grids are named after their files; the rows are the same.
  EXPECT_EQ(csvGrid.substr(csvGrid.find('\n')), projectGrid.substr(projectGrid.find('\n')));

  // Neither or both sources is a usage error.
  EXPECT_EQ(runBifa("grid induce").exitCode, 2);
  EXPECT_EQ(runBifa("grid induce " + (golden / "labels.csv").string() + " --project " + project).exitCode, 2);
  // A contradiction is refused whole: the project keeps its 22 labels.
  EXPECT_EQ(runBifa("labels import " + (kData / "bad" / "contradiction.csv").string() + " --project " + project, err).exitCode, 1);
  EXPECT_NE(bifa::test::readBytes(err).find("labels.contradiction"), std::string::npos);
  // Examples without CHAR and SEGMENT cannot be keyed by segment.
  EXPECT_EQ(runBifa("labels import " + (kData / "bad" / "no-identity.csv").string() + " --project " + project, err).exitCode, 1);
  EXPECT_NE(bifa::test::readBytes(err).find("labels.no-identity"), std::string::npos) << bifa::test::readBytes(err);
  ASSERT_EQ(runBifa("labels export --project " + project + " -o " + exported).exitCode, 0);
  EXPECT_EQ(bifa::induction::readLabelsFile(exported).examples.size(), 22u);
  // --replace replaces.
  ASSERT_EQ(runBifa("labels import " + (kData / "bad" / "one-example.csv").string() + " --replace --project " + project).exitCode, 0);
  ASSERT_EQ(runBifa("labels export --project " + project + " -o " + exported).exitCode, 0);
  EXPECT_EQ(bifa::induction::readLabelsFile(exported).examples.size(), 1u);
}

}  // namespace

// A pack's own codes (issue 19): labels naming A1x, a code Figure 4.5 lacks,
// are refused by default and induce with --codes of a pack that declares it.
TEST(InduceCli, CodesOptionAcceptsAPacksDeclaredCodes) {
  std::string csv = bifa::test::readBytes((kData / "bad" / "good.csv").string());
  const std::string from = ",A1g\n";
  ASSERT_NE(csv.find(from), std::string::npos);
  csv.replace(csv.find(from), from.size(), ",A1x\n");
  const std::filesystem::path labels = scratch("liu-x-labels.csv");
  std::ofstream(labels, std::ios::binary) << csv;
  const std::string err = scratch("codes-err.txt").string();
  EXPECT_EQ(runBifa("grid induce " + labels.string(), err).exitCode, 1);
  EXPECT_NE(bifa::test::readBytes(err).find("labels.unknown-style"), std::string::npos) << bifa::test::readBytes(err);
  const std::string codes = (std::filesystem::path(BIFA_TEST_DATA) / "packs" / "liu-x" / "codes.csv").string();
  const auto r = runBifa("grid induce " + labels.string() + " --codes " + codes, err);
  ASSERT_EQ(r.exitCode, 0) << bifa::test::readBytes(err);
  EXPECT_NE(r.out.find(",A1x"), std::string::npos) << r.out;
}
