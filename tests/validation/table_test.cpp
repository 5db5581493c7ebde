// The generic tier: hand-made tables with known answers.
#include "bifa/validation/table.h"

#include <gtest/gtest.h>

namespace bifa::validation {
namespace {

CellSet iv(double lo, double hi, bool loOpen = false, bool hiOpen = true) {
  CellSet s;
  s.any = false;
  s.intervals.push_back({lo, hi, loOpen, hiOpen});
  return s;
}

Table oneColumn() {
  Table t;
  t.columns.push_back({"X", ColumnKind::Real, 0, 100, 0, {}});
  return t;
}

TEST(Table, DisjointCompleteHasNothing) {
  Table t = oneColumn();
  t.rules.push_back({"a", "A", {iv(0, 50)}});
  t.rules.push_back({"b", "B", {iv(50, 100, false, false)}});
  const TableAnalysis a = analyzeTable(t);
  EXPECT_TRUE(a.overlaps.empty());
  EXPECT_TRUE(a.gaps.empty());
}

TEST(Table, BoundaryPointGapAndOverlap) {
  Table t = oneColumn();
  t.rules.push_back({"a", "A", {iv(0, 50)}});                          // [0,50)
  t.rules.push_back({"b", "B", {iv(50, 100, true, false)}});           // (50,100]
  t.rules.push_back({"c", "C", {iv(90, 100, false, false)}});          // [90,100]
  const TableAnalysis a = analyzeTable(t);
  ASSERT_EQ(a.gaps.size(), 1u);
  EXPECT_EQ(a.gaps[0].witness[0], 50);  // exactly the point 50
  ASSERT_EQ(a.overlaps.size(), 1u);
  EXPECT_EQ(a.overlaps[0].rules, (std::vector<int>{1, 2}));
  EXPECT_TRUE(a.overlaps[0].conflict);
  ASSERT_EQ(a.subsumptions.size(), 1u);
  EXPECT_EQ(a.subsumptions[0].inner, 2);
  EXPECT_EQ(a.subsumptions[0].outer, 1);
}

TEST(Table, EmptyAndFullRules) {
  Table t = oneColumn();
  CellSet empty;
  empty.any = false;
  t.rules.push_back({"e", "A", {empty}});
  t.rules.push_back({"f", "A", {CellSet{}}});
  const TableAnalysis a = analyzeTable(t);
  EXPECT_EQ(a.emptyRules, std::vector<int>{0});
  EXPECT_EQ(a.fullRules, std::vector<int>{1});
  EXPECT_TRUE(a.gaps.empty());
}

TEST(Table, PairwiseButNoCommonPointIsNotOneSet) {
  // Three discrete sets {0,1}, {1,2}, {0,2}: every pair meets, no point is in
  // all three, so the maximal sets are the three pairs.
  Table t;
  t.columns.push_back({"S", ColumnKind::Discrete, 0, 0, 3, {}});
  auto bits = [](std::uint64_t b) { CellSet s; s.any = false; s.bits = {b}; return s; };
  t.rules.push_back({"a", "A", {bits(3)}});
  t.rules.push_back({"b", "B", {bits(6)}});
  t.rules.push_back({"c", "C", {bits(5)}});
  const TableAnalysis a = analyzeTable(t);
  ASSERT_EQ(a.overlaps.size(), 3u);
  EXPECT_EQ(a.overlaps[0].rules, (std::vector<int>{0, 1}));
  EXPECT_EQ(a.overlaps[1].rules, (std::vector<int>{0, 2}));
  EXPECT_EQ(a.overlaps[2].rules, (std::vector<int>{1, 2}));
}

TEST(Table, AdjacentGapsMerge) {
  Table t;
  t.columns.push_back({"X", ColumnKind::Real, 0, 100, 0, {}});
  t.columns.push_back({"Y", ColumnKind::Real, 0, 100, 0, {}});
  // Only the top half of X in [0,30) and [30,60) is covered: the rest of the
  // plane is one L-shaped gap, reported as few boxes.
  t.rules.push_back({"a", "A", {iv(0, 30), iv(50, 100, false, false)}});
  t.rules.push_back({"b", "A", {iv(30, 60), iv(50, 100, false, false)}});
  const TableAnalysis a = analyzeTable(t);
  EXPECT_LE(a.gaps.size(), 2u);
  EXPECT_TRUE(a.overlaps.empty());
}

TEST(Table, SetAlgebra) {
  const Column x{"X", ColumnKind::Real, 0, 100, 0, {}};
  const CellSet d = subtractCells(x, iv(0, 100, false, false), iv(20, 40));
  ASSERT_EQ(d.intervals.size(), 2u);
  EXPECT_EQ(d.intervals[0], (Interval{0, 20, false, true}));
  EXPECT_EQ(d.intervals[1], (Interval{40, 100, false, false}));
  EXPECT_TRUE(isSubset(x, iv(20, 30), iv(20, 40)));
  EXPECT_TRUE(isEmpty(x, intersectCells(x, iv(0, 20), iv(20, 40))));
}

}  // namespace
}  // namespace bifa::validation
