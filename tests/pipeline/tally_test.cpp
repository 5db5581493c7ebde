// FidelityTally, fitStrokes and characterSheet: the library side of
// `bifa eval fidelity`, `bifa fit-profiles` and `bifa render --sheet`.
#include "test_support.h"

#include "bifa/corpus/corpus.h"
#include "bifa/pipeline/fidelity.h"
#include "bifa/pipeline/fit.h"

namespace bifa::pipeline {
namespace {

CharacterScore score(double iou, std::vector<double> strokes) {
  CharacterScore s;
  s.iou = iou;
  s.strokeIou = std::move(strokes);
  return s;
}

TEST(FidelityTally, SummaryPerTypeAndWorst) {
  FidelityTally t;
  t.add(score(0.9, {0.8, 0.9}), {"横", "竖"});
  t.add(score(0.7, {0.6}), {"横"});
  t.add(score(0.9, {0.5, 0.4}), {"点"});  // the second stroke has no name
  t.add(score(0.95, {}), {});
  const Summary s = t.summary();
  EXPECT_EQ(s.count, 4u);
  EXPECT_DOUBLE_EQ(s.min, 0.7);
  EXPECT_DOUBLE_EQ(s.median, 0.9);
  const auto rows = t.perType();
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0].first, "横");  // most strokes first
  EXPECT_EQ(rows[0].second.count, 2u);
  EXPECT_DOUBLE_EQ(rows[0].second.mean, 0.7);
  // Ties (one stroke each) by name: "?" < "点" < "竖" in UTF-8 byte order.
  EXPECT_EQ(rows[1].first, "?");
  EXPECT_EQ(rows[2].first, "点");
  EXPECT_EQ(rows[3].first, "竖");
  EXPECT_EQ(t.worst(2), (std::vector<std::size_t>{1, 0}));  // 0.7, then the first 0.9
  EXPECT_EQ(t.worst(10).size(), 4u);
  EXPECT_TRUE(t.worst(0).empty());
}

TEST(FitStrokes, OneFitStrokePerStrokeWithSegmentsAndOutline) {
  auto pipe = test::makePipeline("yan");
  ASSERT_TRUE(pipe);
  const corpus::CharacterLoad ch = corpus::loadCharacter(BIFA_DATA_DIR, "永");
  ASSERT_TRUE(ch.character);
  const StyledCharacter styled = pipe->style(corpus::tracesOf(*ch.character));
  std::vector<Outline> outlines;
  for (const corpus::CorpusStroke& s : ch.character->strokes) outlines.push_back(corpus::outlinePolygons(s, 400.0));
  const std::size_t strokes = outlines.size();
  outlines[1].clear();  // a stroke without an outline is left out
  const std::vector<FitStroke> fit = fitStrokes(styled, outlines);
  ASSERT_EQ(fit.size(), strokes - 1);
  std::size_t segments = 0;
  for (const FitStroke& f : fit) {
    EXPECT_NE(f.index, 1);
    EXPECT_EQ(f.character, fit.front().character);  // shared, not copied
    EXPECT_EQ(f.character->size(), strokes);
    EXPECT_EQ(f.characterSegments->size(), styled.segments.size());
    EXPECT_EQ(f.characterStrokes, styled.trajectories);
    for (const StyledSegment& g : f.segments) EXPECT_EQ(g.stroke, f.index);
    segments += f.segments.size();
  }
  std::size_t expected = 0;
  for (const StyledSegment& g : styled.segments) expected += g.stroke != 1;
  EXPECT_EQ(segments, expected);
}

TEST(CharacterSheet, ThreePanesAndTheSegmentLabels) {
  auto pipe = test::makePipeline("yan");
  ASSERT_TRUE(pipe);
  const corpus::CharacterLoad ch = corpus::loadCharacter(BIFA_DATA_DIR, "永");
  ASSERT_TRUE(ch.character);
  const engine::CharacterTraces traces = corpus::tracesOf(*ch.character);
  const StyledCharacter styled = pipe->style(traces);
  const Rendered r = renderStyled(styled, pipe->styleInfo().profiles, 400, false);
  Diagnostics ds;
  const geometry::GreyImage blank(400, 400);
  const geometry::GreyImage sheet = characterSheet(styled, traces, blank, r.image, nullptr, "result", "copybook", ds);
  EXPECT_FALSE(hasErrors(ds));
  EXPECT_GT(sheet.width, 3 * 400);
  EXPECT_GE(sheet.height, 400);
  // The result pane holds ink, the blank copybook pane none.
  long left = 0, middle = 0;
  for (int y = 0; y < sheet.height; ++y)
    for (int x = 0; x < sheet.width; ++x) {
      const int v = sheet.pixels[std::size_t(y) * std::size_t(sheet.width) + std::size_t(x)];
      if (x < 380) left += v >= 128;
      if (x > 440 && x < 800) middle += v >= 128;
    }
  EXPECT_EQ(left, 0);  // guides are lighter than 128
  EXPECT_GT(middle, 4000);
}

}  // namespace
}  // namespace bifa::pipeline
