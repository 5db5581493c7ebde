// EditSession::refresh: what the workbench does after each change.
#include "session_fixture.h"

#include "bifa/corpus/corpus.h"

#include <gtest/gtest.h>

using namespace bifa;

namespace {

engine::CharacterTraces yong() {
  const corpus::CharacterLoad load = corpus::loadCharacter(BIFA_DATA_DIR, "永");
  EXPECT_TRUE(load.character);
  return corpus::tracesOf(*load.character);
}

long ink(const geometry::GreyImage& image) {
  long n = 0;
  for (std::uint8_t v : image.pixels) n += v > 0;
  return n;
}

}  // namespace

TEST(EditSession, RecompilesAndRevalidatesOnlyWhenTheGridChanges) {
  workbench::EditSession session = test::YanSession::get().session();
  grids::Grid grid = test::YanSession::get().pack.grid;
  const engine::CharacterTraces traces = yong();
  const workbench::Refresh first = session.refresh(grid, traces, 1);
  EXPECT_TRUE(first.gridChanged);
  EXPECT_TRUE(first.compiled);
  ASSERT_TRUE(first.styled);
  EXPECT_EQ(first.result.width, 400);
  EXPECT_GT(ink(first.result), 1000);
  const workbench::Refresh again = session.refresh(grid, traces, 2);
  EXPECT_FALSE(again.gridChanged);
  EXPECT_EQ(again.report.findings.size(), first.report.findings.size());
  EXPECT_EQ(again.result.pixels, first.result.pixels);
  // r74 (E1 -> E1c) styles 永's first dot: restyled, the picture changes.
  for (grids::Row& row : grid.rows)
    if (row.id == "r74") row.style = "E1a";
  const workbench::Refresh edited = session.refresh(grid, traces, 3);
  EXPECT_TRUE(edited.gridChanged);
  EXPECT_NE(edited.result.pixels, first.result.pixels);
  EXPECT_EQ(edited.styled->segments[0].style, "E1a");
}

TEST(EditSession, ANewerRequestCancelsTheOlder) {
  workbench::EditSession session = test::YanSession::get().session();
  const std::atomic<std::uint64_t> latest{5};
  const workbench::Refresh r = session.refresh(test::YanSession::get().pack.grid, yong(), 4, &latest);
  EXPECT_TRUE(r.cancelled);
  EXPECT_FALSE(r.styled);
  EXPECT_TRUE(r.result.pixels.empty());
  // The cancelled request left nothing half done: the next one compiles.
  const workbench::Refresh next = session.refresh(test::YanSession::get().pack.grid, yong(), 5, &latest);
  EXPECT_FALSE(next.cancelled);
  EXPECT_TRUE(next.gridChanged);
  EXPECT_TRUE(next.compiled);
}

// A cell that does not parse: the grid does not compile, the session says
// why, and the character is still drawn with every segment's base code.
TEST(EditSession, AGridThatDoesNotCompileStillDrawsAndSaysWhy) {
  workbench::EditSession session = test::YanSession::get().session();
  grids::Grid grid = test::YanSession::get().pack.grid;
  Diagnostics parse;
  grid.rows[1].cells[std::size_t(engine::Attr::STRKN)] = grids::makeCell("<<4", engine::Attr::STRKN, {2, 7, "r2"}, parse);
  ASSERT_TRUE(hasErrors(parse));
  const workbench::Refresh r = session.refresh(grid, yong());
  EXPECT_FALSE(r.compiled);
  bool named = false;
  for (const Diagnostic& d : r.diagnostics) named |= d.code == "compile.invalid-cell";
  EXPECT_TRUE(named);
  ASSERT_TRUE(r.styled);
  for (const pipeline::StyledSegment& s : r.styled->segments) EXPECT_TRUE(s.fallback);
  EXPECT_GT(ink(r.result), 1000);
}
