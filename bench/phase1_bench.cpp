// phase1/*: phase 1 plus the attribute set on the TEST characters' medians,
// one core. The baseline in the same run is the hand-rule namer alone.
#include "bifa/corpus/corpus.h"
#include "bifa/engine/analysis.h"
#include "bifa/engine/stroke_model.h"

#include <benchmark/benchmark.h>

#include <memory>

namespace {

struct Phase1Data {
  std::vector<bifa::engine::CharacterTraces> characters;
  long strokes = 0;
  std::shared_ptr<const bifa::engine::StrokeModel> model;
};

const Phase1Data& data() {
  // Loaded once for all phase-1 benchmarks; a benchmark binary's fixture.
  static const Phase1Data d = [] {
    Phase1Data out;
    bifa::corpus::CorpusOptions o;
    o.split = bifa::corpus::Split::Test;
    for (const auto& ch : bifa::corpus::loadCorpus(BIFA_DATA_DIR, o).characters) {
      bifa::engine::CharacterTraces t = bifa::corpus::tracesOf(ch);
      out.strokes += long(t.strokes.size());
      out.characters.push_back(std::move(t));
    }
    bifa::Diagnostics diags;
    if (auto m = bifa::engine::StrokeModel::load(std::string(BIFA_SOURCE_DIR) + "/engine/models/phase1_mlp.txt", diags))
      out.model = std::make_shared<const bifa::engine::StrokeModel>(std::move(*m));
    return out;
  }();
  return d;
}

void run(benchmark::State& state, const bifa::engine::Analyzer& analyzer) {
  const Phase1Data& d = data();
  long segments = 0;
  for (auto _ : state)
    for (const auto& c : d.characters) {
      const auto a = analyzer.analyze(c);
      segments += long(a.segments.size());
      benchmark::DoNotOptimize(a);
    }
  state.counters["strokes/s"] = benchmark::Counter(double(d.strokes) * double(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["chars/s"] = benchmark::Counter(double(d.characters.size()) * double(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["segments"] = double(segments) / double(state.iterations());
}

void learned(benchmark::State& state) {
  if (!data().model) { state.SkipWithError("no shipped model"); return; }
  bifa::engine::AnalyzerOptions o;
  o.ruleNames = false;  // the learned namer alone, as other programs run it
  run(state, bifa::engine::Analyzer(data().model, o));
}
void handRules(benchmark::State& state) { run(state, bifa::engine::Analyzer()); }

}  // namespace

BENCHMARK(learned)->Name("phase1/learned+attributes")->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(handRules)->Name("phase1/hand-rules+attributes (baseline)")->Unit(benchmark::kMillisecond)->MinTime(2.0);

namespace {

// The learned namer's kernel alone, on the TEST strokes' features.
void mlpOnly(benchmark::State& state) {
  const Phase1Data& d = data();
  if (!d.model) { state.SkipWithError("no shipped model"); return; }
  std::vector<bifa::engine::FeatureVector> features;
  const bifa::engine::Analyzer analyzer;
  for (const auto& c : d.characters)
    for (const auto& f : analyzer.features(c))
      if (f) features.push_back(*f);
  for (auto _ : state)
    for (const auto& f : features) benchmark::DoNotOptimize(d.model->predict(f));
  state.counters["strokes/s"] = benchmark::Counter(double(features.size()) * double(state.iterations()), benchmark::Counter::kIsRate);
}

}  // namespace

BENCHMARK(mlpOnly)->Name("phase1/mlp-only")->Unit(benchmark::kMillisecond)->MinTime(1.0);
