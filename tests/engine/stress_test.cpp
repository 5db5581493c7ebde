// Stress transforms (engine/stress.h) and the phase-1 metrics
// (engine/evaluation.h): synthetic strokes whose result is known.
#include "bifa/corpus/corpus.h"
#include "bifa/engine/evaluation.h"
#include "bifa/engine/stress.h"

#include "shipped_model.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

using namespace bifa;
using namespace bifa::engine;
using geometry::Point;
using geometry::Polyline;

namespace {

// A 竖钩: down 200 px, then a 40 px flick up-left.
Polyline shuGou() {
  Polyline p;
  for (int y = 100; y <= 300; y += 10) p.push_back({200, double(y)});
  for (int k = 1; k <= 4; ++k) p.push_back({200 - 7.07 * k, 300 - 7.07 * k});
  return p;
}

CharacterTraces one(const Polyline& p) {
  CharacterTraces c;
  c.strokes.push_back({p, {}, {}, {}});
  return c;
}

}  // namespace

TEST(Stress, HookCornerIsTheTurnBeforeTheFlick) {
  const Polyline p = shuGou();
  const auto corner = hookCorner(p, StrokeClass::ShuGou);
  ASSERT_TRUE(corner);
  EXPECT_EQ(p[*corner], Point(200, 300));
  EXPECT_FALSE(hookCorner(p, StrokeClass::Shu)) << "a 竖 has no hook";
  Polyline straight;
  for (int y = 100; y <= 300; y += 10) straight.push_back({200, double(y)});
  EXPECT_FALSE(hookCorner(straight, StrokeClass::ShuGou)) << "no turn, no hook";
}

TEST(Stress, HookScaleKeepsTheStemAndScalesTheFlick) {
  for (const auto& [name, factor] : std::vector<std::pair<std::string, double>>{
           {"hook-0.35", 0.35}, {"hook-0.5", 0.5}, {"hook-1.5", 1.5}}) {
    SCOPED_TRACE(name);
    const auto s = applyStress(name, one(shuGou()), {StrokeClass::ShuGou}, 7);
    ASSERT_TRUE(s);
    ASSERT_EQ(s->changed, std::vector<bool>{true});
    const Polyline& q = s->traces.strokes[0].points;
    EXPECT_EQ(q[20], Point(200, 300));  // the corner
    EXPECT_NEAR(glm::length(q.back() - q[20]), 40.0 * factor, 0.01);
    EXPECT_EQ(q[0], Point(200, 100));
  }
  // Strokes without a hook are left alone and not counted.
  const auto s = applyStress("hook-0.5", one(shuGou()), {StrokeClass::Shu}, 7);
  ASSERT_TRUE(s);
  EXPECT_EQ(s->changed, std::vector<bool>{false});
  EXPECT_EQ(s->traces.strokes[0].points, shuGou());
}

TEST(Stress, EveryTransformIsDeterministicAndKeepsTheEnds) {
  CharacterTraces c = one(shuGou());
  c.strokes.push_back({{{100, 200}, {300, 200}}, {}, {}, {}});
  const std::vector<StrokeClass> labels = {StrokeClass::ShuGou, StrokeClass::Heng};
  for (const StressTransform& t : kStressTransforms) {
    SCOPED_TRACE(std::string(t.name));
    const auto a = applyStress(t.name, c, labels, 3), b = applyStress(t.name, c, labels, 3);
    ASSERT_TRUE(a && b);
    EXPECT_EQ(a->traces.strokes[0].points, b->traces.strokes[0].points);
    EXPECT_EQ(a->traces.strokes.size(), 2u);
    // Nothing moves a stroke far: every end stays within 60 px of where it was.
    for (std::size_t i = 0; i < 2; ++i) {
      EXPECT_LT(glm::length(a->traces.strokes[i].points.front() - c.strokes[i].points.front()), 60.0);
      EXPECT_LT(glm::length(a->traces.strokes[i].points.back() - c.strokes[i].points.back()), 60.0);
    }
  }
  EXPECT_FALSE(applyStress("no-such", c, labels, 3));
  EXPECT_FALSE(applyStress("length", c, {StrokeClass::Heng}, 3)) << "one label per stroke";
  const auto small = applyStress("small", c, labels, 3);
  ASSERT_TRUE(small);
  EXPECT_NEAR(geometry::length(small->traces.strokes[1].points), 100.0, 1e-9);
}

// The metrics: a plain count (the reference) against evaluatePhase1 on TEST.
TEST(Evaluation, CountsLikeAPlainLoopOnTheTestSplit) {
  auto model = test::shippedModel();
  ASSERT_TRUE(model);
  const Analyzer analyzer(model);
  corpus::CorpusOptions o;
  o.split = corpus::Split::Test;
  const corpus::CorpusLoad load = corpus::loadCorpus(BIFA_DATA_DIR, o);
  ASSERT_TRUE(load.ok());
  std::vector<LabelledCharacter> chars;
  long total = 0, right = 0, rules = 0;
  for (const auto& ch : load.characters) {
    std::optional<LabelledCharacter> labelled = corpus::labelledCharacter(ch);
    ASSERT_TRUE(labelled) << ch.text;
    LabelledCharacter& l = *labelled;
    const CharacterAnalysis a = analyzer.analyze(l.traces);
    for (std::size_t i = 0; i < l.labels.size(); ++i) {
      ++total;
      right += a.strokes[i].valid && a.strokes[i].name == l.labels[i];
      rules += a.strokes[i].valid && a.strokes[i].ruleName == l.labels[i];
    }
    chars.push_back(std::move(l));
  }
  const Phase1Evaluation e = evaluatePhase1(analyzer, chars);
  EXPECT_EQ(e.total, total);
  EXPECT_EQ(e.right, right);
  EXPECT_EQ(e.rulesRight, rules);
  long perClass = 0, confused = 0;
  for (long n : e.perRight) perClass += n;
  for (const auto& [key, examples] : e.confusions) confused += long(examples.size());
  EXPECT_EQ(perClass, right);
  EXPECT_EQ(confused, total - right);
  const auto top = e.topConfusions();
  ASSERT_FALSE(top.empty());
  for (std::size_t i = 1; i < top.size(); ++i) EXPECT_GE(top[i - 1].second.size(), top[i].second.size());
  // Counting only some strokes.
  chars.resize(3);
  for (auto& c : chars) c.counted.assign(c.labels.size(), false), c.counted[0] = true;
  EXPECT_EQ(evaluatePhase1(analyzer, chars).total, 3);
}
