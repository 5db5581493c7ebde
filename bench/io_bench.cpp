// io/*: reading a traces file of 10,000 characters (the corpus's medians,
// repeated to 10,000) through the JSON entry point, one core (issue 18,
// "check memory stays bounded").
//   io/traces-10k             engine::parseTraces: time, MB/s and the peak
//                             memory it adds (VmHWM reset before the read)
//   io/json-library (baseline)  the JSON library's own DOM parser on the same
//                             bytes, the floor the entry point is measured
//                             against; the ratio is printed as a counter
#include "bifa/corpus/corpus.h"
#include "bifa/engine/traces_io.h"

#include <benchmark/benchmark.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <malloc.h>
#include <fstream>
#include <memory>
#include <optional>
#include <string>

namespace {

using namespace bifa;

struct IoData {
  std::string text;  // the traces file
  std::size_t characters = 0;
  double libraryNsPerByte = 0;  // from the baseline run, for the ratio
};
using Fixture = std::shared_ptr<std::optional<IoData>>;

const IoData& data(const Fixture& f) {
  if (!*f) {
    IoData d;
    const corpus::CorpusLoad corpus = corpus::loadCorpus(BIFA_DATA_DIR);
    std::vector<engine::CharacterTraces> chars;
    for (std::size_t i = 0; !corpus.characters.empty() && chars.size() < 10'000; ++i)
      chars.push_back(corpus::tracesOf(corpus.characters[i % corpus.characters.size()]));
    d.characters = chars.size();
    d.text = engine::writeTraces(chars);
    *f = std::move(d);
  }
  return **f;
}

// kB from /proc/self/status ("VmRSS:", "VmHWM:"); 0 if unknown.
long statusKb(const char* key) {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(key, 0) == 0) return std::stol(line.substr(std::string(key).size()));
  return 0;
}

// Peak memory added by `read`, in MiB: the high-water mark is reset to the
// current size first (Linux: "5" to /proc/self/clear_refs; glibc's malloc_trim).
template <class F>
double peakMiB(F&& read) {
  malloc_trim(0);  // hand freed heap back, or the read reuses it unseen
  { std::ofstream("/proc/self/clear_refs") << "5"; }
  const long before = statusKb("VmRSS:");
  read();
  return double(statusKb("VmHWM:") - before) / 1024.0;
}

}  // namespace

void registerIoBenchmarks() {
  const Fixture fixture = std::make_shared<std::optional<IoData>>();
  benchmark::RegisterBenchmark("io/json-library (baseline)", [fixture](benchmark::State& state) {
    IoData& d = const_cast<IoData&>(data(fixture));
    if (d.characters == 0) { state.SkipWithError("no corpus (run scripts/setup)"); return; }
    double ns = 0;
    long reads = 0;
    for (auto _ : state) {
      const auto t0 = std::chrono::steady_clock::now();
      // The baseline: the library parser the entry point wraps (its one
      // other caller, allowed by JsonReader.IsTheOnlyCallerOfTheParser).
      nlohmann::json j = nlohmann::json::parse(d.text, nullptr, false);
      benchmark::DoNotOptimize(j);
      ns += double(std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - t0).count());
      ++reads;
    }
    d.libraryNsPerByte = ns / double(reads) / double(d.text.size());
    state.SetBytesProcessed(std::int64_t(state.iterations()) * std::int64_t(d.text.size()));
    state.counters["peak_MiB"] = peakMiB([&] { benchmark::DoNotOptimize(nlohmann::json::parse(d.text, nullptr, false)); });
  })->Unit(benchmark::kMillisecond)->MinTime(2.0);
  benchmark::RegisterBenchmark("io/traces-10k", [fixture](benchmark::State& state) {
    const IoData& d = data(fixture);
    if (d.characters == 0) { state.SkipWithError("no corpus (run scripts/setup)"); return; }
    double ns = 0;
    long reads = 0;
    for (auto _ : state) {
      const auto t0 = std::chrono::steady_clock::now();
      engine::TracesLoad load = engine::parseTraces(d.text, "bench.json");
      benchmark::DoNotOptimize(load);
      ns += double(std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - t0).count());
      ++reads;
      if (!load.ok() || load.document.characters.size() != d.characters) {
        state.SkipWithError("the traces did not read back");
        return;
      }
    }
    state.SetBytesProcessed(std::int64_t(state.iterations()) * std::int64_t(d.text.size()));
    state.counters["file_MiB"] = double(d.text.size()) / 1048576.0;
    state.counters["characters"] = double(d.characters);
    state.counters["peak_MiB"] = peakMiB([&] { benchmark::DoNotOptimize(engine::parseTraces(d.text, "bench.json")); });
    if (d.libraryNsPerByte > 0)
      state.counters["x_library_time"] = ns / double(reads) / double(d.text.size()) / d.libraryNsPerByte;
  })->Unit(benchmark::kMillisecond)->MinTime(2.0);
}
