// The recovery experiment of issue 19 ("Measured: can it recover an
// expert's grid?"). Nothing here looks at TEST except to score.
#include "bifa/induction/evaluation.h"

#include "bifa/grids/evaluator.h"

#include <algorithm>
#include <numeric>
#include <set>

namespace bifa::induction {
namespace {

std::uint64_t mix(std::uint64_t x) {  // splitmix64: seeded, the same on every platform
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// A seeded permutation of 0..n-1 (sorted by hash: portable, unlike std::shuffle).
std::vector<std::size_t> permutation(std::size_t n, std::uint64_t seed) {
  std::vector<std::pair<std::uint64_t, std::size_t>> keyed(n);
  for (std::size_t i = 0; i < n; ++i) keyed[i] = {mix(seed * 0x100000001B3ull ^ mix(i)), i};
  std::sort(keyed.begin(), keyed.end());
  std::vector<std::size_t> out(n);
  for (std::size_t i = 0; i < n; ++i) out[i] = keyed[i].second;
  return out;
}

// Agreement of the grid with the expert's labels of `test`.
std::size_t agreeing(const grids::Grid& grid, const std::vector<Example>& test) {
  std::vector<engine::SegmentAttributes> segs;
  segs.reserve(test.size());
  for (const Example& e : test) segs.push_back(e.attributes);
  const std::vector<grids::SegmentMatch> m = grids::evaluate(grid, segs);
  std::size_t n = 0;
  for (std::size_t i = 0; i < test.size(); ++i) n += m[i].style() == test[i].style ? 1 : 0;
  return n;
}

double percent(std::size_t a, std::size_t b) { return b ? 100.0 * double(a) / double(b) : 0.0; }

// Flips `share` of the labels, each to another style its INPUT has among the
// labels (uniform, seeded); returns the flipped indices.
std::vector<std::size_t> flipLabels(std::vector<Example>& ex, double share, std::uint64_t seed) {
  std::vector<std::set<std::string>> styles(engine::kSegmentCodeCount);
  for (const Example& e : ex) styles[std::size_t(e.attributes.input)].insert(e.style);
  const std::size_t want = std::size_t(double(ex.size()) * share + 0.5);
  std::vector<std::size_t> flipped;
  for (std::size_t i : permutation(ex.size(), seed ^ 0xF11Bull)) {
    if (flipped.size() == want) break;
    const std::set<std::string>& s = styles[std::size_t(ex[i].attributes.input)];
    if (s.size() < 2) continue;
    std::vector<std::string> others;
    for (const std::string& x : s)
      if (x != ex[i].style) others.push_back(x);
    ex[i].style = others[mix(seed ^ mix(i + 7)) % others.size()];
    flipped.push_back(i);
  }
  std::sort(flipped.begin(), flipped.end());
  return flipped;
}

std::vector<CurvePoint> learningCurve(const std::vector<Example>& train, const std::vector<Example>& test,
                                      const RecoveryOptions& o) {
  InductionOptions io = o.induction;
  io.explain = false;
  const std::vector<std::size_t> order = permutation(train.size(), o.seed);
  std::vector<CurvePoint> curve;
  for (std::size_t b : o.budgets) {
    std::vector<Example> picked;
    for (std::size_t k = 0; k < b && k < order.size(); ++k) picked.push_back(train[order[k]]);
    curve.push_back({b, percent(agreeing(induce(picked, io).grid, test), test.size()), 0});
  }
  // Ask rounds: start from the first askStart random picks; each round asks
  // for an eighth more (at least 10), up to the next budget. Smaller rounds
  // adapt sooner; on the TRAIN holdout, --ask agreement at 1,000 / 2,000
  // labels was 98.45% / 99.24% with a quarter, 98.05% / 99.55% with an
  // eighth, 96.76% / 99.77% with a sixteenth.
  std::vector<bool> labelled(train.size(), false);
  std::vector<Example> picked;
  for (std::size_t k = 0; k < o.askStart && k < order.size(); ++k) labelled[order[k]] = true, picked.push_back(train[order[k]]);
  std::size_t point = 0, round = 0;
  while (point < curve.size()) {
    const Induction in = induce(picked, io);
    if (picked.size() >= curve[point].labels || picked.size() == train.size()) {
      curve[point++].askAgreement = percent(agreeing(in.grid, test), test.size());
      continue;
    }
    std::vector<engine::SegmentAttributes> pool;
    std::vector<std::size_t> poolIndex;
    for (std::size_t i = 0; i < train.size(); ++i)
      if (!labelled[i]) pool.push_back(train[i].attributes), poolIndex.push_back(i);
    const std::size_t batch = std::min(curve[point].labels - picked.size(), std::max<std::size_t>(10, picked.size() / 8));
    for (const AskPick& p : ask(in, pool, batch, o.seed + ++round)) {
      labelled[poolIndex[p.index]] = true;
      picked.push_back(train[poolIndex[p.index]]);  // the expert (the grid) answers
    }
  }
  return curve;
}

}  // namespace

std::vector<Example> labelWithGrid(const grids::Grid& expert, const std::vector<validation::LabeledVector>& segments) {
  std::vector<engine::SegmentAttributes> segs;
  segs.reserve(segments.size());
  for (const auto& v : segments) segs.push_back(v.attributes);
  const std::vector<grids::SegmentMatch> m = grids::evaluate(expert, segs);
  std::vector<Example> out;
  for (std::size_t i = 0; i < segments.size(); ++i)
    if (const auto s = m[i].style()) out.push_back({segments[i].attributes, *s, segments[i].label, 0, -1});
  return out;
}

RecoveryReport evaluateRecovery(const grids::Grid& expert, const std::vector<validation::LabeledVector>& train,
                                const std::vector<validation::LabeledVector>& test, const RecoveryOptions& o) {
  RecoveryReport r;
  r.trainExamples = labelWithGrid(expert, train);
  const std::vector<Example> testEx = labelWithGrid(expert, test);
  r.trainSegments = r.trainExamples.size(), r.testSegments = testEx.size();
  r.induction = induce(r.trainExamples, o.induction);
  r.induced = r.induction.grid;
  r.agreeing = agreeing(r.induced, testEx);
  r.agreement = percent(r.agreeing, testEx.size());
  r.rows = r.induced.rows.size(), r.cells = cellCount(r.induced);
  r.expertRows = expert.rows.size(), r.expertCells = cellCount(expert);
  r.overlaps = r.induction.validation.count(validation::FindingKind::Overlap);
  r.gaps = r.induction.validation.count(validation::FindingKind::Gap);
  std::vector<engine::SegmentAttributes> all;
  for (const auto* part : {&train, &test})
    for (const auto& v : *part) all.push_back(v.attributes);
  for (const grids::SegmentMatch& m : grids::evaluate(r.induced, all)) {
    r.corpusNone += m.styles.empty() ? 1 : 0;
    r.corpusSeveral += m.styles.size() > 1 ? 1 : 0;
  }
  std::vector<engine::SegmentAttributes> testSegs;
  for (const Example& e : testEx) testSegs.push_back(e.attributes);
  const std::vector<grids::SegmentMatch> tm = grids::evaluate(r.induced, testSegs);
  for (std::size_t i = 0; i < testSegs.size(); ++i) r.differential += tm[i].style() != r.induction.predict(testSegs[i]) ? 1 : 0;

  std::vector<Example> noisy = r.trainExamples;
  const std::vector<std::size_t> flipped = flipLabels(noisy, o.flipShare, o.seed);
  InductionOptions quiet = o.induction;
  quiet.explain = false;
  const Induction ni = induce(noisy, quiet);
  r.flipped = flipped.size();
  r.noisyAgreeing = agreeing(ni.grid, testEx);
  r.noisyAgreement = percent(r.noisyAgreeing, testEx.size());
  r.suspicious = ni.suspicious.size();
  for (std::size_t i : ni.suspicious) r.flippedSuspicious += std::binary_search(flipped.begin(), flipped.end(), i) ? 1 : 0;
  if (o.curve) r.curve = learningCurve(r.trainExamples, testEx, o);
  return r;
}

}  // namespace bifa::induction
