// Differential test (issue 5, "Correctness"): the exact analysis against a
// brute-force enumeration with the reference evaluator, on thousands of
// generated small grids (generated_grids.h).
#include "generated_grids.h"
#include "test_support.h"

#include "bifa/grids/evaluator.h"
#include "bifa/validation/validate.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

namespace bifa::validation {
namespace {

using namespace test;

TEST(Differential, ExactAnalysisAgreesWithEnumeration) {
  std::mt19937_64 rng(20240605);
  const Table shape{gridColumns(), {}};
  const int kCases = 3000;
  int withOverlap = 0, withGap = 0;
  for (int i = 0; i < kCases; ++i) {
    const Case c = generate(rng);
    const ValidationReport rep = validateGrid(c.grid);
    SCOPED_TRACE("case " + std::to_string(i) + "\n" + grids::exportCsv(c.grid));
    // Brute force.
    std::set<std::vector<int>> sets;
    std::vector<engine::SegmentAttributes> gapPoints;
    std::vector<std::vector<int>> pointsOf(c.grid.rows.size());
    const auto pts = samples(c);
    for (std::size_t p = 0; p < pts.size(); ++p) {
      const auto m = matches(c.grid, pts[p]);
      if (m.empty()) gapPoints.push_back(pts[p]);
      if (m.size() >= 2) sets.insert(m);
      for (int r : m) pointsOf[std::size_t(r)].push_back(int(p));
    }
    std::set<std::vector<int>> maximal;
    for (const auto& s : sets) {
      bool dom = false;
      for (const auto& t : sets) dom = dom || (t.size() > s.size() && std::includes(t.begin(), t.end(), s.begin(), s.end()));
      if (!dom) maximal.insert(s);
    }
    std::set<std::vector<int>> reported;
    std::vector<const Finding*> gaps;
    std::set<std::pair<int, int>> subsumed, neverFires;
    for (const Finding& f : rep.findings) {
      if (f.kind == FindingKind::Overlap) {
        reported.insert(f.rows);
        ASSERT_TRUE(f.witness);
        EXPECT_EQ(matches(c.grid, *f.witness), f.rows) << "overlap witness";
      }
      if (f.kind == FindingKind::Gap) {
        gaps.push_back(&f);
        ASSERT_TRUE(f.witness);
        EXPECT_TRUE(matches(c.grid, *f.witness).empty()) << "gap witness";
      }
      if (f.kind == FindingKind::Subsumption) subsumed.insert({f.rows[0], f.rows[1]});
      if (f.kind == FindingKind::AlwaysFalse) neverFires.insert({f.rows[0], 0});
    }
    EXPECT_EQ(reported, maximal);
    EXPECT_EQ(gaps.empty(), gapPoints.empty());
    for (const auto& gp : gapPoints) {
      const Point p = toPoint(gp);
      const bool inside = std::any_of(gaps.begin(), gaps.end(), [&](const Finding* f) { return contains(shape, f->region.columns, p); });
      EXPECT_TRUE(inside) << "gap point outside every gap box: " << segmentText(gp);
      if (!inside) break;
    }
    // Subsumption (inner's points all in outer's; pairs reported once).
    std::set<std::pair<int, int>> expectSub;
    for (std::size_t a = 0; a < pointsOf.size(); ++a)
      for (std::size_t b = 0; b < pointsOf.size(); ++b) {
        if (a == b || pointsOf[a].empty()) continue;
        const bool ab = std::includes(pointsOf[b].begin(), pointsOf[b].end(), pointsOf[a].begin(), pointsOf[a].end());
        const bool equal = pointsOf[a] == pointsOf[b];
        if (ab && (!equal || a < b)) expectSub.insert({int(a), int(b)});
      }
    EXPECT_EQ(subsumed, expectSub);
    std::set<std::pair<int, int>> expectNever;
    for (std::size_t a = 0; a < pointsOf.size(); ++a)
      if (pointsOf[a].empty()) expectNever.insert({int(a), 0});
    EXPECT_EQ(neverFires, expectNever);
    withOverlap += !maximal.empty();
    withGap += !gapPoints.empty();
    if (::testing::Test::HasFailure()) break;
  }
  // The generator exercises both properties.
  EXPECT_GT(withOverlap, kCases / 4);
  EXPECT_GT(withGap, kCases / 4);
}

}  // namespace
}  // namespace bifa::validation
