// diffConclusions (issue 15, `bifa pack diff`): the regions where two grids
// conclude differently, checked on known cases and against a brute-force
// enumeration with the reference evaluator on thousands of generated pairs.
#include "generated_grids.h"
#include "test_support.h"

#include "bifa/grids/evaluator.h"
#include "bifa/validation/conclusion_diff.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace bifa::validation {
namespace {

using namespace test;

std::vector<std::string> stylesAt(const grids::Grid& g, const engine::SegmentAttributes& s) {
  std::vector<std::string> out = grids::evaluate(g, {s}).front().styles;
  std::sort(out.begin(), out.end());
  return out;
}

TEST(ConclusionDiff, SameGridHasNoChanges) {
  const grids::Grid g = gridOf("A1,,,,,,,,,<100,,,,,,,,A1a\nA1,,,,,,,,,>=100,,,,,,,,A1b\n");
  const ConclusionDiff d = diffConclusions(g, g);
  EXPECT_TRUE(d.changes.empty());
  EXPECT_FALSE(d.truncated);
}

// Rows reordered and split differently, same conclusions everywhere.
TEST(ConclusionDiff, RewrittenRowsWithTheSameMeaningHaveNoChanges) {
  const grids::Grid a = gridOf("A1,,,,,,,,,<100,,,,,,,,A1a\nA1,,,,,,,,,>=100,,,,,,,,A1b\n");
  const grids::Grid b =
      gridOf("A1,,,,,,,,,>=100,,,,,,,,A1b\nA1,,,,,,,,,<50,,,,,,,,A1a\nA1,,,,,,,,,>=50 <100,,,,,,,,A1a\n");
  EXPECT_TRUE(diffConclusions(a, b).changes.empty());
}

TEST(ConclusionDiff, MovedThresholdIsOneBoxWithAWitness) {
  const grids::Grid a = gridOf("A1,,,,,,,,,<100,,,,,,,,A1a\nA1,,,,,,,,,>=100,,,,,,,,A1b\n");
  const grids::Grid b = gridOf("A1,,,,,,,,,<120,,,,,,,,A1a\nA1,,,,,,,,,>=120,,,,,,,,A1b\n");
  const ConclusionDiff d = diffConclusions(a, b);
  ASSERT_EQ(d.changes.size(), 1U);
  const ConclusionChange& c = d.changes[0];
  EXPECT_EQ(c.group, engine::SegmentCode::A1);
  EXPECT_EQ(c.before, std::vector<std::string>{"A1b"});
  EXPECT_EQ(c.after, std::vector<std::string>{"A1a"});
  EXPECT_EQ(c.regionText, "LENGX [100..120)");
  EXPECT_GE(c.witness.lengX, 100);
  EXPECT_LT(c.witness.lengX, 120);
  EXPECT_EQ(c.beforeRows, std::vector<std::string>{"r2"});
  EXPECT_EQ(c.afterRows, std::vector<std::string>{"r1"});
  EXPECT_FALSE(c.approximate);
  EXPECT_FALSE(c.unconfirmed);
}

// New gaps and new overlaps are changes of the conclusion set too; a group
// the new grid drops changes wholly to no style.
TEST(ConclusionDiff, GapsOverlapsAndDroppedGroups) {
  const grids::Grid a = gridOf("A1,,,,,,,,,<100,,,,,,,,A1a\nA1,,,,,,,,,>=100,,,,,,,,A1b\nB1,,,,,,,,,,,,,,,,,B1a\n");
  const grids::Grid b = gridOf("A1,,,,,,,,,<80,,,,,,,,A1a\nA1,,,,,,,,,>=100,,,,,,,,A1b\nA1,,,,,,,,,>=150,,,,,,,,A1c\n");
  const ConclusionDiff d = diffConclusions(a, b);
  ASSERT_EQ(d.changes.size(), 3U);
  EXPECT_EQ(d.changes[0].regionText, "LENGX [80..100)");
  EXPECT_EQ(conclusionText(d.changes[0].before), "A1a");
  EXPECT_EQ(conclusionText(d.changes[0].after), "(none)");
  EXPECT_EQ(d.changes[1].regionText, "LENGX [150..400]");
  EXPECT_EQ(conclusionText(d.changes[1].after), "A1b|A1c");
  EXPECT_EQ(d.changes[2].group, engine::SegmentCode::B1);
  EXPECT_EQ(d.changes[2].regionText, "(everything)");
  EXPECT_EQ(conclusionText(d.changes[2].before), "B1a");
  EXPECT_TRUE(d.changes[2].after.empty());
  for (const ConclusionChange& c : d.changes) {
    EXPECT_EQ(stylesAt(a, c.witness), c.before);
    EXPECT_EQ(stylesAt(b, c.witness), c.after);
  }
}

TEST(ConclusionDiff, RelationalAtomsOnCoordinatesAreMarkedApproximate) {
  const grids::Grid a = gridOf("A1,<TAILX,,,,,,,,,,,,,,,,A1a\n");
  const grids::Grid b = gridOf("A1,<TAILX,,,,,,,,>=100,,,,,,,,A1a\n");
  const ConclusionDiff d = diffConclusions(a, b);
  ASSERT_FALSE(d.changes.empty());
  EXPECT_TRUE(d.changes[0].approximate);
  ASSERT_FALSE(d.diagnostics.empty());
  EXPECT_EQ(d.diagnostics[0].code, "validation.approximated");
}

// Brute force: every enumerated point whose conclusion differs lies in
// exactly one change box of that (before, after); every other point in none.
TEST(ConclusionDiff, AgreesWithEnumerationOnGeneratedPairs) {
  std::mt19937_64 rng(20261218);
  const Table shape{gridColumns(), {}};
  const int kCases = 1000;
  int changedCases = 0;
  for (int i = 0; i < kCases; ++i) {
    const Case c = generate(rng);
    const grids::Grid after = gridOn(rng, c.active);
    SCOPED_TRACE("case " + std::to_string(i) + "\nbefore\n" + grids::exportCsv(c.grid) + "after\n" + grids::exportCsv(after));
    const ConclusionDiff d = diffConclusions(c.grid, after);
    ASSERT_FALSE(d.truncated);
    for (const ConclusionChange& x : d.changes) {
      EXPECT_FALSE(x.unconfirmed) << x.regionText;
      EXPECT_NE(x.before, x.after);
      EXPECT_EQ(stylesAt(c.grid, x.witness), x.before);
      EXPECT_EQ(stylesAt(after, x.witness), x.after);
    }
    bool any = false;
    for (const engine::SegmentAttributes& s : samples(c)) {
      const std::vector<std::string> before = stylesAt(c.grid, s), now = stylesAt(after, s);
      const Point p = toPoint(s);
      int inside = 0;
      for (const ConclusionChange& x : d.changes)
        if (contains(shape, x.region.columns, p)) {
          ++inside;
          EXPECT_EQ(x.before, before) << segmentText(s);
          EXPECT_EQ(x.after, now) << segmentText(s);
        }
      EXPECT_EQ(inside, before == now ? 0 : 1) << segmentText(s);
      any = any || before != now;
      if (::testing::Test::HasFailure()) return;
    }
    changedCases += any;
  }
  EXPECT_GT(changedCases, kCases / 2);  // the generator exercises changes
}

}  // namespace
}  // namespace bifa::validation
