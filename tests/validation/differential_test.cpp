// Differential test (issue 5, "Correctness"): the exact analysis against a
// brute-force enumeration with the reference evaluator, on thousands of
// generated small grids. Each grid constrains 2-3 columns drawn from LENGX,
// HEADY, STRKN x NTH, HEAD and NEXT1 with constants from small sets; the
// brute force enumerates one point per atom of each constrained column (the
// constants, the open gaps between them, and for STRKN x NTH every class of
// (s, n) with s <= 8, which covers all classes when constants are <= 5), so
// it sees every distinct rule-set that occurs.
#include "test_support.h"

#include "bifa/grids/evaluator.h"
#include "bifa/validation/validate.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

namespace bifa::validation {
namespace {

using engine::Attr;

const std::vector<std::string> kReal = {"", ">=50", "<100", ">=50 <150", ">100 or <=50", "!=100", "=50", ">=150 <100", "<=150"};
const std::vector<std::string> kStrkn = {"", "<3", ">=3", "=2", ">=2 <5", "!=4"};
const std::vector<std::string> kNth = {"", "=1", "=STRKN", "!=STRKN", "!=1 !=STRKN", "<3", ">=2 =STRKN"};
const std::vector<std::string> kHead = {"", "NULL", "!NULL", "B1T", "B1T or A1H", "!A1T", "B1", "!B1 !NULL"};
const std::vector<std::string> kNext = {"", "NULL", "B1", "!B1", "A1 or B1", "!NULL"};
const std::vector<double> kRealSamples = {0, 25, 50, 75, 100, 125, 150, 275, 400};

struct Case {
  grids::Grid grid;
  std::vector<int> active;  // 0 LENGX, 1 HEADY, 2 pair, 3 HEAD, 4 NEXT1
};

Case generate(std::mt19937_64& rng) {
  Case c;
  std::vector<int> all = {0, 1, 2, 3, 4};
  std::shuffle(all.begin(), all.end(), rng);
  c.active.assign(all.begin(), all.begin() + 2 + int(rng() % 2));
  const int rows = 2 + int(rng() % 5);
  std::string csv;
  auto pick = [&rng](const std::vector<std::string>& v) { return v[rng() % v.size()]; };
  auto on = [&c](int k) { return std::find(c.active.begin(), c.active.end(), k) != c.active.end(); };
  for (int r = 0; r < rows; ++r) {
    const std::string lengx = on(0) ? pick(kReal) : "", heady = on(1) ? pick(kReal) : "";
    const std::string strkn = on(2) ? pick(kStrkn) : "", nth = on(2) ? pick(kNth) : "";
    const std::string head = on(3) ? pick(kHead) : "", next = on(4) ? pick(kNext) : "";
    const std::string style = rng() % 2 ? "A1a" : "A1b";
    csv += "A1,," + heady + ",,," + strkn + ",,," + nth + "," + lengx + ",," + head + ",,," + next + ",,," + style + "\n";
  }
  c.grid = test::gridOf(csv);
  return c;
}

std::vector<engine::SegmentAttributes> samples(const Case& c) {
  std::vector<engine::SegmentAttributes> out(1);
  out[0].input = engine::SegmentCode::A1;
  for (int k : c.active) {
    std::vector<engine::SegmentAttributes> next;
    for (const engine::SegmentAttributes& s : out) {
      if (k == 0 || k == 1)
        for (double v : kRealSamples) {
          engine::SegmentAttributes t = s;
          (k == 0 ? t.lengX : t.headY) = v;
          next.push_back(t);
        }
      if (k == 2)
        for (int sv = 1; sv <= 8; ++sv)
          for (int nv = 1; nv <= sv; ++nv) {
            engine::SegmentAttributes t = s;
            t.strkn = sv, t.nth = nv;
            next.push_back(t);
          }
      if (k == 3)
        for (int v = 0; v < 55; ++v) {
          engine::SegmentAttributes t = s;
          if (v < 54) t.head = {true, engine::SegmentCode(v / 3), engine::Part(v % 3), -1};
          next.push_back(t);
        }
      if (k == 4)
        for (int v = 0; v < 19; ++v) {
          engine::SegmentAttributes t = s;
          if (v < 18) t.next1 = engine::SegmentCode(v);
          next.push_back(t);
        }
    }
    out = std::move(next);
  }
  return out;
}

std::vector<int> matches(const grids::Grid& g, const engine::SegmentAttributes& s) {
  std::vector<int> out;
  for (std::size_t r = 0; r < g.rows.size(); ++r)
    if (grids::rowMatches(g.rows[r], s)) out.push_back(int(r));
  return out;
}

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
