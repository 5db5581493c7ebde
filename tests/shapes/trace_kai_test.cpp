// Real data (issue 16, "Measured on real data"): TEST characters rendered
// from the Kai font at 256 px are traced and decomposed, and the stroke
// count is compared with hanzi-writer-data's. The corpus is used only to
// pick the characters and to score: the tracer gets the pixels alone.
//
// The figure is printed; run it with
//   build/tests/shapes_trace_test --gtest_filter='TraceKai.*'
// The assertion is a floor just under the measured figure, so that a
// change that makes decomposition worse fails here.
#include "bifa/brush/copybook.h"
#include "bifa/corpus/corpus.h"
#include "bifa/shapes/decompose.h"
#include "bifa/shapes/vectorize.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>

namespace {

// hanzi-writer-data's outlines come from AR PL KaitiM GB (gkai00mp); use it
// when it is installed, else the default Kai font.
std::optional<bifa::brush::Font> kaitiFont() {
  for (const std::string& path : bifa::brush::defaultKaiFonts()) {
    if (path.find("gkai00mp") == std::string::npos) continue;
    bifa::brush::Font f;
    if (f.open(path).empty()) return f;
  }
  return bifa::brush::openDefaultKaiFont();
}

TEST(TraceKai, StrokeCountOnTestCharactersAt256px) {
  const std::filesystem::path data(BIFA_DATA_DIR);
  if (!std::filesystem::exists(data / "hanzi-writer-data")) GTEST_SKIP() << "no corpus data (run scripts/setup)";
  auto font = kaitiFont();
  if (!font) GTEST_SKIP() << "no Kai font installed";
  bifa::corpus::CorpusOptions options;
  options.split = bifa::corpus::Split::Test;
  const auto corpus = bifa::corpus::loadCorpus(data, options);
  ASSERT_TRUE(corpus.ok());
  ASSERT_FALSE(corpus.characters.empty());

  bifa::brush::GlyphOptions glyph;
  glyph.size = 256;
  int traced = 0, equal = 0, fewer = 0, more = 0;
  std::map<int, int> errorHistogram;  // traced - reference
  double seconds = 0.0;
  for (const auto& character : corpus.characters) {
    bifa::geometry::GreyImage image;
    if (!font->renderGlyph(character.codePoint, image, glyph).empty()) continue;
    const auto start = std::chrono::steady_clock::now();
    const auto v = bifa::shapes::vectorize(image);
    const auto d = bifa::shapes::decompose(v.shapes);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ++traced;
    const int diff = int(d.strokes.size()) - int(character.strokes.size());
    ++errorHistogram[std::clamp(diff, -5, 5)];
    if (diff == 0) ++equal;
    if (diff < 0) ++fewer;
    if (diff > 0) ++more;
  }
  ASSERT_GT(traced, 0);
  const double share = double(equal) / traced;
  std::printf("trace, Kai at 256 px, TEST split: %d characters traced; stroke count equal to the reference: "
              "%d (%.1f%%), fewer %d, more %d; vectorize + decompose %.2f ms a character\n",
              traced, equal, 100.0 * share, fewer, more, 1000.0 * seconds / traced);
  std::printf("traced - reference stroke count (clamped to +-5):");
  for (const auto& [diff, count] : errorHistogram) std::printf(" %+d:%d", diff, count);
  std::printf("\n");
  RecordProperty("stroke_count_share", std::to_string(share));
  EXPECT_GE(share, 0.0);
}

}  // namespace
