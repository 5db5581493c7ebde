#include "bifa/brush/profile.h"
#include "bifa/brush/render.h"

#include "profile_builders.h"
#include "test_files.h"
#include "bifa/brush/style_codes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <unistd.h>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

namespace bifa::brush {
namespace {

const std::string kData = std::string(BIFA_TEST_DATA) + "/brush";
const std::string kStyles = std::string(BIFA_SOURCE_DIR) + "/styles";

using testing::range;

const Diagnostic* findCode(const Diagnostics& ds, std::string_view code) {
  const auto it = std::find_if(ds.begin(), ds.end(), [&](const Diagnostic& d) { return d.code == code; });
  return it == ds.end() ? nullptr : &*it;
}

// Bad-input folder (libmypaint's tests/brushes/bad/): each file is marked
// "load" (tolerated, warning) or "fail" with its expected diagnostic.
TEST(ProfileBadInput, EveryFileGivesItsExpectedDiagnostic) {
  std::ifstream list(kData + "/bad/expected.txt");
  ASSERT_TRUE(list) << "missing expected.txt";
  std::string line;
  int n = 0;
  while (std::getline(list, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream row(line);
    std::string file, should, code, path;
    row >> file >> should >> code >> path;
    StylePackParseResult r;
    EXPECT_NO_THROW(r = loadStylePack(kData + "/bad/" + file)) << file;
    const Diagnostic* d = findCode(r.diagnostics, code);
    ASSERT_NE(d, nullptr) << file << ": expected " << code;
    EXPECT_EQ(should == "fail", !r.ok()) << file;
    if (should == "load") {
      EXPECT_EQ(d->severity, Severity::Warning) << file;
    }
    if (path != "-") {
      EXPECT_EQ(d->where.path, path) << file;
    }
    EXPECT_NE(d->where.file.find(file), std::string::npos) << file;
    ++n;
  }
  EXPECT_GE(n, 29);
}

struct ParseCase {
  const char* name;
  const char* json;
  bool ok;
  const char* code;  // a diagnostic that must be present, or ""
};

TEST(ProfileParse, TableDriven) {
  const ParseCase cases[] = {
      {"minimal", R"({"version":1,"profiles":{"A1":{"ranges":[{"from":0,"to":100,"major":5}]}}})", true, ""},
      {"press", R"({"version":1,"brush":{"stemRadius":20},"profiles":{"A1":{"ranges":[{"from":0,"to":100,"press":0.5,"aspect":0.5}]}}})", true, ""},
      {"not-object", R"([1,2])", false, "profile.bad-type"},
      {"bad-brush", R"({"version":1,"brush":{"stemRadius":-1},"profiles":{}})", false, "profile.bad-radius"},
      {"no-profiles", R"({"version":1})", false, "profile.no-profiles"},
      {"string-version", R"({"version":"1","profiles":{}})", false, "profile.unsupported-version"},
      {"empty-range", R"({"version":1,"profiles":{"A1":{"ranges":[{"from":0,"to":0,"major":5},{"from":0,"to":100,"major":5}]}}})", false, "profile.empty-range"},
      {"out-of-bounds", R"({"version":1,"profiles":{"A1":{"ranges":[{"from":0,"to":120,"major":5}]}}})", false, "profile.range-out-of-bounds"},
      {"missing-from", R"({"version":1,"profiles":{"A1":{"ranges":[{"to":100,"major":5}]}}})", false, "profile.missing-key"},
      {"bad-interp", R"({"version":1,"profiles":{"A1":{"interpolation":"cubic","ranges":[{"from":0,"to":100,"major":5}]}}})", false, "profile.bad-enum"},
  };
  for (const ParseCase& c : cases) {
    const StylePackParseResult r = parseStylePack(c.json, c.name);
    EXPECT_EQ(r.ok(), c.ok) << c.name << (r.diagnostics.empty() ? "" : ": " + format(r.diagnostics[0]));
    if (*c.code) {
      EXPECT_NE(findCode(r.diagnostics, c.code), nullptr) << c.name;
    }
  }
  const StylePackParseResult press = parseStylePack(cases[1].json);
  ASSERT_NE(press.pack.find("A1"), nullptr);
  EXPECT_DOUBLE_EQ(press.pack.find("A1")->ranges[0].major, 10.0);  // R * press
  EXPECT_DOUBLE_EQ(press.pack.find("A1")->ranges[0].minor, 5.0);
}

TEST(ProfileParse, PartialSuccessKeepsGoodProfiles) {
  const StylePackParseResult r = parseStylePack(
      R"({"version":1,"profiles":{"A1a":{"ranges":[{"from":0,"to":100,"major":5}]},
                                   "A1b":{"ranges":[{"from":0,"to":50,"major":5}]}}})");
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.pack.find("A1a"), nullptr);
  EXPECT_EQ(r.pack.find("A1b"), nullptr);
}

TEST(ProfileSample, InterpolationModes) {
  StrokeProfile p;
  p.ranges = {range(0, 20, 0, 2, 2, 0), range(20, 80, 10, 12, 6, 90), range(80, 100, 0, 4, 4, 0)};
  // Knots at the midpoints 10, 50, 90; held to the ends.
  EXPECT_DOUBLE_EQ(p.sample(0.0).major, 2.0);
  EXPECT_DOUBLE_EQ(p.sample(0.1).major, 2.0);
  EXPECT_DOUBLE_EQ(p.sample(0.3).major, 7.0);  // halfway 10% -> 50%
  EXPECT_DOUBLE_EQ(p.sample(0.5).deviation, 10.0);
  EXPECT_DOUBLE_EQ(p.sample(0.7).angle, 45.0);
  EXPECT_DOUBLE_EQ(p.sample(1.0).major, 4.0);
  p.interpolation = Interpolation::Smoothstep;
  EXPECT_DOUBLE_EQ(p.sample(0.3).major, 7.0);  // smoothstep(0.5) = 0.5
  EXPECT_LT(p.sample(0.2).major, 2.0 + 10.0 * 0.25);
  p.interpolation = Interpolation::Step;
  EXPECT_DOUBLE_EQ(p.sample(0.19).major, 2.0);
  EXPECT_DOUBLE_EQ(p.sample(0.2).major, 12.0);
  EXPECT_DOUBLE_EQ(p.sample(1.0).major, 4.0);
}

TEST(ProfileAdapt, SlopesFollowLengthAndStrokeCount) {
  // Table: (length, strokes) -> expected minor of value 6 with slopes
  // byLength.minor 1.5 and byStrokes.minor -2 at references 100 px, 10 strokes.
  const StylePackParseResult r = parseStylePack(R"({"version":1,"profiles":{"A1a":{
      "lengthReference":100,"strokesReference":10,
      "ranges":[{"from":0,"to":100,"major":6,"deviation":1,
                 "byLength":{"minor":1.5,"deviation":0.5},"byStrokes":{"minor":-2}}]}}})");
  ASSERT_TRUE(r.ok()) << (r.diagnostics.empty() ? "" : format(r.diagnostics[0]));
  const StrokeProfile& p = *r.pack.find("A1a");
  EXPECT_TRUE(p.adaptive());
  struct Case {
    double length;
    int strokes;
    double minor, deviation;
  };
  for (const Case& c : {Case{100, 10, 6.0, 1.0}, Case{200, 10, 7.5, 1.5}, Case{50, 10, 4.5, 0.5},
                        Case{100, 20, 4.0, 1.0}, Case{400, 5, 11.0, 2.0},
                        Case{100000, 10, 10.5, 2.5},  // log2 clamped to +3
                        Case{0, 0, 6.0, 1.0},         // unknown context: the plain values
                        Case{100, 640, 0.3, 1.0}}) {  // radius raised to 0.3 px
    const StrokeProfile a = adapted(p, c.length, c.strokes);
    EXPECT_NEAR(a.ranges[0].minor, c.minor, 1e-12) << c.length << " " << c.strokes;
    EXPECT_NEAR(a.ranges[0].deviation, c.deviation, 1e-12) << c.length << " " << c.strokes;
    EXPECT_DOUBLE_EQ(a.ranges[0].major, 6.0);  // no major slope
    EXPECT_FALSE(a.adaptive());
  }
  // Slopes survive the file format.
  const StylePackParseResult again = parseStylePack(toJson(r.pack));
  ASSERT_TRUE(again.ok());
  EXPECT_DOUBLE_EQ(again.pack.find("A1a")->ranges[0].byStrokes.minor, -2.0);
  EXPECT_DOUBLE_EQ(again.pack.find("A1a")->lengthReference, 100.0);
  EXPECT_EQ(toJson(again.pack), toJson(r.pack));
}

TEST(ProfileAdapt, JoinDeltasFollowTheTurn) {
  // Table: (start join, end join) -> minor, deviation, angle of one range
  // with minor 6, deviation 1, angle 10 and deltas joinedStart {minor 2,
  // deviation 3, angle 20}, joinedEnd {minor -1, deviation 0.5}. Deviation
  // and angle deltas point outside the turn: minus for a right turn.
  const StylePackParseResult r = parseStylePack(R"({"version":1,"profiles":{"A1a":{
      "ranges":[{"from":0,"to":100,"major":6,"deviation":1,"angle":10,
                 "joinedStart":{"minor":2,"deviation":3,"angle":20},
                 "joinedEnd":{"minor":-1,"deviation":0.5}}]}}})");
  ASSERT_TRUE(r.ok()) << (r.diagnostics.empty() ? "" : format(r.diagnostics[0]));
  const StrokeProfile& p = *r.pack.find("A1a");
  EXPECT_TRUE(p.adaptive());
  const EndJoin free{}, right{true, 1.2}, left{true, -0.7}, straight{true, 0.0}, notJoined{false, 1.0};
  struct Case {
    EndJoin start, end;
    double minor, deviation, angle;
  };
  for (const Case& c : {Case{free, free, 6.0, 1.0, 10.0}, Case{right, free, 8.0, -2.0, 30.0},
                        Case{left, free, 8.0, 4.0, -10.0}, Case{free, right, 5.0, 0.5, 10.0},
                        Case{free, left, 5.0, 1.5, 10.0}, Case{right, left, 7.0, -1.5, 30.0},
                        Case{straight, free, 6.0, 1.0, 10.0},  // no turn, no side: nothing
                        Case{notJoined, free, 6.0, 1.0, 10.0}}) {
    const StrokeProfile a = adapted(p, 100.0, 10, c.start, c.end);
    EXPECT_NEAR(a.ranges[0].minor, c.minor, 1e-12) << c.start.turn << " " << c.end.turn;
    EXPECT_NEAR(a.ranges[0].deviation, c.deviation, 1e-12) << c.start.turn << " " << c.end.turn;
    EXPECT_NEAR(a.ranges[0].angle, c.angle, 1e-12) << c.start.turn << " " << c.end.turn;
    EXPECT_DOUBLE_EQ(a.ranges[0].major, 6.0);
    EXPECT_FALSE(a.adaptive());
  }
  // A delta that would take a radius below 0.3 px is raised to 0.3.
  StrokeProfile thin = p;
  thin.ranges[0].joinedEnd.minor = -50.0;
  EXPECT_DOUBLE_EQ(adapted(thin, 100.0, 10, free, right).ranges[0].minor, 0.3);
  // Deltas survive the file format.
  const StylePackParseResult again = parseStylePack(toJson(r.pack));
  ASSERT_TRUE(again.ok());
  EXPECT_DOUBLE_EQ(again.pack.find("A1a")->ranges[0].joinedStart.angle, 20.0);
  EXPECT_DOUBLE_EQ(again.pack.find("A1a")->ranges[0].joinedEnd.minor, -1.0);
  EXPECT_EQ(toJson(again.pack), toJson(r.pack));
}

TEST(JoinTurn, SignedAngleBetweenConsecutiveSegments) {
  // y-down page: east then south is a right (clockwise) turn, positive.
  constexpr double kHalfPi = std::numbers::pi / 2;
  struct Case {
    geometry::Polyline before, after;
    double turn;
  };
  for (const Case& c : {Case{{{0, 0}, {100, 0}}, {{100, 0}, {100, 100}}, kHalfPi},
                        Case{{{0, 0}, {100, 0}}, {{100, 0}, {100, -100}}, -kHalfPi},
                        Case{{{0, 0}, {100, 0}}, {{100, 0}, {200, 0}}, 0.0},
                        Case{{{0, 0}, {100, 0}}, {{100, 0}, {0, 1e-9}}, std::numbers::pi},
                        // Only the last / first 6 px count: an early wiggle does not.
                        Case{{{0, 0}, {50, 40}, {100, 0}, {150, 0}}, {{150, 0}, {150, 80}}, kHalfPi},
                        Case{{{5, 5}}, {{5, 5}, {9, 9}}, 0.0},  // a point has no direction
                        Case{{{0, 0}, {10, 0}}, {}, 0.0}}) {
    EXPECT_NEAR(joinTurn(c.before, c.after), c.turn, 1e-6) << c.before.size() << " " << c.after.size();
  }
}

TEST(ProfileAdapt, PlainProfilesAreUnchanged) {
  const ProfileSet yan = loadStylePack(kStyles + "/yan/profiles.json").pack;
  for (const auto& [code, p] : yan.profiles) {
    EXPECT_FALSE(p.adaptive()) << code;
    EXPECT_EQ(adapted(p, 37.0, 17).ranges.size(), p.ranges.size());
    EXPECT_DOUBLE_EQ(adapted(p, 37.0, 17).ranges[0].minor, p.ranges[0].minor);
  }
}

TEST(ProfileValidate, ProgrammaticNaNAndHoles) {
  StrokeProfile p;
  p.ranges = {range(0, 50, 0, std::nan(""), 2, 0), range(60, 100, std::nan(""), 3, 3, 0)};
  const Diagnostics ds = validate(p, "/x");
  EXPECT_NE(findCode(ds, "profile.bad-radius"), nullptr);
  EXPECT_NE(findCode(ds, "profile.range-hole"), nullptr);
  EXPECT_NE(findCode(ds, "profile.not-finite"), nullptr);
  EXPECT_EQ(findCode(ds, "profile.bad-radius")->where.path, "/x/ranges/0/major");
}

TEST(StylePacks, YanAndLiuCoverEveryCodeOfFigure45AndEveryBaseCode) {
  for (const char* name : {"yan", "liu"}) {
    const StylePackParseResult r = loadStylePack(kStyles + "/" + name + "/profiles.json");
    EXPECT_TRUE(r.ok()) << name;
    EXPECT_TRUE(r.diagnostics.empty()) << name << ": " << (r.diagnostics.empty() ? "" : format(r.diagnostics[0]));
    EXPECT_EQ(r.pack.name, name);
    for (std::string_view c : kStyleCodes) EXPECT_NE(r.pack.find(c), nullptr) << name << " " << c;
    for (std::string_view c : kBaseCodes) EXPECT_NE(r.pack.find(c), nullptr) << name << " " << c;
    EXPECT_EQ(r.pack.profiles.size(), kStyleCodes.size() + kBaseCodes.size());
  }
}

double maxWidth(const StrokeProfile& p) {
  double w = 0;
  for (const ProfileRange& r : p.ranges) w = std::max(w, std::max(r.major, r.minor));
  return w;
}

TEST(StylePacks, SeedContrastsHold) {
  const ProfileSet yan = loadStylePack(kStyles + "/yan/profiles.json").pack;
  const ProfileSet liu = loadStylePack(kStyles + "/liu/profiles.json").pack;
  EXPECT_GT(maxWidth(*yan.find("D1c")), maxWidth(*yan.find("D1d")) * 1.3);  // Figure 4.8: wider vs narrower
  EXPECT_GT(maxWidth(*yan.find("E1a")), maxWidth(*yan.find("E1b")));        // Figure 4.7b: imposing first dot
  // Figure 4.7d: A1d has the heavier head, A1e the heavier end.
  EXPECT_GT(yan.find("A1d")->sample(0.07).minor, yan.find("A1e")->sample(0.07).minor);
  EXPECT_LT(yan.find("A1d")->sample(0.92).minor, yan.find("A1e")->sample(0.92).minor);
  // Figure 4.7a: the long A1b has a slimmer body than the short A1g.
  EXPECT_LT(yan.find("A1b")->sample(0.5).minor, yan.find("A1g")->sample(0.5).minor);
  // Liu is thinner than Yan everywhere.
  for (const auto& [code, p] : yan.profiles) EXPECT_LT(maxWidth(*liu.find(code)), maxWidth(p)) << code;
}

TEST(StylePacks, ResolveFallsBackThenFails) {
  const ProfileSet yan = loadStylePack(kStyles + "/yan/profiles.json").pack;
  Diagnostics ds;
  EXPECT_EQ(yan.resolve("A1b", ds), yan.find("A1b"));
  EXPECT_TRUE(ds.empty());
  EXPECT_EQ(yan.resolve("A1x", ds), yan.find("A1"));
  ASSERT_EQ(ds.size(), 1u);
  EXPECT_EQ(ds[0].code, "profile.style-fallback");
  EXPECT_EQ(yan.resolve("Z9q", ds), nullptr);
  EXPECT_EQ(ds.back().code, "profile.unknown-style");
  EXPECT_EQ(ds.back().severity, Severity::Error);
}

TEST(StylePacks, JsonRoundTrip) {
  const ProfileSet yan = loadStylePack(kStyles + "/yan/profiles.json").pack;
  const StylePackParseResult again = parseStylePack(toJson(yan));
  ASSERT_TRUE(again.ok());
  ASSERT_EQ(again.pack.profiles.size(), yan.profiles.size());
  for (const auto& [code, p] : yan.profiles) {
    const StrokeProfile* q = again.pack.find(code);
    ASSERT_NE(q, nullptr);
    ASSERT_EQ(q->ranges.size(), p.ranges.size());
    for (std::size_t i = 0; i < p.ranges.size(); ++i) EXPECT_DOUBLE_EQ(q->ranges[i].major, p.ranges[i].major);
  }
  EXPECT_EQ(toJson(again.pack), toJson(yan));  // deterministic
}

}  // namespace
// profiles_fuzz found ranges that validate() takes as touching (a 1e-9 %
// gap) warped apart by the anchored ends into a hole; they now share one
// warped boundary.
TEST(ProfileAdapt, TouchingRangesStayTouchingWhenAnchored) {
  const StylePackParseResult r = parseStylePack(
      R"({"version":1,"profiles":{"A1a":{"anchoredEnds":44.99,"lengthReference":1e-09,)"
      R"("ranges":[{"from":0,"to":1e-09,"major":5},{"from":2e-09,"to":100,"major":5}]}}})");
  ASSERT_TRUE(r.ok());
  const StrokeProfile* p = r.pack.find("A1a");
  ASSERT_NE(p, nullptr);
  for (double length : {0.5, 12.5, 100.0, 400.0}) {
    const StrokeProfile a = adapted(*p, length, 10, {}, {}, {});
    EXPECT_FALSE(hasErrors(validate(a))) << length;
    EXPECT_EQ(a.ranges[1].from, a.ranges[0].to) << length;
  }
}

}  // namespace bifa::brush

// brush/tools/make_style_packs.py reads Figure 4.5 from the one table
// (bifa/codes/style_codes.h), and regenerates the shipped yan and liu
// profiles byte for byte: the generator, the table and the packs agree.
TEST(StylePacks, TheGeneratorReproducesTheShippedProfilesFromTheOneTable) {
  namespace fs = std::filesystem;
  const fs::path out = fs::temp_directory_path() / ("bifa-make-packs-" + std::to_string(::getpid()));
  fs::remove_all(out);
  const std::string cmd = "python3 " + std::string(BIFA_SOURCE_DIR) + "/brush/tools/make_style_packs.py " +
                          out.string() + " >/dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  using bifa::test::readBytes;
  for (const char* pack : {"yan", "liu"}) {
    const std::string made = readBytes(out / "styles" / pack / "profiles.json");
    ASSERT_FALSE(made.empty()) << pack;
    EXPECT_EQ(made, readBytes(fs::path(BIFA_SOURCE_DIR) / "styles" / pack / "profiles.json")) << pack;
    // Every code of the table has a profile in what the generator wrote.
    const bifa::brush::StylePackParseResult r = bifa::brush::parseStylePack(made, pack);
    for (std::string_view c : bifa::codes::kStyleCodes) EXPECT_NE(r.pack.find(c), nullptr) << pack << " " << c;
  }
  fs::remove_all(out);
}
