// The engine's shared pieces that front-ends call instead of keeping copies:
// analysis JSON, loadAnalyzer, trainPhase1, evaluateUnderStress, and
// corpus::labelledCharacter.
#include "bifa/corpus/corpus.h"
#include "bifa/engine/analysis_json.h"
#include "bifa/engine/evaluation.h"
#include "bifa/engine/perturb.h"
#include "bifa/engine/stroke_model.h"

#include "shipped_model.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace bifa::engine {
namespace {

CharacterTraces twoStrokes() {
  CharacterTraces t;
  t.id = "t";
  t.strokes.push_back({{{100, 120}, {200, 121}, {300, 122.337}}, {}, {}, {}});
  t.strokes.push_back({{{200, 50}, {201, 200}, {202, 350}}, {}, {}, {}});
  t.strokes.push_back({{{1e6, 0}, {2e6, 0}}, {}, {}, {}});  // far outside: rejected
  return t;
}

TEST(AnalysisJson, ShapeOfStrokesSegmentsAndRejections) {
  const Analyzer analyzer(test::shippedModel());
  const CharacterAnalysis a = analyzer.analyze(twoStrokes());
  const nlohmann::json j = analysisJson(a);
  EXPECT_EQ(j["id"], "t");
  ASSERT_EQ(j["strokes"].size(), 3u);
  EXPECT_EQ(j["strokes"][0]["name"], std::string(name(a.strokes[0].name)));
  EXPECT_EQ(j["strokes"][0]["named_by"], "learned");
  EXPECT_EQ(j["strokes"][0]["alternatives"].size(), 3u);
  EXPECT_TRUE(j["strokes"][2]["name"].is_null());
  EXPECT_TRUE(j["strokes"][2]["segments"].empty());
  ASSERT_FALSE(j["diagnostics"].empty());
  EXPECT_EQ(j["diagnostics"][0]["severity"], "error");
  const nlohmann::json& seg = j["strokes"][0]["segments"][0];
  EXPECT_EQ(seg["code"], std::string(name(a.segments[0].code)));
  for (const AttributeSpec& s : kAttributeSchema) EXPECT_TRUE(seg.contains(std::string(s.name))) << s.name;
}

TEST(AnalysisJson, RealsExactOrToHundredths) {
  SegmentAttributes s;
  s.headX = 12.3456;
  s.strkn = 3;
  const nlohmann::json exact = attributesJson(s, RealPrecision::Exact);
  const nlohmann::json shown = attributesJson(s, RealPrecision::Hundredths);
  EXPECT_EQ(exact["HEADX"].get<double>(), 12.3456);
  EXPECT_EQ(shown["HEADX"].get<double>(), 12.35);
  EXPECT_EQ(exact["STRKN"], 3);
  EXPECT_TRUE(exact["STRKN"].is_number_integer());
  EXPECT_EQ(exact["HEAD"], "NULL");
  EXPECT_STREQ(namedByName(NamedBy::Stated), "stated");
  EXPECT_STREQ(namedByName(NamedBy::HandRules), "hand-rules");
}

TEST(LoadAnalyzer, TheShippedModelOrTheHandRulesWithAWarning) {
  Diagnostics ok;
  EXPECT_TRUE(loadAnalyzer(test::shippedModelPath(), ok).hasModel());
  EXPECT_FALSE(hasErrors(ok));
  Diagnostics missing;
  AnalyzerOptions o;
  o.touchTolerance = 5;
  const Analyzer a = loadAnalyzer("/no/such/model.txt", missing, o);
  EXPECT_FALSE(a.hasModel());
  EXPECT_EQ(a.options().touchTolerance, 5);
  ASSERT_FALSE(missing.empty());
  EXPECT_EQ(missing.back().code, "phase1.model-fallback");
  EXPECT_EQ(missing.back().severity, Severity::Warning);
  EXPECT_EQ(a.analyze(twoStrokes()).strokes[0].namedBy, NamedBy::HandRules);
}

// trainPhase1 is the shipped model's recipe: the same as StrokeModel::train
// over phase1TrainingEpoch (a small differential: 40 characters, 2 epochs).
TEST(TrainPhase1, IsStrokeModelTrainOverTheAugmentedEpochs) {
  corpus::CorpusOptions co;
  co.split = corpus::Split::Train;
  const corpus::CorpusLoad load = corpus::loadCorpus(BIFA_DATA_DIR, co);
  ASSERT_TRUE(load.ok());
  std::vector<LabelledCharacter> train;
  for (std::size_t i = 0; i < load.characters.size() && train.size() < 40; i += 97)
    if (auto l = corpus::labelledCharacter(load.characters[i])) train.push_back(std::move(*l));
  ASSERT_EQ(train.size(), 40u);
  TrainingOptions options;
  options.epochs = 2;
  options.hidden = 8;
  std::vector<std::size_t> seen;
  const StrokeModel a = trainPhase1(train, options, {}, [&](int, std::size_t n) { seen.push_back(n); });
  const Analyzer features;
  const StrokeModel b = StrokeModel::train(
      [&](int epoch, std::vector<TrainingSample>& out) { out = phase1TrainingEpoch(features, train, epoch); }, options);
  ASSERT_EQ(seen.size(), 2u);
  EXPECT_GT(seen[0], 100u);
  const std::filesystem::path dir = std::filesystem::temp_directory_path();
  const auto text = [&](const StrokeModel& m, const char* name) {
    const std::filesystem::path p = dir / (std::string(name) + std::to_string(::getpid()) + ".txt");
    Diagnostics ds;
    EXPECT_TRUE(m.save(p, ds));
    std::ifstream in(p);
    std::ostringstream s;
    s << in.rdbuf();
    std::filesystem::remove(p);
    return s.str();
  };
  EXPECT_EQ(text(a, "bifa-train-a-"), text(b, "bifa-train-b-"));
}

TEST(EvaluateUnderStress, UnknownNamesAndTheBaselineOnTheSameStrokes) {
  const Analyzer analyzer(test::shippedModel());
  const corpus::CharacterLoad ch = corpus::loadCharacter(BIFA_DATA_DIR, "永");
  ASSERT_TRUE(ch.character);
  const std::optional<LabelledCharacter> l = corpus::labelledCharacter(*ch.character);
  ASSERT_TRUE(l);
  EXPECT_EQ(l->key, std::uint64_t(U'永'));
  EXPECT_EQ(l->labels.size(), ch.character->strokes.size());
  EXPECT_FALSE(evaluateUnderStress(analyzer, {*l}, "no-such-transform"));
  const std::optional<StressEvaluation> e = evaluateUnderStress(analyzer, {*l}, "length");
  ASSERT_TRUE(e);
  EXPECT_EQ(e->stressed.total, e->clean.total);  // the same strokes, counted twice
  EXPECT_GT(e->clean.total, 0);
  corpus::CorpusCharacter untyped = *ch.character;
  untyped.strokes[0].type.reset();
  EXPECT_FALSE(corpus::labelledCharacter(untyped));
  EXPECT_EQ(perturbSeed(1, 7), 1000003u + 7u);
}

}  // namespace
}  // namespace bifa::engine

namespace bifa::engine {
namespace {

// The namesake check (docs/phase1.md, "Context checks"): 心 with its third
// stroke replaced by its 卧钩 drawn at a sixth of the size (about a 55 px
// dot with a flick, as people trace it), where that stroke
// sits. The namer calls the small copy a 卧钩 too; the check renames it.
TEST(ContextChecks, ASmallSecondWoGouTakesTheNamersNextName) {
  const corpus::CharacterLoad ch = corpus::loadCharacter(BIFA_DATA_DIR, "心");
  ASSERT_TRUE(ch.character);
  CharacterTraces t = corpus::tracesOf(*ch.character);
  ASSERT_EQ(t.strokes.size(), 4u);
  const auto centre = [](const geometry::Polyline& p) {
    geometry::Point c{0, 0};
    for (const geometry::Point& q : p) c += q;
    return c / double(p.size());
  };
  const geometry::Point from = centre(t.strokes[1].points), to = centre(t.strokes[2].points);
  geometry::Polyline small;
  for (const geometry::Point& q : t.strokes[1].points) small.push_back(to + (q - from) / 6.0);
  t.strokes[2].points = small;

  AnalyzerOptions off;
  off.contextChecks = false;
  const CharacterAnalysis plain = Analyzer(test::shippedModel(), off).analyze(t);
  ASSERT_EQ(plain.strokes[1].name, StrokeClass::XieGouWoGou);
  ASSERT_EQ(plain.strokes[2].name, StrokeClass::XieGouWoGou) << "precondition: the namer names the copy a 卧钩";

  const CharacterAnalysis checked = Analyzer(test::shippedModel()).analyze(t);
  EXPECT_EQ(checked.strokes[1].name, StrokeClass::XieGouWoGou);  // the large one keeps its name
  EXPECT_EQ(checked.strokes[1].namedBy, NamedBy::Learned);
  EXPECT_NE(checked.strokes[2].name, StrokeClass::XieGouWoGou);
  EXPECT_EQ(checked.strokes[2].namedBy, NamedBy::Context);
  EXPECT_EQ(checked.strokes[2].name, plain.strokes[2].alternatives[1].name);
  EXPECT_EQ(checked.strokes[2].alternatives[0].name, StrokeClass::XieGouWoGou);  // the namer's own answer stays visible
  const auto it = std::find_if(checked.diagnostics.begin(), checked.diagnostics.end(),
                               [](const Diagnostic& d) { return d.code == "phase1.context-renamed"; });
  ASSERT_NE(it, checked.diagnostics.end());
  EXPECT_EQ(it->where.path, "strokes[2]");
  EXPECT_EQ(it->severity, Severity::Info);
  EXPECT_EQ(analysisJson(checked)["strokes"][2]["named_by"], "context");
  // The untouched character: no check fires.
  const CharacterAnalysis clean = Analyzer(test::shippedModel()).analyze(corpus::tracesOf(*ch.character));
  for (const StrokeResult& r : clean.strokes) EXPECT_NE(r.namedBy, NamedBy::Context);
}

// The hand rules' tie-break, against the analyzer without it on every TEST
// character: it renames exactly the strokes where the learned namer was
// unsure and the rules named its second choice, to that choice, and leaves
// every other stroke as it was.
TEST(RuleTieBreak, TakesTheRulesNameOnlyWhereTheLearnedNamerDoubtsBetweenTwo) {
  corpus::CorpusOptions co;
  co.split = corpus::Split::Test;
  const corpus::CorpusLoad load = corpus::loadCorpus(BIFA_DATA_DIR, co);
  ASSERT_TRUE(load.ok());
  AnalyzerOptions off;
  off.ruleTieBreak = false;
  const Analyzer with(test::shippedModel()), without(test::shippedModel(), off);
  long renamed = 0, strokes = 0;
  for (const corpus::CorpusCharacter& ch : load.characters) {
    const engine::CharacterTraces t = corpus::tracesOf(ch);
    const CharacterAnalysis a = with.analyze(t), b = without.analyze(t);
    ASSERT_EQ(a.strokes.size(), b.strokes.size());
    for (std::size_t i = 0; i < a.strokes.size(); ++i) {
      const StrokeResult &on = a.strokes[i], &plain = b.strokes[i];
      ++strokes;
      EXPECT_EQ(on.ruleName, plain.ruleName);
      EXPECT_EQ(on.alternatives[0].name, plain.alternatives[0].name);
      const bool doubt = plain.namedBy == NamedBy::Learned && plain.confidence < off.unsure &&
                         plain.ruleName != plain.name && plain.alternatives[1].name == plain.ruleName;
      if (!doubt) {
        EXPECT_EQ(on.name, plain.name) << ch.text << " stroke " << i + 1;
        EXPECT_NE(on.namedBy, NamedBy::RulesTieBreak);
        continue;
      }
      ++renamed;
      EXPECT_EQ(on.namedBy, NamedBy::RulesTieBreak) << ch.text;
      EXPECT_EQ(on.name, plain.ruleName) << ch.text;
      EXPECT_EQ(on.confidence, plain.alternatives[1].probability);
      EXPECT_EQ(analysisJson(a)["strokes"][i]["named_by"], "hand-rules-tiebreak");
    }
  }
  EXPECT_GT(renamed, 0) << "no TEST stroke exercised the tie-break";
  EXPECT_LT(renamed * 100, strokes) << "the tie-break should be rare on the corpus";
}

}  // namespace
}  // namespace bifa::engine
