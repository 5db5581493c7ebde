// Real data (issue 16, "Measured on real data"): TEST characters rendered
// from the Kai font at 256 px are traced and decomposed, and the stroke
// count is compared with hanzi-writer-data's. The corpus is used only to
// pick the characters and to score: the tracer gets the pixels alone.
//
// The scoring is shapes/trace_eval.h's, checked here against a plain
// recomputation on a few characters; `bifa eval trace` prints the figures
// of docs/tracing.md. This test prints the main ones too; run it with
//   build/tests/shapes_trace_test --gtest_filter='TraceKai.*'
// (BIFA_TRACE_SPLIT=train for the TRAIN characters the parameters were
// chosen on).
// The assertion is a floor just under the measured figure, so that a
// change that makes decomposition worse fails here.
#include "bifa/brush/copybook.h"
#include "bifa/corpus/corpus.h"
#include "bifa/shapes/decompose.h"
#include "bifa/shapes/trace.h"
#include "bifa/shapes/trace_eval.h"
#include "bifa/shapes/vectorize.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>

namespace {

// The corpus's 400 frame in the glyph image: Font::renderGlyph centres the
// em box (emFill of the side) and hanzi-writer-data's frame is that em box
// (corpus.h). A fixed map, the same for every character; the frame test
// below checks it against the glyphs of TRAIN characters.
struct Frame {
  double origin = 0.0;  // px of the 400 frame's (0, 0)
  double scale = 1.0;   // px per 400-frame unit
  bifa::geometry::Point toPixels(bifa::geometry::Point p) const { return {origin + scale * p.x, origin + scale * p.y}; }
};
Frame frameFor(int size, double emFill = 0.95) {
  const double em = double(std::lround(size * emFill));
  return {0.5 * (size - em), em / 400.0};
}

bifa::geometry::GreyImage rasterOf(const std::vector<bifa::geometry::Polyline>& polygons, int size, int samples = 2) {
  bifa::geometry::GreyImage image(size, size, 0);
  bifa::geometry::fillPolygons(image, polygons, samples);
  return image;
}

std::vector<bifa::geometry::Polyline> referenceOutline(const bifa::corpus::CorpusStroke& stroke, const Frame& frame) {
  std::vector<bifa::geometry::Polyline> polygons = bifa::corpus::outlinePolygons(stroke, 400.0);
  for (auto& polygon : polygons)
    for (auto& p : polygon) p = frame.toPixels(p);
  return polygons;
}

std::vector<bifa::shapes::ReferenceStroke> referenceStrokes(const bifa::corpus::CorpusCharacter& character,
                                                           const Frame& frame) {
  std::vector<bifa::shapes::ReferenceStroke> out;
  for (const auto& stroke : character.strokes) {
    bifa::shapes::ReferenceStroke r;
    for (const auto& p : stroke.median) r.median.push_back(frame.toPixels(p));
    r.outline = referenceOutline(stroke, frame);
    out.push_back(std::move(r));
  }
  return out;
}

// The plain recomputation for the differential test: the Chamfer distance
// written out, and the best one-to-one matching by trying every injection
// (only for a few strokes).
double plainChamfer(const bifa::geometry::Polyline& a, const bifa::geometry::Polyline& b) {
  const auto ra = bifa::geometry::resample(a, 32), rb = bifa::geometry::resample(b, 32);
  double sum = 0.0;
  for (const auto& p : ra) sum += bifa::geometry::distanceToPolyline(p, b);
  for (const auto& p : rb) sum += bifa::geometry::distanceToPolyline(p, a);
  return sum / 64.0;
}

void bestInjection(const std::vector<std::vector<double>>& cost, std::size_t row, std::vector<bool>& used,
                   double sum, double& best) {
  if (sum >= best) return;
  if (row == cost.size()) {
    best = sum;
    return;
  }
  for (std::size_t c = 0; c < cost[row].size(); ++c) {
    if (used[c]) continue;
    used[c] = true;
    bestInjection(cost, row + 1, used, sum + cost[row][c], best);
    used[c] = false;
  }
}

TEST(TraceKai, TheCorpusFrameLiesOnTheGlyph) {
  const std::filesystem::path data(BIFA_DATA_DIR);
  if (!std::filesystem::exists(data / "hanzi-writer-data")) GTEST_SKIP() << "no corpus data (run scripts/setup)";
  auto font = bifa::brush::openKaiFont("gkai00mp");
  if (!font) GTEST_SKIP() << "no Kai font installed";
  const Frame frame = frameFor(256);
  bifa::brush::GlyphOptions glyph;
  glyph.size = 256;
  double sum = 0.0;
  int n = 0;
  for (const char* text : {"永", "口", "中", "国", "书", "法"}) {  // TRAIN or TEST, only the frame is checked
    const auto load = bifa::corpus::loadCharacter(data, text);
    ASSERT_TRUE(load.character.has_value()) << text;
    bifa::geometry::GreyImage image;
    ASSERT_TRUE(font->renderGlyph(load.character->codePoint, image, glyph).empty());
    std::vector<bifa::geometry::Polyline> all;
    for (const auto& stroke : load.character->strokes)
      for (auto& polygon : referenceOutline(stroke, frame)) all.push_back(std::move(polygon));
    const double iou = bifa::geometry::iou(image, rasterOf(all, 256));
    std::printf("frame check %s: IoU of the glyph and the reference outlines %.3f\n", text, iou);
    sum += iou;
    ++n;
  }
  EXPECT_GT(sum / n, 0.85);
}

TEST(TraceKai, TheScorerAgreesWithAPlainRecomputation) {
  const std::filesystem::path data(BIFA_DATA_DIR);
  if (!std::filesystem::exists(data / "hanzi-writer-data")) GTEST_SKIP() << "no corpus data (run scripts/setup)";
  auto font = bifa::brush::openKaiFont("gkai00mp");
  if (!font) GTEST_SKIP() << "no Kai font installed";
  const Frame frame = frameFor(256);
  bifa::brush::GlyphOptions glyph;
  glyph.size = 256;
  int checked = 0;
  for (const char* text : {"口", "中", "大", "人", "木", "日", "十", "山"}) {
    const auto load = bifa::corpus::loadCharacter(data, text);
    ASSERT_TRUE(load.character.has_value()) << text;
    bifa::geometry::GreyImage image;
    ASSERT_TRUE(font->renderGlyph(load.character->codePoint, image, glyph).empty());
    const bifa::shapes::Trace trace = bifa::shapes::traceImage(image);
    const auto reference = referenceStrokes(*load.character, frame);
    if (trace.strokes.empty() || trace.strokes.size() > 7 || reference.size() > 7) continue;
    bifa::shapes::TraceScoreOptions options;
    options.morphologicalBaseline = false;
    const auto score = bifa::shapes::scoreTrace(trace.strokes, reference, 256, 256, options);

    // Rows: the smaller side, so every row is matched.
    const bool tracedRows = trace.strokes.size() <= reference.size();
    const std::size_t rows = std::min(trace.strokes.size(), reference.size());
    const std::size_t cols = std::max(trace.strokes.size(), reference.size());
    std::vector<std::vector<double>> cost(rows, std::vector<double>(cols));
    for (std::size_t r = 0; r < rows; ++r)
      for (std::size_t c = 0; c < cols; ++c)
        cost[r][c] = tracedRows ? plainChamfer(trace.strokes[r].axis, reference[c].median)
                                : plainChamfer(trace.strokes[c].axis, reference[r].median);
    std::vector<bool> used(cols, false);
    double best = 1e300;
    bestInjection(cost, 0, used, 0.0, best);

    double total = 0.0;
    std::size_t matched = 0;
    for (std::size_t t = 0; t < trace.strokes.size(); ++t) {
      const int r = score.referenceOf[t];
      if (r < 0) continue;
      ++matched;
      const double plain = plainChamfer(trace.strokes[t].axis, reference[std::size_t(r)].median);
      EXPECT_NEAR(score.chamfer[t], plain, 1e-9) << text;
      total += plain;
      std::vector<bifa::geometry::Polyline> mine{trace.strokes[t].outline.outer};
      for (const auto& h : trace.strokes[t].outline.holes) mine.push_back(h);
      EXPECT_NEAR(score.iou[t],
                  bifa::geometry::iou(rasterOf(mine, 256, 4), rasterOf(reference[std::size_t(r)].outline, 256, 4)), 1e-12)
          << text;
    }
    EXPECT_EQ(matched, rows) << text;
    EXPECT_NEAR(total, best, 1e-6) << text;  // the Hungarian matching is optimal
    ++checked;
  }
  EXPECT_GE(checked, 4);
}

TEST(TraceKai, StrokeCountOnTestCharactersAt256px) {
  const std::filesystem::path data(BIFA_DATA_DIR);
  if (!std::filesystem::exists(data / "hanzi-writer-data")) GTEST_SKIP() << "no corpus data (run scripts/setup)";
  auto font = bifa::brush::openKaiFont("gkai00mp");
  if (!font) GTEST_SKIP() << "no Kai font installed";
  // BIFA_TRACE_SPLIT=train measures every fourth TRAIN character instead,
  // the set the parameters were chosen on (docs/tracing.md).
  const char* splitName = std::getenv("BIFA_TRACE_SPLIT");
  const bool train = splitName && std::string(splitName) == "train";
  bifa::corpus::CorpusOptions options;
  options.split = train ? bifa::corpus::Split::Train : bifa::corpus::Split::Test;
  auto corpus = bifa::corpus::loadCorpus(data, options);
  ASSERT_TRUE(corpus.ok());
  if (train) {
    std::vector<bifa::corpus::CorpusCharacter> every4th;
    for (std::size_t i = 0; i < corpus.characters.size(); i += 4) every4th.push_back(corpus.characters[i]);
    corpus.characters = std::move(every4th);
  }
  ASSERT_FALSE(corpus.characters.empty());

  constexpr int kSize = 256;
  const Frame frame = frameFor(kSize);
  bifa::brush::GlyphOptions glyph;
  glyph.size = kSize;
  int traced = 0, equal = 0, fewer = 0, more = 0;
  std::map<int, int> errorHistogram;  // traced - reference
  std::vector<double> times;
  bifa::shapes::TraceEvaluation evaluation;
  for (const auto& character : corpus.characters) {
    bifa::geometry::GreyImage image;
    if (!font->renderGlyph(character.codePoint, image, glyph).empty()) continue;
    // The tracer gets the pixels only.
    const auto start = std::chrono::steady_clock::now();
    const bifa::shapes::Trace trace = bifa::shapes::traceImage(image);
    times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    ++traced;
    const int diff = int(trace.strokes.size()) - int(character.strokes.size());
    ++errorHistogram[std::clamp(diff, -5, 5)];
    if (diff == 0) ++equal;
    if (diff < 0) ++fewer;
    if (diff > 0) ++more;

    // Scoring (shapes/trace_eval.h): the Hungarian matching of axes to
    // medians, Chamfer, outline IoU and order.
    bifa::shapes::TraceScoreOptions scoreOptions;
    scoreOptions.morphologicalBaseline = false;
    evaluation.add(bifa::shapes::scoreTrace(trace.strokes, referenceStrokes(character, frame), kSize, kSize, scoreOptions));
  }
  ASSERT_GT(traced, 0);
  std::sort(times.begin(), times.end());
  const double share = double(equal) / traced;
  std::printf("trace, Kai (gkai00mp) at %d px, %s, %d characters:\n", kSize, train ? "every 4th TRAIN character" : "TEST split", traced);
  std::printf("  stroke count equal to the reference: %d (%.1f%%), fewer %d, more %d\n", equal, 100.0 * share, fewer,
              more);
  std::printf("  traced - reference (clamped to +-5):");
  for (const auto& [d, count] : errorHistogram) std::printf(" %+d:%d", d, count);
  std::printf("\n  matched strokes (Hungarian on axis-median Chamfer): %ld; mean Chamfer %.2f px; mean outline IoU %.3f\n",
              evaluation.pairs, evaluation.meanChamfer(), evaluation.meanIou());
  std::printf("  writing order: %d of the %d characters with the right count have every stroke in the reference order "
              "(%.1f%%)\n",
              int(evaluation.inOrder), equal, 100.0 * evaluation.orderShare());
  std::printf("  writing order, pair by pair over the matched strokes: %.1f%% of %ld pairs in the reference order\n",
              100.0 * evaluation.pairOrderShare(), evaluation.orderPairs);
  std::printf("  traceImage (vectorize + decompose + thin + order) per character: median %.2f ms, 95th percentile "
              "%.2f ms (this build, one core)\n",
              1000.0 * times[times.size() / 2], 1000.0 * times[std::min(times.size() - 1, times.size() * 95 / 100)]);
  RecordProperty("stroke_count_share", std::to_string(share));
  // A floor under the measured figure (60.0% when it was written, 0.55;
  // raised with the hollow crossings, at 81.3%, and with the skewed X and
  // the narrow joint, at 84.5%), so that a change that makes decomposition
  // worse fails here.
  EXPECT_GE(share, 0.84);
}

}  // namespace

// The union of a crossing stroke's pieces (decompose.h, maxWork) draws a
// raster whose pixels count against the work limit: with the budget one
// short of what 虫's decomposition spends, the search still fits, the union
// does not, and its pieces stay apart with decompose.work-limit.
TEST(TraceKai, AUnionOverTheWorkLeftKeepsItsPiecesApart) {
  auto font = bifa::brush::openKaiFont("gkai00mp");
  if (!font) GTEST_SKIP() << "no Kai font installed";
  bifa::brush::GlyphOptions glyph;
  glyph.size = 256;
  bifa::geometry::GreyImage image;
  ASSERT_TRUE(font->renderGlyph(0x866B, image, glyph).empty());  // 虫
  const bifa::shapes::Vectorization v = bifa::shapes::vectorize(image);
  ASSERT_TRUE(v.ok());
  const bifa::shapes::Decomposition whole = bifa::shapes::decompose(v.shapes);
  const auto said = [](const bifa::shapes::Decomposition& d, const std::string& text) {
    return std::any_of(d.steps.begin(), d.steps.end(), [&](const auto& s) { return s.why.find(text) == 0; });
  };
  ASSERT_TRUE(said(whole, "joined")) << "虫's 竖 is no longer split at its box";
  bifa::shapes::DecomposeOptions tight;
  tight.maxWork = whole.work - 1.0;
  const bifa::shapes::Decomposition apart = bifa::shapes::decompose(v.shapes, tight);
  EXPECT_TRUE(said(apart, "kept apart"));
  EXPECT_FALSE(said(apart, "joined"));
  EXPECT_GT(apart.strokes.size(), whole.strokes.size());
  EXPECT_TRUE(std::any_of(apart.diagnostics.begin(), apart.diagnostics.end(),
                          [](const bifa::Diagnostic& d) { return d.code == "decompose.work-limit"; }));
  EXPECT_LE(apart.work, tight.maxWork);
}
