// The sample brush (issue 17): a pack's samples load, a bad samples file
// fails with its file, line and column, a style code with samples is drawn
// by stroke transfer near its trajectory, and a code without samples is
// drawn by its profile, pixel for pixel.
#include "test_support.h"

#include "bifa/geometry/polyline.h"

#include <algorithm>
#include <cmath>

namespace bifa::pipeline::test {
namespace {

std::filesystem::path samplesDir() { return dataDir() / "samples"; }

bool hasCode(const Diagnostics& ds, const std::string& code) {
  for (const Diagnostic& d : ds)
    if (d.code == code) return true;
  return false;
}

TEST(SampleBrush, PackWithSamplesLoads) {
  const StyleLoad load = loadStyle((samplesDir() / "with-samples").string(), stylesDir());
  ASSERT_TRUE(load.style.has_value()) << (load.diagnostics.empty() ? "" : format(load.diagnostics[0]));
  const SampleLibrary& s = load.style->samples;
  ASSERT_EQ(s.size(), 2u);
  ASSERT_EQ(s.at("A1").size(), 1u);
  ASSERT_EQ(s.at("B1").size(), 1u);
  EXPECT_EQ(s.at("A1")[0].axis.size(), 3u);
  EXPECT_FALSE(load.style->profiles.profiles.empty());
}

TEST(SampleBrush, PacksWithoutSamplesLoadUnchanged) {
  for (const char* name : {"yan", "liu", "kai-ref"}) {
    const StyleLoad load = loadStyle(name, stylesDir());
    ASSERT_TRUE(load.style.has_value()) << name;
    EXPECT_TRUE(load.style->samples.empty()) << name;
    EXPECT_TRUE(load.style->rules.samplesPath.empty()) << name;
  }
}

TEST(SampleBrush, BadSamplesFileFailsTheStyleWithItsPlace) {
  const StyleLoad load = loadStyle((samplesDir() / "bad-samples").string(), stylesDir());
  EXPECT_FALSE(load.style.has_value());
  ASSERT_TRUE(hasCode(load.diagnostics, "shapes.self-intersecting-outline"));
  for (const Diagnostic& d : load.diagnostics)
    if (d.code == "shapes.self-intersecting-outline") {
      EXPECT_NE(d.where.file.find("samples.json"), std::string::npos) << format(d);
      EXPECT_EQ(d.where.line, 3) << format(d);
      EXPECT_GT(d.where.column, 0) << format(d);
      EXPECT_EQ(d.where.path, "/samples/0/outline") << format(d);
    }
}

TEST(SampleBrush, MissingNamedSamplesFileIsAnError) {
  const StyleLoad load = loadStyle((samplesDir() / "missing-samples").string(), stylesDir());
  EXPECT_FALSE(load.style.has_value());
  EXPECT_TRUE(hasCode(load.diagnostics, "pack.missing-samples"));
}

engine::CharacterTraces oneHorizontal() {
  engine::CharacterTraces t;
  t.id = "h";
  t.strokes.push_back({{{80, 190}, {200, 200}, {320, 210}}, {}, {}, {}});
  return t;
}

int inkPixels(const geometry::GreyImage& img) {
  int n = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) n += img.at(x, y) >= 128;
  return n;
}

TEST(SampleBrush, CodeWithSamplesIsDrawnByTransferNearItsTrajectory) {
  auto pipe = makePipeline("kai-ref");
  ASSERT_TRUE(pipe);
  const StyledCharacter styled = pipe->style(oneHorizontal());
  ASSERT_EQ(styled.segments.size(), 1u);
  Style style = pipe->styleInfo();
  // A lens 20 px thick about a straight axis, serving this segment's code.
  shapes::SampleStroke lens{{{100, 200}, {150, 190}, {250, 190}, {300, 200}, {250, 210}, {150, 210}},
                            {{102, 200}, {200, 200}, {298, 200}}};
  style.samples[styled.segments[0].style] = {lens};
  std::vector<int> used;
  const Rendered bySample = renderStyled(styled, style, 400, true, &used);
  const Rendered byProfile = renderStyled(styled, style.profiles, 400, true);
  ASSERT_FALSE(hasErrors(bySample.diagnostics));
  ASSERT_EQ(used.size(), 1u);
  EXPECT_EQ(used[0], 0);
  ASSERT_EQ(bySample.image.width, 400);
  EXPECT_NE(bySample.image.pixels, byProfile.image.pixels);
  EXPECT_NE(bySample.svg, byProfile.svg);
  // The ink covers the trajectory and stays within the lens's half width
  // (10 px) plus a margin of it.
  const geometry::Polyline& traj = styled.segments[0].points;
  int ink = 0, far = 0;
  for (int y = 0; y < 400; ++y)
    for (int x = 0; x < 400; ++x) {
      if (bySample.image.at(x, y) < 128) continue;
      ++ink;
      if (geometry::distanceToPolyline({x + 0.5, y + 0.5}, traj) > 14.0) ++far;
    }
  EXPECT_GT(ink, 200 * 10);  // about 240 px long, about 20 px thick at the middle
  EXPECT_EQ(far, 0);
  const geometry::Point mid = geometry::pointAt(traj, 0.5 * geometry::length(traj));
  EXPECT_GE(bySample.image.at(int(mid.x), int(mid.y)), 128);
}

TEST(SampleBrush, CodeWithoutSamplesFallsBackToItsProfilePixelForPixel) {
  auto pipe = makePipeline("kai-ref");
  ASSERT_TRUE(pipe);
  const StyledCharacter styled = pipe->style(oneHorizontal());
  Style style = pipe->styleInfo();
  shapes::SampleStroke lens{{{100, 200}, {150, 190}, {250, 190}, {300, 200}, {250, 210}, {150, 210}},
                            {{102, 200}, {200, 200}, {298, 200}}};
  style.samples["no-such-code"] = {lens};
  std::vector<int> used;
  const Rendered bySample = renderStyled(styled, style, 256, true, &used);
  const Rendered byProfile = renderStyled(styled, style.profiles, 256, true);
  ASSERT_EQ(used.size(), 1u);
  EXPECT_EQ(used[0], -1);
  EXPECT_GT(inkPixels(byProfile.image), 0);
  EXPECT_EQ(bySample.image.pixels, byProfile.image.pixels);
  EXPECT_EQ(bySample.svg, byProfile.svg);
}

TEST(SampleBrush, MixedCharacterTransfersOnlyTheCodesWithSamples) {
  auto pipe = makePipeline("kai-ref");
  ASSERT_TRUE(pipe);
  engine::CharacterTraces t = oneHorizontal();
  t.strokes.push_back({{{200, 60}, {201, 200}, {202, 340}}, {}, {}, {}});  // a vertical
  const StyledCharacter styled = pipe->style(t);
  ASSERT_EQ(styled.segments.size(), 2u);
  ASSERT_NE(styled.segments[0].style, styled.segments[1].style);
  Style style = pipe->styleInfo();
  shapes::SampleStroke lens{{{100, 200}, {150, 190}, {250, 190}, {300, 200}, {250, 210}, {150, 210}},
                            {{102, 200}, {200, 200}, {298, 200}}};
  style.samples[styled.segments[0].style] = {lens};
  std::vector<int> used;
  const Rendered r = renderStyled(styled, style, 200, false, &used);
  ASSERT_EQ(used.size(), 2u);
  EXPECT_EQ(used[0], 0);
  EXPECT_EQ(used[1], -1);
  // Per stroke scoring sees the same brush: the sampled stroke alone differs
  // from its profile, the other is the profile's.
  EXPECT_GT(inkPixels(r.image), 0);
}

TEST(SampleBrush, ASampledStrokeCrossingAProfileStrokeLeavesNoHole) {
  auto pipe = makePipeline("kai-ref");
  ASSERT_TRUE(pipe);
  engine::CharacterTraces t = oneHorizontal();
  t.strokes.push_back({{{200, 60}, {201, 200}, {202, 340}}, {}, {}, {}});  // a vertical through it
  const StyledCharacter styled = pipe->style(t);
  ASSERT_EQ(styled.segments.size(), 2u);
  Style style = pipe->styleInfo();
  shapes::SampleStroke lens{{{100, 200}, {150, 190}, {250, 190}, {300, 200}, {250, 210}, {150, 210}},
                            {{102, 200}, {200, 200}, {298, 200}}};
  shapes::SampleStroke reversed = lens;  // the other winding
  std::reverse(reversed.outline.begin(), reversed.outline.end());
  for (const shapes::SampleStroke& sample : {lens, reversed}) {
    style.samples[styled.segments[0].style] = {sample};
    std::vector<int> used;
    const Rendered r = renderStyled(styled, style, 400, false, &used);
    ASSERT_EQ(used[0], 0);
    // Where the two cross, both are ink: the crossing is ink too.
    EXPECT_GE(r.image.at(201, 200), 128);
  }
}

TEST(SampleBrush, PiecesOfACompoundStrokeKeepTheirProfiles) {
  auto pipe = makePipeline("kai-ref");
  ASSERT_TRUE(pipe);
  engine::CharacterTraces t;
  t.id = "hz";
  t.strokes.push_back({{{100, 100}, {200, 100}, {300, 100}, {300, 200}, {300, 300}}, {}, {}, {}});  // a 横折
  const StyledCharacter styled = pipe->style(t);
  ASSERT_EQ(styled.segments.size(), 2u);
  ASSERT_TRUE(styled.segments[0].end.joined);
  Style style = pipe->styleInfo();
  shapes::SampleStroke lens{{{100, 200}, {150, 190}, {250, 190}, {300, 200}, {250, 210}, {150, 210}},
                            {{102, 200}, {200, 200}, {298, 200}}};
  for (const StyledSegment& s : styled.segments) style.samples[s.style] = {lens};
  std::vector<int> used;
  const Rendered bySample = renderStyled(styled, style, 200, false, &used);
  EXPECT_EQ(used, (std::vector<int>{-1, -1}));
  EXPECT_EQ(bySample.image.pixels, renderStyled(styled, style.profiles, 200, false).image.pixels);
}

}  // namespace
}  // namespace bifa::pipeline::test
