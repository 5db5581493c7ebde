#include "bifa/engine/traces_io.h"
#include "bifa/json/reader.h"

#include "bad_manifest.h"
#include "run_command.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <sys/wait.h>

namespace {

using RunResult = bifa::test::CommandResult;
using bifa::test::runBifa;

std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

const std::string kData = BIFA_TEST_DATA;
const std::string kSource = BIFA_SOURCE_DIR;

}  // namespace

TEST(Cli, ClassifyTracesFileAsJson) {
  const RunResult r = runBifa("classify " + kData + "/engine/bad-traces/ok-frame-800.json --json");
  ASSERT_EQ(r.exitCode, 0);
  const auto j = ::bifa::json::parse(r.out).value;
  EXPECT_EQ(j["format"], "bifa-classify/1");
  const auto& stroke = j["characters"][0]["strokes"][0];
  EXPECT_EQ(stroke["name"], "横");
  EXPECT_EQ(stroke["segments"][0]["code"], "A1");
  EXPECT_EQ(stroke["segments"][0]["HEADX"], 10);
  EXPECT_EQ(stroke["segments"][0]["STRKN"], 1);
}

TEST(Cli, BadInputGivesAnErrorNotACrash) {
  const std::string err = ::testing::TempDir() + "/cli_err.txt";
  for (const char* file : {"syntax-unterminated.json", "one-point.json", "far-outside.json", "wrong-format.json"}) {
    const RunResult r = runBifa("classify " + kData + "/engine/bad-traces/" + file, err);
    EXPECT_EQ(r.exitCode, 1) << file;
    EXPECT_NE(readAll(err).find("error"), std::string::npos) << file;
  }
  const RunResult unknown = runBifa("classify A", err);
  EXPECT_EQ(unknown.exitCode, 1);
  EXPECT_NE(readAll(err).find("corpus.unknown-character"), std::string::npos);
}

// Every bad grid of the CSV reader's folder, through `bifa validate` as a CI
// gate would run it: a file the reader refuses (whole or a row or a cell of
// it) exits non-zero and names the place and the code on stderr; a file it
// loads with a warning exits 0. Table: tests/data/grids/bad/MANIFEST.tsv.
TEST(Cli, ValidateFailsOnEveryGridTheReaderRefuses) {
  const std::string dir = kData + "/grids/bad/";
  const std::string err = ::testing::TempDir() + "/cli_validate_bad.txt";
  int failing = 0, loading = 0;
  for (const bifa::test::ManifestEntry& row : bifa::test::readManifest(dir + "MANIFEST.tsv")) {
    const std::string& file = row.file;
    const RunResult r = runBifa("validate " + dir + file, err);
    const std::string text = readAll(err);
    if (row.expect == "should-fail") {
      ++failing;
      EXPECT_NE(r.exitCode, 0) << file << "\n" << text;
      EXPECT_NE(text.find(file + ":" + std::to_string(row.line) + ":" + std::to_string(row.column) + ":"),
                std::string::npos)
          << file << "\n" << text;
      EXPECT_NE(text.find("[" + row.code + "]"), std::string::npos) << file << "\n" << text;
    } else {
      ++loading;
      EXPECT_EQ(r.exitCode, 0) << file << "\n" << text;
    }
  }
  EXPECT_EQ(failing, 21);
  EXPECT_EQ(loading, 5);
  // --json says so too: "ok" false and the refused row's place under "import".
  const RunResult json = runBifa("validate " + dir + "wrong-field-count.csv --json", err);
  EXPECT_EQ(json.exitCode, 1);
  const auto report = ::bifa::json::parse(json.out).value;
  EXPECT_EQ(report["ok"], false);
  ASSERT_TRUE(report.contains("import")) << json.out.substr(0, 400);
  EXPECT_EQ(report["import"][0]["code"], "csv.field-count");
  EXPECT_EQ(report["import"][0]["line"], 3);
  EXPECT_EQ(report["import"][0]["column"], 1);
  EXPECT_EQ(runBifa("validate " + kSource + "/styles/yan --json").out.find("\"import\""), std::string::npos);
}

TEST(Cli, SheetTakesTheCopybookFromAScan) {
  const std::string err = ::testing::TempDir() + "/cli_scan_err.txt";
  const std::string out = ::testing::TempDir() + "/cli_scan_sheet.png";
  const std::string traces = kData + "/engine/bad-traces/ok-frame-800.json";
  std::filesystem::remove(out);
  const RunResult ok = runBifa("render " + traces + " --sheet --copybook " + kData + "/brush/scans/bar-rgb.jpg -o " + out, err);
  EXPECT_EQ(ok.exitCode, 0) << readAll(err);
  EXPECT_TRUE(std::filesystem::exists(out));
  const std::string bad = kData + "/brush/scans/bad/cmyk.jpg";
  const RunResult r = runBifa("render " + traces + " --sheet --copybook " + bad + " -o " + out, err);
  EXPECT_EQ(r.exitCode, 1);
  const std::string msg = readAll(err);
  EXPECT_NE(msg.find("image.bad-jpeg"), std::string::npos) << msg;
  EXPECT_NE(msg.find(bad), std::string::npos) << msg;  // names the file
}

TEST(Cli, GridRoundTripsThroughAProjectFile) {
  const std::string dir = ::testing::TempDir();
  const std::string project = dir + "/cli_test.bifa", out = dir + "/cli_test_out.csv";
  std::filesystem::remove(project);
  const std::string grid = kSource + "/styles/yan/grid.csv";
  ASSERT_EQ(runBifa("grid import " + grid + " --project " + project + " --name yan").exitCode, 0);
  ASSERT_EQ(runBifa("grid export --project " + project + " --name yan -o " + out).exitCode, 0);
  EXPECT_EQ(readAll(out), readAll(grid));
  EXPECT_EQ(runBifa("grid export --project " + project + " --name missing").exitCode, 1);
  // A file that is not a project is refused and left as it was.
  const std::string notProject = dir + "/cli_not_a_project.bifa";
  { std::ofstream(notProject) << "hello"; }
  EXPECT_EQ(runBifa("grid import " + grid + " --project " + notProject).exitCode, 1);
  EXPECT_EQ(readAll(notProject), "hello");
}

// Issue 18: out-of-range numbers in a traces file and in a pack's profiles
// once aborted the CLI (exit 134). Both now name the JSON path and exit 1.
TEST(Cli, OutOfRangeNumbersAreErrorsWithTheirJsonPath) {
  const std::string dir = ::testing::TempDir();
  const std::string err = dir + "/cli_range_err.txt";
  const RunResult traces = runBifa("classify " + kData + "/engine/bad-traces/number-overflow.json", err);
  EXPECT_EQ(traces.exitCode, 1);
  std::string msg = readAll(err);
  EXPECT_NE(msg.find("json.number-range"), std::string::npos) << msg;
  EXPECT_NE(msg.find("/characters/0/strokes/0/points/0/0"), std::string::npos) << msg;
  EXPECT_NE(msg.find("number-overflow.json:1:"), std::string::npos) << msg;

  const std::filesystem::path pack = std::filesystem::path(dir) / "cli_range_pack";
  std::filesystem::create_directories(pack);
  std::filesystem::copy_file(kSource + "/styles/yan/grid.csv", pack / "grid.csv",
                             std::filesystem::copy_options::overwrite_existing);
  std::string profiles = readAll(kSource + "/styles/yan/profiles.json");
  const auto at = profiles.find("\"bundleLength\":");
  ASSERT_NE(at, std::string::npos);
  const auto end = profiles.find_first_of(",}", at);
  profiles.replace(at, end - at, "\"bundleLength\": 1e400");
  { std::ofstream(pack / "profiles.json", std::ios::binary) << profiles; }
  const std::string png = dir + "/cli_range.png";
  const RunResult render = runBifa("render 永 --style " + pack.string() + " -o " + png, err);
  EXPECT_EQ(render.exitCode, 1);
  msg = readAll(err);
  EXPECT_NE(msg.find("json.number-range"), std::string::npos) << msg;
  EXPECT_NE(msg.find("/brush/bundleLength"), std::string::npos) << msg;
  EXPECT_NE(msg.find("profiles.json:"), std::string::npos) << msg;
}

// Issue 12: a stroke's name stated in the traces is what phase 2 and the
// brush use, and every output says so.
TEST(Cli, StatedNamesAreUsedAndMarked) {
  const std::string dir = ::testing::TempDir();
  const std::string traces = dir + "/cli_stated.json", svg = dir + "/cli_stated.svg";
  {
    std::ofstream(traces) << R"({"format":"bifa-traces/1","characters":[{"id":"x","strokes":[)"
                          << R"({"points":[[100,200],[300,196]],"name":"提"},{"points":[[200,60],[201,200],[202,340]]}]}]})";
  }
  const RunResult json = runBifa("classify " + traces + " --json");
  ASSERT_EQ(json.exitCode, 0);
  const auto j = ::bifa::json::parse(json.out).value;
  const auto& strokes = j["characters"][0]["strokes"];
  EXPECT_EQ(strokes[0]["name"], "提");
  EXPECT_EQ(strokes[0]["named_by"], "stated");
  EXPECT_EQ(strokes[0]["segments"][0]["code"], "F1");
  EXPECT_EQ(strokes[0]["alternatives"][0]["name"], "横");
  EXPECT_EQ(strokes[1]["named_by"], "learned");
  EXPECT_EQ(strokes[1]["alternatives"].size(), 3u);
  ASSERT_EQ(runBifa("render " + traces + " --style yan -o " + svg).exitCode, 0);
  const std::string text = readAll(svg);
  const auto first = text.find("data-named-by=\"stated\"");
  EXPECT_NE(first, std::string::npos);
  EXPECT_EQ(text.find("data-named-by", first + 1), std::string::npos) << "only the stated stroke";
}

TEST(Cli, InterpolateWritesFramesAndTheCornerMeasure) {
  const std::string svg = ::testing::TempDir() + "/ren-ba.svg";
  const RunResult r = runBifa("interpolate 人 八 --frames 3 -o " + svg);
  ASSERT_EQ(r.exitCode, 0);
  EXPECT_NE(r.out.find("halfway corr."), std::string::npos);
  EXPECT_NE(r.out.find("kept"), std::string::npos);
  const std::string doc = readAll(svg);
  std::size_t frames = 0, strokes = 0;
  for (auto at = doc.find("class=\"character\""); at != std::string::npos; at = doc.find("class=\"character\"", at + 1)) ++frames;
  for (auto at = doc.find("class=\"stroke\""); at != std::string::npos; at = doc.find("class=\"stroke\"", at + 1)) ++strokes;
  EXPECT_EQ(frames, 3u);
  EXPECT_EQ(strokes, 6u);  // two strokes a frame
  EXPECT_EQ(runBifa("interpolate 口:2 日:2 --t 0.25 -o " + ::testing::TempDir() + "/hz.png").exitCode, 0);
  // Different stroke counts and unknown characters are bad input; bad options are usage errors.
  EXPECT_EQ(runBifa("interpolate 口 日 -o " + svg).exitCode, 1);
  EXPECT_EQ(runBifa("interpolate 口:9 日:2 -o " + svg).exitCode, 1);
  EXPECT_EQ(runBifa("interpolate A 日 -o " + svg).exitCode, 1);
  EXPECT_EQ(runBifa("interpolate 口 山 --t 1.5 -o " + svg).exitCode, 2);
  EXPECT_EQ(runBifa("interpolate 口 山 --frames 1 -o " + svg).exitCode, 2);
  EXPECT_EQ(runBifa("interpolate 口 山 -o out.bmp").exitCode, 2);
  // The animated preview: 4 frames a..b and 2 back, one 400 px frame each.
  const std::string gif = ::testing::TempDir() + "/ren-ba.gif", err = ::testing::TempDir() + "/ren-ba.err";
  ASSERT_EQ(runBifa("interpolate 人 八 --frames 4 -o " + gif, err).exitCode, 0) << readAll(err);
  const std::string bytes = readAll(gif);
  ASSERT_GT(bytes.size(), 800u);
  EXPECT_EQ(bytes.substr(0, 6), "GIF89a");
  EXPECT_EQ(std::uint8_t(bytes[6]) | (std::uint8_t(bytes[7]) << 8), 400);
  EXPECT_EQ(bytes.back(), ';');
  EXPECT_NE(readAll(err).find("6 frames of 400x400"), std::string::npos) << readAll(err);
}

TEST(Cli, StylizeWritesEachCharacterFromALibraryAndEvalScoresIt) {
  const std::string dir = ::testing::TempDir() + "/cli_stylize/";
  const std::string err = ::testing::TempDir() + "/cli_stylize_err.txt";
  std::filesystem::remove_all(dir);
  // A TRAIN library of 100 characters; 水 and 我 are TEST characters.
  const RunResult r = runBifa("stylize 水我 --library corpus:train --library-size 100 --svg -o " + dir, err);
  ASSERT_EQ(r.exitCode, 0) << readAll(err);
  EXPECT_TRUE(std::filesystem::exists(dir + "水.png"));
  EXPECT_TRUE(std::filesystem::exists(dir + "我.svg"));
  EXPECT_NE(r.out.find("水: 1="), std::string::npos) << r.out;
  const std::string svg = readAll(dir + "水.svg");
  std::size_t strokes = 0;
  for (auto at = svg.find("class=\"stroke\""); at != std::string::npos; at = svg.find("class=\"stroke\"", at + 1)) ++strokes;
  EXPECT_EQ(strokes, 4u);
  // A pack with samples is a library too; the same input gives the same bytes.
  const std::string a = ::testing::TempDir() + "/cli_stylize_a.png", b = ::testing::TempDir() + "/cli_stylize_b.png";
  ASSERT_EQ(runBifa("stylize 永 --library kai-samples -o " + a, err).exitCode, 0) << readAll(err);
  ASSERT_EQ(runBifa("stylize 永 --library kai-samples -o " + b, err).exitCode, 0);
  EXPECT_EQ(readAll(a), readAll(b));
  // A pack without samples gives no library (bad input); an unknown one is a usage error.
  EXPECT_EQ(runBifa("stylize 永 --library yan -o " + a, err).exitCode, 1);
  EXPECT_EQ(runBifa("stylize 永 --library no-such-pack -o " + a, err).exitCode, 2);
  EXPECT_EQ(runBifa("stylize 永 -o out.gif", err).exitCode, 2);
  // A traces file with a one-point stroke: a diagnostic, exit 1, no crash.
  EXPECT_EQ(runBifa("stylize " + kData + "/engine/bad-traces/one-point.json --library kai-samples -o " + a, err).exitCode, 1);
  const RunResult e = runBifa("eval stylize --split test --limit 4 --library-size 100 --compare kai-ref", err);
  ASSERT_EQ(e.exitCode, 0) << readAll(err);
  EXPECT_NE(e.out.find("stylize on test: 4 characters"), std::string::npos) << e.out;
  EXPECT_NE(e.out.find("rule-based 'kai-ref'"), std::string::npos) << e.out;
  EXPECT_EQ(runBifa("eval stylize --split all", err).exitCode, 2);
}

TEST(Cli, TraceWritesTracesThatClassifyReads) {
  const std::string out = ::testing::TempDir() + "/cli_trace_plus.json";
  const std::string err = ::testing::TempDir() + "/cli_trace_err.txt";
  const std::string svg = ::testing::TempDir() + "/cli_trace_plus.svg";
  const RunResult t = runBifa("trace " + kData + "/shapes/trace/plus.png -o " + out + " --explain --svg " + svg, err);
  ASSERT_EQ(t.exitCode, 0) << readAll(err);
  // The overlay: two strokes, each an outline and an axis, numbered.
  const std::string overlay = readAll(svg);
  EXPECT_EQ(overlay.rfind("<svg", 0), 0u);
  std::size_t outlines = 0;
  for (std::size_t at = overlay.find("fill-opacity"); at != std::string::npos; at = overlay.find("fill-opacity", at + 1))
    ++outlines;
  EXPECT_EQ(outlines, 2u);
  EXPECT_NE(overlay.find(">2</text>"), std::string::npos);
  EXPECT_NE(readAll(err).find("X"), std::string::npos) << "--explain names the junction";
  const auto traces = ::bifa::json::parse(readAll(out)).value;
  EXPECT_EQ(traces["format"], "bifa-traces/1");
  ASSERT_EQ(traces["characters"][0]["strokes"].size(), 2u);
  // The traced plus goes through phase 1 like a tablet's traces: 横 then 竖.
  const RunResult c = runBifa("classify " + out + " --json");
  ASSERT_EQ(c.exitCode, 0);
  const auto j = ::bifa::json::parse(c.out).value;
  EXPECT_EQ(j["characters"][0]["strokes"][0]["name"], "横");
  EXPECT_EQ(j["characters"][0]["strokes"][1]["name"], "竖");
}

TEST(Cli, TracedStrokesKeepTheirOutlinesAndAreAStylizerLibrary) {
  const std::string out = ::testing::TempDir() + "/cli_trace_lib.json";
  const std::string err = ::testing::TempDir() + "/cli_trace_lib_err.txt";
  ASSERT_EQ(runBifa("trace " + kData + "/shapes/trace/plus.png -o " + out, err).exitCode, 0) << readAll(err);
  const bifa::engine::TracesLoad load = bifa::engine::readTraces(out);
  ASSERT_TRUE(load.ok());
  const std::vector<bifa::engine::Trajectory>& strokes = load.document.characters.at(0).strokes;
  ASSERT_EQ(strokes.size(), 2u);
  for (const bifa::engine::Trajectory& t : strokes) {
    // Each stroke's outline is one polygon around its own axis: the axis's
    // middle point lies inside it (even-odd crossings of a ray to +x).
    ASSERT_EQ(t.outline.size(), 1u);
    const bifa::geometry::Point mid = t.points[t.points.size() / 2];
    int crossings = 0;
    const bifa::geometry::Polyline& poly = t.outline[0];
    for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++)
      if ((poly[i].y > mid.y) != (poly[j].y > mid.y) &&
          mid.x < poly[j].x + (mid.y - poly[j].y) * (poly[i].x - poly[j].x) / (poly[i].y - poly[j].y))
        ++crossings;
    EXPECT_EQ(crossings % 2, 1);
  }
  // The traced set is a library: stylizing the plus from it finds its own two strokes.
  const std::string png = ::testing::TempDir() + "/cli_trace_lib.png";
  const RunResult r = runBifa("stylize " + out + " --library " + out + " -o " + png, err);
  ASSERT_EQ(r.exitCode, 0) << readAll(err);
  EXPECT_NE(r.out.find("1=plus:1"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("2=plus:2"), std::string::npos) << r.out;
  EXPECT_TRUE(std::filesystem::exists(png));
  // Traces without outlines are no library.
  EXPECT_EQ(runBifa("stylize 永 --library " + kData + "/engine/bad-traces/ok-frame-800.json -o " + png, err).exitCode, 1);
  EXPECT_NE(readAll(err).find("no stroke has a one-polygon"), std::string::npos) << readAll(err);
}

TEST(Cli, EvalTracePrintsTheFiveFiguresCleanAndDegraded) {
  const RunResult r = runBifa("eval trace --split test --limit 3 --degrade");
  ASSERT_EQ(r.exitCode, 0) << r.out;
  for (const char* figure : {"stroke count equal to the reference", "mean Chamfer, traced axis", "Zhang-Suen skeleton",
                             "mean outline IoU", "writing order", "phase 1 on traced axes", "degraded scans"})
    EXPECT_NE(r.out.find(figure), std::string::npos) << figure;
  EXPECT_EQ(runBifa("eval trace --split all").exitCode, 2);
}

TEST(Cli, TraceStepsWritesOnePicturePerStage) {
  const std::string dir = ::testing::TempDir() + "/cli_trace_steps";
  std::filesystem::remove_all(dir);
  const RunResult r = runBifa("trace " + kData + "/shapes/trace/plus.png --steps " + dir + " -o /dev/null");
  ASSERT_EQ(r.exitCode, 0);
  for (const char* file : {"1-binary.png", "2-contours.svg", "3-corners.svg", "4-cuts.svg", "5-strokes.svg",
                           "6-axes.svg", "7-order.svg"})
    EXPECT_TRUE(std::filesystem::exists(dir + "/" + file)) << file;
  // The plus is cut once at its X: the cuts picture names the junction, the
  // order picture numbers both strokes.
  EXPECT_NE(readAll(dir + "/4-cuts.svg").find(">X</text>"), std::string::npos);
  const std::string order = readAll(dir + "/7-order.svg");
  EXPECT_NE(order.find(">1</text>"), std::string::npos);
  EXPECT_NE(order.find(">2</text>"), std::string::npos);
}

TEST(Cli, TraceRefusesBadImagesWithADiagnostic) {
  const std::string err = ::testing::TempDir() + "/cli_trace_bad.txt";
  for (const char* file : {"truncated.png", "not-a-jpeg.jpg", "huge.pgm"}) {
    const RunResult r = runBifa("trace " + kData + "/shapes/trace/bad/" + file, err);
    EXPECT_EQ(r.exitCode, 1) << file;
    EXPECT_NE(readAll(err).find("error"), std::string::npos) << file;
  }
  EXPECT_EQ(runBifa("trace /nonexistent/none.png", err).exitCode, 1);
}

// Issue 17: build-samples reads TRAIN strokes only and writes the same bytes
// twice; the pack it writes loads and draws like any pack.
TEST(Cli, BuildSamplesIsDeterministicAndItsPackDraws) {
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "cli_build_samples";
  std::filesystem::remove_all(dir);
  const std::string a = (dir / "a" / "kai-samples").string(), b = (dir / "b" / "kai-samples").string();
  const std::string err = (dir.parent_path() / "cli_build_samples_err.txt").string();
  const RunResult ra = runBifa("build-samples --limit 40 --per-code 3 -o " + a, err);
  ASSERT_EQ(ra.exitCode, 0) << readAll(err);
  ASSERT_EQ(runBifa("build-samples --limit 40 --per-code 3 -o " + b).exitCode, 0);
  const std::string sa = readAll(a + "/samples/samples.json");
  ASSERT_FALSE(sa.empty());
  EXPECT_NE(sa.find("\"bifa-samples/1\""), std::string::npos);
  EXPECT_EQ(sa, readAll(b + "/samples/samples.json"));
  EXPECT_EQ(readAll(a + "/pack.json"), readAll(b + "/pack.json"));
  EXPECT_NE(readAll(a + "/pack.json").find("\"samples\": \"samples/samples.json\""), std::string::npos);
  EXPECT_NE(readAll(a + "/LICENSE.md").find("Arphic Public License"), std::string::npos);
  // At most 3 samples per code: no code is named more than 3 times.
  std::map<std::string, int> perCode;
  for (std::size_t at = sa.find("\"code\": \""); at != std::string::npos; at = sa.find("\"code\": \"", at + 1)) {
    const std::size_t start = at + 9;
    ++perCode[sa.substr(start, sa.find('"', start) - start)];
  }
  ASSERT_FALSE(perCode.empty());
  for (const auto& [code, n] : perCode) EXPECT_LE(n, 3) << code;
  const std::string png = (dir / "yong.png").string();
  EXPECT_EQ(runBifa("render 永 --style " + a + " -o " + png, err).exitCode, 0) << readAll(err);
  EXPECT_TRUE(std::filesystem::is_regular_file(png));
  EXPECT_EQ(runBifa("build-samples --per-code 0 -o " + a).exitCode, 2);
}

// The shipped styles/kai-samples is what its README command builds from the
// corpus today: the same samples, byte for byte, and the same table as
// BUILD.txt (after its comment line). A change to phase 1, the rules or the
// corpus reader that moves a stroke's code fails here until the pack is
// rebuilt (docs/shapes.md, "bifa build-samples").
TEST(Cli, TheShippedSamplePackIsWhatBuildSamplesBuilds) {
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "cli_shipped_samples";
  std::filesystem::remove_all(dir);
  const std::string err = (dir.parent_path() / "cli_shipped_samples_err.txt").string();
  const RunResult built = runBifa("build-samples --style-rules yan -o " + (dir / "kai-samples").string(), err);
  ASSERT_EQ(built.exitCode, 0) << readAll(err);
  const std::string shipped = kSource + "/styles/kai-samples";
  EXPECT_TRUE(readAll((dir / "kai-samples" / "samples" / "samples.json").string()) ==
              readAll(shipped + "/samples/samples.json"))
      << "styles/kai-samples is stale: rebuild it with the command in its BUILD.txt";
  const std::string table = readAll(shipped + "/BUILD.txt");
  ASSERT_NE(table.find('\n'), std::string::npos);
  EXPECT_EQ(built.out, table.substr(table.find('\n') + 1));
  EXPECT_EQ(readAll((dir / "kai-samples" / "LICENSE.md").string()), readAll(shipped + "/LICENSE.md"));
  std::filesystem::remove_all(dir);
}

// Issue 15: a pack goes out as bifa-pack/2 (folder and zip), verifies,
// comes back in (as a folder and into a project) and gives the same answers;
// a hostile pack is refused with its code and line; bifa facts numbers the
// segments as bifa infer --json lists them.
TEST(Cli, PackExportVerifyImportAndFacts) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(::testing::TempDir()) / "cli_pack";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string d = dir.string();
  const std::string err = d + "/err.txt";
  ASSERT_EQ(runBifa("pack export yan -o " + d + "/yan.bifapack").exitCode, 0);
  ASSERT_EQ(runBifa("pack export yan -o " + d + "/yan.bifapack.zip").exitCode, 0);
  EXPECT_EQ(runBifa("pack export yan -o " + d + "/yan.bifapack", err).exitCode, 1) << "never written over";
  for (const char* p : {"/yan.bifapack", "/yan.bifapack.zip"}) {
    const RunResult v = runBifa("pack verify " + d + p);
    EXPECT_EQ(v.exitCode, 0) << p;
    EXPECT_NE(v.out.find(": ok, bifa-pack/2 \"yan\""), std::string::npos) << v.out;
  }
  const RunResult legacy = runBifa("pack verify " + kSource + "/styles/liu");
  EXPECT_EQ(legacy.exitCode, 0);
  EXPECT_NE(legacy.out.find("migrated from bifa-style-pack/1"), std::string::npos) << legacy.out;

  const RunResult hostile = runBifa("pack verify " + kData + "/packs/hostile/calls-system/pack", err);
  EXPECT_EQ(hostile.exitCode, 1);
  EXPECT_NE(hostile.out.find("refused"), std::string::npos);
  EXPECT_NE(readAll(err).find("rules.clp:46:4"), std::string::npos) << readAll(err);
  EXPECT_NE(readAll(err).find("[rules.forbidden-function]"), std::string::npos);
  EXPECT_EQ(runBifa("pack import " + kData + "/packs/hostile/zip-slip/pack.zip -o " + d + "/evil", err).exitCode, 1);
  EXPECT_FALSE(fs::exists(dir / "evil"));

  ASSERT_EQ(runBifa("pack import " + d + "/yan.bifapack.zip -o " + d + "/installed").exitCode, 0);
  const RunResult shipped = runBifa("infer 永 --style yan --json");
  const RunResult installed = runBifa("infer 永 --style " + d + "/installed --json");
  ASSERT_EQ(installed.exitCode, 0);
  EXPECT_EQ(installed.out, shipped.out);

  ASSERT_EQ(runBifa("pack import " + d + "/yan.bifapack --project " + d + "/p.bifa").exitCode, 0);
  ASSERT_EQ(runBifa("pack export " + d + "/p.bifa -o " + d + "/again.bifapack").exitCode, 0);
  EXPECT_EQ(runBifa("pack verify " + d + "/again.bifapack").exitCode, 0);
  EXPECT_EQ(readAll(d + "/again.bifapack/rules.clp"), readAll(d + "/yan.bifapack/rules.clp"));
  EXPECT_EQ(readAll(d + "/again.bifapack/profiles.json"), readAll(d + "/yan.bifapack/profiles.json"));

  // Liu reuses Yan's grid: no row differs; a hostile pack is refused before any diff.
  const RunResult diff = runBifa("pack diff yan " + kSource + "/styles/liu");
  EXPECT_EQ(diff.exitCode, 0);
  EXPECT_NE(diff.out.find("0 rows added, 0 removed, 0 changed, 87 unchanged"), std::string::npos) << diff.out;
  EXPECT_EQ(runBifa("pack diff yan " + kData + "/packs/hostile/calls-system/pack").exitCode, 1);

  ASSERT_EQ(runBifa("facts 永 -o " + d + "/facts.clp").exitCode, 0);
  const std::string facts = readAll(d + "/facts.clp");
  EXPECT_NE(facts.find("(deffacts bifa-segments"), std::string::npos);
  const auto json = ::bifa::json::parse(shipped.out).value;
  std::size_t segments = 0;
  for (const auto& s : json["characters"][0]["strokes"]) segments += s["segments"].size();
  EXPECT_NE(facts.find("(segment (id " + std::to_string(segments - 1) + ")"), std::string::npos);
  EXPECT_EQ(facts.find("(segment (id " + std::to_string(segments) + ")"), std::string::npos);
  fs::remove_all(dir);
}

// bifa pack diff on a colleague's edit of the Yan grid: the rows, the regions
// whose conclusion changed (each witness confirmed) and, with --corpus, the
// changed segments per pair and sheets. The corpus count of the most
// affected character is checked against `bifa infer` (CLIPS) under both packs.
TEST(Cli, PackDiffRegionsAndCorpus) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(::testing::TempDir()) / "bifa-pack-diff";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string edited = (dir / "yan-edited").string();
  fs::copy(kSource + "/styles/yan", edited, fs::copy_options::recursive);
  std::string grid = readAll(edited + "/grid.csv");
  const std::string from = "\nA1,,,,,,,,,<50,", to = "\nA1,,,,,,,,,<60,";
  ASSERT_NE(grid.find(from), std::string::npos);
  grid.replace(grid.find(from), from.size(), to);
  std::ofstream(edited + "/grid.csv", std::ios::binary) << grid;

  const RunResult text = runBifa("pack diff yan " + edited);
  ASSERT_EQ(text.exitCode, 0);
  EXPECT_NE(text.out.find("changed r1 -> r1: LENGX \"<50\" -> \"<60\""), std::string::npos) << text.out;
  // r1 now reaches into r5's region: a new overlap, which the reviewer must see.
  EXPECT_NE(text.out.find("  A1  A1h -> A1g|A1h  LENGX [50..60) HEAD {NULL} TAIL {NULL} BEFORE1 {A1} NEXT1 {A1}"), std::string::npos) << text.out;

  const RunResult r =
      runBifa("pack diff yan " + edited + " --json --corpus --top 3 --sheets " + (dir / "sheets").string());
  ASSERT_EQ(r.exitCode, 0);
  const auto j = ::bifa::json::parse(r.out).value;
  ASSERT_TRUE(j.contains("conclusions"));
  const auto& regions = j["conclusions"]["regions"];
  ASSERT_FALSE(regions.empty());
  for (const auto& x : regions) {
    EXPECT_EQ(x["input"], "A1");  // the edit is an A1 row
    EXPECT_TRUE(x["confirmed"].get<bool>());
    EXPECT_NE(x["before"], x["after"]);
    EXPECT_NE(x["region"].get<std::string>().find("LENGX [50..60)"), std::string::npos) << x["region"];
  }
  const auto& c = j["corpus"];
  std::size_t sum = 0;
  for (const auto& p : c["pairs"]) sum += p["segments"].get<std::size_t>();
  EXPECT_EQ(sum, c["changed_segments"].get<std::size_t>());
  EXPECT_GT(sum, 0U);
  ASSERT_EQ(c["most_affected"].size(), 3U);
  for (const auto& m : c["most_affected"]) EXPECT_TRUE(fs::exists(m["sheet"].get<std::string>()));

  const std::string top = c["most_affected"][0]["character"];
  const auto before = ::bifa::json::parse(runBifa("infer " + top + " --style yan --json").out).value;
  const auto after = ::bifa::json::parse(runBifa("infer " + top + " --style " + edited + " --json").out).value;
  std::size_t changed = 0;
  const auto& sb = before["characters"][0]["strokes"];
  const auto& sa = after["characters"][0]["strokes"];
  ASSERT_EQ(sb.size(), sa.size());
  for (std::size_t i = 0; i < sb.size(); ++i)
    for (std::size_t k = 0; k < sb[i]["segments"].size(); ++k)
      changed += sb[i]["segments"][k]["style"] != sa[i]["segments"][k]["style"];
  EXPECT_EQ(changed, c["most_affected"][0]["changed"].get<std::size_t>());
  fs::remove_all(dir);
}
