#pragma once
// Small generated grids for the differential tests: each constrains 2-3
// columns drawn from LENGX, HEADY, STRKN x NTH, HEAD and NEXT1 with constants
// from small sets. `samples` enumerates one point per atom of each
// constrained column (the constants, the open gaps between them, and for
// STRKN x NTH every class of (s, n) with s <= 8, which covers all classes
// when constants are <= 5), so it sees every distinct rule set that occurs.
#include "test_support.h"

#include "bifa/grids/evaluator.h"

#include <algorithm>
#include <random>
#include <string>
#include <vector>

namespace bifa::validation::test {

inline const std::vector<std::string> kReal = {"", ">=50", "<100", ">=50 <150", ">100 or <=50", "!=100", "=50", ">=150 <100", "<=150"};
inline const std::vector<std::string> kStrkn = {"", "<3", ">=3", "=2", ">=2 <5", "!=4"};
inline const std::vector<std::string> kNth = {"", "=1", "=STRKN", "!=STRKN", "!=1 !=STRKN", "<3", ">=2 =STRKN"};
inline const std::vector<std::string> kHead = {"", "NULL", "!NULL", "B1T", "B1T or A1H", "!A1T", "B1", "!B1 !NULL"};
inline const std::vector<std::string> kNext = {"", "NULL", "B1", "!B1", "A1 or B1", "!NULL"};
inline const std::vector<double> kRealSamples = {0, 25, 50, 75, 100, 125, 150, 275, 400};

struct Case {
  grids::Grid grid;
  std::vector<int> active;  // 0 LENGX, 1 HEADY, 2 pair, 3 HEAD, 4 NEXT1
};

// Rows on the given active columns.
inline grids::Grid gridOn(std::mt19937_64& rng, const std::vector<int>& active) {
  const int rows = 2 + int(rng() % 5);
  std::string csv;
  auto pick = [&rng](const std::vector<std::string>& v) { return v[rng() % v.size()]; };
  auto on = [&active](int k) { return std::find(active.begin(), active.end(), k) != active.end(); };
  for (int r = 0; r < rows; ++r) {
    const std::string lengx = on(0) ? pick(kReal) : "", heady = on(1) ? pick(kReal) : "";
    const std::string strkn = on(2) ? pick(kStrkn) : "", nth = on(2) ? pick(kNth) : "";
    const std::string head = on(3) ? pick(kHead) : "", next = on(4) ? pick(kNext) : "";
    const std::string style = rng() % 2 ? "A1a" : "A1b";
    csv += "A1,," + heady + ",,," + strkn + ",,," + nth + "," + lengx + ",," + head + ",,," + next + ",,," + style + "\n";
  }
  return gridOf(csv);
}

inline Case generate(std::mt19937_64& rng) {
  Case c;
  std::vector<int> all = {0, 1, 2, 3, 4};
  std::shuffle(all.begin(), all.end(), rng);
  c.active.assign(all.begin(), all.begin() + 2 + int(rng() % 2));
  c.grid = gridOn(rng, c.active);
  return c;
}

inline std::vector<engine::SegmentAttributes> samples(const Case& c) {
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

inline std::vector<int> matches(const grids::Grid& g, const engine::SegmentAttributes& s) {
  std::vector<int> out;
  for (std::size_t r = 0; r < g.rows.size(); ++r)
    if (grids::rowMatches(g.rows[r], s)) out.push_back(int(r));
  return out;
}

}  // namespace bifa::validation::test
