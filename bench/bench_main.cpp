// bifa-bench [group] [--benchmark_* flags]
// Groups map to benchmark name prefixes: phase1, brush, infer, validate, io.
// `edit-loop`, `trace`, `induce` and `stylize` are their own timed loops
// (percentiles, which Google Benchmark does not give): edit_loop_bench.cpp,
// trace_bench.cpp, induce_bench.cpp, stylize_bench.cpp.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

void registerPhase1Benchmarks();  // phase1_bench.cpp
void registerBrushBenchmarks();   // brush_bench.cpp
void registerIoBenchmarks();      // io_bench.cpp
int runEditLoop();                // edit_loop_bench.cpp
int runTraceBench();              // trace_bench.cpp
int runInduceBench();             // induce_bench.cpp
int runStylizeBench();            // stylize_bench.cpp

namespace {

int run(int argc, char** argv) {
  if (argc > 1 && std::string(argv[1]) == "edit-loop") return runEditLoop();
  if (argc > 1 && std::string(argv[1]) == "trace") return runTraceBench();
  if (argc > 1 && std::string(argv[1]) == "induce") return runInduceBench();
  if (argc > 1 && std::string(argv[1]) == "stylize") return runStylizeBench();
  registerPhase1Benchmarks();
  registerBrushBenchmarks();
  registerIoBenchmarks();
  std::vector<char*> args{argv[0]};
  std::string filter;
  for (int i = 1; i < argc; ++i) {
    if (argv[i][0] != '-' && filter.empty()) filter = "--benchmark_filter=^" + std::string(argv[i]) + "/";
    else args.push_back(argv[i]);
  }
  if (!filter.empty()) args.push_back(filter.data());
  int n = int(args.size());
  benchmark::Initialize(&n, args.data());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

}  // namespace

// Nothing escapes main: a bug reports itself and exits 70 (EX_SOFTWARE).
int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bifa-bench: internal error: %s\n", e.what());
  } catch (...) {
    std::fputs("bifa-bench: internal error: an unknown exception\n", stderr);
  }
  return 70;
}
