// End anchoring and the knot context slopes of fitted profiles
// (profile.h, context.h): table cases with hand-computed values.
#include "bifa/brush/context.h"
#include "bifa/brush/profile.h"
#include "bifa/brush/render.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace bifa::brush {
namespace {

TEST(AnchoredPercent, EndZonesKeepTheirSizeInPx) {
  // anchoredEnds 10 on a profile whose lengthReference is 100 px.
  struct Case {
    double percent, length, expected;
  };
  for (const Case& c : {Case{3, 100, 3}, Case{50, 100, 50}, Case{97, 100, 97},     // at the reference: identity
                        Case{3, 200, 1.5}, Case{10, 200, 5}, Case{30, 200, 27.5},  // twice as long: k = 0.5
                        Case{50, 200, 50}, Case{90, 200, 95}, Case{97, 200, 98.5},
                        Case{3, 50, 6}, Case{10, 50, 20}, Case{30, 50, 35},  // half as long: k = 2
                        Case{97, 50, 94}, Case{0, 50, 0}, Case{100, 50, 100},
                        Case{10, 10, 45}, Case{50, 10, 50}, Case{90, 10, 55},  // k clamped to 45 / 10
                        Case{10, 1e6, 1.25}}) {                                // k clamped to 1/8
    EXPECT_NEAR(anchoredPercent(c.percent, 10.0, 100.0, c.length), c.expected, 1e-12)
        << c.percent << " on " << c.length;
  }
  EXPECT_DOUBLE_EQ(anchoredPercent(3.0, 0.0, 100.0, 50.0), 3.0);   // off
  EXPECT_DOUBLE_EQ(anchoredPercent(3.0, 10.0, 100.0, 0.0), 3.0);   // no length
}

StrokeProfile threeRanges() {
  StrokeProfile p;
  p.code = "A1a";
  p.lengthReference = 100.0;
  p.anchoredEnds = 10.0;
  for (auto [from, to] : {std::pair{0.0, 10.0}, std::pair{10.0, 90.0}, std::pair{90.0, 100.0}}) {
    ProfileRange r;
    r.from = from, r.to = to, r.major = 6, r.minor = 5;
    p.ranges.push_back(r);
  }
  return p;
}

TEST(ProfileAdapt, AnchoredRangesAreWarpedToTheSegment) {
  const StrokeProfile p = threeRanges();
  EXPECT_TRUE(p.adaptive());
  EXPECT_FALSE(p.usesContext());
  const StrokeProfile a = adapted(p, 200.0, 10);
  ASSERT_EQ(a.ranges.size(), 3u);
  EXPECT_DOUBLE_EQ(a.ranges[0].to, 5.0);
  EXPECT_DOUBLE_EQ(a.ranges[1].from, 5.0);
  EXPECT_DOUBLE_EQ(a.ranges[1].to, 95.0);
  EXPECT_DOUBLE_EQ(a.ranges[2].from, 95.0);
  EXPECT_EQ(a.anchoredEnds, 0.0);
  EXPECT_FALSE(a.adaptive());
  EXPECT_TRUE(validate(a).empty());
  // The knots sit at the warped midpoints.
  const std::vector<double> u = knotFractions(p, 200.0);
  ASSERT_EQ(u.size(), 3u);
  EXPECT_DOUBLE_EQ(u[0], 0.025);
  EXPECT_DOUBLE_EQ(u[1], 0.5);
  EXPECT_DOUBLE_EQ(u[2], 0.975);
  // The file format keeps it.
  ProfileSet pack;
  pack.profiles["A1a"] = p;
  const StylePackParseResult again = parseStylePack(toJson(pack));
  ASSERT_TRUE(again.ok());
  EXPECT_DOUBLE_EQ(again.pack.find("A1a")->anchoredEnds, 10.0);
}

TEST(ProfileAdapt, ContextSlopesFollowEachKnot) {
  ProfileRange r;
  r.major = 6, r.minor = 6;
  const auto term = [&](ContextTerm t) -> ProfileRange::Slopes& { return r.byContext[std::size_t(t)]; };
  term(ContextTerm::RoomRight).minor = 1.0;
  term(ContextTerm::RoomLeft).deviation = -2.0;
  term(ContextTerm::TouchGap).minor = 0.5;
  term(ContextTerm::Touched).minor = -1.0;
  StrokeProfile p;
  p.ranges = {r};  // roomReference 24, touchGapReference 10
  EXPECT_TRUE(p.usesContext());
  struct Case {
    KnotContext knot;
    double minor, deviation;
  };
  for (const Case& c : {Case{{24, 24, false, 0}, 6.0, 0.0},  // at the references: nothing
                        Case{{60, 24, false, 0}, 6.0 + std::log2(64.0 / 28.0), 0.0},
                        Case{{24, 4, true, 12}, 6.0 + 0.5 * 2 - 1, -2.0 * std::log2(8.0 / 28.0)},
                        Case{{500, 24, false, 0}, 6.0 + std::log2(84.0 / 28.0), 0.0},  // capped at kRoomCap
                        Case{{24, 24, true, 2}, 6.0 - 4 - 1, 0.0}}) {
    const KnotContext knots[] = {c.knot};
    const StrokeProfile a = adapted(p, 100.0, 10, {}, {}, knots);
    EXPECT_NEAR(a.ranges[0].minor, c.minor, 1e-12) << c.knot.roomRight << " " << c.knot.touchGap;
    EXPECT_NEAR(a.ranges[0].deviation, c.deviation, 1e-12) << c.knot.roomLeft;
    EXPECT_FALSE(a.usesContext());
  }
  // No knots (or not one per range): the context terms are left out.
  EXPECT_DOUBLE_EQ(adapted(p, 100.0, 10).ranges[0].minor, 6.0);
  // A radius never goes below 0.3 px (6 + 0.5 * (0 - 10) - 1 = 0).
  const KnotContext crowded[] = {{24, 24, true, 0}};
  EXPECT_DOUBLE_EQ(adapted(p, 100.0, 10, {}, {}, crowded).ranges[0].minor, 0.3);
  // The slopes survive the file format.
  ProfileSet pack;
  pack.profiles["A1a"] = p;
  const StylePackParseResult again = parseStylePack(toJson(pack));
  ASSERT_TRUE(again.ok());
  EXPECT_DOUBLE_EQ(again.pack.find("A1a")->ranges[0].byContext[std::size_t(ContextTerm::TouchGap)].minor, 0.5);
  EXPECT_DOUBLE_EQ(again.pack.find("A1a")->ranges[0].byContext[std::size_t(ContextTerm::RoomLeft)].deviation, -2.0);
  EXPECT_NE(toJson(pack).find("\"whenTouched\""), std::string::npos);
  EXPECT_EQ(toJson(again.pack), toJson(pack));
}

TEST(ContextTerms, PlaceAndDirection) {
  StrokeProfile p;  // roomReference 24, touchGapReference 10
  struct Case {
    KnotContext knot;
    double placeX, placeY, cos2, sin2;
  };
  for (const Case& c : {Case{{24, 24, false, 0, 200, 200, 1, 0}, 0, 0, 1, 0},     // centre, east
                        Case{{24, 24, false, 0, 300, 100, 0, 1}, 0.25, -0.25, -1, 0},  // south: cos 2θ = -1
                        Case{{24, 24, false, 0, 0, 400, -1, 0}, -0.5, 0.5, 1, 0},      // west = east
                        Case{{24, 24, false, 0, 900, -500, 3, 3}, 1, -1, 0, 1}}) {     // clamped; 45° down-right
    const std::array<double, kContextTerms> t = contextTerms(c.knot, p);
    EXPECT_NEAR(t[std::size_t(ContextTerm::PlaceX)], c.placeX, 1e-12);
    EXPECT_NEAR(t[std::size_t(ContextTerm::PlaceY)], c.placeY, 1e-12);
    EXPECT_NEAR(t[std::size_t(ContextTerm::Cos2)], c.cos2, 1e-12);
    EXPECT_NEAR(t[std::size_t(ContextTerm::Sin2)], c.sin2, 1e-12);
    EXPECT_DOUBLE_EQ(t[std::size_t(ContextTerm::RoomRight)], 0.0);
    EXPECT_DOUBLE_EQ(t[std::size_t(ContextTerm::Touched)], 0.0);
  }
}

TEST(KnotContext, RoomAndTouchesFromTheNeighbours) {
  // The segment runs east along y = 100 (y down: its right is +y, below).
  const Polyline segment = {{0, 100}, {200, 100}};
  const Polyline below = {{0, 130}, {200, 130}};      // 30 px to the right
  const Polyline hangA = {{100, 108}, {100, 200}};    // a free start 8 px off the body at arc 100
  const Polyline hangB = {{170, 111}, {170, 200}};    // 11 px off at arc 170
  const Polyline atEnd = {{0, 105}, {0, 200}};        // at the segment's own end: not a touch
  const Polyline joined = {{120, 104}, {120, 200}};   // its start is a join: not a free end
  const Neighbour others[] = {{&below, true, true}, {&hangA, true, true}, {&hangB, true, true},
                              {&atEnd, true, true}, {&joined, false, true}};
  const double u[] = {0.25, 0.5, 0.75};  // x = 50, 100, 150
  const std::vector<KnotContext> c = knotContexts(segment, u, others);
  ASSERT_EQ(c.size(), 3u);
  for (std::size_t i = 0; i < c.size(); ++i) {
    const KnotContext& k = c[i];
    EXPECT_NEAR(k.x, 50.0 * double(i + 1), 1e-9);  // where the knot is, and its direction
    EXPECT_NEAR(k.y, 100.0, 1e-9);
    EXPECT_NEAR(k.dx, 1.0, 1e-12);
    EXPECT_NEAR(k.dy, 0.0, 1e-12);
    EXPECT_NEAR(k.roomRight, 30.0, 1e-9);
    EXPECT_DOUBLE_EQ(k.roomLeft, kRoomCap);  // nothing above
    EXPECT_TRUE(k.touched);
  }
  EXPECT_NEAR(c[0].touchGap, 11.0, 1e-9);  // no touch within 30 px: the median of {8, 11} (upper)
  EXPECT_NEAR(c[1].touchGap, 8.0, 1e-9);
  EXPECT_NEAR(c[2].touchGap, 11.0, 1e-9);  // the touch at arc 170 is 20 px along
  // Alone: all room, no touch.
  const std::vector<KnotContext> alone = knotContexts(segment, u, {});
  EXPECT_FALSE(alone[1].touched);
  EXPECT_DOUBLE_EQ(alone[1].roomRight, kRoomCap);
}

TEST(KnotContext, AStrokeIsNotItsOwnNeighbour) {
  // A 横折 that comes back under itself (0: east, 1: down then west, joined)
  // and a separate stroke 70 px below the first segment.
  CharacterInput ch;
  ch.strokes.push_back({{{0, 100}, {100, 100}}, {}, {}, {true, 1.57}});
  ch.strokes.push_back({{{100, 100}, {100, 140}, {0, 140}}, {}, {true, 1.57}, {}});
  ch.strokes.push_back({{{0, 170}, {200, 170}}, {}, {}, {}});
  StrokeProfile p;
  ProfileRange r;
  r.byContext[std::size_t(ContextTerm::RoomRight)].minor = 1.0;
  p.ranges = {r};
  const std::vector<KnotContext> c = strokeContext(ch, 0, p);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0].roomRight, 70.0, 1e-9);  // not 40: segment 1 is the same trajectory
  EXPECT_TRUE(strokeContext(ch, 0, StrokeProfile{}).empty());  // a profile without context slopes
}

// The pruned rays of knotContexts against the plain loops of
// knotContextsReference, field by field and exactly, on random characters:
// long wavy neighbours (many chunks), short ones, axis-parallel and
// collinear ones (flat boxes, edges along the rays' line), neighbours
// passing through the knots, ends near the body, and far-away strokes.
TEST(KnotContext, PrunedRaysMatchThePlainLoops) {
  using geometry::Point;
  std::mt19937 rng(20261218);
  std::uniform_real_distribution<double> coord(0.0, 400.0), unit(0.0, 1.0);
  std::uniform_int_distribution<int> points(2, 90), kind(0, 5);
  long compared = 0, touchedKnots = 0, roomed = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const auto make = [&](int k) {
      Polyline line;
      const int n = points(rng);
      const Point a{coord(rng), coord(rng)}, b{coord(rng), coord(rng)};
      for (int i = 0; i < n; ++i) {
        const double t = double(i) / std::max(1, n - 1);
        Point q = a + (b - a) * t;
        if (k == 0) q += Point{6.0 * std::sin(9.0 * t + trial), 6.0 * std::cos(7.0 * t)};  // wavy
        if (k == 1) q.y = a.y;                                                               // horizontal
        if (k == 2) q.x = a.x;                                                               // vertical
        if (k == 3) q = Point{std::round(q.x), std::round(q.y)};                             // on the pixel grid
        line.push_back(q);
      }
      return line;
    };
    const Polyline self = make(kind(rng));
    std::vector<Polyline> lines;
    const int count = 1 + trial % 14;
    for (int j = 0; j < count; ++j) {
      Polyline line = make(kind(rng));
      if (j % 4 == 1 && line.size() >= 2) {
        // An end set near the body, or a line through a knot.
        const Point on = geometry::pointAt(self, unit(rng) * geometry::length(self));
        line.back() = on + Point{unit(rng) * 10.0 - 5.0, unit(rng) * 10.0 - 5.0};
      }
      if (j % 5 == 2) line = {self.front() + Point{0.0, 30.0}, self.back() + Point{0.0, 30.0}};  // parallel
      if (j % 7 == 3) line = {self[self.size() / 2], self[self.size() / 2] + Point{50.0, 0.0}};  // from the body
      if (trial % 11 == 5 && j == 0 && line.size() > 9) {
        // Unchecked input (only the drawn stroke's own trajectory is
        // checked): NaN points, one opening an 8-edge run.
        line[8] = {std::nan(""), line[8].y};
        line[line.size() / 2 + 1] = {line[1].x, std::nan("")};
      }
      lines.push_back(std::move(line));
    }
    std::vector<Neighbour> others;
    for (std::size_t j = 0; j < lines.size(); ++j) others.push_back({&lines[j], j % 3 != 0, j % 2 == 0});
    if (trial % 9 == 0) others.push_back({nullptr, true, true});
    std::vector<double> fractions;
    for (int k = 0; k < 12; ++k) fractions.push_back(k < 2 ? double(k) : unit(rng));
    const std::vector<KnotContext> fast = knotContexts(self, fractions, others);
    const std::vector<KnotContext> plain = knotContextsReference(self, fractions, others);
    ASSERT_EQ(fast.size(), plain.size());
    for (std::size_t k = 0; k < fast.size(); ++k) {
      const KnotContext &f = fast[k], &r = plain[k];
      EXPECT_EQ(f.roomRight, r.roomRight) << "trial " << trial << " knot " << k;
      EXPECT_EQ(f.roomLeft, r.roomLeft) << "trial " << trial << " knot " << k;
      EXPECT_EQ(f.touched, r.touched) << "trial " << trial << " knot " << k;
      EXPECT_EQ(f.touchGap, r.touchGap) << "trial " << trial << " knot " << k;
      EXPECT_EQ(f.x, r.x);
      EXPECT_EQ(f.y, r.y);
      EXPECT_EQ(f.dx, r.dx);
      EXPECT_EQ(f.dy, r.dy);
      ++compared;
      touchedKnots += r.touched;
      roomed += r.roomRight < kRoomCap || r.roomLeft < kRoomCap;
    }
  }
  // Not vacuous: most knots have a neighbour within reach, many a touch.
  EXPECT_EQ(compared, 400 * 12);
  EXPECT_GT(roomed, compared / 2);
  EXPECT_GT(touchedKnots, compared / 10);
}

}  // namespace
}  // namespace bifa::brush
