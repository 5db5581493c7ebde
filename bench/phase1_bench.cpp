// phase1/*: phase 1 plus the attribute set on the TEST characters' medians,
// one core. The baseline in the same run is the hand-rule namer alone; the
// MLP kernel is also timed alone.
#include "bifa/corpus/corpus.h"
#include "bifa/engine/analysis.h"
#include "bifa/engine/stroke_model.h"

#include <benchmark/benchmark.h>

#include <memory>
#include <optional>

namespace {

struct Phase1Data {
  std::vector<bifa::engine::CharacterTraces> characters;
  long strokes = 0;
  std::shared_ptr<const bifa::engine::StrokeModel> model;
};

// The corpus is loaded on the first phase-1 benchmark that runs (not when
// another group is selected), into storage the registered lambdas share.
using Fixture = std::shared_ptr<std::optional<Phase1Data>>;

const Phase1Data& data(const Fixture& fixture) {
  if (!*fixture) {
    Phase1Data out;
    bifa::corpus::CorpusOptions o;
    o.split = bifa::corpus::Split::Test;
    for (const auto& ch : bifa::corpus::loadCorpus(BIFA_DATA_DIR, o).characters) {
      out.strokes += long(ch.strokes.size());
      out.characters.push_back(bifa::corpus::tracesOf(ch));
    }
    bifa::Diagnostics diags;
    if (auto m = bifa::engine::StrokeModel::load(std::string(BIFA_SOURCE_DIR) + "/engine/models/phase1_mlp.txt", diags))
      out.model = std::make_shared<const bifa::engine::StrokeModel>(std::move(*m));
    *fixture = std::move(out);
  }
  return **fixture;
}

void run(benchmark::State& state, const Phase1Data& d, const bifa::engine::Analyzer& analyzer) {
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

}  // namespace

void registerPhase1Benchmarks() {
  const Fixture fixture = std::make_shared<std::optional<Phase1Data>>();
  benchmark::RegisterBenchmark("phase1/learned+attributes", [fixture](benchmark::State& state) {
    const Phase1Data& d = data(fixture);
    if (!d.model) { state.SkipWithError("no shipped model"); return; }
    bifa::engine::AnalyzerOptions o;
    o.ruleNames = false;  // the learned namer alone, as other programs run it
    run(state, d, bifa::engine::Analyzer(d.model, o));
  })->Unit(benchmark::kMillisecond)->MinTime(2.0);
  benchmark::RegisterBenchmark("phase1/hand-rules+attributes (baseline)", [fixture](benchmark::State& state) {
    run(state, data(fixture), bifa::engine::Analyzer());
  })->Unit(benchmark::kMillisecond)->MinTime(2.0);
  benchmark::RegisterBenchmark("phase1/mlp-only", [fixture](benchmark::State& state) {
    const Phase1Data& d = data(fixture);
    if (!d.model) { state.SkipWithError("no shipped model"); return; }
    std::vector<bifa::engine::FeatureVector> features;
    const bifa::engine::Analyzer analyzer;
    for (const auto& c : d.characters)
      for (const auto& f : analyzer.features(c))
        if (f) features.push_back(*f);
    for (auto _ : state)
      for (const auto& f : features) benchmark::DoNotOptimize(d.model->predict(f));
    state.counters["strokes/s"] =
        benchmark::Counter(double(features.size()) * double(state.iterations()), benchmark::Counter::kIsRate);
  })->Unit(benchmark::kMillisecond)->MinTime(1.0);
}
