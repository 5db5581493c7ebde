// Reference evaluator: matching, multiple matches, explanation and why-not.
#include "bifa/grids/csv.h"
#include "bifa/grids/evaluator.h"

#include <gtest/gtest.h>

using bifa::engine::Attr;
using bifa::engine::Part;
using bifa::engine::SegmentAttributes;
using bifa::engine::SegmentCode;
using namespace bifa::grids;

namespace {

std::string header() {
  std::string h;
  for (int c = 0; c < kColumnCount; ++c) h += std::string(c ? "," : "") + std::string(columnName(c));
  return h + "\n";
}

Grid grid(const std::string& rows) {
  auto r = importCsv(header() + rows, "test.csv");
  EXPECT_TRUE(r.ok());
  for (const auto& d : r.diagnostics) ADD_FAILURE() << bifa::format(d);
  return r.grid;
}

// A grid with the Appendix's kinds of cells:
//   r1 A1a: LENGX >=100 <150, HEAD NULL, TAIL NULL
//   r2 A1d: HEAD NULL, TAIL B1B or B1T or C1H
//   r3 B1g: NTH =STRKN, LENGY >=133 <200
//   r4 B1a: NTH !=STRKN, BEFORE1 !C1 !C2
//   r5 A1f: TAIL B1 (bare code: any part)
const char* kRows =
    "A1,,,,,,,,,>=100 <150,,NULL,NULL,,,,,A1a\n"
    "A1,,,,,,,,,,,NULL,B1B or B1T or C1H,,,,,A1d\n"
    "B1,,,,,,,,=STRKN,,>=133 <200,,,,,,,B1g\n"
    "B1,,,,,,,,!=STRKN,,,,,!C1 !C2,,,,B1a\n"
    "A1,,,,,,,,,,,,B1,,,,,A1f\n";

SegmentAttributes horizontal(double lengX) {
  SegmentAttributes s;
  s.input = SegmentCode::A1;
  s.lengX = lengX;
  s.strkn = 4;
  s.nth = 1;
  return s;
}

TEST(Evaluator, SingleMatch) {
  const Grid g = grid(kRows);
  const auto m = evaluate(g, {horizontal(120)});
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0].ruleIds, (std::vector<std::string>{"r1"}));
  EXPECT_EQ(m[0].rows, (std::vector<int>{0}));
  EXPECT_EQ(m[0].style(), std::optional<std::string>("A1a"));
}

TEST(Evaluator, NoMatchAndBoundary) {
  const Grid g = grid(kRows);
  const auto m = evaluate(g, {horizontal(150), horizontal(100)});
  EXPECT_TRUE(m[0].ruleIds.empty());  // <150 is strict
  EXPECT_FALSE(m[0].style().has_value());
  EXPECT_EQ(m[1].ruleIds, (std::vector<std::string>{"r1"}));  // >=100 inclusive
}

TEST(Evaluator, TouchPartsAndBareCode) {
  const Grid g = grid(kRows);
  SegmentAttributes s = horizontal(300);
  s.tail.touches = true;
  s.tail.code = SegmentCode::B1;
  s.tail.part = Part::Head;  // B1H: not in r2's set, but r5's bare B1 takes any part
  auto m = evaluate(g, {s});
  EXPECT_EQ(m[0].ruleIds, (std::vector<std::string>{"r5"}));
  s.tail.part = Part::Tail;  // B1T: both r2 and r5 -> a conflict, rows in order
  m = evaluate(g, {s});
  EXPECT_EQ(m[0].ruleIds, (std::vector<std::string>{"r2", "r5"}));
  EXPECT_EQ(m[0].styles, (std::vector<std::string>{"A1d", "A1f"}));
  EXPECT_FALSE(m[0].style().has_value());
  s.head.touches = true;  // HEAD no longer NULL: r2 fails
  m = evaluate(g, {s});
  EXPECT_EQ(m[0].ruleIds, (std::vector<std::string>{"r5"}));
}

TEST(Evaluator, RelationalCells) {
  const Grid g = grid(kRows);
  SegmentAttributes s;
  s.input = SegmentCode::B1;
  s.lengY = 150;
  s.strkn = 6;
  s.nth = 6;
  s.before1 = SegmentCode::A1;
  auto m = evaluate(g, {s});
  EXPECT_EQ(m[0].ruleIds, (std::vector<std::string>{"r3"}));
  s.nth = 5;
  m = evaluate(g, {s});
  EXPECT_EQ(m[0].ruleIds, (std::vector<std::string>{"r4"}));
  s.before1 = SegmentCode::C2;
  m = evaluate(g, {s});
  EXPECT_TRUE(m[0].ruleIds.empty());
  s.before1.reset();  // NULL neighbour: neither C1 nor C2
  m = evaluate(g, {s});
  EXPECT_EQ(m[0].ruleIds, (std::vector<std::string>{"r4"}));
}

TEST(Evaluator, InvalidCellNeverHolds) {
  auto r = importCsv(header() + "A1,,,,,,,,,>=FOO,,,,,,,,A1a\n");
  ASSERT_FALSE(r.ok());
  ASSERT_EQ(r.grid.rows.size(), 1u);
  EXPECT_TRUE(evaluate(r.grid, {horizontal(120)})[0].ruleIds.empty());
}

TEST(Explain, CellsAndValues) {
  const Grid g = grid(kRows);
  SegmentAttributes s;
  s.input = SegmentCode::B1;
  s.lengY = 150.5;
  s.strkn = 6;
  s.nth = 6;
  const RowExplanation e = explain(g.rows[2], s);
  EXPECT_TRUE(e.matches);
  EXPECT_EQ(e.ruleId, "r3");
  EXPECT_EQ(e.style, "B1g");
  ASSERT_EQ(e.cells.size(), 3u);  // INPUT, NTH, LENGY; don't-care cells omitted
  EXPECT_EQ(e.cells[0].attribute, Attr::INPUT);
  EXPECT_EQ(e.cells[0].value, "B1");
  EXPECT_EQ(e.cells[1].attribute, Attr::NTH);
  EXPECT_EQ(e.cells[1].condition, "=STRKN");
  EXPECT_EQ(e.cells[1].value, "6");
  EXPECT_EQ(e.cells[1].related, "STRKN=6");
  EXPECT_EQ(e.cells[2].condition, ">=133 <200");
  EXPECT_EQ(e.cells[2].value, "150.5");
  for (const auto& c : e.cells) EXPECT_TRUE(c.holds);
}

TEST(WhyNot, FirstFailingCellAndDistance) {
  const Grid g = grid(kRows);
  SegmentAttributes s = horizontal(90);  // 10 px short of r1's LENGX >=100
  s.tail.touches = true;
  s.tail.code = SegmentCode::C1;
  s.tail.part = Part::Body;  // C1B: r2 fails on TAIL, r5 on TAIL
  const auto misses = whyNot(g, s);
  ASSERT_EQ(misses.size(), 3u);  // r1, r2, r5: the A1 rows; B1 rows are not listed
  EXPECT_EQ(misses[0].ruleId, "r1");
  EXPECT_EQ(misses[0].firstFailure.attribute, Attr::LENGX);
  EXPECT_EQ(misses[0].firstFailure.value, "90");
  ASSERT_TRUE(misses[0].distance.has_value());
  EXPECT_DOUBLE_EQ(*misses[0].distance, 10);
  EXPECT_EQ(misses[0].failingCells, 2);  // LENGX and TAIL
  EXPECT_EQ(misses[1].ruleId, "r2");
  EXPECT_EQ(misses[1].firstFailure.attribute, Attr::TAIL);
  EXPECT_EQ(misses[1].firstFailure.value, "C1B");
  EXPECT_FALSE(misses[1].distance.has_value());  // symbolic
  EXPECT_EQ(misses[2].ruleId, "r5");
}

TEST(WhyNot, NumericDistances) {
  SegmentAttributes s = horizontal(200);
  s.headX = 200;
  s.strkn = 7;
  s.nth = 3;
  auto dist = [&](const char* text, Attr a) {
    const auto p = parseCondition(text, a);
    EXPECT_TRUE(p.ok());
    return numericDistance(p.condition, a, s);
  };
  EXPECT_DOUBLE_EQ(*dist(">=250 or <150", Attr::HEADX), 50);  // min over alternatives
  EXPECT_DOUBLE_EQ(*dist(">=100 <150", Attr::HEADX), 50);
  EXPECT_DOUBLE_EQ(*dist("<=200", Attr::HEADX), 0);
  EXPECT_DOUBLE_EQ(*dist("=STRKN", Attr::NTH), 4);
  EXPECT_DOUBLE_EQ(*dist(">=220 <=230", Attr::HEADX), 20);
  EXPECT_FALSE(dist("", Attr::HEADX) == std::nullopt);
  const auto p = parseCondition("NULL", Attr::HEAD);
  EXPECT_FALSE(numericDistance(p.condition, Attr::HEAD, s).has_value());
}

TEST(Evaluator, ManySegmentsKeepOrder) {
  const Grid g = grid(kRows);
  std::vector<SegmentAttributes> segs = {horizontal(120), horizontal(10), horizontal(149)};
  const auto m = evaluate(g, segs);
  ASSERT_EQ(m.size(), 3u);
  EXPECT_EQ(m[0].ruleIds.size(), 1u);
  EXPECT_TRUE(m[1].ruleIds.empty());
  EXPECT_EQ(m[2].ruleIds, (std::vector<std::string>{"r1"}));
}

}  // namespace
