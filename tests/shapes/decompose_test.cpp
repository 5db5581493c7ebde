// bifa::shapes decompose: seed 001 §3.2 on synthetic shapes.
#include "bifa/shapes/decompose.h"
#include "bifa/shapes/vectorize.h"
#include "trace_images.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace {

using bifa::geometry::GreyImage;
using bifa::shapes::decompose;
using bifa::shapes::Decomposition;
using bifa::shapes::JunctionKind;
using bifa::shapes::signedArea;
using bifa::shapes::vectorize;
using bifa::test::drawRectangles;
using bifa::test::rectangle;

Decomposition decomposeImage(const GreyImage& image) {
  const auto v = vectorize(image);
  EXPECT_TRUE(v.ok());
  return decompose(v.shapes);
}

std::string describe(const Decomposition& d) {
  std::string s;
  for (const auto& step : d.steps)
    s += "  depth " + std::to_string(step.depth) + " " + bifa::shapes::junctionName(step.kind) + ": " + step.why + "\n";
  for (const auto& diag : d.diagnostics) s += "  " + bifa::format(diag) + "\n";
  return s;
}

bool hasCode(const bifa::Diagnostics& diagnostics, const std::string& code) {
  return std::any_of(diagnostics.begin(), diagnostics.end(),
                     [&](const bifa::Diagnostic& d) { return d.code == code; });
}

int countKind(const Decomposition& d, JunctionKind kind) {
  return int(std::count_if(d.steps.begin(), d.steps.end(), [&](const auto& s) { return s.kind == kind; }));
}

TEST(Decompose, BarIsOneStrokeWithNoCut) {
  const auto d = decomposeImage(drawRectangles(100, 40, {rectangle(10, 15, 90, 27)}));
  ASSERT_TRUE(d.ok()) << describe(d);
  EXPECT_EQ(d.strokes.size(), 1u) << describe(d);
  ASSERT_EQ(d.steps.size(), 1u);
  EXPECT_EQ(d.steps[0].kind, JunctionKind::None);
  EXPECT_NEAR(d.thickness, 12.0 * 80.0 * 2.0 / (2 * 80 + 2 * 12), 1.0);
}

TEST(Decompose, PlusSplitsAtAnXJunctionIntoTwoBars) {
  const auto d = decomposeImage(drawRectangles(100, 100, {rectangle(10, 44, 90, 56), rectangle(44, 10, 56, 90)}));
  ASSERT_TRUE(d.ok()) << describe(d);
  ASSERT_EQ(d.strokes.size(), 2u) << describe(d);
  EXPECT_EQ(countKind(d, JunctionKind::X), 1) << describe(d);
  // One horizontal and one vertical bar, each about 80 x 12.
  int horizontal = 0, vertical = 0;
  for (const auto& s : d.strokes) {
    const auto b = bifa::geometry::bounds(s.outer);
    EXPECT_TRUE(s.holes.empty());
    EXPECT_GT(signedArea(s.outer), 0.0);
    EXPECT_NEAR(signedArea(s.outer), 80.0 * 12.0, 60.0) << describe(d);
    if (b.width() > 70 && b.height() < 16) ++horizontal;
    if (b.height() > 70 && b.width() < 16) ++vertical;
  }
  EXPECT_EQ(horizontal, 1) << describe(d);
  EXPECT_EQ(vertical, 1) << describe(d);
  // The log says where and why it cut.
  ASSERT_FALSE(d.steps.empty());
  EXPECT_EQ(d.steps[0].corners.size(), 4u);
  EXPECT_NE(d.steps[0].why.find("bridge"), std::string::npos);
}

TEST(Decompose, TShapeSplitsIntoTwo) {
  const auto d = decomposeImage(drawRectangles(100, 100, {rectangle(10, 10, 90, 22), rectangle(44, 22, 56, 90)}));
  ASSERT_TRUE(d.ok()) << describe(d);
  ASSERT_EQ(d.strokes.size(), 2u) << describe(d);
  EXPECT_EQ(countKind(d, JunctionKind::T), 1) << describe(d);
  // The bar keeps its full length: the bridge closes it under the stem.
  double widest = 0.0;
  for (const auto& s : d.strokes) widest = std::max(widest, bifa::geometry::bounds(s.outer).width());
  EXPECT_NEAR(widest, 80.0, 1.0);
}

TEST(Decompose, LShapeIsOneStroke) {
  const auto d = decomposeImage(drawRectangles(100, 100, {rectangle(20, 10, 32, 80), rectangle(20, 68, 85, 80)}));
  ASSERT_TRUE(d.ok()) << describe(d);
  EXPECT_EQ(d.strokes.size(), 1u) << describe(d);
}

// A bar of half-width w from a to b, as a quadrilateral (same orientation
// for every direction, so the union fills by the nonzero rule).
bifa::geometry::Polyline bar(double ax, double ay, double bx, double by, double w) {
  const double dx = bx - ax, dy = by - ay, l = std::hypot(dx, dy);
  const double nx = -dy / l * w, ny = dx / l * w;
  bifa::geometry::Polyline q{{ax + nx, ay + ny}, {bx + nx, by + ny}, {bx - nx, by - ny}, {ax - nx, ay - ny}};
  if (signedArea(q) < 0) std::reverse(q.begin(), q.end());
  return q;
}

// The corner joint (decompose.h, jointTurn): two strokes that meet at a
// corner whose arms both point right-to-down-left, which no stroke turns at.
TEST(DecomposeJoint, TopLeftCornerIsTwoStrokes) {
  // The top-left of 口: a bar going right and a bar going down from one corner.
  const auto d = decomposeImage(drawRectangles(100, 100, {rectangle(20, 20, 32, 85), rectangle(20, 20, 85, 32)}));
  ASSERT_TRUE(d.ok()) << describe(d);
  EXPECT_EQ(d.strokes.size(), 2u) << describe(d);
  EXPECT_EQ(countKind(d, JunctionKind::L), 1) << describe(d);
  // The log names the rule and the arms.
  bool logged = false;
  for (const auto& step : d.steps)
    if (step.kind == JunctionKind::L) logged = step.why.find("arms at") != std::string::npos && step.corners.size() == 2;
  EXPECT_TRUE(logged) << describe(d);
}

TEST(DecomposeJoint, TopRightTurnIsOneStroke) {
  // 横折: right, then down. A stroke turns there: no cut.
  const auto d = decomposeImage(drawRectangles(100, 100, {rectangle(15, 20, 80, 32), rectangle(68, 20, 80, 85)}));
  ASSERT_TRUE(d.ok()) << describe(d);
  EXPECT_EQ(d.strokes.size(), 1u) << describe(d);
  EXPECT_EQ(countKind(d, JunctionKind::L), 0) << describe(d);
}

TEST(DecomposeJoint, ApexOfAnInvertedVIsTwoStrokes) {
  // 人: down-left and down-right from one apex.
  const auto d = decomposeImage(drawRectangles(120, 120, {bar(60, 15, 20, 100, 6), bar(60, 15, 100, 100, 6)}));
  ASSERT_TRUE(d.ok()) << describe(d);
  EXPECT_EQ(d.strokes.size(), 2u) << describe(d);
}

// A narrow joint (decompose.h, jointGap): a 撇 leaving a 丨 at 18 deg from
// a flat top (a 木's lower half, once the X at its 横 has cut it) overlaps
// the 丨 for over three thicknesses above the notch; the joint's cut runs
// up to five.
TEST(DecomposeJoint, ANarrowJointIsCutAcrossALongOverlap) {
  const auto v = vectorize(drawRectangles(120, 160, {rectangle(54, 40, 66, 145), bar(60, 46, 30, 140, 6)}));
  ASSERT_TRUE(v.ok());
  const auto d = decompose(v.shapes);
  ASSERT_TRUE(d.ok()) << describe(d);
  EXPECT_EQ(d.strokes.size(), 2u) << describe(d);
  ASSERT_EQ(countKind(d, JunctionKind::L), 1) << describe(d);
  // The cut is longer than the bridges' limit (maxGap, 3 t): with the
  // joint's reach cut down to it, the shape stays one stroke.
  double length = 0.0;
  for (const auto& step : d.steps)
    if (step.kind == JunctionKind::L) length = std::hypot(step.corners[1].x - step.corners[0].x, step.corners[1].y - step.corners[0].y);
  EXPECT_GT(length, 3.0 * d.thickness) << describe(d);
  bifa::shapes::DecomposeOptions shortCut;
  shortCut.jointGap = shortCut.maxGap;
  const auto k = decompose(v.shapes, shortCut);
  ASSERT_TRUE(k.ok()) << describe(k);
  EXPECT_EQ(k.strokes.size(), 1u) << describe(k);
}

TEST(DecomposeJoint, SideOpeningVIsNoCornerJoint) {
  // 撇点 (女's first stroke): down-left, then down-right. A stroke turns
  // there, so the joint rule leaves it (the loose T limits of decompose.h
  // still cut this synthetic one: a known over-cut, not the joint's).
  const auto d = decomposeImage(drawRectangles(120, 120, {bar(70, 15, 25, 60, 6), bar(25, 60, 70, 105, 6)}));
  ASSERT_TRUE(d.ok()) << describe(d);
  EXPECT_EQ(countKind(d, JunctionKind::L), 0) << describe(d);
}

TEST(DecomposeJoint, KaiMouthIsThreeStrokes) {
  // 口 as Kai writes it: 丨 running past the bottom, 横折, and the bottom 横
  // reaching past the 折.
  const auto d = decomposeImage(drawRectangles(
      120, 120,
      {rectangle(20, 20, 32, 100), rectangle(20, 20, 90, 32), rectangle(78, 20, 90, 80), rectangle(32, 80, 100, 92)}));
  ASSERT_TRUE(d.ok()) << describe(d);
  EXPECT_EQ(d.strokes.size(), 3u) << describe(d);
  EXPECT_GE(countKind(d, JunctionKind::L), 1) << describe(d);
}

// The foot joint (decompose.h, footReach): a bottom 横 running into a
// 横折's foot makes a ┘ whose arms are both long; a hook makes the same
// corner with a short arm.
TEST(DecomposeFoot, FootOfATurnIsTwoStrokes) {
  // The bottom-right of 日: the 折 coming down, the bottom 横 running into it.
  const auto d = decomposeImage(drawRectangles(100, 100, {rectangle(68, 15, 80, 80), rectangle(15, 68, 80, 80)}));
  ASSERT_TRUE(d.ok()) << describe(d);
  EXPECT_EQ(d.strokes.size(), 2u) << describe(d);
  bool logged = false;
  for (const auto& step : d.steps)
    if (step.kind == JunctionKind::L) logged = step.why.find("a foot") != std::string::npos;
  EXPECT_TRUE(logged) << describe(d);
}

TEST(DecomposeFoot, ShortHookIsOneStroke) {
  // 竖钩: down, then a short hook up and to the left.
  const auto d = decomposeImage(drawRectangles(100, 110, {rectangle(60, 10, 72, 90), bar(68, 86, 48, 74, 5)}));
  ASSERT_TRUE(d.ok()) << describe(d);
  EXPECT_EQ(d.strokes.size(), 1u) << describe(d);
  EXPECT_EQ(countKind(d, JunctionKind::L), 0) << describe(d);
}

TEST(DecomposeFoot, DisablingTheFootRuleKeepsTheCorner) {
  bifa::shapes::DecomposeOptions o;
  o.footReach = 0.0;
  const auto v = vectorize(drawRectangles(100, 100, {rectangle(68, 15, 80, 80), rectangle(15, 68, 80, 80)}));
  const auto d = decompose(v.shapes, o);
  ASSERT_TRUE(d.ok()) << describe(d);
  EXPECT_EQ(d.strokes.size(), 1u) << describe(d);
}

// The Kai shoulder (decompose.h, tSoftTurn): 横折 whose pressed head sticks
// out to the right, with a dent under it on the outside of the turn.
struct ShoulderCase {
  const char* name;
  double tipX, notchX;  // the pressed head's tip (y 36) and the notch under it (y 46)
  double softTurn;      // tSoftTurn (0: the rule off)
  std::size_t strokes;
};

TEST(DecomposeT, ShoulderDentIsNoBranch) {
  // The shallow dent turns 16 deg and the bridge from it to the inner
  // corner deviates 63 deg from the contour; the sharp notch turns 44 deg
  // (a corner a branch makes), and is cut as the T it looks like.
  const ShoulderCase cases[] = {
      {"shallow dent", 114.5, 109.5, 25, 1}, {"shallow dent, rule off", 114.5, 109.5, 0, 2}, {"sharp notch", 118, 108, 25, 2}};
  for (const ShoulderCase& c : cases) {
    bifa::geometry::Polyline turn{{15, 30}, {100, 28}, {c.tipX, 36}, {c.notchX, 46}, {110, 120},
                                  {96, 120}, {96, 44}, {15, 44}};
    bifa::shapes::DecomposeOptions o;
    o.tSoftTurn = c.softTurn;
    const auto v = vectorize(drawRectangles(140, 140, {turn}));
    const auto d = decompose(v.shapes, o);
    ASSERT_TRUE(d.ok()) << c.name << "\n" << describe(d);
    EXPECT_EQ(d.strokes.size(), c.strokes) << c.name << "\n" << describe(d);
  }
}

// A corner joint with a rising arm (decompose.h, jointRisingSpread).
struct RisingCase {
  const char* name;
  double fromX, fromY;  // the second bar leaves a rising bar's left end towards here
  std::size_t strokes;  // expected with the rule on
};

TEST(DecomposeJoint, RisingArmNeedsASpread) {
  // A rising bar from (20, 60) up to (110, 40), and a second bar leaving
  // its left end: 45 deg below it (a 点 at a narrow corner: not two strokes
  // starting together) or straight down (口's top-left, tilted: two).
  const RisingCase cases[] = {{"narrow", 60, 100, 1}, {"square", 28, 110, 2}};
  for (const RisingCase& c : cases) {
    const auto image = drawRectangles(130, 130, {bar(20, 60, 110, 40, 6), bar(20, 60, c.fromX, c.fromY, 6)});
    const auto d = decomposeImage(image);
    ASSERT_TRUE(d.ok()) << c.name << "\n" << describe(d);
    EXPECT_EQ(d.strokes.size(), c.strokes) << c.name << "\n" << describe(d);
  }
}

TEST(Decompose, DisablingTheJointRuleKeepsTheCorner) {
  bifa::shapes::DecomposeOptions o;
  o.jointTurn = 0.0;
  const auto v = vectorize(drawRectangles(100, 100, {rectangle(20, 20, 32, 85), rectangle(20, 20, 85, 32)}));
  const auto d = decompose(v.shapes, o);
  ASSERT_TRUE(d.ok()) << describe(d);
  EXPECT_EQ(d.strokes.size(), 1u) << describe(d);
}

// Hollow shapes as Kai closes them (seed 001 §3.2, hollow shapes): the
// left 丨 running past the bottom, the bottom 横 running flush into the
// 折's foot (a ┘, decompose.h footReach). Each cut opens or splits a hole,
// and every hole left goes to the piece that holds it (most of its points:
// a bridge may graze a hole beside the junction). 田 drawn so is still cut
// into three (its centre X crosses two strokes that both run on into the
// ring, docs/tracing.md).
struct HollowCase {
  const char* name;
  std::vector<bifa::geometry::Polyline> bars;
  std::size_t strokes;
};

TEST(Decompose, KaiBoxesSplitIntoTheirStrokes) {
  const auto frame = [](std::vector<bifa::geometry::Polyline> inside) {
    std::vector<bifa::geometry::Polyline> bars{rectangle(20, 20, 32, 118), rectangle(20, 20, 110, 32),
                                               rectangle(98, 20, 110, 110), rectangle(32, 98, 110, 110)};
    bars.insert(bars.end(), inside.begin(), inside.end());
    return bars;
  };
  const HollowCase cases[] = {
      {"口", frame({}), 3},
      {"日", frame({rectangle(32, 59, 98, 71)}), 4},
  };
  for (const HollowCase& c : cases) {
    const auto d = decomposeImage(drawRectangles(130, 140, c.bars));
    ASSERT_TRUE(d.ok()) << c.name << "\n" << describe(d);
    EXPECT_EQ(d.strokes.size(), c.strokes) << c.name << "\n" << describe(d);
  }
}

// A stroke crossing a ring (decompose.cpp, cut()): an X at each crossing
// passes a hole's corner on either side of the crossing stroke, the holes
// stay with the ring that still holds them, and the crossing stroke, split
// at its crossings, is united again into one stroke. The ring is then cut
// into its strokes as an empty box is.
struct CrossingCase {
  const char* name;
  std::vector<bifa::geometry::Polyline> inside;  // bars added to the Kai box
  std::size_t strokes;
  double crossingLength;  // the crossing stroke's length, px (whole)
};

TEST(Decompose, AStrokeCrossingABoxIsOneStroke) {
  const CrossingCase cases[] = {
      {"中: a 丨 through a box", {rectangle(59, 5, 71, 135)}, 4, 130.0},
      {"由: a 丨 out of the top only", {rectangle(59, 5, 71, 98)}, 4, 93.0},
      {"甲: a 丨 out of the bottom only", {rectangle(59, 32, 71, 135)}, 4, 103.0},
      {"a 一 through a box", {rectangle(5, 59, 125, 71)}, 4, 120.0},
  };
  for (const CrossingCase& c : cases) {
    std::vector<bifa::geometry::Polyline> bars{rectangle(20, 20, 32, 118), rectangle(20, 20, 110, 32),
                                               rectangle(98, 20, 110, 110), rectangle(32, 98, 110, 110)};
    bars.insert(bars.end(), c.inside.begin(), c.inside.end());
    const GreyImage image = drawRectangles(130, 140, bars);
    const auto d = decomposeImage(image);
    ASSERT_TRUE(d.ok()) << c.name << "\n" << describe(d);
    EXPECT_EQ(d.strokes.size(), c.strokes) << c.name << "\n" << describe(d);
    // Every stroke lies on the ink: none is wrapped round a hole of the box.
    for (const auto& s : d.strokes) {
      GreyImage fill(image.width, image.height);
      std::vector<bifa::geometry::Polyline> outline{s.outer};
      outline.insert(outline.end(), s.holes.begin(), s.holes.end());
      bifa::geometry::fillPolygons(fill, outline, 2);
      int filled = 0, offInk = 0;
      for (std::size_t i = 0; i < fill.pixels.size(); ++i) {
        if (fill.pixels[i] < 128) continue;
        ++filled;
        if (image.pixels[i] < 128) ++offInk;
      }
      EXPECT_LT(offInk, 0.05 * filled) << c.name << "\n" << describe(d);
    }
    // The crossing stroke is one stroke, as long as drawn: the 丨 (x 59..71)
    // or the 一 (y 59..71).
    int crossing = 0;
    for (const auto& s : d.strokes) {
      EXPECT_TRUE(s.holes.empty()) << c.name << "\n" << describe(d);
      const bifa::geometry::Box b = bifa::geometry::bounds(s.outer);
      const bool vertical = b.min.x > 55.0 && b.max.x < 75.0, horizontal = b.min.y > 55.0 && b.max.y < 75.0;
      if (!vertical && !horizontal) continue;
      ++crossing;
      EXPECT_NEAR(std::max(b.width(), b.height()), c.crossingLength, 4.0) << c.name << "\n" << describe(d);
    }
    EXPECT_EQ(crossing, 1) << c.name << "\n" << describe(d);
  }
}

// A skewed X (decompose.h, xSkewRange): a bar rising steeply through a 竖,
// as 扌's 提 crosses the 竖钩, makes a crossing whose internal angles are
// further than xAngleRange from square, but whose edges run straight
// through it, so every bridge follows them. It is two strokes, cut by one
// X; with the skew allowance off, a K takes the crossing for a trunk and
// two branches.
TEST(DecomposeSkew, ASteepCrossingIsTwoStrokes) {
  const auto crossing = [](double rise) {
    const double r = rise * 3.14159265358979 / 180.0, cx = 70.0, cy = 80.0, half = 45.0;
    return vectorize(drawRectangles(140, 160,
                                    {rectangle(64, 15, 76, 145), bar(cx - half * std::cos(r), cy + half * std::sin(r),
                                                                     cx + half * std::cos(r), cy - half * std::sin(r), 6)}));
  };
  // Rising at 40 deg the crossing is square enough for any X; at 47 deg its
  // corners are 48 deg off square, an X only by the skew allowance.
  for (double rise : {40.0, 47.0}) {
    const auto v = crossing(rise);
    ASSERT_TRUE(v.ok());
    const auto d = decompose(v.shapes);
    ASSERT_TRUE(d.ok()) << rise << "\n" << describe(d);
    EXPECT_EQ(d.strokes.size(), 2u) << rise << "\n" << describe(d);
    ASSERT_EQ(countKind(d, JunctionKind::X), 1) << rise << "\n" << describe(d);
    const bool skewed = d.steps.front().why.find("skewed") != std::string::npos;
    EXPECT_EQ(skewed, rise > 45.0) << rise << "\n" << describe(d);
  }
  // Without the allowance, or with a bridge limit under the bridges' 1 deg,
  // the steep crossing is cut by two Ts and the 竖 falls in two.
  bifa::shapes::DecomposeOptions off, strict;
  off.xSkewRange = off.xAngleRange;
  strict.xSkewBridge = 0.5;
  for (const auto& o : {off, strict}) {
    const auto d = decompose(crossing(47.0).shapes, o);
    ASSERT_TRUE(d.ok()) << describe(d);
    EXPECT_EQ(countKind(d, JunctionKind::X), 0) << describe(d);
    EXPECT_EQ(d.strokes.size(), 3u) << describe(d);
  }
}

// A stub less than a square of the stroke's thickness is no stroke
// (decompose.h, minPieceArea): the tip of a stroke poking through another.
struct StubCase {
  const char* name;
  double stubHeight;  // above a 12 px bar, 12 px wide
  double minPieceArea;
  std::size_t strokes;
};

TEST(Decompose, AStubUnderASquareOfTheThicknessIsNoPiece) {
  const StubCase cases[] = {
      {"stub 8 px", 8, 1.0, 1}, {"stub 8 px, half a square allowed", 8, 0.5, 2}, {"branch 30 px", 30, 1.0, 2}};
  for (const StubCase& c : cases) {
    bifa::shapes::DecomposeOptions o;
    o.minPieceArea = c.minPieceArea;
    const auto v = vectorize(drawRectangles(120, 100, {rectangle(10, 50, 110, 62), rectangle(54, 50 - c.stubHeight, 66, 50)}));
    const auto d = decompose(v.shapes, o);
    ASSERT_TRUE(d.ok()) << c.name << "\n" << describe(d);
    EXPECT_EQ(d.strokes.size(), c.strokes) << c.name << "\n" << describe(d);
  }
}

TEST(Decompose, HashSignSplitsIntoFourBars) {
  const auto d = decomposeImage(drawRectangles(
      140, 140,
      {rectangle(10, 45, 130, 57), rectangle(10, 83, 130, 95), rectangle(45, 10, 57, 130), rectangle(83, 10, 95, 130)}));
  ASSERT_TRUE(d.ok()) << describe(d);
  EXPECT_EQ(d.strokes.size(), 4u) << describe(d);
  for (const auto& s : d.strokes) EXPECT_TRUE(s.holes.empty()) << describe(d);
}

TEST(Decompose, IsDeterministic) {
  const GreyImage image = drawRectangles(100, 100, {rectangle(10, 10, 90, 22), rectangle(44, 10, 56, 90),
                                                    rectangle(20, 60, 80, 70)});
  const auto a = decomposeImage(image), b = decomposeImage(image);
  ASSERT_EQ(a.strokes.size(), b.strokes.size());
  for (std::size_t i = 0; i < a.strokes.size(); ++i) EXPECT_EQ(a.strokes[i].outer, b.strokes[i].outer);
  ASSERT_EQ(a.steps.size(), b.steps.size());
  for (std::size_t i = 0; i < a.steps.size(); ++i) EXPECT_EQ(a.steps[i].why, b.steps[i].why);
}

// Bad and awkward input.
TEST(DecomposeBadInput, NoShapesGiveNoStrokes) {
  const auto d = decompose(std::vector<bifa::shapes::Shape>{});
  EXPECT_TRUE(d.ok());
  EXPECT_TRUE(d.strokes.empty());
}

TEST(DecomposeBadInput, DegenerateShapeIsAnError) {
  bifa::shapes::Shape line;
  line.outer = {{0, 0}, {10, 0}, {20, 0}};
  const auto d = decompose(line);
  EXPECT_TRUE(hasCode(d.diagnostics, "decompose.degenerate"));
  EXPECT_TRUE(d.strokes.empty());
}

TEST(DecomposeBadInput, BadOptionIsAnError) {
  bifa::shapes::DecomposeOptions o;
  o.spacing = 0.0;
  EXPECT_TRUE(hasCode(decompose(bifa::shapes::Shape{}, o).diagnostics, "decompose.bad-option"));
}

TEST(DecomposeBadInput, RingIsOneHollowStrokeWithAWarning) {
  const auto d = decomposeImage(bifa::test::drawRing(80, 80, 40, 40, 18, 30));
  EXPECT_TRUE(d.ok()) << describe(d);
  ASSERT_EQ(d.strokes.size(), 1u) << describe(d);
  EXPECT_EQ(d.strokes[0].holes.size(), 1u);
  EXPECT_TRUE(hasCode(d.diagnostics, "decompose.hollow-stroke"));
}

TEST(DecomposeBadInput, SpiralIsCutAtItsJointAndItsFeet) {
  // A square spiral of 12 px wide arms: many convex corners and four
  // inward ones, none of which forms an X, K or T junction. Any square
  // spiral turns up and then right somewhere inside (its inner top-left
  // corner), a turn no stroke makes, so the corner joint cuts it there,
  // once; its two inner ┘ corners, whose arms run long up and left, are
  // feet (decompose.h, footReach), cut too: four strokes.
  const auto d = decomposeImage(drawRectangles(
      160, 160,
      {rectangle(10, 10, 150, 22), rectangle(138, 10, 150, 150), rectangle(10, 138, 150, 150), rectangle(10, 40, 22, 150),
       rectangle(10, 40, 120, 52), rectangle(108, 40, 120, 120), rectangle(40, 108, 120, 120)}));
  EXPECT_TRUE(d.ok()) << describe(d);
  EXPECT_EQ(d.strokes.size(), 4u) << describe(d);
  EXPECT_EQ(countKind(d, JunctionKind::L), 3) << describe(d);
  const auto feet = std::count_if(d.steps.begin(), d.steps.end(),
                                  [](const auto& s) { return s.why.find("a foot") != std::string::npos; });
  EXPECT_EQ(feet, 2) << describe(d);
}

TEST(DecomposeBadInput, SelfTouchingContourIsHandled) {
  // Two squares touching at one corner: potrace's turn policy decides
  // whether this is one contour pinched at the corner or two shapes; either
  // way each square comes out as one stroke.
  const auto d = decomposeImage(drawRectangles(80, 80, {rectangle(10, 10, 40, 40), rectangle(40, 40, 70, 70)}));
  EXPECT_TRUE(d.ok()) << describe(d);
  EXPECT_GE(d.strokes.size(), 1u);
  EXPECT_LE(d.strokes.size(), 2u) << describe(d);
  for (const auto& s : d.strokes) EXPECT_GT(signedArea(s.outer), 0.0);
}

TEST(DecomposeBadInput, ManyJunctionsStopAtTheCutLimit) {
  // A comb of 40 teeth on a bar: 40 T junctions.
  std::vector<bifa::geometry::Polyline> rects{rectangle(0, 10, 820, 22)};
  for (int i = 0; i < 40; ++i) rects.push_back(rectangle(15 + 20.0 * i, 22, 23 + 20.0 * i, 60));
  const GreyImage comb = drawRectangles(830, 70, rects);
  const auto all = decomposeImage(comb);
  EXPECT_TRUE(all.ok()) << describe(all);
  EXPECT_EQ(all.strokes.size(), 41u) << describe(all);
  bifa::shapes::DecomposeOptions few;
  few.maxCuts = 5;
  const auto v = vectorize(comb);
  const auto limited = decompose(v.shapes, few);
  EXPECT_TRUE(hasCode(limited.diagnostics, "decompose.cut-limit"));
  EXPECT_EQ(limited.strokes.size(), 6u);
}

TEST(DecomposeBadInput, AGridOfFiveHundredCrossingsIsKeptUncutWithAWarning) {
  // 23 x 23 bars, 529 X junctions and over 2000 inward corners: over
  // maxCorners, so the shape comes back whole, quickly.
  std::vector<bifa::geometry::Polyline> bars;
  for (int i = 0; i < 23; ++i) {
    const double a = 20 + 20.0 * i;
    bars.push_back(rectangle(10, a, 480, a + 8));
    bars.push_back(rectangle(a, 10, a + 8, 480));
  }
  const auto d = decomposeImage(drawRectangles(490, 490, bars));
  EXPECT_TRUE(d.ok()) << describe(d);
  EXPECT_EQ(d.strokes.size(), 1u);
  EXPECT_TRUE(hasCode(d.diagnostics, "decompose.too-many-corners"));
}

}  // namespace
