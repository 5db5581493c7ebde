// Real data (issue 16, "Measured on real data"): TEST characters rendered
// from the Kai font at 256 px are traced and decomposed, and the stroke
// count is compared with hanzi-writer-data's. The corpus is used only to
// pick the characters and to score: the tracer gets the pixels alone.
//
// The figures are printed; run it with
//   build/tests/shapes_trace_test --gtest_filter='TraceKai.*'
// (BIFA_TRACE_SPLIT=train for the TRAIN characters the parameters were
// chosen on).
// The assertion is a floor just under the measured figure, so that a
// change that makes decomposition worse fails here.
#include "bifa/brush/copybook.h"
#include "bifa/corpus/corpus.h"
#include "bifa/shapes/decompose.h"
#include "bifa/shapes/trace.h"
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

bifa::geometry::GreyImage rasterOf(const std::vector<bifa::geometry::Polyline>& polygons, int size) {
  bifa::geometry::GreyImage image(size, size, 0);
  bifa::geometry::fillPolygons(image, polygons, 2);
  return image;
}

std::vector<bifa::geometry::Polyline> referenceOutline(const bifa::corpus::CorpusStroke& stroke, const Frame& frame) {
  std::vector<bifa::geometry::Polyline> polygons = bifa::corpus::outlinePolygons(stroke, 400.0);
  for (auto& polygon : polygons)
    for (auto& p : polygon) p = frame.toPixels(p);
  return polygons;
}

// Mean symmetric distance between two polylines, each resampled to 32 points.
double chamfer(const bifa::geometry::Polyline& a, const bifa::geometry::Polyline& b) {
  if (a.size() < 2 || b.size() < 2) return 1e9;
  const auto ra = bifa::geometry::resample(a, 32), rb = bifa::geometry::resample(b, 32);
  double sum = 0.0;
  for (const auto& p : ra) sum += bifa::geometry::distanceToPolyline(p, b);
  for (const auto& p : rb) sum += bifa::geometry::distanceToPolyline(p, a);
  return sum / 64.0;
}

// Optimal assignment (Hungarian method, Kuhn-Munkres with potentials) of
// rows to columns minimising the total cost; cost is rows x cols with
// rows <= cols. Returns the column of each row.
std::vector<int> hungarian(const std::vector<std::vector<double>>& cost) {
  const int n = int(cost.size()), m = n ? int(cost[0].size()) : 0;
  std::vector<double> u(n + 1, 0.0), v(m + 1, 0.0);
  std::vector<int> p(m + 1, 0), way(m + 1, 0);
  for (int i = 1; i <= n; ++i) {
    p[0] = i;
    int j0 = 0;
    std::vector<double> minv(m + 1, 1e18);
    std::vector<bool> used(m + 1, false);
    do {
      used[j0] = true;
      const int i0 = p[j0];
      double delta = 1e18;
      int j1 = 0;
      for (int j = 1; j <= m; ++j) {
        if (used[j]) continue;
        const double cur = cost[i0 - 1][j - 1] - u[i0] - v[j];
        if (cur < minv[j]) {
          minv[j] = cur;
          way[j] = j0;
        }
        if (minv[j] < delta) {
          delta = minv[j];
          j1 = j;
        }
      }
      for (int j = 0; j <= m; ++j) {
        if (used[j]) {
          u[p[j]] += delta;
          v[j] -= delta;
        } else {
          minv[j] -= delta;
        }
      }
      j0 = j1;
    } while (p[j0] != 0);
    do {
      const int j1 = way[j0];
      p[j0] = p[j1];
      j0 = j1;
    } while (j0);
  }
  std::vector<int> column(n, -1);
  for (int j = 1; j <= m; ++j)
    if (p[j] > 0) column[p[j] - 1] = j - 1;
  return column;
}

TEST(TraceKai, HungarianFindsTheCheapestAssignment) {
  const auto c = hungarian({{4, 1, 3}, {2, 0, 5}, {3, 2, 2}});
  EXPECT_EQ(c, (std::vector<int>{1, 0, 2}));
  const auto wide = hungarian({{9, 1, 9, 9}, {9, 9, 9, 2}});
  EXPECT_EQ(wide, (std::vector<int>{1, 3}));
}

TEST(TraceKai, TheCorpusFrameLiesOnTheGlyph) {
  const std::filesystem::path data(BIFA_DATA_DIR);
  if (!std::filesystem::exists(data / "hanzi-writer-data")) GTEST_SKIP() << "no corpus data (run scripts/setup)";
  auto font = kaitiFont();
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

TEST(TraceKai, StrokeCountOnTestCharactersAt256px) {
  const std::filesystem::path data(BIFA_DATA_DIR);
  if (!std::filesystem::exists(data / "hanzi-writer-data")) GTEST_SKIP() << "no corpus data (run scripts/setup)";
  auto font = kaitiFont();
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
  int traced = 0, equal = 0, fewer = 0, more = 0, inOrder = 0;
  std::map<int, int> errorHistogram;  // traced - reference
  std::vector<double> times;
  double chamferSum = 0.0, iouSum = 0.0;
  int pairs = 0;
  long orderPairs = 0, orderPairsRight = 0;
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
    if (trace.strokes.empty()) continue;

    // Scoring: match traced strokes to reference strokes one to one by the
    // Chamfer distance of axis and median (Hungarian), rows the smaller side.
    std::vector<bifa::geometry::Polyline> medians;
    for (const auto& stroke : character.strokes) {
      bifa::geometry::Polyline m;
      for (const auto& p : stroke.median) m.push_back(frame.toPixels(p));
      medians.push_back(std::move(m));
    }
    const bool tracedRows = trace.strokes.size() <= medians.size();
    const std::size_t rows = tracedRows ? trace.strokes.size() : medians.size();
    const std::size_t cols = tracedRows ? medians.size() : trace.strokes.size();
    std::vector<std::vector<double>> cost(rows, std::vector<double>(cols));
    for (std::size_t r = 0; r < rows; ++r)
      for (std::size_t c = 0; c < cols; ++c)
        cost[r][c] = tracedRows ? chamfer(trace.strokes[r].axis, medians[c]) : chamfer(trace.strokes[c].axis, medians[r]);
    const std::vector<int> match = hungarian(cost);
    std::vector<int> refOfTraced(trace.strokes.size(), -1);
    for (std::size_t r = 0; r < rows; ++r) {
      const std::size_t t = tracedRows ? r : std::size_t(match[r]);
      const std::size_t ref = tracedRows ? std::size_t(match[r]) : r;
      refOfTraced[t] = int(ref);
      chamferSum += cost[r][std::size_t(match[r])];
      std::vector<bifa::geometry::Polyline> mine{trace.strokes[t].outline.outer};
      for (const auto& h : trace.strokes[t].outline.holes) mine.push_back(h);
      iouSum += bifa::geometry::iou(rasterOf(mine, kSize), rasterOf(referenceOutline(character.strokes[ref], frame), kSize));
      ++pairs;
    }
    // Writing order: with the counts equal, the matched reference strokes
    // come in the reference order.
    if (diff == 0 && std::is_sorted(refOfTraced.begin(), refOfTraced.end())) ++inOrder;
    // And pair by pair over every matched stroke: the share of pairs that
    // come in the reference's order.
    std::vector<int> refs;
    for (int r : refOfTraced)
      if (r >= 0) refs.push_back(r);
    for (std::size_t x = 0; x < refs.size(); ++x)
      for (std::size_t y = x + 1; y < refs.size(); ++y) {
        ++orderPairs;
        if (refs[x] < refs[y]) ++orderPairsRight;
      }
  }
  ASSERT_GT(traced, 0);
  std::sort(times.begin(), times.end());
  const double share = double(equal) / traced;
  std::printf("trace, Kai (gkai00mp) at %d px, %s, %d characters:\n", kSize, train ? "every 4th TRAIN character" : "TEST split", traced);
  std::printf("  stroke count equal to the reference: %d (%.1f%%), fewer %d, more %d\n", equal, 100.0 * share, fewer,
              more);
  std::printf("  traced - reference (clamped to +-5):");
  for (const auto& [d, count] : errorHistogram) std::printf(" %+d:%d", d, count);
  std::printf("\n  matched strokes (Hungarian on axis-median Chamfer): %d; mean Chamfer %.2f px; mean outline IoU %.3f\n",
              pairs, chamferSum / std::max(pairs, 1), iouSum / std::max(pairs, 1));
  std::printf("  writing order: %d of the %d characters with the right count have every stroke in the reference order "
              "(%.1f%%)\n",
              inOrder, equal, 100.0 * inOrder / std::max(equal, 1));
  std::printf("  writing order, pair by pair over the matched strokes: %.1f%% of %ld pairs in the reference order\n",
              100.0 * double(orderPairsRight) / double(std::max(orderPairs, 1L)), orderPairs);
  std::printf("  traceImage (vectorize + decompose + thin + order) per character: median %.2f ms, 95th percentile "
              "%.2f ms (this build, one core)\n",
              1000.0 * times[times.size() / 2], 1000.0 * times[std::min(times.size() - 1, times.size() * 95 / 100)]);
  RecordProperty("stroke_count_share", std::to_string(share));
  // A floor under the measured figure (60.0% when it was written), so that
  // a change that makes decomposition worse fails here.
  EXPECT_GE(share, 0.55);
}

}  // namespace
