// The pipeline on small inputs: metadata, determinism, bad input (issue 4,
// "Bad input": a clear error or a documented clamp, never a crash).
#include "test_support.h"

#include "bifa/brush/profile.h"
#include "bifa/pipeline/fidelity.h"
#include "bifa/brush/context.h"
#include "bifa/pipeline/fit.h"

#include <cmath>
#include <limits>
#include <numbers>

namespace bifa::pipeline::test {
namespace {

engine::CharacterTraces sampleTraces() {
  engine::CharacterTraces t;
  t.id = "sample";
  t.strokes.push_back({{{100, 120}, {200, 118}, {300, 116}}, {}, {}, {}});  // a horizontal
  t.strokes.push_back({{{200, 60}, {201, 200}, {202, 340}}, {}, {}, {}});   // a vertical
  t.strokes.push_back({{{180, 220}, {140, 280}, {90, 330}}, {}, {}, {}});   // a left-falling
  return t;
}

bool hasCode(const Diagnostics& ds, const std::string& code) {
  for (const Diagnostic& d : ds)
    if (d.code == code) return true;
  return false;
}

TEST(Pipeline, StylesEverySegmentAndCarriesMetadataIntoSvg) {
  auto pipe = makePipeline("yan");
  ASSERT_TRUE(pipe);
  EXPECT_TRUE(pipe->hasRules());
  const StyledCharacter s = pipe->style(sampleTraces());
  ASSERT_GE(s.segments.size(), 3u);
  for (const StyledSegment& g : s.segments) {
    EXPECT_EQ(g.style.substr(0, 2), g.type);
    EXPECT_EQ(g.fallback, g.rule.empty());
  }
  const Rendered r = renderStyled(s, pipe->styleInfo().profiles, 200);
  ASSERT_EQ(r.image.width, 200);
  EXPECT_FALSE(hasErrors(r.diagnostics));
  long ink = 0;
  for (auto v : r.image.pixels) ink += v > 127;
  EXPECT_GT(ink, 1000);
  EXPECT_NE(r.svg.find("data-style=\"" + s.segments[0].style + "\""), std::string::npos);
  EXPECT_NE(r.svg.find("data-type=\"" + s.segments[0].type + "\""), std::string::npos);
  EXPECT_NE(r.svg.find("data-stroke=\"0\""), std::string::npos);
  if (!s.segments[0].rule.empty()) {
    EXPECT_NE(r.svg.find("data-rule=\"" + s.segments[0].rule + "\""), std::string::npos);
  }
}

TEST(Pipeline, CompoundStrokesCarryTheirJoins) {
  // A 横折-like trace (east, then a right turn south) is cut at its corner
  // by phase 1; both sides of the cut know the turn (+pi/2 on the y-down
  // page), the free ends do not, and brushInput passes them on.
  std::optional<Pipeline> pipe = makePipeline("yan");
  ASSERT_TRUE(pipe);
  engine::CharacterTraces t;
  t.id = "corner";
  t.strokes.push_back({{{100, 100}, {200, 100}, {300, 100}, {300, 200}, {300, 300}}, {}, {}, {}});
  t.strokes.push_back({{{120, 360}, {280, 356}}, {}, {}, {}});
  const StyledCharacter s = pipe->style(t);
  ASSERT_EQ(s.segments.size(), 3u);
  EXPECT_EQ(s.segments[0].stroke, 0);
  EXPECT_EQ(s.segments[1].stroke, 0);
  EXPECT_FALSE(s.segments[0].start.joined);
  EXPECT_TRUE(s.segments[0].end.joined);
  EXPECT_TRUE(s.segments[1].start.joined);
  EXPECT_FALSE(s.segments[1].end.joined);
  EXPECT_NEAR(s.segments[0].end.turn, std::numbers::pi / 2, 0.1);
  EXPECT_DOUBLE_EQ(s.segments[1].start.turn, s.segments[0].end.turn);
  EXPECT_FALSE(s.segments[2].start.joined);  // another trajectory
  EXPECT_FALSE(s.segments[2].end.joined);
  const brush::CharacterInput in = brushInput(s);
  ASSERT_EQ(in.strokes.size(), 3u);
  EXPECT_TRUE(in.strokes[0].end.joined);
  EXPECT_TRUE(in.strokes[1].start.joined);
  EXPECT_DOUBLE_EQ(in.strokes[1].start.turn, s.segments[1].start.turn);
  EXPECT_FALSE(in.strokes[2].start.joined);
}

TEST(Pipeline, DeterministicOutput) {
  auto a = makePipeline("yan");
  auto b = makePipeline("yan");
  ASSERT_TRUE(a && b);
  const Rendered ra = renderStyled(a->style(sampleTraces()), a->styleInfo().profiles, 160);
  const Rendered rb = renderStyled(b->style(sampleTraces()), b->styleInfo().profiles, 160);
  EXPECT_EQ(ra.image.pixels, rb.image.pixels);
  EXPECT_EQ(ra.svg, rb.svg);
}

TEST(Pipeline, EveryShippedPackLoadsAndDraws) {
  for (const char* name : {"yan", "liu", "kai-ref", "kai-samples"}) {
    auto pipe = makePipeline(name);
    ASSERT_TRUE(pipe) << name;
    const Rendered r = renderStyled(pipe->style(sampleTraces()), pipe->styleInfo(), 128, false);
    EXPECT_EQ(r.image.width, 128) << name;
    EXPECT_FALSE(hasErrors(r.diagnostics)) << name;
  }
}

TEST(PipelineBadInput, UnknownStylePackIsAnError) {
  const StyleLoad load = loadStyle("no-such-style", stylesDir());
  EXPECT_FALSE(load.style.has_value());
  EXPECT_TRUE(hasCode(load.diagnostics, "pack.not-found"));
}

TEST(PipelineBadInput, PackWithoutProfilesIsAnError) {
  const StyleLoad load = loadStyle((dataDir() / "bad/no-profiles").string(), stylesDir());
  EXPECT_FALSE(load.style.has_value());
  EXPECT_TRUE(hasCode(load.diagnostics, "pipeline.no-profiles"));
}

TEST(PipelineBadInput, PackWithBadProfileIsAnError) {
  // Overlapping ranges and a negative radius (docs/stroke-profile.md).
  const StyleLoad load = loadStyle((dataDir() / "bad/bad-profile").string(), stylesDir());
  EXPECT_FALSE(load.style.has_value());
  EXPECT_TRUE(hasCode(load.diagnostics, "profile.range-overlap"));
  EXPECT_TRUE(hasCode(load.diagnostics, "profile.bad-radius"));
}

TEST(PipelineBadInput, UnknownStyleCodeFallsBackOrIsSkipped) {
  auto pipe = makePipeline("yan");
  ASSERT_TRUE(pipe);
  StyledCharacter s = pipe->style(sampleTraces());
  ASSERT_GE(s.segments.size(), 2u);
  s.segments[0].style = "A1z";  // not in Figure 4.5: base-code fallback
  s.segments[1].style = "Q9x";  // nothing to fall back to: skipped
  const Rendered r = renderStyled(s, pipe->styleInfo().profiles, 100);
  EXPECT_TRUE(hasCode(r.diagnostics, "profile.style-fallback"));
  EXPECT_TRUE(hasCode(r.diagnostics, "profile.unknown-style"));
  EXPECT_EQ(r.image.width, 100);
}

TEST(PipelineBadInput, SizesAreCheckedAtTheEntry) {
  auto pipe = makePipeline("yan");
  ASSERT_TRUE(pipe);
  const StyledCharacter s = pipe->style(sampleTraces());
  for (int bad : {0, -5}) {
    const Rendered r = renderStyled(s, pipe->styleInfo().profiles, bad);
    EXPECT_EQ(r.image.width, 0);
    EXPECT_TRUE(hasCode(r.diagnostics, "brush.bad-size"));
  }
  int big = 9000;
  Diagnostics ds;
  EXPECT_TRUE(checkSize(big, ds));
  EXPECT_EQ(big, 8192);
  EXPECT_TRUE(hasCode(ds, "brush.size-clamped"));
}

TEST(PipelineBadInput, ZeroLengthAndBrokenTrajectoriesDoNotCrash) {
  auto pipe = makePipeline("yan");
  ASSERT_TRUE(pipe);
  engine::CharacterTraces t = sampleTraces();
  t.strokes.push_back({{{150, 150}, {150, 150}, {150, 150}}, {}, {}, {}});  // zero length
  t.strokes.push_back({{{150, 150}}, {}, {}, {}});                          // one point
  t.strokes.push_back({{}, {}, {}, {}});                                    // empty
  const double nan = std::numeric_limits<double>::quiet_NaN();
  t.strokes.push_back({{{nan, 10}, {20, 20}}, {}, {}, {}});  // NaN
  const StyledCharacter s = pipe->style(t);
  EXPECT_FALSE(s.diagnostics.empty());
  const Rendered r = renderStyled(s, pipe->styleInfo().profiles, 120);
  EXPECT_EQ(r.image.width, 120);
  // A zero-length segment given to the brush directly: one footprint.
  StyledCharacter dot;
  dot.segments.push_back({0, "A1", "A1", "", true, {{200, 200}, {200, 200}}, {}, {}, {}});
  const Rendered rd = renderStyled(dot, pipe->styleInfo().profiles, 100);
  EXPECT_TRUE(hasCode(rd.diagnostics, "brush.zero-length-trajectory"));
  long ink = 0;
  for (auto v : rd.image.pixels) ink += v > 0;
  EXPECT_GT(ink, 0);
}

TEST(Fidelity, IdenticalMasksScoreOneAndSummaryIsExact) {
  const Outline square = {{{100, 100}, {300, 100}, {300, 300}, {100, 300}}};
  const geometry::GreyImage a = outlineRaster({square}, 128);
  EXPECT_DOUBLE_EQ(geometry::iou(a, a), 1.0);
  const Summary s = summarize({0.5, 1.0, 0.7, 0.9});
  EXPECT_EQ(s.count, 4u);
  EXPECT_DOUBLE_EQ(s.mean, 0.775);
  EXPECT_DOUBLE_EQ(s.median, 0.8);
  EXPECT_DOUBLE_EQ(s.min, 0.5);
}

TEST(Fit, RecoversTheWidthOfASyntheticStroke) {
  // A straight bar 24 px thick with rounded-off ends: the fitted A1 profile
  // should be close to half-width 12 across travel, and reproducible.
  std::vector<FitStroke> strokes;
  for (int k = 0; k < 10; ++k) {
    const double y = 60 + 30 * k;
    FitStroke fs;
    fs.segments.push_back({0, "A1", "A1", "", true, {{110, y}, {290, y}}, {}, {}, {}});
    fs.outline = {{{100, y - 12}, {300, y - 12}, {300, y + 12}, {100, y + 12}}};
    strokes.push_back(fs);
  }
  StyleLoad yan = loadStyle("yan", stylesDir());
  ASSERT_TRUE(yan.style);
  FitOptions o;
  o.passes = 1;
  const FitResult a = fitProfiles(strokes, yan.style->profiles, "synthetic", o);
  const FitResult b = fitProfiles(strokes, yan.style->profiles, "synthetic", o);
  EXPECT_EQ(brush::toJson(a.pack), brush::toJson(b.pack));
  const brush::StrokeProfile* p = a.pack.find("A1");
  ASSERT_NE(p, nullptr);
  EXPECT_NEAR(p->sample(0.5).minor, 12.0, 1.5);
  bool sawA1 = false;
  for (const CodeFit& c : a.codes)
    if (c.code == "A1") {
      sawA1 = true;
      EXPECT_EQ(c.source, ProfileSource::Fitted);
      EXPECT_STREQ(sourceName(c.source), "fitted");
      EXPECT_GT(c.fittedIou, 0.9);
    }
  EXPECT_TRUE(sawA1);
  EXPECT_NE(a.pack.find("H1b"), nullptr);  // every code is present
}

TEST(Fit, SourceNames) {
  // What bifa fit-profiles prints in its "source" column.
  const std::pair<ProfileSource, const char*> cases[] = {{ProfileSource::Fitted, "fitted"},
                                                         {ProfileSource::Base, "base"},
                                                         {ProfileSource::Template, "template"},
                                                         {ProfileSource::None, "none"}};
  for (const auto& [source, name] : cases) EXPECT_STREQ(sourceName(source), name);
  EXPECT_EQ(CodeFit{}.source, ProfileSource::None);
}

TEST(Fit, LearnsThatCrowdedStrokesAreThinner) {
  // Characters of two parallel bars: 30 px apart they are 12 px thick, 250
  // px apart 24 px. Step 3 (knot context) must learn the room slopes, so
  // that the same code is drawn thin beside a neighbour and thick alone,
  // reading only the trajectories.
  std::vector<FitStroke> strokes;
  for (int k = 0; k < 100; ++k) {
    const double gap = k % 2 ? 30.0 : 250.0, half = k % 2 ? 6.0 : 12.0;
    auto segments = std::make_shared<std::vector<StyledSegment>>();
    auto outlines = std::make_shared<std::vector<Outline>>();
    for (int i = 0; i < 2; ++i) {
      const double y = 100.0 + i * gap;
      segments->push_back({i, "A1", "A1", "", true, {{110, y}, {290, y}}, {}, {}, {}});
      outlines->push_back({{{100, y - half}, {300, y - half}, {300, y + half}, {100, y + half}}});
    }
    for (int i = 0; i < 2; ++i) {
      FitStroke fs;
      fs.segments = {(*segments)[std::size_t(i)]};
      fs.outline = (*outlines)[std::size_t(i)];
      fs.characterStrokes = 2;
      fs.character = outlines;
      fs.index = i;
      fs.characterSegments = segments;
      strokes.push_back(fs);
    }
  }
  StyleLoad yan = loadStyle("yan", stylesDir());
  ASSERT_TRUE(yan.style);
  FitOptions o;
  o.passes = 1;
  o.rounds = 1;  // then step 3 and one more round with the context (the default)
  const auto midMinor = [](const brush::ProfileSet& pack, double gap) {
    brush::CharacterInput ch;
    for (int i = 0; i < 2; ++i) {
      const double y = 100.0 + i * gap;
      ch.strokes.push_back({{{110, y}, {290, y}}, {i, "A1", "A1", ""}, {}, {}});
    }
    const brush::StrokeProfile* p = pack.find("A1");
    const brush::StrokeProfile a = brush::adapted(*p, 180.0, 2, {}, {}, brush::strokeContext(ch, 0, *p));
    return a.sample(0.5).minor;
  };
  const FitResult with = fitProfiles(strokes, yan.style->profiles, "synthetic", o);
  ASSERT_TRUE(with.pack.find("A1"));
  EXPECT_TRUE(with.pack.find("A1")->usesContext());
  EXPECT_NEAR(midMinor(with.pack, 30.0), 6.0, 1.5);
  EXPECT_NEAR(midMinor(with.pack, 250.0), 12.0, 1.5);
  // Without step 3 one width serves both.
  o.contextSlopes = false;
  o.contextRounds = 0;
  const FitResult without = fitProfiles(strokes, yan.style->profiles, "synthetic", o);
  EXPECT_FALSE(without.pack.find("A1")->usesContext());
  EXPECT_DOUBLE_EQ(midMinor(without.pack, 30.0), midMinor(without.pack, 250.0));
}

}  // namespace
}  // namespace bifa::pipeline::test
