#include "bifa/brush/image_io.h"

#include "profile_builders.h"
#include "bifa/brush/render.h"
#include "bifa/brush/svg.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <regex>

namespace bifa::brush {
namespace {

using testing::range;

std::string tmp(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("bifa-brush-" + name)).string();
}

TEST(Png, RoundTripIsExact) {
  geometry::GreyImage img(37, 23);
  for (std::size_t i = 0; i < img.pixels.size(); ++i) img.pixels[i] = std::uint8_t((i * 37) % 256);
  const std::string path = tmp("roundtrip.png");
  ASSERT_TRUE(writePng(path, img).empty());
  geometry::GreyImage back;
  ASSERT_TRUE(readPng(path, back).empty());
  EXPECT_EQ(back.width, 37);
  EXPECT_EQ(back.height, 23);
  EXPECT_EQ(back.pixels, img.pixels);
  std::filesystem::remove(path);
}

TEST(Png, BadInputLeavesImageUntouched) {
  geometry::GreyImage img(3, 3, 9);
  EXPECT_FALSE(readPng(tmp("does-not-exist.png"), img).empty());
  EXPECT_EQ(img.width, 3);
  EXPECT_EQ(img.pixels[0], 9);
  EXPECT_FALSE(writePng(tmp("x.png"), geometry::GreyImage{}).empty());
  EXPECT_FALSE(writePng("/nonexistent-dir/x.png", img).empty());
}

TEST(Pgm, RoundTrip) {
  geometry::GreyImage img(5, 4);
  img.at(2, 1) = 200;
  const std::string path = tmp("rt.pgm");
  ASSERT_TRUE(writePgm(path, img).empty());
  geometry::GreyImage back;
  ASSERT_TRUE(readPgm(path, back).empty());
  EXPECT_EQ(back.pixels, img.pixels);
  std::filesystem::remove(path);
}

TEST(Svg, OnePathPerStrokeGroupedPerCharacterWithMetadata) {
  ProfileSet pack;
  pack.name = "t";
  StrokeProfile p;
  p.code = "A1";
  p.ranges = {range(0, 100, 0, 5, 3, 0)};
  pack.profiles["A1"] = p;
  CharacterInput c;
  c.meta = {"U+4E8C", "二", 400, 400};
  c.strokes.push_back({{{100, 150}, {300, 150}}, {0, "A1", "A1b", "rule-7"}, {}, {}});
  c.strokes.push_back({{{80, 250}, {320, 250}}, {0, "A1", "", "a<b&\"c\""}, {}, {}});
  SvgWriter svg(800, 400);
  EXPECT_FALSE(hasErrors(renderCharacter(c, pack, RenderOptions{}, svg)));
  svg.setOffset({400, 0});
  EXPECT_FALSE(hasErrors(renderCharacter(c, pack, RenderOptions{}, svg)));
  const std::string doc = svg.document();
  const auto count = [&](const std::string& re) {
    const std::regex r(re);
    return std::distance(std::sregex_iterator(doc.begin(), doc.end(), r), std::sregex_iterator());
  };
  EXPECT_EQ(count("<g class=\"character\""), 2);
  EXPECT_EQ(count("<path "), 4);
  EXPECT_EQ(count("data-stroke=\"0\""), 2);
  EXPECT_EQ(count("data-stroke=\"1\""), 2);
  EXPECT_EQ(count("data-type=\"A1\" data-style=\"A1b\" data-rule=\"rule-7\""), 2);
  EXPECT_EQ(count("data-rule=\"a&lt;b&amp;&quot;c&quot;\""), 2);
  EXPECT_EQ(count("translate\\(400.00 0.00\\)"), 1);
  EXPECT_EQ(count("fill-rule=\"nonzero\""), 1);
  EXPECT_EQ(count("<g"), count("</g>"));
  EXPECT_NE(doc.find("data-text=\"二\""), std::string::npos);
  EXPECT_EQ(doc.rfind("</svg>\n"), doc.size() - 7);
}

}  // namespace
}  // namespace bifa::brush
