// Induction: golden folders (labels.csv -> expected.csv), the threshold
// table, exclusivity and coverage on random label sets, merge, ask, noise.
#include "bifa/grids/csv.h"
#include "bifa/grids/evaluator.h"
#include "bifa/induction/induce.h"
#include "bifa/induction/labels.h"

#include "test_files.h"
#include "tree_p.h"

#include <gtest/gtest.h>

#include <random>

namespace bifa::induction {
namespace {

const std::filesystem::path kGolden = std::filesystem::path(BIFA_TEST_DATA) / "induction" / "golden";

TEST(InductionGolden, EveryCaseInducesItsExpectedGrid) {
  int cases = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kGolden)) {
    if (!entry.is_directory()) continue;
    SCOPED_TRACE(entry.path().filename().string());
    ++cases;
    const LabelSet set = readLabelsFile(entry.path() / "labels.csv");
    ASSERT_TRUE(set.ok());
    InductionOptions o;
    o.gridName = "expected";
    const Induction in = induce(set.examples, o);
    ASSERT_TRUE(in.ok());
    EXPECT_EQ(grids::exportCsv(in.grid), test::readBytes(entry.path() / "expected.csv"));
    EXPECT_TRUE(in.validation.ok());
    EXPECT_TRUE(in.suspicious.empty());
    // Every label is what its row says.
    for (const Example& e : set.examples) EXPECT_EQ(in.predict(e.attributes), e.style);
  }
  EXPECT_EQ(cases, 3);
}

// chooseThreshold(a, b): a < t <= b, the roundest number there.
TEST(Thresholds, SnapToTheRoundestNumberInTheGap) {
  struct Case {
    double a, b, want;
  };
  const Case cases[] = {
      {40, 60, 50},      {45, 60, 50},          {148.2, 151.7, 150},  {11, 12, 12},     {1, 2, 2},
      {99.6094, 100.391, 100}, {49.99, 50, 50}, {0.31, 0.34, 0.33},   {120, 180, 150},  {0, 400, 200},
      {236, 249, 240},   {24.61, 24.78, 24.7},  {3.001, 3.002, 3.002}, {180, 260, 200}, {7, 9, 8},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(std::to_string(c.a) + " " + std::to_string(c.b));
    const double t = detail::chooseThreshold(c.a, c.b, true);
    EXPECT_DOUBLE_EQ(t, c.want);
    EXPECT_GT(t, c.a);
    EXPECT_LE(t, c.b);
  }
  EXPECT_DOUBLE_EQ(detail::chooseThreshold(40, 60, false), 50);
  EXPECT_DOUBLE_EQ(detail::chooseThreshold(148.2, 151.7, false), 149.95);
}

// Random segments, styles from a hidden rule over LENGX, HEAD, BEFORE1 and
// NTH = STRKN, and attributes the rule ignores.
std::vector<Example> randomExamples(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * double(rng() >> 11) / double(1ull << 53); };
  std::vector<Example> out;
  for (std::size_t i = 0; i < n; ++i) {
    Example e;
    engine::SegmentAttributes& s = e.attributes;
    s.input = i % 3 == 0 ? engine::SegmentCode::B1 : engine::SegmentCode::A1;
    s.headX = uniform(0, 400), s.headY = uniform(0, 400), s.tailX = uniform(0, 400), s.tailY = uniform(0, 400);
    s.strkn = 1 + int(rng() % 20);
    s.nth = 1 + int(rng() % std::uint64_t(s.strkn));
    s.maxX = uniform(0, 400), s.maxY = uniform(0, 400), s.lengX = uniform(0, 400), s.lengY = uniform(0, 400);
    if (rng() % 3 == 0) s.head = {true, engine::SegmentCode(rng() % 18), engine::Part(rng() % 3), 0};
    if (rng() % 2 == 0) s.before1 = engine::SegmentCode(rng() % 18);
    const bool touchesC1 = s.head.touches && s.head.code == engine::SegmentCode::C1;
    if (s.input == engine::SegmentCode::B1) e.style = s.nth == s.strkn ? "B1g" : s.lengY < 133 ? "B1c" : "B1a";
    else if (s.lengX < 50) e.style = "A1g";
    else if (touchesC1) e.style = "A1d";
    else e.style = s.before1 == engine::SegmentCode::A1 ? "A1h" : s.lengX >= 150 ? "A1c" : "A1a";
    e.label = "#" + std::to_string(i + 1);
    out.push_back(e);
  }
  return out;
}

std::vector<engine::SegmentAttributes> attributesOf(const std::vector<Example>& ex) {
  std::vector<engine::SegmentAttributes> out;
  for (const Example& e : ex) out.push_back(e.attributes);
  return out;
}

TEST(Induction, RowsAreExclusiveAndCoverTheDomainByConstruction) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    SCOPED_TRACE(seed);
    const std::vector<Example> ex = randomExamples(3000, seed);
    const Induction in = induce(ex);
    ASSERT_TRUE(in.ok()) << format(in.diagnostics.front());
    EXPECT_EQ(in.validation.count(validation::FindingKind::Overlap), 0u);
    EXPECT_EQ(in.validation.count(validation::FindingKind::Gap), 0u);
    EXPECT_EQ(in.validation.count(Severity::Error), 0u);
    // Fresh segments: exactly one row each, and the grid agrees with the tree.
    const std::vector<Example> probes = randomExamples(2000, seed + 100);
    const std::vector<grids::SegmentMatch> m = grids::evaluate(in.grid, attributesOf(probes));
    std::size_t right = 0;
    for (std::size_t i = 0; i < probes.size(); ++i) {
      ASSERT_EQ(m[i].rows.size(), 1u);
      EXPECT_EQ(m[i].style(), in.predict(probes[i].attributes));
      right += m[i].style() == probes[i].style ? 1 : 0;
    }
    EXPECT_GE(right, 1960u);  // the hidden rule is found, up to the thresholds' slack
  }
}

TEST(Induction, TheHiddenRuleComesBackInTheGridsOwnLanguage) {
  const Induction in = induce(randomExamples(6000, 7));
  std::string csv = grids::exportCsv(in.grid);
  EXPECT_NE(csv.find(",<50,"), std::string::npos) << csv;
  EXPECT_NE(csv.find(">=150"), std::string::npos) << csv;
  EXPECT_NE(csv.find("=STRKN"), std::string::npos) << csv;
  EXPECT_NE(csv.find("C1"), std::string::npos) << csv;
  EXPECT_LE(in.grid.rows.size(), 14u) << csv;
}

TEST(Induction, AFlippedLabelIsSuspiciousAndGetsNoRow) {
  // 12,000 examples: the full pruning cost applies (InductionOptions::fullPruningAt).
  std::vector<Example> ex = randomExamples(12'000, 11);
  const Induction clean = induce(ex);
  ASSERT_EQ(ex[42].attributes.input, engine::SegmentCode::B1);
  ASSERT_EQ(ex[1000].attributes.input, engine::SegmentCode::A1);
  ex[42].style = ex[42].style == "B1a" ? "B1c" : "B1a";
  ex[1000].style = ex[1000].style == "A1a" ? "A1c" : "A1a";
  const Induction noisy = induce(ex);
  EXPECT_TRUE(std::binary_search(noisy.suspicious.begin(), noisy.suspicious.end(), std::size_t(42)));
  EXPECT_TRUE(std::binary_search(noisy.suspicious.begin(), noisy.suspicious.end(), std::size_t(1000)));
  EXPECT_EQ(grids::exportCsv(noisy.grid), grids::exportCsv(clean.grid));
}

TEST(Induction, ContradictionsAndNothingAreDiagnosed) {
  EXPECT_EQ(induce({}).diagnostics.front().code, "induction.no-examples");
  std::vector<Example> ex = randomExamples(50, 5);
  ex.push_back(ex[3]);
  ex.back().style = ex[3].style == "A1a" ? "A1c" : "A1a";
  const Induction in = induce(ex);
  EXPECT_FALSE(in.ok());
  EXPECT_EQ(in.diagnostics.front().code, "induction.contradiction");
  EXPECT_TRUE(in.validation.ok());  // the grid is still built, by majority
}

TEST(Induction, OneExampleIsOneDontCareRow) {
  const LabelSet set = readLabelsFile(std::filesystem::path(BIFA_TEST_DATA) / "induction" / "bad" / "one-example.csv");
  const Induction in = induce(set.examples);
  ASSERT_EQ(in.grid.rows.size(), 1u);
  EXPECT_EQ(grids::exportCsv(in.grid), "INPUT,HEADX,HEADY,TAILX,TAILY,STRKN,MAXX,MAXY,NTH,LENGX,LENGY,HEAD,TAIL,BEFORE1,NEXT1,"
                                      "BEFORE2,NEXT2,STYLE\nA1,,,,,,,,,,,,,,,,,A1a\n");
}

TEST(Induction, ExplanationNamesCoverageCounterExampleAndSlack) {
  const LabelSet set = readLabelsFile(kGolden / "lengx-thresholds" / "labels.csv");
  const Induction in = induce(set.examples);
  ASSERT_EQ(in.rows.size(), 3u);
  EXPECT_EQ(in.rows[1].covered.size(), 9u);
  EXPECT_EQ(in.rows[1].agreeing, 9u);
  ASSERT_TRUE(in.rows[1].nearestCounter.has_value());
  EXPECT_EQ(set.examples[*in.rows[1].nearestCounter].attributes.lengX, 45);  // 5 px below the row's >=50
  ASSERT_EQ(in.rows[1].slack.size(), 2u);
  EXPECT_EQ(in.rows[1].slack[0].below, 45);
  EXPECT_EQ(in.rows[1].slack[0].above, 60);
  EXPECT_EQ(in.rows[1].slack[1].threshold, 150);
  const std::string text = formatExplanation(in, set.examples);
  EXPECT_NE(text.find("r2 -> A1a: INPUT A1, LENGX >=50 <150"), std::string::npos) << text;
  EXPECT_NE(text.find("covers 9 examples, 9 labelled A1a"), std::string::npos) << text;
  EXPECT_NE(text.find("nearest counter-example: 永#5 (line 6) A1g, distance 0.0125, outside on LENGX=45"), std::string::npos) << text;
  EXPECT_NE(text.find("LENGX <150 can move within (140, 160]"), std::string::npos) << text;
}

grids::Grid gridOf(const std::string& rows) {
  const std::string header = "INPUT,HEADX,HEADY,TAILX,TAILY,STRKN,MAXX,MAXY,NTH,LENGX,LENGY,HEAD,TAIL,BEFORE1,NEXT1,BEFORE2,NEXT2,STYLE\n";
  const grids::CsvImport imp = grids::importCsv(header + rows, "expert.csv", "expert");
  EXPECT_TRUE(imp.ok());
  return imp.grid;
}

TEST(Merge, KeepsTheExpertRowsAndProposesOnlyForWhatTheyMiss) {
  const LabelSet set = readLabelsFile(kGolden / "lengx-thresholds" / "labels.csv");
  // The expert knows A1a and A1c but left LENGX < 50 uncovered.
  const grids::Grid expert = gridOf("A1,,,,,,,,,>=50 <150,,,,,,,,A1a\nA1,,,,,,,,,>=150,,,,,,,,A1c\n");
  const MergeResult m = mergeWithGrid(expert, set.examples);
  EXPECT_EQ(m.uncovered.size(), 5u);
  EXPECT_TRUE(m.wrong.empty());
  ASSERT_EQ(m.proposed, (std::vector<int>{2}));
  EXPECT_EQ(m.grid.rows[0].cells, expert.rows[0].cells);
  EXPECT_EQ(m.grid.rows[2].cell(engine::Attr::LENGX).text, "<50");
  EXPECT_EQ(m.grid.rows[2].style, "A1g");
  EXPECT_TRUE(m.findings.empty());  // it fills the gap exactly
}

TEST(Merge, AProposalThatOverlapsAnExpertRowIsAFinding) {
  const LabelSet set = readLabelsFile(kGolden / "lengx-thresholds" / "labels.csv");
  // The expert says every A1 is A1a: wrong below 50 and from 150.
  const MergeResult m = mergeWithGrid(gridOf("A1,,,,,,,,,,,,,,,,,A1a\n"), set.examples);
  EXPECT_EQ(m.wrong.size(), 13u);
  ASSERT_EQ(m.proposed.size(), 2u);  // A1g and A1c; the induced A1a row fixes nothing
  ASSERT_FALSE(m.findings.empty());
  EXPECT_EQ(m.findings[0].kind, validation::FindingKind::Overlap);
  EXPECT_EQ(m.findings[0].code, "validation.overlap.conflict");
}

TEST(Ask, GapsFirstThenTheSlackMiddleThenExploration) {
  const LabelSet set = readLabelsFile(kGolden / "lengx-thresholds" / "labels.csv");
  const Induction in = induce(set.examples);
  std::vector<engine::SegmentAttributes> pool;
  engine::SegmentAttributes s = set.examples[0].attributes;
  s.lengX = 100, pool.push_back(s);                  // deep inside r2: nothing to learn
  s.lengX = 46, pool.push_back(s);                   // inside the slack (45, 60], off its middle
  s.lengX = 52, pool.push_back(s);                   // nearest the middle 52.5: the bisection pick
  s.input = engine::SegmentCode::E1, pool.push_back(s);  // no E1 rows at all: a gap
  const std::vector<AskPick> picks = ask(in, pool, 2);
  ASSERT_EQ(picks.size(), 2u);
  EXPECT_EQ(picks[0].index, 3u);
  EXPECT_NE(picks[0].reason.find("no row has INPUT E1"), std::string::npos) << picks[0].reason;
  // A quarter of 2, rounded up, explores: a member of r2, the row with the
  // most pool segments per labelled example; the gap fills the other place.
  EXPECT_TRUE(picks[1].index == 2u || picks[1].index == 0u) << picks[1].reason;
  const std::vector<AskPick> all = ask(in, pool, 10);
  EXPECT_EQ(all.size(), 4u);  // every pool member once, never twice
}

TEST(Ask, IsDeterministic) {
  const std::vector<Example> ex = randomExamples(500, 3);
  const Induction in = induce(ex);
  const std::vector<engine::SegmentAttributes> pool = attributesOf(randomExamples(3000, 4));
  const std::vector<AskPick> a = ask(in, pool, 20, 9), b = ask(in, pool, 20, 9);
  ASSERT_EQ(a.size(), 20u);
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].index, b[i].index);
}

}  // namespace
}  // namespace bifa::induction
