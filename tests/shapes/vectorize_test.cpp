// bifa::shapes vectorize: threshold, speck removal and potrace (seed 001
// §2.3 step 2, §4.1), with seed 001 §4.3's orientation.
#include "bifa/brush/image_io.h"
#include "bifa/shapes/vectorize.h"
#include "trace_images.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace {

using bifa::geometry::GreyImage;
using bifa::shapes::signedArea;
using bifa::shapes::vectorize;
using bifa::shapes::VectorizeOptions;
using bifa::test::drawRectangles;
using bifa::test::drawRing;
using bifa::test::rectangle;

bool hasCode(const bifa::Diagnostics& diagnostics, const std::string& code) {
  return std::any_of(diagnostics.begin(), diagnostics.end(),
                     [&](const bifa::Diagnostic& d) { return d.code == code; });
}

const std::string kData = std::string(BIFA_TEST_DATA) + "/shapes/trace/";

TEST(Vectorize, FilledRectangleIsOneClockwiseContourOfItsArea) {
  const GreyImage image = drawRectangles(64, 48, {rectangle(10, 8, 50, 30)});
  const auto v = vectorize(image);
  ASSERT_TRUE(v.ok());
  ASSERT_EQ(v.shapes.size(), 1u);
  EXPECT_TRUE(v.shapes[0].holes.empty());
  const double area = signedArea(v.shapes[0].outer);
  EXPECT_GT(area, 0.0) << "outer contours are clockwise (seed 001 §4.3)";
  // potrace rounds the corners a little: within 2% of 40 x 22.
  EXPECT_NEAR(area, 40.0 * 22.0, 0.02 * 40.0 * 22.0);
  const auto box = bifa::geometry::bounds(v.shapes[0].outer);
  EXPECT_NEAR(box.min.x, 10.0, 0.5);
  EXPECT_NEAR(box.min.y, 8.0, 0.5);
  EXPECT_NEAR(box.max.x, 50.0, 0.5);
  EXPECT_NEAR(box.max.y, 30.0, 0.5);
}

TEST(Vectorize, RingHasClockwiseOuterAndAnticlockwiseHole) {
  const GreyImage image = drawRing(80, 80, 40, 40, 15, 30);
  const auto v = vectorize(image);
  ASSERT_TRUE(v.ok());
  ASSERT_EQ(v.shapes.size(), 1u);
  ASSERT_EQ(v.shapes[0].holes.size(), 1u);
  const double pi = std::acos(-1.0);
  EXPECT_NEAR(signedArea(v.shapes[0].outer), pi * 30 * 30, 0.03 * pi * 30 * 30);
  EXPECT_NEAR(signedArea(v.shapes[0].holes[0]), -pi * 15 * 15, 0.05 * pi * 15 * 15);
}

TEST(Vectorize, IslandInsideAHoleIsItsOwnShape) {
  GreyImage image = drawRing(80, 80, 40, 40, 15, 30);
  for (int y = 35; y < 45; ++y)
    for (int x = 35; x < 45; ++x) image.at(x, y) = 255;
  const auto v = vectorize(image);
  ASSERT_TRUE(v.ok());
  ASSERT_EQ(v.shapes.size(), 2u);
  int withHole = 0;
  for (const auto& s : v.shapes) {
    EXPECT_GT(signedArea(s.outer), 0.0);
    withHole += s.holes.empty() ? 0 : 1;
  }
  EXPECT_EQ(withHole, 1);
}

TEST(Vectorize, SpecksBelowTheSizeVanish) {
  GreyImage image = drawRectangles(64, 64, {rectangle(10, 10, 40, 40)});
  image.at(55, 55) = 255;                                   // a 1 px speck
  for (int y = 50; y < 52; ++y) image.at(5, y) = 255;       // 2 px
  for (int y = 20; y < 22; ++y) image.at(25, y) = 0;        // a 2 px pinhole in the square
  for (int y = 2; y < 5; ++y)
    for (int x = 50; x < 53; ++x) image.at(x, y) = 255;     // 9 px: kept at the default 8
  const auto v = vectorize(image);
  ASSERT_TRUE(v.ok());
  EXPECT_EQ(v.specksRemoved, 3);
  EXPECT_TRUE(hasCode(v.diagnostics, "vectorize.specks-removed"));
  ASSERT_EQ(v.shapes.size(), 2u);
  for (const auto& s : v.shapes) EXPECT_TRUE(s.holes.empty());

  VectorizeOptions keepAll;
  keepAll.minSpeckArea = 0;
  const auto all = vectorize(image, keepAll);
  EXPECT_EQ(all.specksRemoved, 0);
  EXPECT_EQ(all.shapes.size(), 4u);
}

TEST(Vectorize, OtsuSplitsTwoGreysInTheMiddleAndAFixedLevelIsObeyed) {
  GreyImage image(40, 40, 20);
  for (int y = 10; y < 30; ++y)
    for (int x = 10; x < 30; ++x) image.at(x, y) = 200;
  EXPECT_EQ(bifa::shapes::otsuLevel(image), 110);
  EXPECT_EQ(bifa::shapes::otsuLevel(GreyImage(5, 5, 77)), 128);
  EXPECT_EQ(vectorize(image).shapes.size(), 1u);
  VectorizeOptions fixed;
  fixed.level = 10;  // everything is ink now
  const auto v = vectorize(image, fixed);
  EXPECT_EQ(v.level, 10);
  EXPECT_TRUE(hasCode(v.diagnostics, "vectorize.all-ink"));
  fixed.level = 201;  // nothing is
  EXPECT_TRUE(vectorize(image, fixed).shapes.empty());
  fixed.level = 300;
  EXPECT_TRUE(hasCode(vectorize(image, fixed).diagnostics, "vectorize.bad-option"));
}

TEST(Vectorize, GreyScanWithNoiseTracesLikeTheCleanOne) {
  // An anti-aliased square on paper with a little deterministic noise.
  GreyImage image = drawRectangles(64, 64, {rectangle(16.3, 16.7, 47.6, 47.2)});
  unsigned state = 12345u;
  for (auto& p : image.pixels) {
    state = state * 1103515245u + 12345u;
    const int noise = int((state >> 16) % 41) - 20;
    p = std::uint8_t(std::clamp(int(p) + noise, 0, 255));
  }
  const auto v = vectorize(image);
  ASSERT_TRUE(v.ok());
  ASSERT_EQ(v.shapes.size(), 1u);
  EXPECT_NEAR(signedArea(v.shapes[0].outer), 31.3 * 30.5, 40.0);
}

// Bad input: each a clear diagnostic or a documented graceful result.
TEST(VectorizeBadInput, EmptyImageIsAnError) {
  const auto v = vectorize(GreyImage{});
  EXPECT_FALSE(v.ok());
  EXPECT_TRUE(hasCode(v.diagnostics, "vectorize.empty-image"));
}

TEST(VectorizeBadInput, AllWhiteGivesNoShapesAndAWarning) {
  const auto v = vectorize(GreyImage(32, 32, 0));
  EXPECT_TRUE(v.ok());
  EXPECT_TRUE(v.shapes.empty());
  EXPECT_TRUE(hasCode(v.diagnostics, "vectorize.no-ink"));
}

TEST(VectorizeBadInput, AllBlackIsTheFrameWithAWarning) {
  const auto v = vectorize(GreyImage(32, 20, 255));
  EXPECT_TRUE(v.ok());
  ASSERT_EQ(v.shapes.size(), 1u);
  EXPECT_NEAR(signedArea(v.shapes[0].outer), 32.0 * 20.0, 8.0);
  EXPECT_TRUE(hasCode(v.diagnostics, "vectorize.all-ink"));
}

TEST(VectorizeBadInput, OnePixelImage) {
  // An inked 1x1 image is a 1 px speck: removed, so no shapes (a warning).
  const auto v = vectorize(GreyImage(1, 1, 255));
  EXPECT_TRUE(v.ok());
  EXPECT_TRUE(v.shapes.empty());
  EXPECT_TRUE(hasCode(v.diagnostics, "vectorize.no-ink"));
  VectorizeOptions keepAll;
  keepAll.minSpeckArea = 0;
  const auto kept = vectorize(GreyImage(1, 1, 255), keepAll);
  ASSERT_EQ(kept.shapes.size(), 1u);
  EXPECT_GT(signedArea(kept.shapes[0].outer), 0.0);
}

TEST(VectorizeBadInput, OversizeImageIsRefused) {
  GreyImage wide(bifa::shapes::kMaxTraceSide + 1, 1, 0);
  const auto v = vectorize(wide);
  EXPECT_FALSE(v.ok());
  EXPECT_TRUE(hasCode(v.diagnostics, "vectorize.too-large"));
  // A size and pixel buffer that disagree are refused, not read past.
  GreyImage liar;
  liar.width = 100;
  liar.height = 100;
  EXPECT_TRUE(hasCode(vectorize(liar).diagnostics, "vectorize.empty-image"));
}

TEST(VectorizeBadInput, ImageFilesAreCheckedByTheReaders) {
  GreyImage image;
  EXPECT_TRUE(bifa::brush::readImage(kData + "square.png", image).empty());
  const auto v = vectorize(image);
  ASSERT_EQ(v.shapes.size(), 1u);
  EXPECT_NEAR(signedArea(v.shapes[0].outer), 256.0, 6.0);

  GreyImage untouched;
  EXPECT_TRUE(hasCode(bifa::brush::readImage(kData + "bad/truncated.png", untouched), "image.bad-png"));
  EXPECT_TRUE(hasCode(bifa::brush::readImage(kData + "bad/not-a-jpeg.jpg", untouched), "image.bad-jpeg"));
  EXPECT_TRUE(hasCode(bifa::brush::readImage(kData + "bad/huge.pgm", untouched), "image.too-large"));
  EXPECT_EQ(untouched.width, 0);
}

}  // namespace
