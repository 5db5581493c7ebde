// The tracer's work bounds (decompose.h maxWork, thin.h kMaxThinSamples):
// shapes no ink makes come back at once with a Warning or an Error, and a
// glyph-like shape is not touched by them.
#include "bifa/shapes/decompose.h"
#include "bifa/shapes/thin.h"
#include "bifa/shapes/trace.h"
#include "trace_images.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace {

using bifa::geometry::Polyline;
using bifa::shapes::Shape;

bool hasCode(const bifa::Diagnostics& ds, const std::string& code) {
  return std::any_of(ds.begin(), ds.end(), [&](const bifa::Diagnostic& d) { return d.code == code; });
}

// A zig-zag band `teeth` teeth long: every tooth two inward corners.
Shape comb(int teeth, double scale) {
  Shape s;
  for (int i = 0; i <= teeth; ++i) s.outer.push_back({scale * i, scale * (i % 2 ? 1.0 : 0.0)});
  for (int i = teeth; i >= 0; --i) s.outer.push_back({scale * i, scale * (i % 2 ? 1.0 : 0.0) + 0.3 * scale});
  return s;
}

}  // namespace

TEST(TraceLimits, WorkLimitKeepsPiecesUncutWithAWarning) {
  // Table-driven: the same plus under budgets from none to plenty.
  const Shape plus{bifa::shapes::vectorize(bifa::test::drawRectangles(
                       120, 120, {bifa::test::rectangle(10, 55, 110, 65), bifa::test::rectangle(55, 10, 65, 110)}))
                       .shapes.at(0)};
  struct Case {
    double maxWork;
    bool limited;
  };
  for (const Case c : {Case{0, true}, Case{100, true}, Case{1e8, false}}) {
    bifa::shapes::DecomposeOptions o;
    o.maxWork = c.maxWork;
    const bifa::shapes::Decomposition d = bifa::shapes::decompose(plus, o);
    EXPECT_TRUE(d.ok()) << c.maxWork;
    EXPECT_EQ(hasCode(d.diagnostics, "decompose.work-limit"), c.limited) << c.maxWork;
    EXPECT_LE(d.work, c.maxWork);
    EXPECT_EQ(d.strokes.size(), c.limited ? 1u : 2u) << c.maxWork;  // kept whole, or the 横 and the 竖
  }
  bifa::shapes::DecomposeOptions bad;
  bad.maxWork = -1;
  EXPECT_TRUE(hasCode(bifa::shapes::decompose(plus, bad).diagnostics, "decompose.bad-option"));
}

TEST(TraceLimits, AContourMillionsOfPixelsLongIsRefusedBeforeResampling) {
  // 2,000 teeth a million px apart: the contour is ~4e9 px long. Resampled
  // at 1 px it would not fit in memory; it comes back at once instead.
  const Shape huge = comb(2000, 1e6);
  const bifa::shapes::Decomposition d = bifa::shapes::decompose(huge);
  EXPECT_TRUE(hasCode(d.diagnostics, "decompose.work-limit"));
  ASSERT_EQ(d.strokes.size(), 1u);
  EXPECT_EQ(d.strokes[0].outer, huge.outer);  // returned as it came
  const bifa::shapes::CentralAxis a = bifa::shapes::centralAxis(huge);
  EXPECT_TRUE(hasCode(a.diagnostics, "thin.too-long"));
  EXPECT_TRUE(a.axis.empty());
  // Just under the limit the search is coarse but ends: a result, no hang.
  Shape band;
  const double len = 0.49 * double(bifa::shapes::kMaxThinSamples);
  band.outer = {{0, 0}, {len, 0}, {len, 4}, {0, 4}};
  EXPECT_TRUE(bifa::shapes::centralAxis(band).ok());
  // A 2,000 px band (4,008 samples, over the 2,048-point coarse grid, so
  // the grid steps by 2) still gets its whole axis.
  band.outer = {{0, 0}, {2000, 0}, {2000, 4}, {0, 4}};
  const bifa::shapes::CentralAxis b = bifa::shapes::centralAxis(band);
  EXPECT_TRUE(b.ok());
  ASSERT_GE(b.axis.size(), 2u);
  const auto [lo, hi] = std::minmax_element(b.axis.begin(), b.axis.end(),
                                            [](auto p, auto q) { return p.x < q.x; });
  EXPECT_GT(hi->x - lo->x, 1900.0);
  for (const auto& p : b.axis) EXPECT_NEAR(p.y, 2.0, 0.5);
}

TEST(TraceLimits, ThePairingWalkStopsAtItsBudget) {
  // A bar 60 px thick and 600 long: its sections are 60 px, so each step of
  // the walk scores hundreds of pairs. Table-driven budgets.
  Shape bar;
  bar.outer = {{0, 0}, {600, 0}, {600, 60}, {0, 60}};
  struct Case {
    double maxPairs;
    bool stopped;
  };
  double full = 0;
  for (const Case c : {Case{2e7, false}, Case{1e3, true}, Case{0, true}}) {
    bifa::shapes::ThinOptions o;
    o.maxPairs = c.maxPairs;
    const bifa::shapes::CentralAxis a = bifa::shapes::centralAxis(bar, o);
    EXPECT_TRUE(a.ok()) << c.maxPairs;
    EXPECT_EQ(hasCode(a.diagnostics, "thin.work-limit"), c.stopped) << c.maxPairs;
    EXPECT_LE(a.pairsScored, c.maxPairs);
    EXPECT_FALSE(a.axis.empty());  // the first pair at least
    if (!c.stopped) full = a.pairsScored;
  }
  EXPECT_GT(full, 1e3);  // the budget of the stopped case was below the need
}
