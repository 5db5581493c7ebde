// Compiler: golden .clp files, load in Debian's stock clips without error or
// warning, and agreement of CLIPS with the reference evaluator on generated
// segments (run through the stock binary, so no embedded session is needed).
#include "bifa/engine/clips_contract.h"
#include "bifa/grids/compiler.h"
#include "bifa/grids/csv.h"
#include "bifa/grids/evaluator.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <set>
#include <sstream>

#include <unistd.h>

namespace fs = std::filesystem;
using namespace bifa::grids;
using bifa::engine::SegmentAttributes;
using bifa::engine::SegmentCode;

namespace {

const fs::path kGolden = fs::path(BIFA_TEST_DATA) / "grids" / "golden";
const fs::path kYan = fs::path(BIFA_SOURCE_DIR) / "styles" / "yan" / "grid.csv";  // the fixed grid
const fs::path kYanAppendix = fs::path(BIFA_SOURCE_DIR) / "styles" / "yan" / "grid.appendix.csv";
const char* kClips = "/usr/bin/clips";

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void spit(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}

Grid load(const fs::path& csv, const std::string& name) {
  auto r = importCsv(slurp(csv), csv.string(), name);
  for (const auto& d : r.diagnostics)
    if (d.severity != bifa::Severity::Info) ADD_FAILURE() << bifa::format(d);
  return r.grid;
}

// A scratch path of this test process. ctest runs each test case as its own
// process, two at a time: shared names let one case's batch file overwrite
// another's while stock CLIPS was reading it (CI saw a 60 s timeout).
fs::path scratch(const std::string& name) {
  return fs::path(testing::TempDir()) / ("bifa-grids-" + std::to_string(getpid()) + "-" + name);
}

// Runs the stock clips binary on a batch file; returns everything it printed.
std::string runClips(const std::string& batch, const std::string& tag) {
  const fs::path dir = scratch(tag);
  fs::create_directories(dir);
  const fs::path script = dir / "batch.clp";
  spit(script, batch);
  const std::string cmd = "timeout 60 " + std::string(kClips) + " -f2 '" + script.string() + "' </dev/null 2>&1";
  std::string out;
  if (FILE* p = popen(cmd.c_str(), "r")) {
    char buf[4096];
    std::size_t n;
    while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
    pclose(p);
  }
  return out;
}

// The markers CLIPS 6.30 prints on trouble: "[PRNTUTIL2] ...", "ERROR:", "WARNING".
void expectCleanLoad(const std::string& clipsOutput) {
  EXPECT_EQ(clipsOutput.find('['), std::string::npos) << clipsOutput;
  EXPECT_EQ(clipsOutput.find("ERROR"), std::string::npos) << clipsOutput;
  EXPECT_EQ(clipsOutput.find("WARNING"), std::string::npos) << clipsOutput;
}

std::vector<std::string> goldenCases() {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(kGolden)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(Compiler, GoldenFiles) {
  const auto cases = goldenCases();
  ASSERT_GE(cases.size(), 3u);
  const bool update = std::getenv("BIFA_UPDATE_GOLDEN") != nullptr;
  for (const std::string& c : cases) {
    SCOPED_TRACE(c);
    const Grid g = load(kGolden / c / "grid.csv", c);
    const CompileResult r = compileToClips(g);
    ASSERT_TRUE(r.ok());
    if (update) spit(kGolden / c / "expected.clp", r.clips);
    EXPECT_EQ(r.clips, slurp(kGolden / c / "expected.clp"));
    // Deterministic: a second compile (and a copy of the grid) give the same bytes.
    const Grid copy = g;
    EXPECT_EQ(compileToClips(copy).clips, r.clips);
  }
}

TEST(Compiler, ShapeOfOneRule) {
  const Grid g = load(kGolden / "relational" / "grid.csv", "rel");
  const CompileResult r = compileToClips(g);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.clips.find(bifa::engine::clipsTemplates()), r.clips.find("(deftemplate segment"));
  EXPECT_NE(r.clips.find("; r2: grid rel, row 2 -> B1b\n(defrule rel-r2\n"), std::string::npos) << r.clips;
  // =STRKN binds ?STRKN from the same fact and tests it.
  EXPECT_NE(r.clips.find("(STRKN ?STRKN&:(< ?STRKN 10)) (NTH ?NTH)"), std::string::npos) << r.clips;
  EXPECT_NE(r.clips.find("(test (= ?NTH ?STRKN))"), std::string::npos) << r.clips;
  EXPECT_NE(r.clips.find("(assert (conclusion (segment ?id) (style B1b) (rule \"r2\")))"), std::string::npos);
  CompileOptions noTemplates;
  noTemplates.includeTemplates = false;
  EXPECT_EQ(compileToClips(g, noTemplates).clips.find("deftemplate"), std::string::npos);
}

TEST(Compiler, RefusesBrokenGrid) {
  std::string h;
  for (int c = 0; c < kColumnCount; ++c) h += std::string(c ? "," : "") + std::string(columnName(c));
  const auto imported = importCsv(h + "\nA1,,,,,,,,,>=FOO,,,,,,,,A1a\nA1,,,,,,,,,,,,,,,,,Z9z\n");
  const CompileResult r = compileToClips(imported.grid);
  EXPECT_FALSE(r.ok());
  EXPECT_TRUE(r.clips.empty());
  ASSERT_EQ(r.diagnostics.size(), 2u);
  EXPECT_EQ(r.diagnostics[0].code, "compile.invalid-cell");
  EXPECT_EQ(r.diagnostics[0].where.path, "r1.LENGX");
  EXPECT_EQ(r.diagnostics[1].code, "compile.unknown-style");
}

TEST(Compiler, RuleNamesAreClipsSymbols) {
  Grid g;
  g.name = "9 bad name";
  Row row;
  row.id = "r1";
  EXPECT_EQ(clipsRuleName(g, row), "g9_bad_name-r1");
  g.name = "yan";
  EXPECT_EQ(clipsRuleName(g, row), "yan-r1");
}

bool haveClips() { return fs::exists(kClips); }

TEST(StockClips, GoldenAndYanLoadWithoutErrorOrWarning) {
  if (!haveClips()) FAIL() << "no " << kClips << " (Debian package clips; scripts/setup installs it)";
  std::vector<std::pair<std::string, Grid>> grids;
  for (const std::string& c : goldenCases()) grids.emplace_back(c, load(kGolden / c / "grid.csv", c));
  grids.emplace_back("yan", load(kYan, "yan"));
  grids.emplace_back("yan-appendix", load(kYanAppendix, "yan"));
  for (const auto& [name, g] : grids) {
    SCOPED_TRACE(name);
    const CompileResult r = compileToClips(g);
    ASSERT_TRUE(r.ok());
    const fs::path clp = scratch(name + ".clp");
    spit(clp, r.clips);
    const std::string out = runClips("(if (load \"" + clp.string() +
                                    "\") then (printout t \"LOADED TRUE\" crlf) else (printout t \"LOADED FALSE\" crlf))\n(exit)\n",
                                name);
    expectCleanLoad(out);
    // Every rule was defined, and the load returned TRUE.
    std::size_t defined = 0;
    for (std::size_t p = out.find("Defining defrule:"); p != std::string::npos; p = out.find("Defining defrule:", p + 1))
      ++defined;
    EXPECT_EQ(defined, g.rows.size()) << out;
    EXPECT_NE(out.find("LOADED TRUE"), std::string::npos) << out;
  }
}

// Segments drawn near the Yan grid's thresholds, so that most rows are exercised.
std::vector<SegmentAttributes> generateSegments(std::size_t count, unsigned seed) {
  std::mt19937 rng(seed);
  auto pick = [&](std::initializer_list<double> xs) {
    std::uniform_int_distribution<std::size_t> d(0, xs.size() - 1);
    return *(xs.begin() + std::ptrdiff_t(d(rng)));
  };
  auto code = [&] { return SegmentCode(std::uniform_int_distribution<int>(0, bifa::engine::kSegmentCodeCount - 1)(rng)); };
  auto neighbour = [&]() -> std::optional<SegmentCode> {
    const int r = std::uniform_int_distribution<int>(0, 3)(rng);
    if (r == 0) return std::nullopt;
    if (r == 1) return code();
    return SegmentCode(int(pick({0, 1, 3, 4, 7, 13, 15})));  // the codes the grid names
  };
  auto touch = [&] {
    bifa::engine::Touch t;
    if (std::uniform_int_distribution<int>(0, 2)(rng) == 0) return t;
    t.touches = true;
    t.code = std::uniform_int_distribution<int>(0, 1)(rng) ? SegmentCode(int(pick({0, 1, 3, 4, 7, 15}))) : code();
    t.part = bifa::engine::Part(std::uniform_int_distribution<int>(0, 2)(rng));
    return t;
  };
  const auto inputs = {SegmentCode::A1, SegmentCode::B1, SegmentCode::C1, SegmentCode::D1, SegmentCode::E1,
                       SegmentCode::C3, SegmentCode::H1, SegmentCode::F5};
  std::vector<SegmentAttributes> out;
  for (std::size_t i = 0; i < count; ++i) {
    SegmentAttributes s;
    s.input = *(inputs.begin() + std::uniform_int_distribution<int>(0, int(inputs.size()) - 1)(rng));
    s.headX = pick({0, 100, 149.5, 150, 199, 200, 249, 250, 400});
    s.headY = pick({50, 99, 100, 199.25, 200, 300});
    s.tailX = pick({10, 200, 390});
    s.tailY = pick({100, 229, 230, 231, 300});
    s.strkn = int(pick({1, 2, 4, 5, 9, 10, 11, 12, 15, 16, 30}));
    s.nth = std::uniform_int_distribution<int>(0, 2)(rng) == 0 ? s.strkn : int(pick({1, 2, 3, 5, 10}));
    s.maxX = pick({100, 300});
    s.maxY = pick({100, 300});
    s.lengX = pick({10, 49, 50, 99, 100, 120, 149, 150, 151, 155, 200, 201, 300});
    s.lengY = pick({10, 119, 120, 132.5, 133, 150, 199, 200, 250});
    s.head = touch();
    s.tail = touch();
    s.before1 = neighbour();
    s.next1 = neighbour();
    s.before2 = neighbour();
    s.next2 = neighbour();
    out.push_back(s);
  }
  return out;
}

// The compiled rules, run in stock CLIPS, conclude exactly what the reference
// evaluator concludes: same set of (segment, rule) pairs.
// `minStyled`: how many segments must match some row, so the comparison is not vacuous.
void expectAgreement(const Grid& g, const std::vector<SegmentAttributes>& segs, const std::string& tag,
                     std::size_t minStyled) {
  const CompileResult r = compileToClips(g);
  ASSERT_TRUE(r.ok());
  const fs::path clp = scratch("agree-" + tag + ".clp");
  spit(clp, r.clips);
  std::string batch = "(load \"" + clp.string() + "\")\n(reset)\n";
  for (std::size_t i = 0; i < segs.size(); ++i) batch += "(assert " + bifa::engine::clipsFact(int(i), segs[i]) + ")\n";
  batch += "(run)\n(do-for-all-facts ((?c conclusion)) TRUE (printout t \"@@ \" ?c:segment \" \" ?c:rule \" \" ?c:style crlf))\n(exit)\n";
  const std::string out = runClips(batch, tag);
  expectCleanLoad(out);
  std::map<int, std::set<std::string>> fromClips;
  std::size_t lines = 0;
  std::istringstream in(out);
  std::string line;
  while (std::getline(in, line)) {
    const auto at = line.find("@@ ");
    if (at == std::string::npos) continue;
    std::istringstream f(line.substr(at + 3));
    int seg = 0;
    std::string rule, style;
    f >> seg >> rule >> style;
    fromClips[seg].insert(rule + " " + style);
    ++lines;
  }
  const auto ref = evaluate(g, segs);
  std::size_t refPairs = 0, styled = 0;
  for (std::size_t i = 0; i < segs.size(); ++i) {
    std::set<std::string> expected;
    for (std::size_t k = 0; k < ref[i].rows.size(); ++k)
      expected.insert(ref[i].ruleIds[k] + " " + g.rows[std::size_t(ref[i].rows[k])].style);
    refPairs += expected.size();
    styled += ref[i].rows.empty() ? 0 : 1;
    EXPECT_EQ(fromClips[int(i)], expected) << "segment " << i << ": " << bifa::engine::clipsFact(int(i), segs[i]);
  }
  EXPECT_EQ(lines, refPairs);
  // The comparison is not vacuous: many segments matched some row.
  EXPECT_GE(styled, minStyled) << tag;
  testing::Test::RecordProperty("segments_compared_" + tag, int(segs.size()));
}

TEST(StockClips, AgreesWithReferenceEvaluatorOnYan) {
  if (!haveClips()) FAIL() << "no " << kClips << " (scripts/setup installs it)";
  expectAgreement(load(kYan, "yan"), generateSegments(3000, 20261214u), "yan", 750);
  expectAgreement(load(kYanAppendix, "yan"), generateSegments(3000, 20261214u), "yan-appendix", 750);
}

TEST(StockClips, AgreesWithReferenceEvaluatorOnGoldenCases) {
  if (!haveClips()) FAIL() << "no " << kClips << " (scripts/setup installs it)";
  for (const std::string& c : goldenCases()) {
    SCOPED_TRACE(c);
    expectAgreement(load(kGolden / c / "grid.csv", c), generateSegments(1500, 7u), c, 30);
  }
}

}  // namespace
