// bifa-bench stylize (issue 17, "Data-driven stylization"): seed 001's
// stylizer (component analysis, the linear search with promotion, stroke
// transfer) per character, one core, with a library of every TRAIN
// character, timed over every 10th TEST character. Prints
//   stylize p50 X ms p95 Y ms mean Z ms
// and, in the same run on the same characters, the rule-based pipeline
// (phases 1-2 with the kai-ref pack, then its brush at 256 px) as the
// baseline, and the ratio of the means. The library is built before the
// clock starts (stage A, offline); its build time is printed apart. The
// stylizer's time includes no rasterising (the baseline's includes the
// brush's, which makes the outlines it needs); both include making outlines.
#include "bench_stats.h"
#include "bifa/corpus/corpus.h"
#include "bifa/engine/analysis.h"
#include "bifa/pipeline/pipeline.h"
#include "bifa/shapes/stylize.h"

#include <cstdio>
#include <ctime>
#include <vector>

namespace {

using namespace bifa;
using bench::percentile;

// CPU time of f in ms (README: times are CPU time on one core, which a
// shared machine's load changes less than wall time).
template <class F>
double millis(F&& f) {
  const std::clock_t start = std::clock();
  f();
  return 1000.0 * double(std::clock() - start) / CLOCKS_PER_SEC;
}

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0 : s / double(v.size());
}

}  // namespace

int runStylizeBench() {
  corpus::CorpusOptions options;
  options.split = corpus::Split::Train;
  const corpus::CorpusLoad train = corpus::loadCorpus(BIFA_DATA_DIR, options);
  options.split = corpus::Split::Test;
  const corpus::CorpusLoad test = corpus::loadCorpus(BIFA_DATA_DIR, options);
  if (train.characters.empty() || test.characters.empty()) {
    std::fputs("stylize: the corpus is missing (run scripts/setup)\n", stderr);
    return 1;
  }
  std::vector<shapes::LibraryCharacter> chars;
  for (const corpus::CorpusCharacter& ch : train.characters) {
    shapes::LibraryCharacter c{ch.text, {}};
    for (const corpus::CorpusStroke& s : ch.strokes) {
      const std::vector<geometry::Polyline> polys = corpus::outlinePolygons(s, 400.0);
      c.strokes.push_back({polys.size() == 1 ? polys[0] : geometry::Polyline{}, s.median});
    }
    chars.push_back(std::move(c));
  }
  shapes::StylizeLibrary library;
  const double buildMs = millis([&] { library = shapes::buildLibrary(chars).library; });

  pipeline::StyleLoad style = pipeline::loadStyle("kai-ref", BIFA_SOURCE_DIR "/styles");
  if (!style.style) {
    std::fputs("stylize: the kai-ref pack does not load\n", stderr);
    return 1;
  }
  Diagnostics modelDs;
  engine::Analyzer analyzer = engine::loadAnalyzer(BIFA_SOURCE_DIR "/engine/models/phase1_mlp.txt", modelDs);
  pipeline::PipelineBuild build = pipeline::Pipeline::create(std::move(*style.style), std::move(analyzer));
  if (!build.pipeline) {
    std::fputs("stylize: the kai-ref pipeline does not build\n", stderr);
    return 1;
  }
  std::vector<double> stylize, rules;
  std::size_t strokes = 0, fallbacks = 0, segments = 0;  // printed, so no call is optimised away
  int characters = 0;
  for (std::size_t i = 0; i < test.characters.size(); i += 10) {
    const corpus::CorpusCharacter& ch = test.characters[i];
    const engine::CharacterTraces traces = corpus::tracesOf(ch);
    std::vector<geometry::Polyline> curves;
    for (const engine::Trajectory& t : traces.strokes) curves.push_back(t.points);
    ++characters;
    stylize.push_back(millis([&] {
      const shapes::Stylized s = shapes::stylizeCharacter(library, curves);
      for (const shapes::StylizedStroke& k : s.strokes) {
        ++strokes;
        fallbacks += k.fallback ? 1 : 0;
      }
    }));
    rules.push_back(millis([&] {
      const pipeline::StyledCharacter styled = build.pipeline->style(traces);
      segments += styled.segments.size();
      const pipeline::Rendered r = pipeline::renderStyled(styled, build.pipeline->styleInfo(), 256, false);
      segments += r.image.pixels.size() > 0 ? 0 : 1;
    }));
  }
  std::printf("stylize p50 %.2f ms p95 %.2f ms mean %.2f ms a character (%d TEST characters, every 10th; %zu strokes, "
              "%zu fallbacks; library: %zu TRAIN characters, %zu strokes, built in %.0f ms; goal 5 ms, seed 500-660 ms)\n",
              percentile(stylize, 0.5), percentile(stylize, 0.95), mean(stylize), characters, strokes, fallbacks,
              library.labels.size(), library.entries.size(), buildMs);
  std::printf("  baseline, rule-based kai-ref (phases 1-2 + brush at 256 px): p50 %.2f ms p95 %.2f ms mean %.2f ms "
              "(%zu segments)\n",
              percentile(rules, 0.5), percentile(rules, 0.95), mean(rules), segments);
  std::printf("  stylize / rule-based: %.1f (means)\n", mean(rules) > 0 ? mean(stylize) / mean(rules) : 0.0);
  return 0;
}
