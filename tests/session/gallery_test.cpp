// The rule gallery: which corpus segments a row fires on (checked against
// the compiled CLIPS rules over the whole corpus), their ranking, and the
// pages of tiles.
#include "session_fixture.h"

#include "bifa/inference/inferencer.h"

#include <gtest/gtest.h>

#include <map>

using namespace bifa;

namespace {

using test::corpusSession;

int rowIndex(const grids::Grid& grid, const std::string& id) {
  for (int r = 0; r < int(grid.rows.size()); ++r)
    if (grid.rows[std::size_t(r)].id == id) return r;
  return -1;
}

}  // namespace

// Differential: the gallery's firings (the reference evaluator over the
// stored analyses) equal the rules CLIPS fires on the same segments, row by
// row, over every corpus character.
TEST(Gallery, EveryRowFiresWhereTheClipsRulesFire) {
  const workbench::CorpusIndex& index = corpusSession().corpus();
  ASSERT_GT(index.size(), 6000u);
  const grids::Grid& grid = test::YanSession::get().pack.grid;
  inference::InferencerBuild build = inference::Inferencer::create(test::YanSession::get().pack, test::YanSession::get().analyzer);
  ASSERT_TRUE(build.inferencer);
  std::map<std::string, long> clips;
  for (std::size_t c = 0; c < index.size(); ++c) {
    const std::vector<engine::SegmentAttributes> attributes = inference::segmentAttributes(index.analysis(c));
    for (const inference::SegmentStyle& s : build.inferencer->classify(attributes))
      for (const std::string& rule : s.rules) ++clips[rule];
  }
  long total = 0;
  for (int r = 0; r < int(grid.rows.size()); ++r) {
    const std::vector<workbench::RowFiring> firings = workbench::rowFirings(index, grid, r);
    EXPECT_EQ(long(firings.size()), clips[grid.rows[std::size_t(r)].id]) << grid.rows[std::size_t(r)].id;
    total += long(firings.size());
  }
  EXPECT_GT(total, index.segments() / 2);
}

TEST(Gallery, FiringsAreRankedMostTypicalFirstAndNameEveryRuleThatFired) {
  const workbench::CorpusIndex& index = corpusSession().corpus();
  const grids::Grid& grid = test::YanSession::get().pack.grid;
  const std::vector<workbench::RowFiring> firings = workbench::rowFirings(index, grid, rowIndex(grid, "r74"));
  ASSERT_GT(firings.size(), 20u);
  for (std::size_t k = 0; k < firings.size(); ++k) {
    if (k > 0) {
      EXPECT_LE(firings[k - 1].typicality, firings[k].typicality);
    }
    EXPECT_NE(std::find(firings[k].rules.begin(), firings[k].rules.end(), "r74"), firings[k].rules.end());
    EXPECT_EQ(index.analysis(firings[k].character).segments[std::size_t(firings[k].segment)].code, engine::SegmentCode::E1);
  }
  EXPECT_GT(firings.back().typicality, firings.front().typicality);
}

TEST(Gallery, PagesOfTilesDrawTheStrokeInsideItsCharacter) {
  const grids::Grid& grid = test::YanSession::get().pack.grid;
  const workbench::GalleryPage first = corpusSession().gallery(grid, "r74", 0, 12, 160);
  ASSERT_TRUE(first.rowFound);
  EXPECT_EQ(first.style, "E1c");
  ASSERT_GT(first.total, 12);
  EXPECT_EQ(first.pages, int((first.total + 11) / 12));
  ASSERT_EQ(first.tiles.size(), 12u);
  for (const workbench::GalleryTile& t : first.tiles) {
    EXPECT_EQ(t.type, "E1");
    ASSERT_EQ(t.rendered.width, 160);
    ASSERT_EQ(t.segmentInk.width, 160);
    EXPECT_EQ(t.copybook.width, 160);
    // The stroke alone lies inside the whole character's ink.
    long own = 0, inside = 0;
    for (std::size_t i = 0; i < t.segmentInk.pixels.size(); ++i)
      if (t.segmentInk.pixels[i] > 128) {
        ++own;
        inside += t.rendered.pixels[i] > 0;
      }
    EXPECT_GT(own, 20) << t.character;
    EXPECT_GE(double(inside), 0.95 * double(own)) << t.character;
  }
  const workbench::GalleryPage last = corpusSession().gallery(grid, "r74", 1000, 12, 160);
  EXPECT_EQ(last.page, first.pages - 1);
  EXPECT_EQ(long(last.tiles.size()), first.total - 12L * (first.pages - 1));
}

TEST(Gallery, ARowThatFiresNowhereOrAConflictSaysSo) {
  grids::Grid grid = test::YanSession::get().pack.grid;
  Diagnostics d;
  // HEADX below 0 holds for no segment.
  grids::Row never = grid.rows[std::size_t(rowIndex(grid, "r74"))];
  never.id = "r900";
  never.cells[std::size_t(engine::Attr::HEADX)] = grids::makeCell("<0", engine::Attr::HEADX, {88, 2, "r900"}, d);
  // A copy of r74 with another style: every stroke r74 fires on conflicts.
  grids::Row rival = grid.rows[std::size_t(rowIndex(grid, "r74"))];
  rival.id = "r901";
  rival.style = "E1a";
  grid.rows.push_back(never);
  grid.rows.push_back(rival);
  const workbench::GalleryPage none = corpusSession().gallery(grid, "r900", 0);
  EXPECT_TRUE(none.rowFound);
  EXPECT_EQ(none.total, 0);
  EXPECT_TRUE(none.tiles.empty());
  const workbench::GalleryPage conflict = corpusSession().gallery(grid, "r74", 0);
  ASSERT_GT(conflict.total, 0);
  EXPECT_EQ(conflict.conflicting, conflict.total);
  for (const workbench::GalleryTile& t : conflict.tiles) {
    EXPECT_EQ(t.firing.styles, (std::vector<std::string>{"E1c", "E1a"}));
    EXPECT_NE(std::find(t.firing.rules.begin(), t.firing.rules.end(), "r901"), t.firing.rules.end());
  }
  EXPECT_FALSE(corpusSession().gallery(grid, "r999", 0).rowFound);
}
