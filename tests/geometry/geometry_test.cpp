#include "bifa/geometry/path.h"
#include "bifa/geometry/polyline.h"
#include "bifa/geometry/raster.h"
#include "bifa/geometry/transform.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

using namespace bifa;
using namespace bifa::geometry;

namespace {

std::vector<std::string> splitTabs(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, '\t')) out.push_back(cell);
  if (!line.empty() && line.back() == '\t') out.push_back("");
  return out;
}

}  // namespace

TEST(Transform, HanziFrameToCopybook) {
  // hanzi-writer-data: 1024 units, y up, top-left of the box at (0, 900).
  const Affine m = hanziToCopybook(400);
  struct Case { Point in, out; } cases[] = {
      {{0, 900}, {0, 0}},
      {{1024, 900}, {400, 0}},
      {{0, -124}, {0, 400}},
      {{1024, -124}, {400, 400}},
      {{512, 388}, {200, 200}},
  };
  for (const Case& c : cases) {
    const Point p = m.apply(c.in);
    EXPECT_NEAR(p.x, c.out.x, 1e-9);
    EXPECT_NEAR(p.y, c.out.y, 1e-9);
  }
  const Affine big = hanziToCopybook(1024);
  EXPECT_NEAR(big.apply({10, 900}).x, 10, 1e-12);
}

TEST(Transform, ComposesAndRotates) {
  const Affine r = Affine::rotateAbout({200, 200}, M_PI / 2);
  const Point p = r.apply({300, 200});
  EXPECT_NEAR(p.x, 200, 1e-9);
  EXPECT_NEAR(p.y, 300, 1e-9);
  const Affine t = Affine::translate(5, 0).then(Affine::scale(2, 2));
  EXPECT_NEAR(t.apply({1, 1}).x, 12, 1e-12);
}

TEST(Path, TableOfCases) {
  std::ifstream in(std::string(BIFA_TEST_DATA) + "/geometry/paths.tsv");
  ASSERT_TRUE(in) << "missing paths.tsv";
  std::string line;
  int cases = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const auto cells = splitTabs(line);
    ASSERT_EQ(cells.size(), 3u) << line;
    const PathParseResult r = parsePath(cells[1]);
    if (cells[0] == "ok") {
      EXPECT_TRUE(r.ok()) << cells[1] << ": " << (r.diagnostics.empty() ? "" : format(r.diagnostics[0]));
      std::size_t segments = 0;
      for (const Contour& c : r.path) segments += c.segments.size();
      EXPECT_EQ(std::to_string(r.path.size()) + "/" + std::to_string(segments), cells[2]) << cells[1];
    } else {
      ASSERT_FALSE(r.ok()) << cells[1];
      const std::string got = r.diagnostics[0].code + "@" + std::to_string(r.diagnostics[0].where.offset);
      EXPECT_EQ(got, cells[2]) << cells[1];
    }
    ++cases;
  }
  EXPECT_GE(cases, 14);
}

TEST(Path, SmoothCubicReflectsThePreviousControlPoint) {
  const PathParseResult r = parsePath("M10,10C20,20,30,20,40,10S60,0,70,10s10,10,20,0M0,0S5,5,10,0h3v-4");
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r.path.size(), 2u);
  const std::vector<PathSegment>& a = r.path[0].segments;
  ASSERT_EQ(a.size(), 3u);
  EXPECT_EQ(a[1].c1, (Point{50, 0}));   // (40,10) reflected (30,20)
  EXPECT_EQ(a[1].c2, (Point{60, 0}));
  EXPECT_EQ(a[2].c1, (Point{80, 20}));  // (70,10) reflected (60,0)
  EXPECT_EQ(a[2].c2, (Point{80, 20}));  // relative to (70,10)
  EXPECT_EQ(a[2].to, (Point{90, 10}));
  const std::vector<PathSegment>& b = r.path[1].segments;
  ASSERT_EQ(b.size(), 3u);
  EXPECT_EQ(b[0].c1, (Point{0, 0}));  // no cubic before: the current point
  EXPECT_EQ(b[1].to, (Point{13, 0}));
  EXPECT_EQ(b[2].to, (Point{13, -4}));
  // An open contour keeps a single straight segment's two points.
  EXPECT_EQ(flattenContour(parsePath("M0,0L5,0").path[0]).size(), 2u);
  EXPECT_TRUE(flatten(parsePath("M0,0L5,0").path).empty());
}

// A curve whose control points are far out (a fuzzer's find) is cut into at
// most 4,096 pieces, not into more points than memory holds.
TEST(Path, FarControlPointsKeepThePieceCountBounded) {
  for (const char* text : {"M0,0C1e300,1e300,-1e300,1e300,0,0", "M0,0Q1e300,-1e300,5,5", "M0,0C1e30,0,0,1e30,1,1"}) {
    const PathParseResult r = parsePath(text);
    ASSERT_TRUE(r.ok()) << text;
    const Polyline p = flattenContour(r.path[0], 0.2);
    EXPECT_GE(p.size(), 2u) << text;
    EXPECT_LE(p.size(), 4097u) << text;
  }
}

TEST(Path, FlattensCurvesWithinTolerance) {
  const PathParseResult r = parsePath("M 0 0 Q 50 100 100 0 Z");
  ASSERT_TRUE(r.ok());
  const auto polys = flatten(r.path, 0.1);
  ASSERT_EQ(polys.size(), 1u);
  // The quadratic's apex is at (50, 50); the flattened polygon must reach it.
  double maxY = 0;
  for (const Point& p : polys[0]) maxY = std::max(maxY, p.y);
  EXPECT_NEAR(maxY, 50, 0.1);
}

TEST(Polyline, ResampleKeepsEndsAndSpacing) {
  const Polyline line{{0, 0}, {10, 0}, {10, 10}};
  const Polyline r = resample(line, 5);
  ASSERT_EQ(r.size(), 5u);
  EXPECT_EQ(r.front(), line.front());
  EXPECT_EQ(r.back(), line.back());
  EXPECT_NEAR(r[2].x, 10, 1e-12);
  EXPECT_NEAR(r[2].y, 0, 1e-12);
  EXPECT_NEAR(r[3].y, 5, 1e-12);
  const Polyline dot = resample(Polyline{{3, 4}}, 3);
  EXPECT_EQ(dot.size(), 3u);
}

TEST(Polyline, Measures) {
  const Polyline line{{0, 0}, {3, 4}, {6, 0}};
  EXPECT_DOUBLE_EQ(length(line), 10);
  EXPECT_DOUBLE_EQ(maxChordDeviation(line), 4);
  EXPECT_NEAR(distanceToPolyline({3, 0}, line), 2.4, 1e-12);
  EXPECT_NEAR(projectArcLength({6, 0}, line), 10, 1e-12);
  EXPECT_EQ(dedupe(Polyline{{1, 1}, {1, 1}, {2, 2}}).size(), 2u);
}

// Differential: the scanline fill against the plain point-in-polygon twin.
TEST(Raster, ScanlineFillMatchesReference) {
  const std::vector<std::vector<Polyline>> shapes = {
      {{{10.3, 10.7}, {50.2, 12.1}, {30.5, 40.9}}},
      {{{5, 5}, {60, 5}, {60, 60}, {5, 60}}, {{20, 20}, {20, 40}, {40, 40}, {40, 20}}},  // hole, opposite winding
      {{{0, 0}, {64, 64}, {0, 64}, {64, 0}}},                                             // bow tie
      {{{-10, 30}, {80, 25.5}, {70, 70}}},                                                // clipped
  };
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    GreyImage fast(64, 64), slow(64, 64);
    fillPolygons(fast, shapes[i], 4);
    fillPolygonsReference(slow, shapes[i], 4);
    int differing = 0;
    for (std::size_t k = 0; k < fast.pixels.size(); ++k) differing += fast.pixels[k] != slow.pixels[k];
    EXPECT_LE(differing, 2) << "shape " << i;
    EXPECT_GT(iou(fast, slow), 0.995) << "shape " << i;
  }
}

TEST(Raster, IouOfKnownMasks) {
  GreyImage a(10, 10), b(10, 10), empty(10, 10);
  for (int x = 0; x < 5; ++x) a.at(x, 0) = 255;
  for (int x = 0; x < 10; ++x) b.at(x, 0) = 255;
  EXPECT_DOUBLE_EQ(iou(a, b), 0.5);
  EXPECT_DOUBLE_EQ(iou(empty, empty), 1.0);
  EXPECT_DOUBLE_EQ(iou(a, empty), 0.0);
}

// Differential: the one-pass window resampler against pointAt per point.
TEST(Polyline, ResampleRangeMatchesPointAt) {
  const Polyline line{{0, 0}, {10, 0}, {10, 10}, {3, 12}, {3, 12}, {-5, 30}};
  const double len = length(line);
  for (double s0 : {0.0, 1.5, 0.75 * len})
    for (int n : {2, 3, 6, 24}) {
      const Polyline r = resampleRange(line, s0, len, n);
      ASSERT_EQ(r.size(), std::size_t(n));
      for (int k = 0; k < n; ++k) {
        const Point p = pointAt(line, s0 + (len - s0) * k / (n - 1));
        EXPECT_NEAR(r[k].x, p.x, 1e-9);
        EXPECT_NEAR(r[k].y, p.y, 1e-9);
      }
    }
}
