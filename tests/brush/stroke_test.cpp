#include "bifa/brush/render.h"

#include "profile_builders.h"
#include "bifa/brush/stroke.h"
#include "bifa/brush/style_codes.h"
#include "bifa/brush/image_io.h"

#include "synthetic_strokes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <limits>
#include <numbers>

namespace bifa::brush {
namespace {

using testing::range;

using geometry::GreyImage;
using geometry::Point;
using geometry::Polyline;

const std::string kStyles = std::string(BIFA_SOURCE_DIR) + "/styles";
const std::string kData = std::string(BIFA_TEST_DATA) + "/brush";

ProfileSet loadPack(const std::string& name) {
  StylePackParseResult r = loadStylePack(kStyles + "/" + name + "/profiles.json");
  EXPECT_TRUE(r.ok()) << (r.diagnostics.empty() ? "" : format(r.diagnostics.front()));
  return r.pack;
}

bool hasCode(const Diagnostics& ds, std::string_view code) {
  return std::any_of(ds.begin(), ds.end(), [&](const Diagnostic& d) { return d.code == code; });
}

StrokeProfile constantProfile(double major, double minor, double angle = 0.0) {
  StrokeProfile p;
  p.code = "test";
  p.ranges = {range(0, 100, 0, major, minor, angle)};
  return p;
}

GreyImage fast(const Polyline& t, const StrokeProfile& p, const BrushParams& b, int size = 400) {
  RenderOptions o;
  o.width = o.height = size;
  Diagnostics ds;
  GreyImage img(size, size);
  fillNonZero(img, sweepOutline(t, p, b, frameToOutput(o), o.sweep, ds));
  return img;
}

GreyImage stamped(const Polyline& t, const StrokeProfile& p, const BrushParams& b, int size = 400) {
  RenderOptions o;
  o.width = o.height = size;
  Diagnostics ds;
  GreyImage img(size, size);
  stampReference(img, t, p, b, frameToOutput(o), o.sweep, ds);
  return img;
}

std::size_t inkCount(const GreyImage& img) {
  return std::size_t(std::count_if(img.pixels.begin(), img.pixels.end(), [](std::uint8_t v) { return v >= 128; }));
}

// ---- fast fill against the geometry reference fill ------------------------

TEST(FillNonZero, MatchesPointInPolygonReference) {
  // Overlapping, self-intersecting and oppositely wound polygons.
  const std::vector<std::vector<Polyline>> cases = {
      {{{10, 10}, {50, 12}, {40, 50}}},
      {{{5, 5}, {60, 5}, {60, 60}, {5, 60}}, {{20, 20}, {80, 20}, {80, 80}, {20, 80}}},
      {{{10, 30}, {60, 30}, {20, 60}, {35, 5}, {50, 60}}},      // pentagram: non-zero fills the centre
      {{{10, 10}, {60, 10}, {60, 60}, {10, 60}}, {{20, 20}, {20, 50}, {50, 50}, {50, 20}}},  // hole
      {{{-10, -10}, {70.3, 3.7}, {30.1, 90}}},                 // clipped
  };
  for (std::size_t k = 0; k < cases.size(); ++k) {
    GreyImage a(64, 64), b(64, 64);
    fillNonZero(a, cases[k]);
    geometry::fillPolygonsReference(b, cases[k], 4);
    EXPECT_GE(geometry::iou(a, b), 0.97) << "case " << k;
    int worst = 0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) worst = std::max(worst, std::abs(a.pixels[i] - b.pixels[i]));
    EXPECT_LE(worst, 80) << "case " << k;  // 4 sub-rows vs 4x4 samples at edges
  }
}

TEST(FillNonZero, EmptyInputLeavesImageUntouched) {
  GreyImage img(8, 8, 7);
  fillNonZero(img, {});
  fillNonZero(img, {{{1, 1}, {2, 2}}});  // degenerate
  for (auto v : img.pixels) EXPECT_EQ(v, 7);
  GreyImage none;
  fillNonZero(none, {{{0, 0}, {5, 0}, {5, 5}}});
  EXPECT_TRUE(none.pixels.empty());
}

// Differential: the exact-area fill against a plain point-sampled fill
// (geometry::fillPolygonsReference, 16 x 16 samples per pixel, so it is
// within about 1/16 of the true coverage at an edge pixel).
struct FillDiff {
  int worst = 0;          // largest |fast - reference| in grey levels
  double mean = 0.0;      // mean |fast - reference| over all pixels
  int darker = 0;         // largest fast - reference (fast darker)
  double iou = 1.0;
};

FillDiff fillAgainstReference(const std::vector<Polyline>& polys, int size, int samples = 16) {
  GreyImage a(size, size), b(size, size);
  fillNonZero(a, polys);
  geometry::fillPolygonsReference(b, polys, samples);
  FillDiff d;
  double sum = 0.0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) {
    const int e = int(a.pixels[i]) - int(b.pixels[i]);
    d.worst = std::max(d.worst, std::abs(e));
    d.darker = std::max(d.darker, e);
    sum += std::abs(e);
  }
  d.mean = sum / double(a.pixels.size());
  d.iou = geometry::iou(a, b);
  return d;
}

// Deterministic pseudo-random numbers in [0, 1) (no <random> distributions:
// their output differs between standard libraries).
struct Lcg {
  std::uint64_t s;
  double next() {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    return double(s >> 11) * (1.0 / 9007199254740992.0);
  }
};

// A star-shaped polygon around c (simple), radii in [r0, r1), positive
// orientation (angles increasing, y down) unless `reverse`.
Polyline randomStar(Lcg& g, Point c, double r0, double r1, int n, bool reverse = false) {
  Polyline p;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * std::numbers::pi * (i + 0.8 * g.next()) / n, r = r0 + (r1 - r0) * g.next();
    p.push_back(c + r * Point{std::cos(a), std::sin(a)});
  }
  if (reverse) std::reverse(p.begin(), p.end());
  return p;
}

TEST(FillNonZero, ExactAreaAgreesWithSuperSampledReferenceOnSimplePolygons) {
  // Random simple polygons, some reaching past every side of the image; one
  // polygon per fill, so coverage is exact up to the reference's sampling.
  Lcg g{1};
  for (int k = 0; k < 40; ++k) {
    const Point c{48.0 * g.next() - 8.0 + 8.0, 48.0 * g.next()};
    const Polyline p = randomStar(g, c, 3.0 + 10.0 * g.next(), 14.0 + 20.0 * g.next(), 5 + k % 30, k % 3 == 0);
    const FillDiff d = fillAgainstReference({p}, 48);
    EXPECT_LE(d.worst, 18) << "polygon " << k;
    EXPECT_LT(d.mean, 0.6) << "polygon " << k;
  }
}

TEST(FillNonZero, HolesSelfIntersectionsAndOverlappingPieces) {
  Lcg g{7};
  // A hole (oppositely wound inner polygon): filled as one non-zero group.
  {
    const FillDiff d = fillAgainstReference(
        {randomStar(g, {24, 24}, 16, 20, 24), randomStar(g, {24.3, 23.6}, 6, 9, 17, true)}, 48);
    EXPECT_LE(d.worst, 18);
    EXPECT_LT(d.mean, 0.6);
  }
  // Self-intersecting polygons (random vertex order: many crossings): the
  // non-zero interior is exact; only pixels holding crossings of edges can
  // be darker than the union.
  for (int k = 0; k < 10; ++k) {
    Polyline p;
    for (int i = 0; i < 7 + k; ++i) p.push_back({-6.0 + 60.0 * g.next(), -6.0 + 60.0 * g.next()});
    const FillDiff d = fillAgainstReference({p}, 48);
    EXPECT_GE(d.iou, 0.97) << "polygon " << k;
    EXPECT_LT(d.mean, 3.0) << "polygon " << k;
  }
  // Overlapping pieces of one orientation, as the brush emits them (e.g.
  // two footprints sharing an arc, or crossing strokes): combined with max,
  // so never darker than their union (up to sampling), lighter only where
  // two boundaries cross.
  for (int k = 0; k < 20; ++k) {
    std::vector<Polyline> polys;
    for (int j = 0; j < 2 + k % 4; ++j)
      polys.push_back(randomStar(g, {12.0 + 24.0 * g.next(), 12.0 + 24.0 * g.next()}, 4.0, 14.0, 12 + j));
    polys.push_back(polys.front());  // an exact duplicate: boundaries coincide
    const FillDiff d = fillAgainstReference(polys, 48);
    EXPECT_LE(d.darker, 18) << "set " << k;
    EXPECT_GE(d.iou, 0.98) << "set " << k;
    EXPECT_LT(d.mean, 1.5) << "set " << k;
  }
}

TEST(FillNonZero, BrushOutlinesAgreeWithSuperSampledReference) {
  // Real outlines (every piece of a few synthetic strokes with the yan
  // profiles) at 96 px, where the reference is affordable.
  const ProfileSet pack = loadPack("yan");
  RenderOptions o;
  o.width = o.height = 96;
  for (const testing::SyntheticStroke& s : testing::syntheticStrokes()) {
    if (s.name != "hook" && s.name != "s-curve" && s.name != "corner-135" && s.name != "dot") continue;
    const StrokeProfile* p = pack.find(s.base);
    ASSERT_NE(p, nullptr);
    Diagnostics ds;
    const std::vector<Polyline> outline = sweepOutline(s.trajectory, *p, pack.brush, frameToOutput(o), o.sweep, ds);
    const FillDiff d = fillAgainstReference(outline, 96, 8);
    EXPECT_GE(d.iou, 0.98) << s.name;
    EXPECT_LE(d.darker, 34) << s.name;  // 8 x 8 samples: 1/8 of a pixel per edge
    EXPECT_LT(d.mean, 1.0) << s.name;
  }
}

TEST(FillNonZero, NonFinitePointsAreDroppedAndOutputIsDeterministic) {
  GreyImage a(32, 32), b(32, 32);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  fillNonZero(a, {{{4, 4}, {28, 5}, {nan, 3}, {27, 27}, {5, 26}}});
  fillNonZero(b, {{{4, 4}, {28, 5}, {27, 27}, {5, 26}}});
  EXPECT_EQ(a.pixels, b.pixels);
}

// ---- the stroke model ------------------------------------------------------

TEST(StrokeModel, FootprintFollowsTravelAndDeviation) {
  StrokeProfile p = constantProfile(10, 4, 30);
  p.ranges[0].deviation = 2.0;
  const BrushParams b;
  const Footprint f = footprintAt({{0, 0}, {100, 0}}, p, b, 50.0);
  EXPECT_NEAR(f.centre.x, 50.0, 1e-9);
  EXPECT_NEAR(f.centre.y, 2.0, 1e-9);  // writer's right of an eastward stroke is +y (down)
  EXPECT_NEAR(f.angle, 30.0 * std::numbers::pi / 180.0, 1e-9);
  const Footprint g = footprintAt({{0, 0}, {0, 100}}, p, b, 50.0);  // downward travel
  EXPECT_NEAR(g.centre.x, -2.0, 1e-9);
  EXPECT_NEAR(g.angle, (90.0 + 30.0) * std::numbers::pi / 180.0, 1e-9);
  p.orientation = OrientationMode::Absolute;
  EXPECT_NEAR(footprintAt({{0, 0}, {0, 100}}, p, b, 50.0).angle, 30.0 * std::numbers::pi / 180.0, 1e-9);
}

TEST(StrokeModel, ContactRadiusFollowsTheCone) {
  BrushParams b;
  b.stemRadius = 20;
  EXPECT_DOUBLE_EQ(b.contactRadius(0.5), 10.0);
  EXPECT_DOUBLE_EQ(b.contactRadius(2.0), 20.0);  // clamped: press past L
  EXPECT_DOUBLE_EQ(b.contactRadius(std::nan("")), 0.0);
}

TEST(StrokeModel, StraightStrokeHasExpectedArea) {
  // A circle of radius 10 swept over 200 px: a 200x20 rectangle plus a disc.
  const GreyImage img = fast({{100, 200}, {300, 200}}, constantProfile(10, 10), BrushParams{});
  const double expected = 200 * 20 + std::numbers::pi * 100;
  EXPECT_NEAR(double(inkCount(img)), expected, expected * 0.01);
}

// ---- differential: envelope outline vs stamping reference -----------------

struct DiffStats {
  double min = 1.0, sum = 0.0;
  int n = 0;
  std::string worst;
};

void differential(const ProfileSet& pack, DiffStats& st, int size = 400) {
  for (const testing::SyntheticStroke& s : testing::syntheticStrokes()) {
    std::vector<std::string> codes = {s.base};
    for (std::string_view c : kStyleCodes)
      if (baseCode(c) == s.base && codes.size() < 4) codes.emplace_back(c);
    for (const std::string& code : codes) {
      const StrokeProfile* p = pack.find(code);
      ASSERT_NE(p, nullptr) << code;
      const GreyImage a = fast(s.trajectory, *p, pack.brush, size), b = stamped(s.trajectory, *p, pack.brush, size);
      const double v = geometry::iou(a, b);
      EXPECT_GE(v, 0.98) << pack.name << " " << s.name << " " << code;
      if (v < 0.98 && std::getenv("BIFA_BRUSH_DUMP")) {  // debugging aid: writes both rasters
        const std::string stem = std::string(std::getenv("BIFA_BRUSH_DUMP")) + "/" + pack.name + "-" + s.name + "-" + code;
        EXPECT_TRUE(writePng(stem + "-fast.png", a).empty());
        EXPECT_TRUE(writePng(stem + "-stamp.png", b).empty());
        GreyImage d(a.width, a.height);  // 128 = agree, darker = fast only, lighter = stamp only
        for (std::size_t i = 0; i < d.pixels.size(); ++i) d.pixels[i] = std::uint8_t(128 + (a.pixels[i] - b.pixels[i]) / 2);
        EXPECT_TRUE(writePng(stem + "-diff.png", d).empty());
      }
      if (v < st.min) { st.min = v; st.worst = pack.name + " " + s.name + " " + code; }
      st.sum += v;
      ++st.n;
    }
  }
}

TEST(Differential, OutlineAgreesWithStampingOnSyntheticStrokes) {
  DiffStats st;
  for (const char* name : {"yan", "liu"}) differential(loadPack(name), st);
  // Each synthetic stroke under its base code and up to 3 style codes, in
  // both packs: a test that compared nothing would pass vacuously.
  ASSERT_GE(std::size_t(st.n), 2 * 2 * testing::syntheticStrokes().size());
  std::cout << "[differential] strokes=" << st.n << " IoU min=" << st.min << " mean=" << st.sum / st.n
            << " worst=" << st.worst << "\n";
  RecordProperty("iou_min", std::to_string(st.min));
  RecordProperty("iou_mean", std::to_string(st.sum / st.n));
}

TEST(Differential, EveryPackProfileOnItsFamilyShape) {
  // Every profile of both packs on a plain stroke of its family, and on a
  // scaled output (800 px) to exercise the Affine.
  DiffStats st;
  const std::vector<testing::SyntheticStroke> shapes = testing::syntheticStrokes();
  for (const char* name : {"yan", "liu"}) {
    const ProfileSet pack = loadPack(name);
    for (const auto& [code, profile] : pack.profiles) {
      const auto shape = std::find_if(shapes.begin(), shapes.end(),
                                      [&](const auto& s) { return s.base == baseCode(code); });
      const Polyline t = shape != shapes.end() ? shape->trajectory : Polyline{{100, 100}, {300, 300}};
      const int size = (code.size() == 2) ? 800 : 400;
      const double v = geometry::iou(fast(t, profile, pack.brush, size), stamped(t, profile, pack.brush, size));
      EXPECT_GE(v, 0.98) << name << " " << code;
      if (v < st.min) { st.min = v; st.worst = std::string(name) + " " + code; }
      st.sum += v;
      ++st.n;
    }
  }
  EXPECT_EQ(std::size_t(st.n), loadPack("yan").profiles.size() + loadPack("liu").profiles.size());
  std::cout << "[differential-all-profiles] strokes=" << st.n << " IoU min=" << st.min << " mean=" << st.sum / st.n
            << " worst=" << st.worst << "\n";
}

TEST(Differential, ExtremeEllipsesAndFastRadiusChange) {
  StrokeProfile p;
  p.code = "extreme";
  p.ranges = {range(0, 5, 0, 1, 1, 0), range(5, 10, 3, 25, 2, 80), range(10, 60, -4, 3, 14, -60), range(60, 100, 0, 20, 20, 0)};
  const BrushParams b;
  for (const auto& s : testing::syntheticStrokes()) {
    const double v = geometry::iou(fast(s.trajectory, p, b), stamped(s.trajectory, p, b));
    EXPECT_GE(v, 0.98) << s.name;
  }
}

TEST(Differential, AdaptiveSamplingOnBendsThinStrokesAndSlowTurns) {
  // The outline samples footprints up to maxStep apart and halves intervals
  // only where the middle footprint sticks out of the hull of the ends:
  // tight bends of thin and wide strokes, a deviation that swings, and a
  // footprint turning slowly along a straight stroke must still agree with
  // stamping, at 400 and 800 px.
  const BrushParams b;
  struct Case {
    std::string name;
    Polyline t;
    StrokeProfile p;
  };
  std::vector<Case> cases;
  for (const double r : {12.0, 25.0, 60.0, 150.0}) {
    const Polyline a = testing::arc({200, 200}, r, 0.0, 4.5, 90);
    // 4 px wide: narrower, a thresholded IoU measures pixel rounding (a
    // 2.4 px wide arc of radius 25 gave 0.972 with 3 px sampling as well).
    cases.push_back({"thin arc r=" + std::to_string(int(r)), a, constantProfile(4, 2, 30)});
    cases.push_back({"wide arc r=" + std::to_string(int(r)), a, constantProfile(14, 5, 70)});
  }
  StrokeProfile swing;
  swing.code = "swing";
  swing.ranges = {range(0, 25, -3, 6, 3, 20), range(25, 50, 3, 6, 3, 20), range(50, 75, -3, 6, 3, 20),
                  range(75, 100, 3, 6, 3, 20)};
  cases.push_back({"deviation swing", {{60, 200}, {340, 205}}, swing});
  StrokeProfile turn;
  turn.code = "turn";
  turn.orientation = OrientationMode::Absolute;
  turn.ranges = {range(0, 50, 0, 12, 2, -60), range(50, 100, 0, 12, 2, 80)};
  cases.push_back({"slow turn", {{40, 120}, {360, 290}}, turn});
  // Tight spirals under a footprint larger than the path's radius, turning
  // with the travel or at fixed angles: common tangents nearly nest, inner
  // sides drop swallowed segments.
  for (const double r : {4.0, 8.0, 15.0})
    for (const OrientationMode mode : {OrientationMode::Absolute, OrientationMode::Relative}) {
      StrokeProfile p;
      p.code = "spiral";
      p.orientation = mode;
      p.ranges = {range(0, 30, 0, 6, 3, 0), range(30, 70, 0, 16, 5, 60), range(70, 100, 0, 4, 2, 150)};
      cases.push_back({"spiral r=" + std::to_string(int(r)) + (mode == OrientationMode::Absolute ? " absolute" : " relative"),
                       testing::arc({200, 200}, r, 0.0, 5.0, 60), p});
    }
  for (const Case& c : cases)
    for (const int size : {400, 800}) {
      const double v = geometry::iou(fast(c.t, c.p, b, size), stamped(c.t, c.p, b, size));
      EXPECT_GE(v, 0.98) << c.name << " at " << size;
    }
}

// ---- bad input -------------------------------------------------------------

TEST(BadInput, TrajectoriesAndProfilesGiveDiagnosticsNotCrashes) {
  const BrushParams b;
  const StrokeProfile good = constantProfile(5, 3);
  const geometry::Affine id;
  const SweepParams sp;
  {
    Diagnostics ds;
    EXPECT_TRUE(sweepOutline({}, good, b, id, sp, ds).empty());
    EXPECT_TRUE(hasCode(ds, "brush.empty-trajectory"));
  }
  {
    Diagnostics ds;
    const auto out = sweepOutline({{10, 10}, {10, 10}}, good, b, id, sp, ds);
    EXPECT_EQ(out.size(), 1u);  // one footprint
    EXPECT_TRUE(hasCode(ds, "brush.zero-length-trajectory"));
    EXPECT_FALSE(hasErrors(ds));
  }
  {
    Diagnostics ds;
    EXPECT_TRUE(sweepOutline({{0, 0}, {std::nan(""), 3}}, good, b, id, sp, ds).empty());
    EXPECT_TRUE(hasCode(ds, "brush.bad-trajectory"));
  }
  {
    Diagnostics ds;
    const double inf = std::numeric_limits<double>::infinity();
    EXPECT_TRUE(sweepOutline({{0, 0}, {inf, 3}}, good, b, id, sp, ds).empty());
  }
  for (double bad : {0.0, -3.0, std::nan("")}) {
    Diagnostics ds;
    EXPECT_TRUE(sweepOutline({{0, 0}, {100, 0}}, constantProfile(bad, 3), b, id, sp, ds).empty());
    EXPECT_TRUE(hasCode(ds, "profile.bad-radius"));
    GreyImage img(20, 20);
    Diagnostics ds2;
    stampReference(img, {{0, 0}, {100, 0}}, constantProfile(3, bad), b, id, sp, ds2);
    EXPECT_TRUE(hasCode(ds2, "profile.bad-radius"));
  }
  {
    StrokeProfile holes = constantProfile(3, 3);
    holes.ranges = {range(0, 40, 0, 3, 3, 0), range(50, 100, 0, 3, 3, 0)};
    Diagnostics ds;
    EXPECT_TRUE(sweepOutline({{0, 0}, {100, 0}}, holes, b, id, sp, ds).empty());
    EXPECT_TRUE(hasCode(ds, "profile.range-hole"));
  }
}

TEST(BadInput, OutputSizesAndUnknownStyles) {
  const ProfileSet pack = loadPack("yan");
  CharacterInput c;
  c.strokes.push_back({{{100, 200}, {300, 200}}, {0, "A1", "A1b", "r1"}, {}, {}});
  c.strokes.push_back({{{100, 100}, {300, 100}}, {0, "A1", "A1z", ""}, {}, {}});  // falls back to A1
  c.strokes.push_back({{{100, 300}, {300, 300}}, {0, "Z9", "", ""}, {}, {}});  // unknown: skipped
  for (int size : {0, -5}) {
    RenderOptions o;
    o.width = o.height = size;
    const RasterResult r = renderRaster(c, pack, o);
    EXPECT_TRUE(hasCode(r.diagnostics, "brush.bad-size"));
    EXPECT_EQ(r.image.width, 0);
  }
  {
    int w = 9000, h = 100;
    Diagnostics ds;
    EXPECT_TRUE(checkOutputSize(w, h, ds));
    EXPECT_EQ(w, kMaxOutputSize);
    EXPECT_TRUE(hasCode(ds, "brush.size-clamped"));
  }
  const RasterResult r = renderRaster(c, pack);
  EXPECT_TRUE(hasCode(r.diagnostics, "profile.style-fallback"));
  EXPECT_TRUE(hasCode(r.diagnostics, "profile.unknown-style"));
  const auto unknown = std::find_if(r.diagnostics.begin(), r.diagnostics.end(),
                                    [](const Diagnostic& d) { return d.code == "profile.unknown-style"; });
  ASSERT_NE(unknown, r.diagnostics.end());
  EXPECT_EQ(unknown->where.path.rfind("strokes[2]", 0), 0u) << unknown->where.path;
  EXPECT_GT(inkCount(r.image), 1000u);
}

// ---- characters, sinks, goldens --------------------------------------------

CharacterInput yong() {
  // A synthetic 永 (eight strokes of the eight laws), 400 frame.
  CharacterInput c;
  c.meta = {"U+6C38", "永", 400, 400};
  const auto add = [&](Polyline t, std::string type, std::string style) {
    c.strokes.push_back({std::move(t), {0, std::move(type), std::move(style), "synthetic"}, {}, {}});
  };
  add({{185, 45}, {215, 80}}, "E1", "E1a");
  add({{140, 120}, {220, 112}}, "A1", "A1g");
  add({{220, 112}, {205, 180}, {205, 330}, {170, 305}}, "B1", "B1a");
  add({{110, 210}, {170, 180}}, "F1", "F1a");
  add({{170, 180}, {80, 310}}, "C1", "C1d");
  add({{255, 150}, {310, 130}}, "C1", "C1f");
  add({{250, 165}, {240, 190}, {200, 230}}, "C1", "C1g");
  add({{230, 200}, {290, 270}, {345, 320}}, "D1", "D1c");
  return c;
}

TEST(Render, SinksSeeEveryStrokeWithMetadata) {
  const ProfileSet pack = loadPack("yan");
  RecordingSink rec;
  const Diagnostics ds = renderCharacter(yong(), pack, RenderOptions{}, rec);
  EXPECT_FALSE(hasErrors(ds));
  ASSERT_EQ(rec.records().size(), 1u);
  ASSERT_EQ(rec.records()[0].strokes.size(), 8u);
  for (int i = 0; i < 8; ++i) {
    EXPECT_EQ(rec.records()[0].strokes[std::size_t(i)].first.index, i);
    EXPECT_FALSE(rec.records()[0].strokes[std::size_t(i)].second.empty());
  }
  EXPECT_EQ(rec.records()[0].strokes[7].first.style, "D1c");
}

TEST(Render, CharacterFastAgreesWithReferenceAtSeveralSizes) {
  for (const char* name : {"yan", "liu"}) {
    const ProfileSet pack = loadPack(name);
    for (int size : {100, 256, 400}) {
      RenderOptions o;
      o.width = o.height = size;
      const RasterResult a = renderRaster(yong(), pack, o), b = renderRasterReference(yong(), pack, o);
      EXPECT_GE(geometry::iou(a.image, b.image), 0.98) << name << " " << size;
    }
  }
}

TEST(Render, DeterministicOutput) {
  const ProfileSet pack = loadPack("yan");
  EXPECT_EQ(renderRaster(yong(), pack).image.pixels, renderRaster(yong(), pack).image.pixels);
}

TEST(Render, EmptyCharacterIsExactlyBlank) {
  const RasterResult r = renderRaster(CharacterInput{}, loadPack("yan"));
  EXPECT_EQ(inkCount(r.image), 0u);
  EXPECT_TRUE(std::all_of(r.image.pixels.begin(), r.image.pixels.end(), [](auto v) { return v == 0; }));
}

// Raster goldens within a tolerance (potrace compares greymaps): the mean
// absolute difference must stay under 1 grey level and IoU >= 0.995.
// BIFA_UPDATE_GOLDENS=1 rewrites them.
TEST(Render, GoldenRasters) {
  for (const char* name : {"yan", "liu"}) {
    const ProfileSet pack = loadPack(name);
    for (int size : {128, 400}) {
      RenderOptions o;
      o.width = o.height = size;
      const GreyImage img = renderRaster(yong(), pack, o).image;
      const std::string path = kData + "/golden/yong-" + name + "-" + std::to_string(size) + ".pgm";
      if (std::getenv("BIFA_UPDATE_GOLDENS")) {
        std::filesystem::create_directories(kData + "/golden");
        ASSERT_TRUE(writePgm(path, img).empty());
        EXPECT_TRUE(writePng(std::string(BIFA_BIN_DIR) + "/../yong-" + name + "-" + std::to_string(size) + ".png", img).empty());
      }
      GreyImage golden;
      ASSERT_TRUE(readPgm(path, golden).empty()) << path;
      ASSERT_EQ(golden.width, img.width);
      double sum = 0;
      for (std::size_t i = 0; i < img.pixels.size(); ++i) sum += std::abs(img.pixels[i] - golden.pixels[i]);
      EXPECT_LT(sum / double(img.pixels.size()), 1.0) << path;
      EXPECT_GE(geometry::iou(img, golden), 0.995) << path;
    }
  }
}

TEST(Render, YanIsWiderThanLiu) {
  const std::size_t yan = inkCount(renderRaster(yong(), loadPack("yan")).image);
  const std::size_t liu = inkCount(renderRaster(yong(), loadPack("liu")).image);
  EXPECT_GT(double(yan), 1.3 * double(liu));
}

}  // namespace
}  // namespace bifa::brush
