// bifa-bench validate: exact overlap + gap analysis (issue 5) on tables shaped
// like Calvanese et al.'s (BPM 2016; journal version 2018): rules derived
// from a random decision tree, 10% of them perturbed, N numeric columns plus
// 2 code-set columns, seeded. One core. Report sizes are the counters.
// Anchors (2.2 GHz i5, one core): 1,492x3 24.5 s overlaps / 1.7 s gaps;
// 1,496x7 30.7 s / 18.3 s; 1,514x15 196 s / 705 s.
#include "bifa/grids/csv.h"
#include "bifa/validation/table.h"
#include "bifa/validation/validate.h"

#include <benchmark/benchmark.h>

#include <fstream>
#include <random>
#include <sstream>

namespace {

using namespace bifa::validation;

constexpr int kCodeColumns = 2;
constexpr int kCodeValues = 8;

// A decision tree grown leaf by leaf: a random leaf is cut on a random
// column (numeric: a threshold inside its interval; code: a random proper
// subset). Leaves become rules; then 10% of the rules get one bound moved
// (numeric) or one value flipped (code), which opens gaps and overlaps.
Table generateTable(int rules, int numeric, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  Table t;
  for (int c = 0; c < numeric; ++c) t.columns.push_back({"N" + std::to_string(c), ColumnKind::Real, 0, 1000, 0, {}});
  for (int c = 0; c < kCodeColumns; ++c) t.columns.push_back({"S" + std::to_string(c), ColumnKind::Discrete, 0, 0, kCodeValues, {}});
  struct Leaf {
    std::vector<double> lo, hi;
    std::vector<std::uint64_t> set;
  };
  std::vector<Leaf> leaves(1);
  leaves[0].lo.assign(std::size_t(numeric), 0);
  leaves[0].hi.assign(std::size_t(numeric), 1000);
  leaves[0].set.assign(kCodeColumns, (1u << kCodeValues) - 1);
  std::uniform_real_distribution<double> u(0, 1);
  while (int(leaves.size()) < rules) {
    const std::size_t i = rng() % leaves.size();
    const int c = int(rng() % std::uint64_t(numeric + kCodeColumns));
    Leaf a = leaves[i], b = leaves[i];
    if (c < numeric) {
      const double lo = a.lo[std::size_t(c)], hi = a.hi[std::size_t(c)];
      if (hi - lo < 2) continue;
      const double x = std::round(lo + (hi - lo) * (0.2 + 0.6 * u(rng)));
      a.hi[std::size_t(c)] = x, b.lo[std::size_t(c)] = x;
    } else {
      const std::uint64_t s = a.set[std::size_t(c - numeric)];
      if (__builtin_popcountll(s) < 2) continue;
      std::uint64_t part = 0;
      while (part == 0 || part == s) part = s & rng();
      a.set[std::size_t(c - numeric)] = part, b.set[std::size_t(c - numeric)] = s & ~part;
    }
    leaves[i] = std::move(a);
    leaves.push_back(std::move(b));
  }
  for (std::size_t i = 0; i < leaves.size(); ++i) {
    Leaf& l = leaves[i];
    if (rng() % 10 == 0) {  // perturb 10% of the rules
      const int c = int(rng() % std::uint64_t(numeric + kCodeColumns));
      if (c < numeric) {
        const double w = (l.hi[std::size_t(c)] - l.lo[std::size_t(c)]) * 0.3 * (u(rng) * 2 - 1);
        (rng() % 2 ? l.lo : l.hi)[std::size_t(c)] += std::round(w);
      } else {
        l.set[std::size_t(c - numeric)] ^= std::uint64_t(1) << (rng() % kCodeValues);
      }
    }
    TableRule r;
    r.id = "r" + std::to_string(i + 1);
    r.conclusion = "C" + std::to_string(rng() % 5);
    for (int c = 0; c < numeric; ++c) {
      CellSet s;
      const double lo = l.lo[std::size_t(c)], hi = l.hi[std::size_t(c)];
      if (lo > 0 || hi < 1000) {
        s.any = false;
        s.intervals.push_back({lo, hi, false, hi < 1000});
      }
      r.cells.push_back(s);
    }
    for (int c = 0; c < kCodeColumns; ++c) {
      CellSet s;
      if (l.set[std::size_t(c)] != (1u << kCodeValues) - 1) {
        s.any = false;
        s.bits = {l.set[std::size_t(c)]};
      }
      r.cells.push_back(s);
    }
    t.rules.push_back(std::move(r));
  }
  return t;
}

void tableBench(benchmark::State& state) {
  const Table t = generateTable(int(state.range(0)), int(state.range(1)), 1000 + std::uint64_t(state.range(0) * 31 + state.range(1)));
  TableAnalysis a;
  for (auto _ : state) {
    a = analyzeTable(t);
    benchmark::DoNotOptimize(a);
  }
  state.counters["overlap_sets"] = double(a.overlaps.size());
  state.counters["conflicts"] = double(std::count_if(a.overlaps.begin(), a.overlaps.end(), [](const OverlapSet& o) { return o.conflict; }));
  state.counters["gap_boxes"] = double(a.gaps.size());
  state.counters["cells"] = double(a.cells);
  state.counters["truncated"] = a.truncated;
}
BENCHMARK(tableBench)
    ->Name("validate/table")
    ->ArgNames({"rules", "numeric"})
    ->Args({500, 3})->Args({1492, 3})->Args({1496, 7})->Args({1514, 15})
    ->Args({5000, 7})->Args({10000, 3})->Args({10000, 7})->Args({10000, 15})
    ->Unit(benchmark::kMillisecond);

void yanBench(benchmark::State& state) {
  std::ifstream in(std::string(BIFA_SOURCE_DIR) + "/styles/yan/grid.csv", std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  const auto imp = bifa::grids::importCsv(s.str(), "grid.csv", "yan");
  ValidationReport r;
  for (auto _ : state) {
    r = validateGrid(imp.grid);
    benchmark::DoNotOptimize(r);
  }
  state.counters["rows"] = double(imp.grid.rows.size());
  state.counters["overlap_sets"] = double(r.count(FindingKind::Overlap));
  state.counters["gap_boxes"] = double(r.count(FindingKind::Gap));
}
BENCHMARK(yanBench)->Name("validate/yan")->Unit(benchmark::kMillisecond);

}  // namespace
