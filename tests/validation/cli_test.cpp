// `bifa validate` as a CI gate (issue 5, "Interfaces"): exit codes, the JSON
// report's stable order, and the witness drawings. Runs the built binary
// (BIFA_BIN_DIR/bifa); skips when it is not built.
#include "bifa/engine/attributes.h"
#include "bifa/geometry/polyline.h"
#include "bifa/grids/csv.h"
#include "bifa/validation/validate.h"
#include "bifa/validation/witness_drawing.h"

#include "bifa/json/reader.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <tuple>

namespace bifa::validation {
namespace {

namespace fs = std::filesystem;

const fs::path kBifa = fs::path(BIFA_BIN_DIR) / "bifa";
const fs::path kCases = fs::path(BIFA_TEST_DATA) / "validation" / "cli";
const fs::path kStyles = fs::path(BIFA_SOURCE_DIR) / "styles";

struct CliRun {
  int exitCode = -1;
  std::string out;
};

// Runs bifa with `args` (shell-quoted by the caller); stdout only.
CliRun runBifa(const std::string& args) {
  CliRun r;
  const std::string cmd = "'" + kBifa.string() + "' " + args + " 2>/dev/null";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  char buf[4096];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  const int status = pclose(p);
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

int severityRank(const std::string& s) { return s == "error" ? 0 : s == "warning" ? 1 : 2; }

// Findings sorted by (severity, group order, kind order, rows) without
// --corpus (docs/validation.md, "Order is stable").
void expectStableOrder(const nlohmann::json& j) {
  const std::vector<std::string> kinds = {"overlap", "gap", "subsumption", "always-false", "always-true",
                                          "approximated", "invalid-row"};
  auto key = [&](const nlohmann::json& f) {
    int group = -1;
    for (int g = 0; g < engine::kSegmentCodeCount; ++g)
      if (engine::name(engine::SegmentCode(g)) == f["group"].get<std::string>()) group = g;
    const int kind = int(std::find(kinds.begin(), kinds.end(), f["kind"].get<std::string>()) - kinds.begin());
    return std::tuple(severityRank(f["severity"]), group, kind, f["rows"].get<std::vector<int>>());
  };
  const auto& fs = j["findings"];
  for (std::size_t i = 1; i < fs.size(); ++i) EXPECT_LE(key(fs[i - 1]), key(fs[i])) << "finding " << i;
}

class Cli : public testing::Test {
protected:
  void SetUp() override {
    if (!fs::exists(kBifa)) FAIL() << "no " << kBifa << " (build the bifa target)";
  }
};

TEST_F(Cli, ExitsNonZeroOnErrorsAndReportsThemInJson) {
  const CliRun r = runBifa("validate " + q(kCases / "bad.csv") + " --json");
  EXPECT_EQ(r.exitCode, 1);
  const nlohmann::json j = bifa::json::parse(r.out).value;
  EXPECT_EQ(j["schema"], "bifa.validation/1");
  EXPECT_EQ(j["ok"], false);
  EXPECT_EQ(j["summary"]["overlapSets"], 2);  // A1a/A1b conflict, B1a/B1a same style
  EXPECT_EQ(j["summary"]["gapBoxes"], 1);     // B1 with LENGY < 133
  EXPECT_EQ(j["summary"]["errors"], 2);
  ASSERT_FALSE(j["findings"].empty());
  const auto& first = j["findings"][0];
  EXPECT_EQ(first["severity"], "error");
  EXPECT_EQ(first["code"], "validation.overlap.conflict");
  EXPECT_EQ(first["rules"], (std::vector<std::string>{"r1", "r2"}));
  // The gap's free columns sit at typical values, not at the domain minimum.
  for (const auto& f : j["findings"])
    if (f["code"] == "validation.gap") {
      EXPECT_EQ(f["group"], "B1");
      EXPECT_EQ(f["witness"]["HEADX"], 200.0);
      EXPECT_LT(f["witness"]["LENGY"].get<double>(), 133.0);
    }
  expectStableOrder(j);
  // Byte-identical on a second run.
  EXPECT_EQ(runBifa("validate " + q(kCases / "bad.csv") + " --json").out, r.out);
}

TEST_F(Cli, ExitsZeroOnAGoodGridAndTheShippedYanGrid) {
  const CliRun good = runBifa("validate " + q(kCases / "good.csv"));
  EXPECT_EQ(good.exitCode, 0) << good.out;
  const CliRun yan = runBifa("validate " + q(kStyles / "yan") + " --json");
  EXPECT_EQ(yan.exitCode, 0);
  const nlohmann::json j = bifa::json::parse(yan.out).value;
  EXPECT_EQ(j["ok"], true);
  EXPECT_EQ(j["summary"]["errors"], 0);
  EXPECT_EQ(j["summary"]["warnings"], 0);
  expectStableOrder(j);
}

TEST_F(Cli, TheAppendixTranscriptionFailsWithStableJson) {
  const CliRun r = runBifa("validate " + q(kStyles / "yan" / "grid.appendix.csv") + " --json");
  EXPECT_EQ(r.exitCode, 1);
  const nlohmann::json j = bifa::json::parse(r.out).value;
  EXPECT_EQ(j["summary"]["overlapSets"], 54);
  EXPECT_EQ(j["summary"]["gapBoxes"], 77);
  expectStableOrder(j);
  EXPECT_EQ(runBifa("validate " + q(kStyles / "yan" / "grid.appendix.csv") + " --json").out, r.out);
}

TEST_F(Cli, UnreadableGridExitsTwo) {
  EXPECT_EQ(runBifa("validate " + q(kCases / "no-such.csv")).exitCode, 2);
}

TEST_F(Cli, DrawsWitnessesAndAnIndex) {
  const fs::path dir = fs::path(testing::TempDir()) / "bifa-witnesses";
  fs::remove_all(dir);
  const CliRun r = runBifa("validate " + q(kCases / "bad.csv") + " --draw-witnesses " + q(dir) + " --profiles " +
                        q(kStyles / "yan" / "profiles.json"));
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_TRUE(fs::exists(dir / "index.html"));
  EXPECT_TRUE(fs::exists(dir / "01-overlap-A1.png"));
  EXPECT_TRUE(fs::exists(dir / "02-gap-B1.png"));
}

// witnessTrajectory: the code's direction, the witness's position and length.
TEST(WitnessTrajectory, FollowsTheCodeAndTheLengths) {
  engine::SegmentAttributes a;
  a.input = engine::SegmentCode::A1;
  a.headX = 100, a.headY = 150, a.lengX = 180, a.lengY = 10;
  const geometry::Polyline h = witnessTrajectory(a);
  ASSERT_GE(h.size(), 2u);
  EXPECT_DOUBLE_EQ(h.front().x, 100);
  EXPECT_DOUBLE_EQ(h.front().y, 150);
  EXPECT_NEAR(h.back().x - h.front().x, 180, 1e-9);  // rightwards
  EXPECT_LE(h.back().y, h.front().y);                 // rising a little
  engine::SegmentAttributes b = a;
  b.input = engine::SegmentCode::B1;
  b.lengX = 0, b.lengY = 0;  // a domain corner still draws
  const geometry::Polyline v = witnessTrajectory(b);
  EXPECT_GE(v.back().y - v.front().y, 60 - 1e-9);  // downwards, at least 60 px
  // Kept inside the frame by shifting.
  engine::SegmentAttributes c = a;
  c.headX = 350;
  for (const auto& p : witnessTrajectory(c)) EXPECT_LE(p.x, 400 + 1e-9);
  // To the tail when asked.
  c.headX = 50, c.tailX = 250, c.tailY = 160;
  EXPECT_NEAR(witnessTrajectory(c, true).back().x, 250, 1e-9);
}

// placeWitnesses with data: the gap's witness moves to the corpus median of
// the vectors inside the region, and stays a gap.
TEST(PlaceWitnesses, UsesTheMedianOfTheVectorsInside) {
  const auto imp = grids::importCsv(
      "INPUT,HEADX,HEADY,TAILX,TAILY,STRKN,MAXX,MAXY,NTH,LENGX,LENGY,HEAD,TAIL,BEFORE1,NEXT1,BEFORE2,NEXT2,STYLE\n"
      "A1,,,,,,,,,>=100,,,,,,,,A1a\n",
      "g.csv", "g");
  ValidationReport report = validateGrid(imp.grid);
  ASSERT_EQ(report.count(FindingKind::Gap), 1u);
  std::vector<LabeledVector> vectors;
  for (double x : {40.0, 60.0, 80.0, 150.0}) {  // 150 is outside the gap
    engine::SegmentAttributes s;
    s.input = engine::SegmentCode::A1;
    s.lengX = x;
    s.headX = x + 10;
    s.strkn = 8, s.nth = 3;
    vectors.push_back({s, "x"});
  }
  placeWitnesses(report, imp.grid, &vectors);
  for (const Finding& f : report.findings)
    if (f.kind == FindingKind::Gap) {
      ASSERT_TRUE(f.witness);
      EXPECT_EQ(f.witness->lengX, 60);
      EXPECT_EQ(f.witness->headX, 70);
      EXPECT_EQ(f.witness->strkn, 8);
      EXPECT_EQ(f.witness->nth, 3);
    }
}

}  // namespace
}  // namespace bifa::validation
