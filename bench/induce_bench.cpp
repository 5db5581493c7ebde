// bifa-bench induce (issue 19, "Speed"): induction over every TRAIN corpus
// segment the Yan grid styles (about 72,000), and one --ask round over the
// same pool, one core, 3 repetitions each (median printed). Baseline of the
// same run on the same segments: labelling them with the Yan grid through
// the reference evaluator (grids::evaluate), the step before induction.
// The corpus is analysed before the clock starts.
#include "bench_stats.h"
#include "bifa/corpus/corpus.h"
#include "bifa/grids/csv.h"
#include "bifa/grids/evaluator.h"
#include "bifa/induction/evaluation.h"
#include "bifa/induction/induce.h"
#include "bifa/validation/report_json.h"

#include <chrono>
#include <cstdio>
#include <vector>

namespace {

using namespace bifa;

template <class F>
double millis(F&& f) {
  const auto start = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

int runInduceBench() {
  corpus::CorpusOptions options;
  options.split = corpus::Split::Train;
  const corpus::CorpusLoad load = corpus::loadCorpus(BIFA_DATA_DIR, options);
  const grids::CsvImport yan = grids::importCsvFile(BIFA_SOURCE_DIR "/styles/yan/grid.csv", "yan");
  Diagnostics diags;
  const engine::Analyzer analyzer = engine::loadAnalyzer(BIFA_SOURCE_DIR "/engine/models/phase1_mlp.txt", diags);
  if (!load.ok() || load.characters.empty() || !yan.ok()) {
    std::fputs("induce: the corpus (run scripts/setup) or styles/yan/grid.csv is missing\n", stderr);
    return 1;
  }
  std::vector<validation::LabeledVector> train;
  for (const corpus::CorpusCharacter& ch : load.characters) {
    const auto v = validation::labeledSegments(analyzer.analyze(corpus::tracesOf(ch)), ch.text);
    train.insert(train.end(), v.begin(), v.end());
  }
  std::vector<engine::SegmentAttributes> pool;
  for (const auto& v : train) pool.push_back(v.attributes);
  constexpr int kRepetitions = 3;
  std::vector<double> labelMs, induceMs, explainMs, askMs;
  std::vector<induction::Example> examples;
  std::size_t rows = 0, picks = 0;
  induction::InductionOptions quick;
  quick.explain = false;
  for (int r = 0; r < kRepetitions; ++r) {
    labelMs.push_back(millis([&] { examples = induction::labelWithGrid(yan.grid, train); }));
    induction::Induction in;
    induceMs.push_back(millis([&] { in = induction::induce(examples, quick); }));
    explainMs.push_back(millis([&] { rows += induction::induce(examples).grid.rows.size(); }));
    askMs.push_back(millis([&] { picks += induction::ask(in, pool, 20).size(); }));
    rows += in.grid.rows.size();
  }
  const double label = bench::percentile(labelMs, 0.5), induce = bench::percentile(induceMs, 0.5);
  std::printf("induce %.0f ms over %zu TRAIN segments (%zu rows; budget 2000 ms); with explanations %.0f ms\n", induce,
              examples.size(), rows / (2 * kRepetitions), bench::percentile(explainMs, 0.5));
  std::printf("ask 20 over %zu pool segments: %.1f ms (budget 1000 ms; %zu picks)\n", pool.size(),
              bench::percentile(askMs, 0.5), picks / kRepetitions);
  std::printf("  baseline, labelling the same segments with the Yan grid (reference evaluator): %.0f ms; induce / label %.2f\n",
              label, label > 0 ? induce / label : 0.0);
  return 0;
}
