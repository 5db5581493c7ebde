// Golden case (house style, "Golden case folders"): grid.csv -> yan.clp ->
// per-segment style and fired rules for 永, 才, 口 and a dozen more, in
// tests/data/inference/golden/yan/. Regenerate (then review the diff!) with
//   BIFA_REGENERATE_GOLDEN=1 <build>/tests/inference_test --gtest_filter='Golden.*'
// which copies styles/yan/grid.csv, recompiles it and re-runs the characters'
// corpus medians through the shipped phase-1 model; see the folder's README.md.
#include "test_support.h"

#include "bifa/engine/traces_io.h"
#include "bifa/grids/compiler.h"
#include "bifa/grids/csv.h"

#include <cstdio>
#include <cstdlib>

namespace bifa::inference {
namespace {

namespace fs = std::filesystem;

// 永 (the eight principles), 才 (§4.3.2.2 principle 5), 口 (the "口" pattern
// of §4.3.2.2), then common characters covering every segment family.
constexpr const char* kCharacters[] = {"永", "才", "口", "十", "大", "人", "中", "国", "山",
                                       "水", "木", "日", "月", "心", "小", "我", "书"};

fs::path caseDir() { return test::dataDir() / "golden" / "yan"; }

std::string hex(const std::string& utf8) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "U+%04X", unsigned(corpus::firstCodePoint(utf8).value_or(0)));
  return buf;
}

std::string join(const std::vector<std::string>& xs, const char* sep) {
  std::string out;
  for (const std::string& x : xs) out += (out.empty() ? "" : sep) + x;
  return out.empty() ? "-" : out;
}

std::string render(const std::string& label, const CharacterInference& r) {
  std::string out = "# golden: grid.csv -> yan.clp -> styles; character " + label +
                    " (a label only)\n# segment stroke code outcome style rules\n";
  for (std::size_t i = 0; i < r.segments.size(); ++i) {
    const SegmentStyle& s = r.segments[i];
    out += std::to_string(i + 1) + " " + std::to_string(r.analysis.segments[i].stroke + 1) + " " +
           std::string(engine::name(r.analysis.segments[i].code)) + " " + engine::outcomeName(s.outcome) + " " +
           join(s.styles, "|") + " " + join(s.rules, ",") + "\n";
  }
  return out;
}

void write(const fs::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << text;
}

void regenerate() {
  fs::create_directories(caseDir() / "expected");
  fs::copy_file(test::stylesDir() / "yan" / "grid.csv", caseDir() / "grid.csv", fs::copy_options::overwrite_existing);
  std::vector<engine::CharacterTraces> traces;
  for (const char* c : kCharacters) {
    const corpus::CharacterLoad ch = corpus::loadCharacter(BIFA_DATA_DIR, c);
    ASSERT_TRUE(ch.character) << c;
    traces.push_back(test::tracesOf(*ch.character));
  }
  write(caseDir() / "traces.json", engine::writeTraces(traces));
}

TEST(Golden, YanGridToClipsToStyles) {
  if (std::getenv("BIFA_REGENERATE_GOLDEN")) regenerate();
  const std::string csv = test::readText(caseDir() / "grid.csv");
  ASSERT_FALSE(csv.empty());
  const grids::CsvImport grid = grids::importCsv(csv, "grid.csv", "yan");
  ASSERT_TRUE(grid.ok());

  // grid -> .clp, byte-exact.
  const grids::CompileResult clp = grids::compileToClips(grid.grid);
  ASSERT_TRUE(clp.ok());
  if (std::getenv("BIFA_REGENERATE_GOLDEN")) write(caseDir() / "yan.clp", clp.clips);
  EXPECT_EQ(clp.clips, test::readText(caseDir() / "yan.clp")) << "compiled rules differ from yan.clp";

  // .clp -> styles.
  RulePack pack;
  pack.name = "yan";
  pack.gridCsv = csv;
  pack.grid = grid.grid;
  auto inf = test::makeInferencer(pack, test::shippedAnalyzer());
  ASSERT_TRUE(inf);
  EXPECT_EQ(inf->clips(), clp.clips);
  const engine::TracesLoad traces = engine::readTraces(caseDir() / "traces.json");
  ASSERT_TRUE(traces.ok());
  ASSERT_EQ(traces.document.characters.size(), std::size(kCharacters));
  for (const engine::CharacterTraces& t : traces.document.characters) {
    const CharacterInference r = inf->infer(t);
    const std::string got = render(t.id, r);
    const fs::path file = caseDir() / "expected" / (hex(t.id) + ".txt");
    if (std::getenv("BIFA_REGENERATE_GOLDEN")) write(file, got);
    EXPECT_EQ(got, test::readText(file)) << t.id;
    EXPECT_TRUE(compare(r.segments, inf->reference(segmentAttributes(r.analysis))).empty()) << t.id;
  }
}

}  // namespace
}  // namespace bifa::inference
