// The differential test (issue 3, "A reference evaluator"): on every TRAIN
// and TEST character of the corpus, the compiled CLIPS rules and the grids
// reference evaluator conclude the same styles from the same rows.
#include "test_support.h"

namespace bifa::inference {
namespace {

void runDifferential(const std::string& style, long minimumSegments) {
  const corpus::CorpusLoad load = corpus::loadCorpus(BIFA_DATA_DIR);
  ASSERT_TRUE(load.ok());
  ASSERT_EQ(load.characters.size(), 6807u);
  const StylePackLoad pack = loadStylePack(style, test::stylesDir());
  ASSERT_TRUE(pack.ok());
  auto inf = test::makeInferencer(pack.pack, test::shippedAnalyzer());
  ASSERT_TRUE(inf);
  long compared = 0, train = 0, test = 0, disagreements = 0, sameOrder = 0, fired = 0;
  for (const corpus::CorpusCharacter& ch : load.characters) {
    const CharacterInference r = inf->infer(test::tracesOf(ch));
    ASSERT_TRUE(r.complete) << ch.text;
    const std::vector<SegmentStyle> ref = inf->reference(segmentAttributes(r.analysis));
    ASSERT_EQ(ref.size(), r.segments.size());
    for (const Disagreement& d : compare(r.segments, ref)) {
      if (++disagreements <= 20)
        ADD_FAILURE() << ch.text << " segment " << d.segment + 1 << ": CLIPS " << d.clips.rules.size()
                      << " rules, reference " << d.reference.rules.size();
    }
    for (std::size_t i = 0; i < ref.size(); ++i) {
      sameOrder += r.segments[i].rules == ref[i].rules;
      fired += long(r.segments[i].rules.size());
    }
    compared += long(r.segments.size());
    (ch.split() == corpus::Split::Train ? train : test) += long(r.segments.size());
  }
  ::testing::Test::RecordProperty("segments_compared", std::to_string(compared));
  std::printf("[differential %s] %ld segments compared (TRAIN %ld, TEST %ld), %ld rule firings, "
              "%ld disagreements, %ld segments with firing order = row order\n",
              style.c_str(), compared, train, test, fired, disagreements, sameOrder);
  EXPECT_EQ(disagreements, 0);
  EXPECT_GT(train, 0);
  EXPECT_GT(test, 0);
  EXPECT_GT(compared, minimumSegments);
}

TEST(Differential, YanClipsEqualsReferenceOnWholeCorpus) { runDifferential("yan", 60'000); }

}  // namespace
}  // namespace bifa::inference
