#include "bifa/brush/copybook.h"
#include "bifa/brush/image_io.h"
#include "bifa/brush/layout.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace bifa::brush {
namespace {

const std::string kData = std::string(BIFA_TEST_DATA) + "/brush";

struct Moments {
  double count = 0, cx = 0, cy = 0;
  int minX = 1 << 30, maxX = -1, minY = 1 << 30, maxY = -1;
};

Moments moments(const geometry::GreyImage& img) {
  Moments m;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      if (img.at(x, y) >= 128) {
        m.count += 1;
        m.cx += x;
        m.cy += y;
        m.minX = std::min(m.minX, x);
        m.maxX = std::max(m.maxX, x);
        m.minY = std::min(m.minY, y);
        m.maxY = std::max(m.maxY, y);
      }
  if (m.count > 0) { m.cx /= m.count; m.cy /= m.count; }
  return m;
}

TEST(Copybook, KaiGlyphIsNonEmptyAndCentred) {
  const std::vector<std::string> fonts = defaultKaiFonts();
  if (fonts.empty()) FAIL() << "no Kai font installed (scripts/setup installs fonts-arphic-ukai)";
  for (const std::string& path : fonts) {
    Font font;
    ASSERT_TRUE(font.open(path).empty()) << path;
    ASSERT_TRUE(font.hasGlyph(U'永'));
    geometry::GreyImage img;
    ASSERT_TRUE(font.renderGlyph(U'永', img).empty());
    EXPECT_EQ(img.width, 400);
    const Moments m = moments(img);
    EXPECT_GT(m.count, 400 * 400 * 0.05) << path;
    // The ink box sits inside the image and is roughly centred.
    EXPECT_NEAR(0.5 * (m.minX + m.maxX), 200, 40) << path;
    EXPECT_NEAR(0.5 * (m.minY + m.maxY), 200, 40) << path;
    geometry::GreyImage ink;
    GlyphOptions o;
    o.centreInk = true;
    o.size = 256;
    ASSERT_TRUE(font.renderGlyph(U'永', ink, o).empty());
    const Moments mi = moments(ink);
    EXPECT_NEAR(0.5 * (mi.minX + mi.maxX), 128, 3);
    EXPECT_NEAR(0.5 * (mi.minY + mi.maxY), 128, 3);
  }
}

TEST(Copybook, ErrorsLeaveImageUntouched) {
  Font closed;
  geometry::GreyImage img(2, 2, 5);
  EXPECT_FALSE(closed.renderGlyph(U'永', img).empty());
  EXPECT_FALSE(closed.open("/no/such/font.ttf").empty());
  EXPECT_FALSE(closed.isOpen());
  const auto fonts = defaultKaiFonts();
  ASSERT_FALSE(fonts.empty()) << "no Kai font installed (scripts/setup installs fonts-arphic-ukai)";
  Font font;
  ASSERT_TRUE(font.open(fonts[0]).empty());
  GlyphOptions zero;
  zero.size = 0;
  EXPECT_EQ(font.renderGlyph(U'永', img, zero)[0].code, "brush.bad-size");
  EXPECT_EQ(img.width, 2);
  EXPECT_EQ(font.renderGlyph(char32_t(0x10FFFD), img)[0].code, "copybook.missing-glyph");
}

TEST(Copybook, ScanLoadsAndFits) {
  geometry::GreyImage scan(200, 100);
  for (int x = 50; x < 150; ++x) scan.at(x, 50) = 255;
  const std::string path = (std::filesystem::temp_directory_path() / "bifa-scan.png").string();
  ASSERT_TRUE(writePng(path, scan).empty());
  geometry::GreyImage img;
  ASSERT_TRUE(loadScan(path, img, 400).empty());
  EXPECT_EQ(img.width, 400);
  EXPECT_EQ(img.height, 400);
  EXPECT_GT(moments(img).count, 150);
  std::filesystem::remove(path);
}

TEST(Copybook, ScansDecodeTheSameFromEveryFormat) {
  // Table: one 64x48 bar (black 10..54 x 20..28 on white) saved as a grey
  // PNG and as grey, RGB and progressive JPEGs (ImageMagick; JPEG is lossy,
  // so values agree within a few levels). readImage picks the decoder from
  // the first bytes, not from the name.
  const std::string dir = kData + "/scans/";
  geometry::GreyImage png;
  ASSERT_TRUE(readPng(dir + "bar.png", png).empty());
  ASSERT_EQ(png.width, 64);
  ASSERT_EQ(png.height, 48);
  EXPECT_EQ(png.at(32, 24), 255);  // ink: 255 - luminance
  EXPECT_EQ(png.at(2, 2), 0);
  for (const char* name : {"bar.png", "bar-grey.jpg", "bar-rgb.jpg", "bar-progressive.jpg"}) {
    geometry::GreyImage img;
    const Diagnostics ds = readImage(dir + name, img);
    ASSERT_TRUE(ds.empty()) << name << ": " << format(ds[0]);
    ASSERT_EQ(img.width, 64) << name;
    ASSERT_EQ(img.height, 48) << name;
    int worst = 0;
    for (std::size_t i = 0; i < img.pixels.size(); ++i)
      worst = std::max(worst, std::abs(int(img.pixels[i]) - int(png.pixels[i])));
    EXPECT_LE(worst, 40) << name;  // JPEG ringing at the bar's edges
    EXPECT_GE(img.at(32, 24), 240) << name;
    EXPECT_LE(img.at(2, 2), 8) << name;
    geometry::GreyImage fitted;
    ASSERT_TRUE(loadScan(dir + name, fitted, 400).empty()) << name;
    EXPECT_EQ(fitted.width, 400);
    EXPECT_GE(fitted.at(200, 200), 200) << name;  // the bar lands in the middle of the pane
  }
}

// Bad-input folder for scans: each file is marked "load" (decoded, with a
// Warning) or "fail" (image untouched) with its expected diagnostic, which
// names the file.
TEST(Copybook, BadScansGiveTheirExpectedDiagnostic) {
  const std::string dir = kData + "/scans/bad/";
  std::ifstream list(dir + "expected.txt");
  ASSERT_TRUE(list) << "missing " << dir << "expected.txt";
  std::string line;
  int cases = 0;
  while (std::getline(list, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream row(line);
    std::string file, should, code;
    row >> file >> should >> code;
    geometry::GreyImage img(3, 2);
    Diagnostics ds;
    EXPECT_NO_THROW(ds = readImage(dir + file, img)) << file;
    ASSERT_FALSE(ds.empty()) << file;
    EXPECT_EQ(ds[0].code, code) << file;
    EXPECT_EQ(ds[0].where.file, dir + file) << file;
    if (should == "fail") {
      EXPECT_TRUE(hasErrors(ds)) << file;
      EXPECT_EQ(img.width, 3) << file;  // untouched
    } else {
      EXPECT_FALSE(hasErrors(ds)) << file;
      EXPECT_EQ(img.width, 64) << file;
    }
    ++cases;
  }
  EXPECT_EQ(cases, 10);
}

// The documented image limits (image_io.h), at the limit and one above, for
// each reader that can be written here (PNG, PGM); JPEG is covered by the
// huge-claim file in the bad-input folder.
TEST(Copybook, ImageSizeLimitsAtAndAboveTheLimit) {
  const std::string dir = ::testing::TempDir();
  const auto roundTrip = [&](int w, int h, const std::string& ext) {
    const std::string path = dir + "/bifa-limit-" + std::to_string(w) + "x" + std::to_string(h) + ext;
    geometry::GreyImage img(w, h);
    img.pixels.back() = 200;
    const Diagnostics written = ext == ".png" ? writePng(path, img) : writePgm(path, img);
    EXPECT_FALSE(hasErrors(written));
    geometry::GreyImage back(1, 1);
    const Diagnostics ds = readImage(path, back);
    std::filesystem::remove(path);
    if (!ds.empty()) return ds[0].code;
    EXPECT_EQ(back.width, w);
    EXPECT_EQ(back.height, h);
    EXPECT_EQ(back.pixels.back(), 200);
    return std::string("ok");
  };
  for (const std::string ext : {".png", ".pgm"}) {
    SCOPED_TRACE(ext);
    EXPECT_EQ(roundTrip(kMaxImageSide, 1, ext), "ok");
    EXPECT_EQ(roundTrip(kMaxImageSide + 1, 1, ext), "image.too-large");
    EXPECT_EQ(roundTrip(1, kMaxImageSide + 1, ext), "image.too-large");
  }
  // The pixel count: 8192 x 8192 is the limit.
  static_assert(std::int64_t(8192) * 8192 == kMaxImagePixels);
  EXPECT_EQ(roundTrip(8192, 8192, ".png"), "ok");
  EXPECT_EQ(roundTrip(8192, 8193, ".png"), "image.too-large");
}

TEST(Copybook, Utf8Decoding) {
  EXPECT_EQ(decodeUtf8("A永"), std::u32string(U"A永"));
  EXPECT_EQ(decodeUtf8("\xff" "B"), std::u32string(U"B"));
}

TEST(Layout, ColumnsRightToLeftAndGuides) {
  std::vector<geometry::GreyImage> cells;
  for (int i = 0; i < 5; ++i) {
    geometry::GreyImage c(100, 100);
    for (int y = 0; y <= i; ++y) c.at(50, 10 + y) = 255;  // marker: i + 1 pixels
    cells.push_back(c);
  }
  PageLayout l;
  l.cellSize = 100;
  l.perLine = 2;
  l.gap = 10;
  l.margin = 20;
  Diagnostics ds;
  const geometry::GreyImage page = composePage(cells, l, ds);
  EXPECT_TRUE(ds.empty());
  EXPECT_EQ(page.width, 2 * 20 + 3 * 100 + 2 * 10);   // three columns
  EXPECT_EQ(page.height, 2 * 20 + 2 * 100 + 10);      // two per column
  // The first cell is the top of the rightmost column.
  const int x0 = 20 + 2 * 110;
  EXPECT_EQ(page.at(x0 + 50, 20 + 10), 255);
  EXPECT_EQ(page.at(x0 + 50, 20 + 11), 0);
  l.flow = PageFlow::RowsLeftToRight;
  l.guide = Guide::Mi;
  const geometry::GreyImage rows = composePage(cells, l, ds);
  EXPECT_EQ(rows.width, 2 * 20 + 2 * 100 + 10);
  EXPECT_GT(rows.at(20 + 50, 20 + 50), 0);  // guide cross at the first cell's centre
  l.cellSize = 5000;
  EXPECT_EQ(composePage(cells, l, ds).width, 0);
  EXPECT_EQ(ds.back().code, "layout.bad-size");
  EXPECT_EQ(perLineFor(15, 3), 5);
}

TEST(Layout, SheetHasThreePanes) {
  Sheet s;
  s.copybook = geometry::GreyImage(400, 400, 10);
  s.result = geometry::GreyImage(400, 400, 20);
  s.trajectories = drawTrajectories({{{10, 10}, {300, 300}}}, 400);
  s.labels.push_back({{20, 40}, "A1b"});
  s.paneSize = 200;
  Font font;
  const auto fonts = defaultKaiFonts();
  ASSERT_FALSE(fonts.empty()) << "no Kai font: scripts/setup installs fonts-arphic-ukai";
  ASSERT_TRUE(font.open(fonts[0]).empty());
  Diagnostics ds;
  const geometry::GreyImage sheet = composeSheet(s, &font, ds);
  EXPECT_TRUE(ds.empty());
  EXPECT_EQ(sheet.width, 3 * 200 + 4 * 16);
  EXPECT_GT(moments(s.trajectories).count, 300);
}

}  // namespace
}  // namespace bifa::brush
