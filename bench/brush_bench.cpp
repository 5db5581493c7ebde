// brush group of bifa-bench: 400x400 characters per second (outline plus
// raster), the stamping reference in the same run, and the physical floor
// (filling 160 KB of grey, one 400x400 8-bit image).
//   bifa-bench brush
// brush/corpus_*: real characters (every 34th TEST character's medians
// through phases 1-2 with the yan rules, done once before timing; the brush
// stage alone is timed, with the yan profiles). brush/character_*: a fixed
// synthetic 12-stroke character (2-3 point trajectories).
// chars/s = items_per_second; ratio = stamping time / fast time on the same
// characters; floor fraction = (floor time) / (fast time per character).
#include "bifa/brush/render.h"
#include "bifa/corpus/corpus.h"
#include "bifa/pipeline/pipeline.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstring>
#include <memory>
#include <optional>
#include <string>

namespace {

using bifa::brush::CharacterInput;
using bifa::geometry::Polyline;

// A 12-stroke synthetic character in the 400 frame (the corpus version is
// added when corpus trajectories are wired into the bench).
CharacterInput twelveStrokes() {
  CharacterInput c;
  c.meta = {"bench", "", 400, 400};
  const auto add = [&](Polyline t, const char* type, const char* style) {
    c.strokes.push_back({std::move(t), {0, type, style, ""}, {}, {}});
  };
  add({{190, 40}, {212, 72}}, "E1", "E1a");
  add({{90, 100}, {310, 94}}, "A1", "A1b");
  add({{120, 150}, {280, 146}}, "A1", "A1g");
  add({{200, 100}, {202, 360}}, "B1", "B1b");
  add({{110, 200}, {110, 300}}, "B1", "B1a");
  add({{110, 200}, {290, 196}, {288, 300}}, "B2", "B2a");
  add({{130, 250}, {270, 247}}, "A1", "A1d");
  add({{120, 300}, {280, 298}}, "A1", "A1e");
  add({{180, 150}, {150, 220}, {70, 330}}, "C1", "C1a");
  add({{220, 150}, {280, 240}, {350, 330}}, "D1", "D1c");
  add({{300, 40}, {320, 70}}, "E1", "E1b");
  add({{60, 360}, {140, 330}}, "F1", "F1a");
  return c;
}

const bifa::brush::ProfileSet& yanPack() {
  // Loaded once per process for the benchmark harness only (not library
  // code, so the no-statics rule of the libraries does not apply here).
  static const bifa::brush::ProfileSet pack =
      bifa::brush::loadStylePack(std::string(BIFA_SOURCE_DIR) + "/styles/yan/profiles.json").pack;
  return pack;
}

void BM_BrushCharacter(benchmark::State& state) {
  const CharacterInput c = twelveStrokes();
  const auto& pack = yanPack();
  for (auto _ : state) {
    bifa::brush::RasterResult r = bifa::brush::renderRaster(c, pack);
    benchmark::DoNotOptimize(r.image.pixels.data());
  }
  state.SetItemsProcessed(state.iterations());
  state.SetLabel("chars (400x400, 12 strokes, outline + raster)");
}
BENCHMARK(BM_BrushCharacter)->Name("brush/character_fast")->Unit(benchmark::kMicrosecond);

void BM_BrushOutlineOnly(benchmark::State& state) {
  const CharacterInput c = twelveStrokes();
  const auto& pack = yanPack();
  for (auto _ : state) {
    bifa::brush::RecordingSink rec;
    benchmark::DoNotOptimize(bifa::brush::renderCharacter(c, pack, {}, rec));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_BrushOutlineOnly)->Name("brush/character_outline_only")->Unit(benchmark::kMicrosecond);

void BM_BrushStamping(benchmark::State& state) {
  const CharacterInput c = twelveStrokes();
  const auto& pack = yanPack();
  for (auto _ : state) {
    bifa::brush::RasterResult r = bifa::brush::renderRasterReference(c, pack);
    benchmark::DoNotOptimize(r.image.pixels.data());
  }
  state.SetItemsProcessed(state.iterations());
  state.SetLabel("chars, stamping reference");
}
BENCHMARK(BM_BrushStamping)->Name("brush/character_stamping")->Unit(benchmark::kMillisecond);

void BM_BrushFloor(benchmark::State& state) {
  // The physical floor: allocate and fill one 400x400 grey image (160 KB).
  for (auto _ : state) {
    bifa::geometry::GreyImage img(400, 400);
    std::memset(img.pixels.data(), 0x80, img.pixels.size());
    benchmark::DoNotOptimize(img.pixels.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations());
  state.SetBytesProcessed(state.iterations() * 160000);
}
BENCHMARK(BM_BrushFloor)->Name("brush/floor_fill_160k")->Unit(benchmark::kMicrosecond);

struct CorpusBrushData {
  std::vector<CharacterInput> characters;
  bifa::brush::ProfileSet profiles;
  long strokes = 0;
};
using CorpusFixture = std::shared_ptr<std::optional<CorpusBrushData>>;

const CorpusBrushData& corpusData(const CorpusFixture& fixture) {
  if (!*fixture) {
    CorpusBrushData out;
    bifa::pipeline::StyleLoad yan = bifa::pipeline::loadStyle("yan", std::string(BIFA_SOURCE_DIR) + "/styles");
    if (yan.style) {
      out.profiles = yan.style->profiles;
      bifa::pipeline::PipelineBuild build = bifa::pipeline::Pipeline::create(*yan.style, bifa::engine::Analyzer());
      bifa::corpus::CorpusOptions o;
      o.split = bifa::corpus::Split::Test;
      const auto load = bifa::corpus::loadCorpus(BIFA_DATA_DIR, o);
      for (std::size_t i = 0; build.pipeline && i < load.characters.size(); i += 34) {
        CharacterInput c = bifa::pipeline::brushInput(build.pipeline->style(bifa::corpus::tracesOf(load.characters[i])));
        out.strokes += long(c.strokes.size());
        out.characters.push_back(std::move(c));
      }
    }
    *fixture = std::move(out);
  }
  return **fixture;
}

void runCorpus(benchmark::State& state, const CorpusFixture& fixture, bool stamping) {
  const CorpusBrushData& d = corpusData(fixture);
  if (d.characters.empty()) {
    state.SkipWithError("no corpus characters (run scripts/setup)");
    return;
  }
  for (auto _ : state)
    for (const CharacterInput& c : d.characters) {
      bifa::brush::RasterResult r = stamping ? bifa::brush::renderRasterReference(c, d.profiles)
                                             : bifa::brush::renderRaster(c, d.profiles);
      benchmark::DoNotOptimize(r.image.pixels.data());
    }
  state.SetItemsProcessed(state.iterations() * std::int64_t(d.characters.size()));
  state.counters["segments/char"] = double(d.strokes) / double(d.characters.size());
  state.SetLabel(std::to_string(d.characters.size()) + " TEST chars, 400x400, yan");
}

// The sample brush (issue 17): the same TEST characters through phases 1-2
// with kai-samples' rules, drawn by renderStyled with the pack's samples
// (stroke transfer for the codes that have them) or with its profiles alone.
struct SampleBrushData {
  std::vector<bifa::pipeline::StyledCharacter> characters;
  std::optional<bifa::pipeline::Style> style;
};
using SampleFixture = std::shared_ptr<std::optional<SampleBrushData>>;

const SampleBrushData& sampleData(const SampleFixture& fixture) {
  if (!*fixture) {
    SampleBrushData out;
    bifa::pipeline::StyleLoad load =
        bifa::pipeline::loadStyle("kai-samples", std::string(BIFA_SOURCE_DIR) + "/styles");
    if (load.style) {
      out.style = *load.style;
      bifa::pipeline::PipelineBuild build = bifa::pipeline::Pipeline::create(*load.style, bifa::engine::Analyzer());
      bifa::corpus::CorpusOptions o;
      o.split = bifa::corpus::Split::Test;
      const auto corpus = bifa::corpus::loadCorpus(BIFA_DATA_DIR, o);
      for (std::size_t i = 0; build.pipeline && i < corpus.characters.size(); i += 34)
        out.characters.push_back(build.pipeline->style(bifa::corpus::tracesOf(corpus.characters[i])));
    }
    *fixture = std::move(out);
  }
  return **fixture;
}

void runSamples(benchmark::State& state, const SampleFixture& fixture, bool withSamples) {
  const SampleBrushData& d = sampleData(fixture);
  if (d.characters.empty() || !d.style) {
    state.SkipWithError("no corpus characters or no kai-samples pack (run scripts/setup)");
    return;
  }
  for (auto _ : state)
    for (const bifa::pipeline::StyledCharacter& c : d.characters) {
      const bifa::pipeline::Rendered r = withSamples ? bifa::pipeline::renderStyled(c, *d.style, 400, false)
                                                     : bifa::pipeline::renderStyled(c, d.style->profiles, 400, false);
      benchmark::DoNotOptimize(r.image.pixels.data());
    }
  state.SetItemsProcessed(state.iterations() * std::int64_t(d.characters.size()));
  state.SetLabel(std::to_string(d.characters.size()) + " TEST chars, 400x400, kai-samples" +
                 (withSamples ? "" : " profiles only"));
}

}  // namespace

void registerBrushBenchmarks() {
  const SampleFixture samples = std::make_shared<std::optional<SampleBrushData>>();
  benchmark::RegisterBenchmark("brush/corpus_samples", [samples](benchmark::State& state) {
    runSamples(state, samples, true);
  })->Unit(benchmark::kMillisecond)->MinTime(2.0);
  benchmark::RegisterBenchmark("brush/corpus_samples_profiles_only", [samples](benchmark::State& state) {
    runSamples(state, samples, false);
  })->Unit(benchmark::kMillisecond)->MinTime(2.0);
  const CorpusFixture fixture = std::make_shared<std::optional<CorpusBrushData>>();
  benchmark::RegisterBenchmark("brush/corpus_fast", [fixture](benchmark::State& state) {
    runCorpus(state, fixture, false);
  })->Unit(benchmark::kMillisecond)->MinTime(2.0);
  benchmark::RegisterBenchmark("brush/corpus_stamping", [fixture](benchmark::State& state) {
    runCorpus(state, fixture, true);
  })->Unit(benchmark::kMillisecond)->Iterations(1);
}
