// The induced grid against its own tree on the real corpus: the shipped
// Yan grid labels the TRAIN segments, induction proposes rows, and on every
// corpus segment (TRAIN and TEST) the reference evaluator running the
// induced grid must give exactly one style, the tree's own answer. (The
// fast-path-against-a-plain-twin check of the house style: here the tree is
// the fast path and grids::evaluate the plain one.)
#include "bifa/corpus/corpus.h"
#include "bifa/grids/csv.h"
#include "bifa/grids/evaluator.h"
#include "bifa/induction/evaluation.h"
#include "bifa/induction/induce.h"
#include "bifa/validation/report_json.h"

#include "shipped_model.h"

#include <gtest/gtest.h>

namespace bifa::induction {
namespace {

TEST(Differential, InducedGridAndTreeAgreeOnEveryCorpusSegment) {
  const corpus::CorpusLoad load = corpus::loadCorpus(BIFA_DATA_DIR);
  ASSERT_TRUE(load.ok()) << "run scripts/setup for the corpus";
  const grids::CsvImport yan = grids::importCsvFile(std::filesystem::path(BIFA_SOURCE_DIR) / "styles/yan/grid.csv", "yan");
  ASSERT_TRUE(yan.ok());
  const engine::Analyzer analyzer = test::shippedAnalyzer();
  std::vector<validation::LabeledVector> train, all;
  for (const corpus::CorpusCharacter& ch : load.characters) {
    const auto v = validation::labeledSegments(analyzer.analyze(corpus::tracesOf(ch)), ch.text);
    if (ch.split() == corpus::Split::Train) train.insert(train.end(), v.begin(), v.end());
    all.insert(all.end(), v.begin(), v.end());
  }
  const std::vector<Example> labels = labelWithGrid(yan.grid, train);
  EXPECT_GT(labels.size(), 70'000u);
  const Induction in = induce(labels);
  ASSERT_TRUE(in.ok());
  EXPECT_TRUE(in.validation.ok());
  std::vector<engine::SegmentAttributes> segments;
  for (const auto& v : all) segments.push_back(v.attributes);
  const std::vector<grids::SegmentMatch> m = grids::evaluate(in.grid, segments);
  std::size_t disagreements = 0, notOne = 0;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    notOne += m[i].rows.size() == 1 ? 0 : 1;
    disagreements += m[i].style() == in.predict(segments[i]) ? 0 : 1;
  }
  EXPECT_EQ(notOne, 0u);
  EXPECT_EQ(disagreements, 0u);
  EXPECT_EQ(segments.size(), 89'729u);
  // The CSV round trip keeps the rows' meaning: the written grid reads back
  // and evaluates the same.
  const grids::CsvImport back = grids::importCsv(grids::exportCsv(in.grid), "induced.csv");
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(grids::exportCsv(back.grid), grids::exportCsv(in.grid));
}

TEST(Differential, RecoveryOfTheYanGridIsDeterministic) {
  // Two runs of the experiment on the same segments give the same grid and
  // figures (no clock, no unseeded randomness). A small slice keeps it quick.
  const corpus::CorpusLoad load = corpus::loadCorpus(BIFA_DATA_DIR);
  ASSERT_TRUE(load.ok());
  const grids::CsvImport yan = grids::importCsvFile(std::filesystem::path(BIFA_SOURCE_DIR) / "styles/yan/grid.csv", "yan");
  const engine::Analyzer analyzer = test::shippedAnalyzer();
  std::vector<validation::LabeledVector> train, test;
  for (std::size_t c = 0; c < load.characters.size() && c < 1500; ++c) {
    const corpus::CorpusCharacter& ch = load.characters[c];
    const auto v = validation::labeledSegments(analyzer.analyze(corpus::tracesOf(ch)), ch.text);
    auto& to = ch.split() == corpus::Split::Train ? train : test;
    to.insert(to.end(), v.begin(), v.end());
  }
  RecoveryOptions o;
  o.budgets = {50, 100};
  const RecoveryReport a = evaluateRecovery(yan.grid, train, test, o);
  const RecoveryReport b = evaluateRecovery(yan.grid, train, test, o);
  EXPECT_EQ(grids::exportCsv(a.induced), grids::exportCsv(b.induced));
  EXPECT_EQ(a.agreeing, b.agreeing);
  EXPECT_EQ(a.noisyAgreeing, b.noisyAgreeing);
  EXPECT_EQ(a.suspicious, b.suspicious);
  ASSERT_EQ(a.curve.size(), 2u);
  EXPECT_EQ(a.curve[1].askAgreement, b.curve[1].askAgreement);
  EXPECT_EQ(a.overlaps + a.gaps, 0u);
  EXPECT_EQ(a.differential, 0u);
  EXPECT_EQ(a.flipped, std::size_t(double(a.trainSegments) * 0.02 + 0.5));
}

TEST(Differential, MergeGivesBackARowDeletedFromTheYanGrid) {
  // The expert forgot `A1 LENGX <50 -> A1g` (the Yan grid's first row); the
  // Yan grid's own labels of TRAIN say what is missing, and the merge
  // proposes exactly that row, with no overlap.
  const corpus::CorpusLoad load = corpus::loadCorpus(BIFA_DATA_DIR, {true, corpus::Split::Train});
  ASSERT_TRUE(load.ok());
  const grids::CsvImport yan = grids::importCsvFile(std::filesystem::path(BIFA_SOURCE_DIR) / "styles/yan/grid.csv", "yan");
  ASSERT_TRUE(yan.ok());
  ASSERT_EQ(yan.grid.rows[0].cell(engine::Attr::LENGX).text, "<50");
  const engine::Analyzer analyzer = test::shippedAnalyzer();
  std::vector<validation::LabeledVector> train;
  for (const corpus::CorpusCharacter& ch : load.characters) {
    const auto v = validation::labeledSegments(analyzer.analyze(corpus::tracesOf(ch)), ch.text);
    train.insert(train.end(), v.begin(), v.end());
  }
  const std::vector<Example> labels = labelWithGrid(yan.grid, train);
  grids::Grid forgetful = yan.grid;
  forgetful.rows.erase(forgetful.rows.begin());
  const MergeResult m = mergeWithGrid(forgetful, labels);
  EXPECT_TRUE(m.wrong.empty());
  EXPECT_GT(m.uncovered.size(), 1000u);
  ASSERT_EQ(m.proposed.size(), 1u);
  const grids::Row& row = m.grid.rows[std::size_t(m.proposed[0])];
  EXPECT_EQ(row.style, "A1g");
  EXPECT_EQ(row.cell(engine::Attr::LENGX).text, "<50");
  EXPECT_TRUE(m.findings.empty());
  EXPECT_TRUE(validation::validateGrid(m.grid).ok());
}

}  // namespace
}  // namespace bifa::induction
