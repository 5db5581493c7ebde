// The layout helpers the CLI and the workbench share: stacking, side by
// side, guides over a whole image, and the copybook glyph pane.
#include "bifa/brush/copybook.h"
#include "bifa/brush/layout.h"

#include <gtest/gtest.h>

namespace bifa::brush {
namespace {

geometry::GreyImage filled(int w, int h, std::uint8_t v) {
  geometry::GreyImage g(w, h);
  std::fill(g.pixels.begin(), g.pixels.end(), v);
  return g;
}

TEST(LayoutHelpers, StackVerticallyLeftAlignsWithGaps) {
  const geometry::GreyImage s = stackVertically({filled(3, 2, 10), filled(5, 1, 20)}, 4);
  ASSERT_EQ(s.width, 5);
  ASSERT_EQ(s.height, 2 + 4 + 1);
  EXPECT_EQ(s.at(0, 0), 10);
  EXPECT_EQ(s.at(2, 1), 10);
  EXPECT_EQ(s.at(3, 0), 0);  // right of the narrower image: white
  EXPECT_EQ(s.at(0, 3), 0);  // the gap
  EXPECT_EQ(s.at(4, 6), 20);
  EXPECT_EQ(stackVertically({}).width, 0);
}

TEST(LayoutHelpers, SideBySideTopAligns) {
  const geometry::GreyImage s = sideBySide(filled(2, 3, 7), filled(1, 1, 9), 5);
  ASSERT_EQ(s.width, 2 + 5 + 1);
  ASSERT_EQ(s.height, 3);
  EXPECT_EQ(s.at(1, 2), 7);
  EXPECT_EQ(s.at(3, 0), 0);
  EXPECT_EQ(s.at(7, 0), 9);
  EXPECT_EQ(s.at(7, 1), 0);
}

TEST(LayoutHelpers, OverlayGuideIsTheGuideOfABlankCellCombinedWithMax) {
  for (const Guide g : {Guide::Tian, Guide::Mi, Guide::Jiu}) {
    geometry::GreyImage ink = filled(120, 120, 0);
    for (int i = 0; i < 120; ++i) ink.pixels[std::size_t(i) * 121 % ink.pixels.size()] = 200;
    geometry::GreyImage expected = ink, guide(120, 120);
    drawGuide(guide, 0, 0, 120, g, 60, 110);
    for (std::size_t p = 0; p < expected.pixels.size(); ++p)
      expected.pixels[p] = std::max(expected.pixels[p], guide.pixels[p]);
    overlayGuide(ink, g);
    EXPECT_EQ(ink.pixels, expected.pixels) << int(g);
  }
  geometry::GreyImage none = filled(10, 10, 3);
  overlayGuide(none, Guide::None);
  EXPECT_EQ(none.pixels, filled(10, 10, 3).pixels);
}

TEST(LayoutHelpers, CopybookGlyphIsBlankUnlessTheLabelIsOneCharacter) {
  const std::optional<Font> font = openDefaultKaiFont();
  ASSERT_TRUE(font) << "no Kai font: scripts/setup installs fonts-arphic-ukai";
  const auto inkOf = [](const geometry::GreyImage& g) {
    long n = 0;
    for (std::uint8_t v : g.pixels) n += v >= 128;
    return n;
  };
  const geometry::GreyImage one = copybookGlyph("永", &*font, 200);
  EXPECT_EQ(one.width, 200);
  EXPECT_GT(inkOf(one), 2000);
  EXPECT_EQ(inkOf(copybookGlyph("永字", &*font, 200)), 0);
  EXPECT_EQ(inkOf(copybookGlyph("永", nullptr, 200)), 0);
  EXPECT_EQ(copybookGlyph("", &*font, 64).height, 64);
}

}  // namespace
}  // namespace bifa::brush
