// Component profiles, similarity and the data-driven stylizer (seed 001
// §3.6, §4.4, §3.7): synthetic characters whose best matches are known, the
// Hungarian assignment against brute force, bad input, determinism, and a
// golden stylization of two TEST characters with a TRAIN library.
#include "bifa/corpus/corpus.h"
#include "bifa/geometry/raster.h"
#include "bifa/shapes/components.h"
#include "bifa/shapes/stylize.h"
#include "bifa/shapes/trace_eval.h"

#include <gtest/gtest.h>
#include <map>
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <random>

namespace {

using namespace bifa;
using geometry::Point;
using geometry::Polyline;

Polyline line(Point a, Point b, int steps = 20) {
  Polyline l;
  for (int i = 0; i <= steps; ++i) l.push_back(a + (b - a) * (double(i) / steps));
  return l;
}

// A bar of half width `hw` around the straight axis a -> b: the axis and its outline.
shapes::SampleStroke bar(Point a, Point b, double hw) {
  const Point d = glm::normalize(b - a), n{-d.y, d.x};
  shapes::SampleStroke s;
  s.axis = line(a, b);
  for (int i = 0; i <= 10; ++i) s.outline.push_back(a + (b - a) * (i / 10.0) + n * hw);
  for (int i = 10; i >= 0; --i) s.outline.push_back(a + (b - a) * (i / 10.0) - n * hw);
  return s;
}

double bruteForce(const std::vector<std::vector<double>>& c, int rows, int cols, double penalty) {
  // Every injection of the smaller side into the larger.
  const bool flip = rows > cols;
  const int small = std::min(rows, cols), large = std::max(rows, cols);
  std::vector<int> perm(static_cast<std::size_t>(large));
  std::iota(perm.begin(), perm.end(), 0);
  double best = std::numeric_limits<double>::infinity();
  do {
    double sum = penalty * (large - small);
    for (int i = 0; i < small; ++i)
      sum += flip ? c[std::size_t(perm[std::size_t(i)])][std::size_t(i)] : c[std::size_t(i)][std::size_t(perm[std::size_t(i)])];
    best = std::min(best, sum);
  } while (std::next_permutation(perm.begin(), perm.end()));
  return best;
}

}  // namespace

TEST(Similarity, HungarianAssignmentCostEqualsBruteForceOnSmallMatrices) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(0.0, 10.0);
  int cases = 0;
  for (int rows = 0; rows <= 6; ++rows)
    for (int cols = 0; cols <= 6; ++cols)
      for (int rep = 0; rep < 20; ++rep) {
        std::vector<std::vector<double>> c(static_cast<std::size_t>(rows), std::vector<double>(static_cast<std::size_t>(cols)));
        for (auto& r : c)
          for (double& v : r) v = std::floor(u(rng) * 4) / 4;  // ties on purpose
        const double penalty = 1.5;
        if (rows == 0 || cols == 0) {
          EXPECT_DOUBLE_EQ(shapes::assignmentCost(c, rows, cols, penalty), penalty * std::max(rows, cols));
          continue;
        }
        EXPECT_NEAR(shapes::assignmentCost(c, rows, cols, penalty), bruteForce(c, rows, cols, penalty), 1e-9)
            << rows << "x" << cols << " rep " << rep;
        ++cases;
      }
  EXPECT_EQ(cases, 36 * 20);
  // A known one: the diagonal is not the optimum.
  EXPECT_DOUBLE_EQ(shapes::assignmentCost({{4, 1, 3}, {2, 0, 5}, {3, 2, 2}}, 3, 3, 0), 5.0);
}

TEST(Similarity, IntersectionWeightIsABellPeakingAtTheMiddle) {
  EXPECT_NEAR(shapes::intersectionWeight(0.5), 1.0, 0.01);
  EXPECT_NEAR(shapes::intersectionWeight(0.2), shapes::intersectionWeight(0.8), 1e-12);
  EXPECT_LT(shapes::intersectionWeight(0.0), shapes::intersectionWeight(0.25));
  EXPECT_LT(shapes::intersectionWeight(2.0), 0.02);  // 1.5 beyond the peak
  EXPECT_LT(shapes::intersectionWeight(-1.0), 0.02);
}

TEST(Components, ACrossATeeADotAndAHookAreProfiledAsTheSeedDefines) {
  // 0: a horizontal; 1: a vertical crossing it in the middle; 2: a vertical
  // stopping 8 px short of 0's end zone (a T, found by the extension);
  // 3 and 4: two dots far away; 5: a vertical with a hook at its end.
  const std::vector<Polyline> curves{
      line({100, 100}, {300, 100}), line({200, 20}, {200, 180}), line({260, 108}, {260, 200}),
      line({40, 300}, {52, 312}, 4), line({80, 300}, {92, 312}, 4),
      [] {
        Polyline h = line({340, 200}, {340, 360});
        h.push_back({325, 345});
        return h;
      }()};
  const shapes::ComponentAnalysis a = shapes::analyzeComponents(curves);
  ASSERT_TRUE(a.diagnostics.empty());
  const auto& p = a.profiles;
  ASSERT_EQ(p[0].intersects.size(), 2u);
  EXPECT_NEAR(p[0].intersects[0].a, 0.5, 1e-9);
  EXPECT_NEAR(p[0].intersects[0].b, 0.5, 1e-9);
  EXPECT_NEAR(p[0].intersects[0].angle, std::numbers::pi / 2, 1e-9);
  EXPECT_EQ(p[0].intersects[0].other, 1);
  EXPECT_EQ(p[0].intersects[1].other, 2);
  EXPECT_NEAR(p[0].intersects[1].a, 0.8, 1e-9);
  EXPECT_LT(p[2].intersects[0].a, 0.0);  // out of the polyline itself
  EXPECT_EQ(p[0].group, p[1].group);
  EXPECT_EQ(p[0].group, p[2].group);
  EXPECT_NE(p[3].group, p[0].group);
  EXPECT_NE(p[3].group, p[4].group);
  EXPECT_EQ(a.groups, 4);
  EXPECT_TRUE(p[3].dot);
  EXPECT_FALSE(p[0].dot);
  ASSERT_EQ(p[3].otherDots.size(), 1u);
  EXPECT_EQ(p[3].otherDots[0].other, 4);
  EXPECT_NEAR(p[3].otherDots[0].offset.x, 0.1, 1e-9);  // 40 px of 400
  EXPECT_TRUE(p[5].hook[1]);
  EXPECT_FALSE(p[5].hook[0]);
  EXPECT_FALSE(p[0].hook[1]);
  EXPECT_TRUE(p[3].join[1] == false && p[0].join[0] == false);
  EXPECT_NEAR(p[0].bound.width(), 0.5, 1e-9);
  EXPECT_NEAR(p[0].length, 0.5, 1e-9);
}

TEST(Components, EndsThatMeetJoin) {
  const shapes::ComponentAnalysis a =
      shapes::analyzeComponents({line({100, 100}, {200, 100}), line({205, 104}, {205, 250}), line({50, 300}, {150, 300})});
  EXPECT_TRUE(a.profiles[0].join[1]);
  EXPECT_FALSE(a.profiles[0].join[0]);
  EXPECT_TRUE(a.profiles[1].join[0]);
  EXPECT_FALSE(a.profiles[2].join[0] || a.profiles[2].join[1]);
}

TEST(Components, ADegenerateCurveIsAnErrorAndTheOthersAreStillProfiled) {
  const shapes::ComponentAnalysis a =
      shapes::analyzeComponents({line({100, 100}, {300, 100}), Polyline{{5, 5}, {5, 5}},
                                 Polyline{{1, std::nan("")}, {2, 2}}, line({200, 20}, {200, 180})});
  ASSERT_EQ(a.diagnostics.size(), 2u);
  EXPECT_EQ(a.diagnostics[0].code, "shapes.degenerate-curve");
  EXPECT_EQ(a.diagnostics[0].where.path, "curves[1]");
  EXPECT_EQ(a.diagnostics[1].code, "shapes.non-finite");
  EXPECT_FALSE(a.profiles[1].valid);
  EXPECT_TRUE(a.profiles[3].valid);
  EXPECT_EQ(a.profiles[0].intersects.size(), 1u);
  EXPECT_TRUE(std::isinf(shapes::componentDistance(a.profiles[0], a.profiles[1]).total));
}

TEST(Similarity, AProfileIsNearestItselfAndTermsGrowWithDifference) {
  const shapes::ComponentAnalysis a = shapes::analyzeComponents(
      {line({100, 100}, {300, 100}), line({200, 20}, {200, 180}), line({100, 300}, {300, 300})});
  const auto& p = a.profiles;
  EXPECT_DOUBLE_EQ(shapes::componentDistance(p[0], p[0]).total, 0.0);
  const shapes::Similarity crossed = shapes::componentDistance(p[0], p[2]);  // same shape, not crossed
  EXPECT_GT(crossed.intersects, 0.0);
  EXPECT_DOUBLE_EQ(crossed.bound, 0.0);
  const shapes::Similarity turned = shapes::componentDistance(p[0], p[1]);
  EXPECT_GT(turned.correspondence, 0.0);
  EXPECT_GT(turned.bound, 0.0);
}

namespace {

// A library of three synthetic characters: a cross (十), two horizontals
// (二) and a vertical beside a short horizontal (卜-like), all bars, each
// character with its own width so the one transferred is visible.
shapes::StylizeLibrary syntheticLibrary() {
  std::vector<shapes::LibraryCharacter> chars;
  chars.push_back({"cross", {bar({100, 200}, {300, 200}, 6), bar({200, 80}, {200, 320}, 6)}});
  chars.push_back({"two", {bar({120, 140}, {280, 140}, 12), bar({100, 280}, {300, 280}, 12)}});
  chars.push_back({"beside", {bar({200, 80}, {200, 320}, 18), bar({220, 200}, {280, 200}, 18)}});
  shapes::LibraryBuild b = shapes::buildLibrary(chars);
  EXPECT_TRUE(b.diagnostics.empty());
  return std::move(b.library);
}

}  // namespace

TEST(Stylize, EachCurveTakesTheLibraryStrokeThatMatchesItsShapeAndContext) {
  const shapes::StylizeLibrary lib = syntheticLibrary();
  ASSERT_EQ(lib.usable, 6u);
  // A slightly moved and shrunk cross: both strokes should come from "cross".
  const shapes::Stylized s = shapes::stylizeCharacter(lib, {line({110, 205}, {290, 195}), line({198, 90}, {203, 310})});
  ASSERT_TRUE(s.ok());
  ASSERT_EQ(s.strokes.size(), 2u);
  EXPECT_EQ(s.strokes[0].entry, 0);
  EXPECT_EQ(s.strokes[1].entry, 1);
  EXPECT_FALSE(s.strokes[0].fallback);
  EXPECT_LE(s.strokes[0].candidates.size(), 5u);
  // Two horizontals, not crossed: the strokes of "two".
  const shapes::Stylized t = shapes::stylizeCharacter(lib, {line({110, 150}, {290, 150}), line({100, 290}, {300, 290})});
  EXPECT_EQ(t.strokes[0].entry, 2);
  EXPECT_EQ(t.strokes[1].entry, 3);
  // The transferred outline is the sample's width (half width 12) around the new curve.
  geometry::GreyImage img(400, 400);
  geometry::fillPolygons(img, t.strokes[0].outline);
  EXPECT_GT(img.at(200, 150 + 10), 128);
  EXPECT_LT(img.at(200, 150 + 16), 128);
}

TEST(Stylize, PromotionPrefersCandidatesThatAreNeighboursInBothGraphs) {
  // Two library characters with the same vertical: in "tee" it crosses a
  // horizontal, in "lone" it stands alone, and the lone one is a shade closer
  // in shape to the query's vertical. The query's vertical crosses a
  // horizontal, whose best candidate is tee's horizontal: promotion gives
  // the vertical tee's vertical even with the intersection terms off.
  std::vector<shapes::LibraryCharacter> chars;
  chars.push_back({"lone", {bar({200, 81}, {200, 319}, 8)}});                                   // 238 long
  chars.push_back({"tee", {bar({100, 100}, {300, 100}, 8), bar({200, 79}, {200, 321.5}, 8)}});  // 242.5
  const shapes::StylizeLibrary lib = shapes::buildLibrary(chars).library;
  shapes::StylizeOptions o;
  o.weights.intersects = o.weights.unmatchedIntersect = 0;
  const std::vector<Polyline> q{line({100, 100}, {300, 100}), line({200, 80}, {200, 320})};
  o.promotionGain = 0;
  EXPECT_EQ(shapes::stylizeCharacter(lib, q, o).strokes[1].entry, 0);
  o.promotionGain = 0.5;
  const shapes::Stylized s = shapes::stylizeCharacter(lib, q, o);
  EXPECT_EQ(s.strokes[1].entry, 2);
  EXPECT_TRUE(s.strokes[1].promoted);
  EXPECT_EQ(s.strokes[0].entry, 1);
}

TEST(Stylize, BadInputGetsADiagnosticOrTheDocumentedFallback) {
  const shapes::StylizeLibrary lib = syntheticLibrary();
  // A 2-point trajectory is a straight stroke; a 10,000-point one is fine.
  Polyline wiggle;
  for (int i = 0; i < 10000; ++i) wiggle.push_back({100 + 0.02 * i, 300 + 3 * std::sin(i * 0.01)});
  const shapes::Stylized s =
      shapes::stylizeCharacter(lib, {Polyline{{100, 100}, {300, 100}}, wiggle, Polyline{{7, 7}}, Polyline{}});
  ASSERT_EQ(s.strokes.size(), 4u);
  EXPECT_GE(s.strokes[0].entry, 0);
  EXPECT_GE(s.strokes[1].entry, 0);
  for (const Polyline& ring : s.strokes[1].outline)
    for (const Point& p : ring) EXPECT_TRUE(std::isfinite(p.x) && std::isfinite(p.y));
  EXPECT_TRUE(s.strokes[2].outline.empty());
  EXPECT_TRUE(s.strokes[3].outline.empty());
  ASSERT_EQ(s.diagnostics.size(), 2u);
  EXPECT_EQ(s.diagnostics[0].code, "shapes.degenerate-curve");
  EXPECT_EQ(s.diagnostics[0].where.path, "strokes[2]");
  EXPECT_FALSE(s.ok());

  // An empty library (or one no candidate of which transfers): the round pen.
  const shapes::StylizeLibrary empty = shapes::buildLibrary({}).library;
  const shapes::Stylized f = shapes::stylizeCharacter(empty, {line({100, 100}, {300, 100}), wiggle});
  ASSERT_EQ(f.diagnostics.size(), 2u);
  EXPECT_EQ(f.diagnostics[0].code, "shapes.stylize-fallback");
  EXPECT_EQ(f.diagnostics[0].severity, Severity::Warning);
  EXPECT_TRUE(f.ok());
  EXPECT_TRUE(f.strokes[0].fallback);
  geometry::GreyImage img(400, 400);
  geometry::fillPolygons(img, f.strokes[0].outline);
  EXPECT_GT(img.at(200, 100), 128);
  EXPECT_GT(img.at(200, 110), 128);  // half of 0.055 · 400 = 11 px
  EXPECT_LT(img.at(200, 113), 128);
  EXPECT_LE(f.strokes[1].outline.size(), 512u * 2);

  // A library of unusable strokes only: nothing to transfer, the round pen.
  shapes::LibraryCharacter broken{"broken", {{Polyline{{0, 0}, {1, 0}}, line({100, 100}, {300, 100})}}};
  const shapes::LibraryBuild b = shapes::buildLibrary({broken});
  ASSERT_EQ(b.diagnostics.size(), 1u);
  EXPECT_EQ(b.diagnostics[0].code, "shapes.library-unusable");
  EXPECT_TRUE(shapes::stylizeCharacter(b.library, {line({100, 100}, {300, 100})}).strokes[0].fallback);
}

TEST(Stylize, TheShortlistFindsWhatTheFullSearchFinds) {
  const shapes::StylizeLibrary lib = syntheticLibrary();
  shapes::StylizeOptions all;
  all.shortlist = 0;
  shapes::StylizeOptions few;
  few.shortlist = 2;
  const std::vector<Polyline> q{line({110, 205}, {290, 195}), line({198, 90}, {203, 310})};
  EXPECT_EQ(shapes::stylizeCharacter(lib, q, all).strokes[0].entry, shapes::stylizeCharacter(lib, q, few).strokes[0].entry);
}

namespace {

struct CorpusFixture {
  corpus::CorpusLoad train, test;
};

const CorpusFixture& corpusData() {
  static const CorpusFixture data = [] {
    CorpusFixture f;
    corpus::CorpusOptions o;
    o.split = corpus::Split::Train;
    f.train = corpus::loadCorpus(BIFA_DATA_DIR, o);
    o.split = corpus::Split::Test;
    f.test = corpus::loadCorpus(BIFA_DATA_DIR, o);
    return f;
  }();
  return data;
}

// The library strokes chosen for 水 and 我 (TEST: code point mod 5 == 0).
const char* const kGoldenShui = "副:11 褚:2 呢:7 汞:7";
const char* const kGoldenWo = "乔:1 娥:5 娥:6 拉:3 戟:10 践:11 瘦:1";

shapes::LibraryCharacter libraryCharacter(const corpus::CorpusCharacter& ch) {
  shapes::LibraryCharacter out{ch.text, {}};
  for (const corpus::CorpusStroke& s : ch.strokes) {
    const std::vector<Polyline> polys = corpus::outlinePolygons(s, 400.0);
    out.strokes.push_back({polys.size() == 1 ? polys[0] : Polyline{}, s.median});
  }
  return out;
}

}  // namespace

// Golden: two TEST characters (水, 我) stylized with every 20th TRAIN character as
// the library. The choice of library stroke per input stroke is exact (the
// stylizer is deterministic); the IoU against the reference outlines at
// 256 px has a floor.
TEST(StylizeCorpus, TwoTestCharactersGolden) {
  const CorpusFixture& data = corpusData();
  if (data.train.characters.empty()) GTEST_SKIP() << "no corpus (run scripts/setup)";
  std::vector<shapes::LibraryCharacter> chars;
  for (std::size_t i = 0; i < data.train.characters.size(); i += 20) chars.push_back(libraryCharacter(data.train.characters[i]));
  const shapes::StylizeLibrary lib = shapes::buildLibrary(chars).library;
  const std::map<std::string, std::string> golden{{"水", kGoldenShui}, {"我", kGoldenWo}};
  for (const auto& [text, expected] : golden) {
    const auto it = std::find_if(data.test.characters.begin(), data.test.characters.end(),
                                 [&](const corpus::CorpusCharacter& c) { return c.text == text; });
    ASSERT_NE(it, data.test.characters.end()) << text;
    std::vector<Polyline> curves;
    for (const corpus::CorpusStroke& s : it->strokes) curves.push_back(s.median);
    const shapes::Stylized a = shapes::stylizeCharacter(lib, curves), b = shapes::stylizeCharacter(lib, curves);
    ASSERT_TRUE(a.ok()) << text;
    std::string chosen;
    std::vector<Polyline> mine, reference;
    for (std::size_t k = 0; k < a.strokes.size(); ++k) {
      const shapes::LibraryEntry& e = lib.entries[std::size_t(a.strokes[k].entry)];
      chosen += (k ? " " : "") + lib.labels[std::size_t(e.character)] + ":" + std::to_string(e.stroke + 1);
      EXPECT_EQ(a.strokes[k].outline, b.strokes[k].outline);  // deterministic
      for (Polyline p : a.strokes[k].outline) {
        for (Point& q : p) q *= 0.64;
        mine.push_back(std::move(p));
      }
      for (const Polyline& p : corpus::outlinePolygons(it->strokes[k], 256.0)) reference.push_back(p);
    }
    EXPECT_EQ(chosen, expected) << text;
    geometry::GreyImage m(256, 256), r(256, 256);
    geometry::fillPolygons(m, mine);
    geometry::fillPolygons(r, reference);
    std::printf("%s: %s  IoU %.4f\n", text.c_str(), chosen.c_str(), geometry::iou(m, r));
    EXPECT_GT(geometry::iou(m, r), 0.75) << text;
  }
}
