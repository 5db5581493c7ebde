// bifa-bench trace (issue 16, "Speed"): trace + decompose + thin (+ order)
// of a 256 px Kai character, timed over the first 500 TEST characters, one
// core. Prints
//   trace p50 X ms p95 Y ms
// with two baselines of the same run on the same glyphs: vectorize alone
// (threshold, specks, potrace: what decomposition and thinning add to) and
// Zhang-Suen thinning of the whole glyph (the morphological reference of
// shapes/trace_eval.h). The glyphs are rendered before the clock starts.
#include "bench_stats.h"
#include "bifa/brush/copybook.h"
#include "bifa/corpus/corpus.h"
#include "bifa/shapes/trace.h"
#include "bifa/shapes/trace_eval.h"
#include "bifa/shapes/vectorize.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

namespace {

using namespace bifa;

using bench::percentile;

template <class F>
double millis(F&& f) {
  const auto start = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

int runTraceBench() {
  corpus::CorpusOptions options;
  options.split = corpus::Split::Test;
  const corpus::CorpusLoad load = corpus::loadCorpus(BIFA_DATA_DIR, options);
  auto font = brush::openKaiFont("gkai00mp");
  if (!load.ok() || load.characters.empty() || !font) {
    std::fputs("trace: the corpus (run scripts/setup) or a Kai font is missing\n", stderr);
    return 1;
  }
  constexpr int kCharacters = 500, kSize = 256;
  brush::GlyphOptions glyph;
  glyph.size = kSize;
  std::vector<geometry::GreyImage> images;
  for (const corpus::CorpusCharacter& c : load.characters) {
    if (int(images.size()) == kCharacters) break;
    geometry::GreyImage image;
    if (font->renderGlyph(c.codePoint, image, glyph).empty()) images.push_back(std::move(image));
  }
  std::vector<double> trace, vectorize, zhangSuen;
  std::size_t strokes = 0, contours = 0, skeleton = 0;  // printed, so no call is optimised away
  for (const geometry::GreyImage& image : images) {
    trace.push_back(millis([&] { strokes += shapes::traceImage(image).strokes.size(); }));
    vectorize.push_back(millis([&] { contours += shapes::vectorize(image).shapes.size(); }));
    zhangSuen.push_back(millis([&] { skeleton += shapes::pixelCentres(shapes::zhangSuenThinning(image)).size(); }));
  }
  std::printf("trace p50 %.2f ms p95 %.2f ms (traceImage: vectorize + decompose + thin + order; %zu TEST characters "
              "at %d px, %zu strokes; budget 20 ms)\n",
              percentile(trace, 0.5), percentile(trace, 0.95), images.size(), kSize, strokes);
  std::printf("  baseline, vectorize alone (Otsu, specks, potrace): p50 %.2f ms p95 %.2f ms (%zu ink pieces)\n",
              percentile(vectorize, 0.5), percentile(vectorize, 0.95), contours);
  std::printf("  baseline, Zhang-Suen thinning of the whole glyph: p50 %.2f ms p95 %.2f ms (%zu skeleton px)\n",
              percentile(zhangSuen, 0.5), percentile(zhangSuen, 0.95), skeleton);
  return 0;
}
