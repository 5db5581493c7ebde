// bifa::shapes traceImage, orientAxis and writingOrder (issue 16, step 4).
#include "bifa/shapes/trace.h"
#include "trace_images.h"

#include <gtest/gtest.h>

namespace {

using bifa::shapes::traceImage;
using bifa::test::drawRectangles;
using bifa::test::rectangle;

bool horizontal(const bifa::shapes::TracedStroke& s) {
  const auto d = s.axis.back() - s.axis.front();
  return std::abs(d.x) > std::abs(d.y);
}

TEST(TraceOrder, PlusIsHorizontalThenVerticalInWritingDirection) {
  const auto t = traceImage(drawRectangles(100, 100, {rectangle(10, 44, 90, 56), rectangle(44, 10, 56, 90)}));
  ASSERT_TRUE(t.ok());
  ASSERT_EQ(t.strokes.size(), 2u);
  EXPECT_TRUE(horizontal(t.strokes[0])) << "横 before a crossing 竖 (十)";
  EXPECT_FALSE(horizontal(t.strokes[1]));
  EXPECT_LT(t.strokes[0].axis.front().x, t.strokes[0].axis.back().x) << "left to right";
  EXPECT_LT(t.strokes[1].axis.front().y, t.strokes[1].axis.back().y) << "top to bottom";
  for (const auto& s : t.strokes) EXPECT_EQ(s.axis.size(), s.widths.size());
}

TEST(TraceOrder, ThreeBarsTopToBottomAndThreeColumnsLeftToRight) {
  const auto san = traceImage(drawRectangles(
      100, 100, {rectangle(20, 60, 80, 70), rectangle(20, 15, 80, 25), rectangle(15, 85, 85, 95)}));
  ASSERT_EQ(san.strokes.size(), 3u);
  EXPECT_LT(san.strokes[0].axis.front().y, san.strokes[1].axis.front().y);
  EXPECT_LT(san.strokes[1].axis.front().y, san.strokes[2].axis.front().y);
  const auto chuan = traceImage(drawRectangles(
      100, 100, {rectangle(70, 10, 80, 90), rectangle(20, 10, 30, 90), rectangle(45, 15, 55, 85)}));
  ASSERT_EQ(chuan.strokes.size(), 3u);
  EXPECT_LT(chuan.strokes[0].axis.front().x, chuan.strokes[1].axis.front().x);
  EXPECT_LT(chuan.strokes[1].axis.front().x, chuan.strokes[2].axis.front().x);
}

TEST(TraceOrder, TShapeBarFirst) {
  const auto t = traceImage(drawRectangles(100, 100, {rectangle(10, 10, 90, 22), rectangle(44, 22, 56, 90)}));
  ASSERT_EQ(t.strokes.size(), 2u);
  EXPECT_TRUE(horizontal(t.strokes[0]));
}

TEST(TraceOrder, LeftComponentBeforeRight) {
  // Two short bars on the left (two components, like 氵's dots) and a tall
  // bar on the right that starts above the lower left bar: by the start
  // key alone the tall bar would come second; the component rule puts
  // both left bars first.
  const auto t = traceImage(drawRectangles(
      100, 100, {rectangle(10, 15, 40, 25), rectangle(10, 75, 40, 85), rectangle(60, 10, 70, 90)}));
  ASSERT_TRUE(t.ok());
  ASSERT_EQ(t.strokes.size(), 3u);
  EXPECT_LT(t.strokes[0].axis.front().y, 30.0);
  EXPECT_GT(t.strokes[1].axis.front().y, 70.0) << "the lower left bar before the right bar";
  EXPECT_GT(t.strokes[2].axis.front().x, 55.0);
  // Each came from its own connected ink.
  EXPECT_NE(t.strokes[0].component, t.strokes[1].component);
  EXPECT_NE(t.strokes[1].component, t.strokes[2].component);
}

TEST(TraceOrder, StrokesOfOneShapeShareAComponent) {
  const auto t = traceImage(drawRectangles(100, 100, {rectangle(10, 44, 90, 56), rectangle(44, 10, 56, 90)}));
  ASSERT_EQ(t.strokes.size(), 2u);
  EXPECT_EQ(t.strokes[0].component, t.strokes[1].component);
}

TEST(TraceOrder, EnclosureBeforeItsClosingStroke) {
  // 回-like: a Kai 口 frame (丨 past the bottom, 横折, the bottom 横 past
  // the 折) around a separate bar: the bar comes before the closing 横.
  const auto t = traceImage(drawRectangles(120, 120,
                                           {rectangle(20, 20, 32, 100), rectangle(20, 20, 90, 32), rectangle(78, 20, 90, 80),
                                            rectangle(32, 80, 100, 92), rectangle(44, 50, 66, 58)}));
  ASSERT_TRUE(t.ok());
  ASSERT_EQ(t.strokes.size(), 4u);
  const auto& last = t.strokes.back();
  EXPECT_TRUE(horizontal(last));
  EXPECT_GT(last.axis.front().y, 75.0) << "the closing 横 last";
  const auto& inner = t.strokes[t.strokes.size() - 2];
  EXPECT_NEAR(inner.axis.front().y, 54.0, 4.0) << "the inside just before it";
}

TEST(TraceOrderBadInput, ErrorsAndEmptyImages) {
  EXPECT_FALSE(traceImage(bifa::geometry::GreyImage{}).ok());
  const auto blank = traceImage(bifa::geometry::GreyImage(50, 50, 0));
  EXPECT_TRUE(blank.ok());
  EXPECT_TRUE(blank.strokes.empty());
  EXPECT_EQ(blank.width, 50);
}

}  // namespace
