// infer/*: phase 2 on the whole corpus (TRAIN and TEST, 6,807 characters),
// one core, with the shipped model and the shipped Yan pack (issue 3, "Bar":
// target >= 2,000 characters/s through CLIPS).
// Rates are per CPU second of the benchmark thread (Google Benchmark's
// default), so a loaded shared machine does not distort them much.
//   infer/end-to-end        traces -> phase 1 -> attributes -> CLIPS
//   infer/end-to-end-reference   the same with the grids reference evaluator
//   infer/rules-only        precomputed attributes -> CLIPS vs reference, timed
//                           in the same iterations; reports clips/reference
#include "bifa/corpus/corpus.h"
#include "bifa/engine/stroke_model.h"
#include "bifa/inference/inferencer.h"

#include <benchmark/benchmark.h>

#include <ctime>
#include <memory>
#include <optional>

namespace {

using namespace bifa;

// Loaded on the first infer/* run only, so other groups do not pay for it.
// Shared by the lambdas registered below (no function-level static).
struct InferData {
  bool loaded = false;
  std::string error;
  std::vector<engine::CharacterTraces> characters;
  std::vector<std::vector<engine::SegmentAttributes>> attributes;  // per character
  long segments = 0;
  std::optional<inference::Inferencer> inferencer;

  bool load() {
    if (loaded) return error.empty();
    loaded = true;
    for (const auto& ch : corpus::loadCorpus(BIFA_DATA_DIR).characters) {
      characters.push_back(corpus::tracesOf(ch));
    }
    Diagnostics diags;
    auto model = engine::StrokeModel::load(std::string(BIFA_SOURCE_DIR) + "/engine/models/phase1_mlp.txt", diags);
    if (!model) return (error = "no shipped model"), false;
    // The default options, as the CLI, the workbench and the embed API run phase 1.
    const engine::Analyzer analyzer(std::make_shared<const engine::StrokeModel>(std::move(*model)));
    inference::StylePackLoad pack = inference::loadStylePack("yan", std::string(BIFA_SOURCE_DIR) + "/styles");
    if (!pack.ok()) return (error = "cannot load styles/yan"), false;
    inference::InferencerBuild build = inference::Inferencer::create(std::move(pack.pack), analyzer);
    if (!build.inferencer) return (error = "the Yan grid does not compile"), false;
    inferencer = std::move(build.inferencer);
    for (const auto& t : characters) {
      attributes.push_back(inference::segmentAttributes(analyzer.analyze(t)));
      segments += long(attributes.back().size());
    }
    return characters.empty() ? ((error = "empty corpus"), false) : true;
  }
};

void rates(benchmark::State& state, const InferData& d) {
  state.counters["chars/s"] =
      benchmark::Counter(double(d.characters.size()) * double(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["segments/s"] = benchmark::Counter(double(d.segments) * double(state.iterations()), benchmark::Counter::kIsRate);
}

void endToEnd(benchmark::State& state, InferData& d) {
  if (!d.load()) return state.SkipWithError(d.error.c_str());
  for (auto _ : state)
    for (const auto& c : d.characters) benchmark::DoNotOptimize(d.inferencer->infer(c));
  rates(state, d);
}

void endToEndReference(benchmark::State& state, InferData& d) {
  if (!d.load()) return state.SkipWithError(d.error.c_str());
  for (auto _ : state)
    for (const auto& c : d.characters) {
      const auto a = d.inferencer->analyzer().analyze(c);
      benchmark::DoNotOptimize(d.inferencer->reference(inference::segmentAttributes(a)));
    }
  rates(state, d);
}

// This thread's CPU time in seconds: the machine is shared, and wall time
// would charge other processes' load to whichever engine was running.
double threadSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

// Both rule engines on the same precomputed attributes, alternating per
// character so both see the same cache and load; the ratio is of summed
// thread CPU times.
void rulesOnly(benchmark::State& state, InferData& d) {
  if (!d.load()) return state.SkipWithError(d.error.c_str());
  double clips = 0, reference = 0;
  for (auto _ : state)
    for (const auto& a : d.attributes) {
      const double t0 = threadSeconds();
      benchmark::DoNotOptimize(d.inferencer->classify(a));
      const double t1 = threadSeconds();
      benchmark::DoNotOptimize(d.inferencer->reference(a));
      const double t2 = threadSeconds();
      clips += t1 - t0;
      reference += t2 - t1;
    }
  const double n = double(d.characters.size()) * double(state.iterations());
  state.counters["clips chars/s"] = n / clips;
  state.counters["reference chars/s"] = n / reference;
  state.counters["clips/reference time"] = clips / reference;
}

bool registerInferBenchmarks() {
  auto data = std::make_shared<InferData>();
  benchmark::RegisterBenchmark("infer/end-to-end (phase 1 + attributes + CLIPS)",
                               [data](benchmark::State& s) { endToEnd(s, *data); })
      ->Unit(benchmark::kMillisecond)->MinTime(3.0);
  benchmark::RegisterBenchmark("infer/end-to-end-reference (phase 1 + attributes + reference evaluator)",
                               [data](benchmark::State& s) { endToEndReference(s, *data); })
      ->Unit(benchmark::kMillisecond)->MinTime(3.0);
  benchmark::RegisterBenchmark("infer/rules-only (CLIPS vs reference, same iterations)",
                               [data](benchmark::State& s) { rulesOnly(s, *data); })
      ->Unit(benchmark::kMillisecond)->MinTime(3.0);
  return true;
}

// Registration at start-up, as BENCHMARK() itself does; the data stays unloaded
// until an infer/* benchmark runs.
[[maybe_unused]] const bool kInferRegistered = registerInferBenchmarks();

}  // namespace
