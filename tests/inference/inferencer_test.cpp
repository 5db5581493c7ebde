// The Inferencer on hand-made and real characters: per-segment styles,
// flags, explanation and why-not.
#include "test_support.h"

#include "bifa/grids/csv.h"

#include <algorithm>

namespace bifa::inference {
namespace {

// A two-row grid where both rows match any A1 with LENGX >= 100: a conflict
// on long A1s, a gap on short ones, and one style for B1.
RulePack tinyPack() {
  RulePack p;
  p.name = "tiny";
  p.gridCsv =
      "INPUT,HEADX,HEADY,TAILX,TAILY,STRKN,MAXX,MAXY,NTH,LENGX,LENGY,HEAD,TAIL,BEFORE1,NEXT1,BEFORE2,NEXT2,STYLE\n"
      "A1,,,,,,,,,>=100,,,,,,,,A1a\n"
      "A1,,,,,,,,,>=100 <300,,,,,,,,A1b\n"
      "B1,,,,,,,,=STRKN,,,,,,,,,B1a\n"
      "B1,,,,,,,,=STRKN,,>=10,,,,,,,B1a\n";
  grids::CsvImport g = grids::importCsv(p.gridCsv, "tiny.csv", "tiny");
  EXPECT_TRUE(g.ok());
  p.grid = g.grid;
  return p;
}

engine::SegmentAttributes segment(engine::SegmentCode code, double lengX, double lengY, int nth, int strkn) {
  engine::SegmentAttributes a;
  a.input = code;
  a.lengX = lengX;
  a.lengY = lengY;
  a.nth = nth;
  a.strkn = strkn;
  return a;
}

TEST(Inferencer, FlagsGapsConflictsAndAgreement) {
  auto inf = test::makeInferencer(tinyPack(), engine::Analyzer());
  ASSERT_TRUE(inf);
  const std::vector<engine::SegmentAttributes> segs = {
      segment(engine::SegmentCode::A1, 150, 5, 1, 3),  // r1 and r2: conflict
      segment(engine::SegmentCode::A1, 50, 5, 2, 3),   // none
      segment(engine::SegmentCode::B1, 5, 200, 3, 3),  // r3 and r4 agree on B1a
  };
  Diagnostics diags;
  bool complete = false;
  const std::vector<SegmentStyle> got = inf->classify(segs, &diags, &complete);
  ASSERT_EQ(got.size(), 3u);
  EXPECT_TRUE(complete);
  EXPECT_EQ(got[0].outcome, engine::Outcome::Conflicting);
  EXPECT_FALSE(got[0].style);
  EXPECT_EQ(got[0].styles.size(), 2u);
  EXPECT_EQ(got[1].outcome, engine::Outcome::NoStyle);
  EXPECT_TRUE(got[1].rules.empty());
  EXPECT_EQ(got[2].outcome, engine::Outcome::Agreeing);
  EXPECT_EQ(got[2].style, "B1a");
  EXPECT_EQ(got[2].rules.size(), 2u);
  EXPECT_TRUE(std::any_of(diags.begin(), diags.end(), [](const Diagnostic& d) { return d.code == "rules.no-style"; }));
  EXPECT_TRUE(compare(got, inf->reference(segs)).empty());
}

TEST(Inferencer, ExplainAndWhyNot) {
  auto inf = test::makeInferencer(tinyPack(), engine::Analyzer());
  ASSERT_TRUE(inf);
  const engine::SegmentAttributes b1 = segment(engine::SegmentCode::B1, 5, 8, 3, 3);
  const std::vector<SegmentStyle> got = inf->classify(std::vector{b1});
  ASSERT_EQ(got[0].rules, std::vector<std::string>{"r3"});
  const auto why = inf->explain(b1, got[0].rules);
  ASSERT_EQ(why.size(), 1u);
  EXPECT_EQ(why[0].ruleId, "r3");
  EXPECT_TRUE(why[0].matches);
  ASSERT_EQ(why[0].cells.size(), 2u);  // INPUT and NTH
  EXPECT_EQ(why[0].cells[1].attribute, engine::Attr::NTH);
  EXPECT_EQ(why[0].cells[1].condition, "=STRKN");
  EXPECT_EQ(why[0].cells[1].value, "3");
  EXPECT_EQ(why[0].cells[1].related, "STRKN=3");

  const auto misses = inf->whyNot(b1);
  ASSERT_EQ(misses.size(), 1u);  // r4: same INPUT, LENGY 8 < 10; A1 rows are not listed
  EXPECT_EQ(misses[0].ruleId, "r4");
  EXPECT_EQ(misses[0].firstFailure.attribute, engine::Attr::LENGY);
  ASSERT_TRUE(misses[0].distance);
  EXPECT_DOUBLE_EQ(*misses[0].distance, 2.0);
  EXPECT_EQ(misses[0].failingCells, 1);
  EXPECT_TRUE(inf->explain(b1, {"r99"}).empty());
}

TEST(Inferencer, YongOnTheYanGrid) {
  auto inf = test::yanInferencer();
  ASSERT_TRUE(inf);
  const engine::CharacterTraces yong = test::yongTraces();
  ASSERT_FALSE(yong.strokes.empty());
  const CharacterInference r = inf->infer(yong);
  ASSERT_EQ(r.segments.size(), r.analysis.segments.size());
  ASSERT_FALSE(r.segments.empty());
  EXPECT_TRUE(r.complete);
  for (std::size_t i = 0; i < r.segments.size(); ++i) {
    const engine::SegmentAttributes& a = r.analysis.segments[i].attributes;
    // Every fired rule's cells hold, and every near miss really fails.
    for (const grids::RowExplanation& e : inf->explain(a, r.segments[i].rules)) {
      EXPECT_TRUE(e.matches);
      for (const grids::CellExplanation& c : e.cells) EXPECT_TRUE(c.holds) << e.ruleId;
    }
    for (const grids::NearMiss& m : inf->whyNot(a)) {
      EXPECT_FALSE(m.firstFailure.holds);
      EXPECT_GE(m.failingCells, 1);
      EXPECT_EQ(std::count(r.segments[i].rules.begin(), r.segments[i].rules.end(), m.ruleId), 0);
    }
  }
  // The same traces under another label give the same styles: the label is opaque.
  engine::CharacterTraces relabelled = yong;
  relabelled.id = "something else";
  EXPECT_EQ(inf->infer(relabelled).segments, r.segments);
}

TEST(Inferencer, BrokenGridDoesNotBuild) {
  RulePack p = tinyPack();
  p.grid.rows[0].cells[std::size_t(engine::Attr::LENGX)].valid = false;
  const InferencerBuild build = Inferencer::create(p, engine::Analyzer());
  EXPECT_FALSE(build.inferencer);
  EXPECT_TRUE(hasErrors(build.diagnostics));
}

}  // namespace
}  // namespace bifa::inference
