// CorpusCoverage and the bifa-infer/1 JSON writer: the library side of
// `bifa infer --corpus` and `bifa infer --json`.
#include "test_support.h"

#include "bifa/inference/coverage.h"
#include "bifa/inference/inference_json.h"
#include "bifa/inference/style_pack.h"

namespace bifa::inference {
namespace {

CharacterInference fake(std::initializer_list<std::pair<engine::SegmentCode, engine::Outcome>> segments) {
  CharacterInference r;
  int k = 0;
  for (const auto& [code, outcome] : segments) {
    engine::Segment s;
    s.code = code;
    r.analysis.segments.push_back(s);
    SegmentStyle st;
    st.outcome = outcome;
    if (outcome == engine::Outcome::Single) st.rules = {"r" + std::to_string(++k)};
    if (outcome == engine::Outcome::Agreeing) st.rules = {"r1", "r2"};
    if (outcome == engine::Outcome::Conflicting) st.rules = {"r1", "r3"};
    r.segments.push_back(st);
  }
  return r;
}

TEST(CorpusCoverage, CountsOutcomesRulesCodesAndCharacters) {
  using engine::Outcome;
  using engine::SegmentCode;
  CorpusCoverage cov;
  cov.add("a", fake({{SegmentCode::A1, Outcome::Single}, {SegmentCode::B1, Outcome::NoStyle}}));
  cov.add("b", fake({{SegmentCode::A1, Outcome::Agreeing}, {SegmentCode::A1, Outcome::Conflicting},
                     {SegmentCode::B1, Outcome::NoStyle}}));
  CharacterInference broken = fake({});
  broken.complete = false;
  cov.add("c", broken);
  EXPECT_EQ(cov.characters, 3);
  EXPECT_EQ(cov.incomplete, 1);
  EXPECT_EQ(cov.segments, 5);
  EXPECT_EQ(cov.single, 1);
  EXPECT_EQ(cov.agreeing, 1);
  EXPECT_EQ(cov.none, 2);
  EXPECT_EQ(cov.conflicting, 1);
  EXPECT_DOUBLE_EQ(cov.percent(cov.none), 40.0);
  EXPECT_EQ(cov.firings.at("r1"), 3);  // single in a, agreeing and conflicting in b
  EXPECT_EQ(cov.firings.at("r2"), 1);
  EXPECT_EQ(cov.firings.at("r3"), 1);
  const CodeTally& a1 = cov.byCode[std::size_t(SegmentCode::A1)];
  EXPECT_EQ(a1.segments, 3);
  EXPECT_EQ(a1.noStyle, 0);
  EXPECT_EQ(a1.conflicting, 1);
  EXPECT_EQ(cov.byCode[std::size_t(SegmentCode::B1)].noStyle, 2);
  ASSERT_EQ(cov.gaps.size(), 3u);
  EXPECT_EQ(cov.gaps[1].label, "b");
  EXPECT_EQ(cov.gaps[1].count, 1);
  EXPECT_EQ(cov.gaps[1].segments, 3);
  EXPECT_EQ(cov.conflicts[1].count, 1);
  EXPECT_EQ(CorpusCoverage{}.percent(0), 0.0);
}

TEST(CorpusCoverage, MostAffectedKeepsTheOrderOfTiesAndLeavesOutZeros) {
  const std::vector<CharacterTally> t = {{"a", 1, 3}, {"b", 3, 4}, {"c", 0, 2}, {"d", 3, 5}, {"e", 1, 1}};
  const std::vector<CharacterTally> top = mostAffected(t, 3);
  ASSERT_EQ(top.size(), 3u);
  EXPECT_EQ(top[0].label, "b");
  EXPECT_EQ(top[1].label, "d");
  EXPECT_EQ(top[2].label, "a");
  EXPECT_EQ(mostAffected(t, 10).size(), 4u);  // "c" has none
  EXPECT_TRUE(mostAffected(t, 0).empty());
}

TEST(CorpusCoverage, WithACheckerItCountsNoDisagreementOnTheShippedGrid) {
  auto inf = test::yanInferencer();
  ASSERT_TRUE(inf);
  const engine::CharacterTraces yong = test::yongTraces();
  ASSERT_FALSE(yong.strokes.empty());
  CorpusCoverage cov;
  cov.add("永", inf->infer(yong), &*inf);
  EXPECT_EQ(cov.characters, 1);
  EXPECT_GT(cov.segments, 4);
  EXPECT_EQ(cov.disagreements, 0);
  EXPECT_EQ(cov.single + cov.agreeing + cov.none + cov.conflicting, cov.segments);
}

TEST(InferenceJson, EverySegmentCarriesItsStyleRulesAndOutcome) {
  auto inf = test::yanInferencer();
  ASSERT_TRUE(inf);
  const engine::CharacterTraces yong = test::yongTraces();
  ASSERT_FALSE(yong.strokes.empty());
  const CharacterInference r = inf->infer(yong);
  const nlohmann::json plain = characterJson(*inf, r);
  const nlohmann::json full = characterJson(*inf, r, {true, true});
  EXPECT_EQ(plain["complete"], true);
  std::size_t segments = 0;
  for (std::size_t i = 0; i < plain["strokes"].size(); ++i)
    for (std::size_t k = 0; k < plain["strokes"][i]["segments"].size(); ++k, ++segments) {
      const nlohmann::json& s = plain["strokes"][i]["segments"][k];
      const SegmentStyle& st = r.segments[segments];
      EXPECT_EQ(s["outcome"], engine::outcomeName(st.outcome));
      EXPECT_EQ(s["rules"], st.rules);
      EXPECT_EQ(s["style"].is_null(), !st.style.has_value());
      EXPECT_FALSE(s.contains("explain"));
      const nlohmann::json& f = full["strokes"][i]["segments"][k];
      ASSERT_TRUE(f.contains("explain"));
      ASSERT_TRUE(f.contains("why_not"));
      EXPECT_EQ(f["explain"].size(), st.rules.size());
    }
  EXPECT_EQ(segments, r.segments.size());
}

}  // namespace
}  // namespace bifa::inference
