#include "bifa/corpus/corpus.h"
#include "bifa/engine/analysis.h"
#include "bifa/engine/perturb.h"
#include "bifa/engine/segmentation.h"
#include "bifa/engine/stroke_model.h"
#include "bifa/engine/traces_io.h"

#include "shipped_model.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <memory>
#include <sstream>

using namespace bifa;
using namespace bifa::engine;
using geometry::Point;
using geometry::Polyline;

namespace {

const std::string kData = BIFA_TEST_DATA;

std::vector<std::string> splitOn(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(s);
  while (std::getline(in, cell, sep)) out.push_back(cell);
  return out;
}


bool hasCode(const Diagnostics& d, const std::string& code) {
  for (const auto& x : d)
    if (x.code == code) return true;
  return false;
}

Trajectory line(std::initializer_list<Point> pts) { return Trajectory{Polyline(pts), {}, {}, {}}; }

}  // namespace

TEST(TracesBadInput, EveryFileInTheFolder) {
  std::ifstream manifest(kData + "/engine/bad-traces/MANIFEST.tsv");
  ASSERT_TRUE(manifest);
  std::string row;
  int files = 0;
  const Analyzer analyzer;
  while (std::getline(manifest, row)) {
    if (row.empty() || row[0] == '#') continue;
    const auto cells = splitOn(row, '\t');
    ASSERT_TRUE(cells.size() == 4u || cells.size() == 5u) << row;
    TracesLoad load;
    EXPECT_NO_THROW(load = readTraces(kData + "/engine/bad-traces/" + cells[0])) << cells[0];
    EXPECT_EQ(load.document.characters.size(), std::stoul(cells[3])) << cells[0];
    Diagnostics all = load.diagnostics;
    for (const CharacterTraces& c : load.document.characters) {
      const CharacterAnalysis a = analyzer.analyze(c);
      all.insert(all.end(), a.diagnostics.begin(), a.diagnostics.end());
      EXPECT_EQ(a.strokes.size(), c.strokes.size()) << cells[0];
    }
    if (cells[1] == "ok") {
      EXPECT_FALSE(hasErrors(all)) << cells[0];
    } else {
      EXPECT_TRUE(hasCode(all, cells[2])) << cells[0] << " lacks " << cells[2];
      if (cells[1] == "load") {
        EXPECT_FALSE(load.ok()) << cells[0];
        for (const auto& d : load.diagnostics) {
          EXPECT_TRUE(d.where.line > 0 || !d.where.path.empty()) << cells[0] << ": no location in " << format(d);
          EXPECT_FALSE(d.where.file.empty()) << cells[0] << ": no file in " << format(d);
        }
      }
      if (cells.size() == 5u) {
        const auto it = std::find_if(all.begin(), all.end(), [&](const Diagnostic& d) { return d.code == cells[2]; });
        ASSERT_NE(it, all.end());
        EXPECT_EQ(it->where.path.substr(0, cells[4].size()), cells[4]) << cells[0] << ": " << format(*it);
      }
    }
    ++files;
  }
  EXPECT_GE(files, 20);
}

// The documented limits (traces_io.h), each at the limit and one above,
// with the CLI's default limits.
TEST(Traces, LimitsAtTheLimitAndOneAbove) {
  const TracesLimits limits;
  EXPECT_EQ(limits.maxBytes, std::size_t(64) << 20);
  const auto doc = [](std::size_t characters, std::size_t strokes, std::size_t points) {
    std::string stroke = "{\"points\":[";
    for (std::size_t p = 0; p < points; ++p) stroke += p ? ",[1,2]" : "[1,2]";
    stroke += "]}";
    std::string character = "{\"strokes\":[";
    for (std::size_t s = 0; s < strokes; ++s) character += (s ? "," : "") + stroke;
    character += "]}";
    std::string text = R"({"format":"bifa-traces/1","characters":[)";
    for (std::size_t c = 0; c < characters; ++c) text += (c ? "," : "") + character;
    return text + "]}";
  };
  const auto codeOf = [](const TracesLoad& load) { return load.diagnostics.empty() ? std::string("ok") : load.diagnostics[0].code; };
  EXPECT_EQ(codeOf(parseTraces(doc(limits.maxCharacters, 0, 0))), "ok");
  EXPECT_EQ(parseTraces(doc(limits.maxCharacters, 0, 0)).document.characters.size(), limits.maxCharacters);
  EXPECT_EQ(codeOf(parseTraces(doc(limits.maxCharacters + 1, 0, 0))), "traces.too-many-characters");
  EXPECT_EQ(codeOf(parseTraces(doc(1, limits.maxStrokes, 2))), "ok");
  EXPECT_EQ(codeOf(parseTraces(doc(1, limits.maxStrokes + 1, 2))), "traces.too-many-strokes");
  const TracesLoad atPoints = parseTraces(doc(1, 1, limits.maxPoints));
  EXPECT_EQ(codeOf(atPoints), "ok");
  ASSERT_EQ(atPoints.document.characters.size(), 1u);
  EXPECT_EQ(atPoints.document.characters[0].strokes[0].points.size(), limits.maxPoints);
  const TracesLoad overPoints = parseTraces(doc(1, 1, limits.maxPoints + 1));
  EXPECT_EQ(codeOf(overPoints), "traces.too-many-points");
  EXPECT_EQ(overPoints.diagnostics[0].where.path, "/characters/0/strokes/0/points");
  // Bytes: a valid document padded with spaces to exactly the limit, then one more.
  std::string text = doc(1, 1, 2);
  text.resize(limits.maxBytes, ' ');
  EXPECT_EQ(codeOf(parseTraces(text)), "ok");
  text.push_back(' ');
  EXPECT_EQ(codeOf(parseTraces(text)), "json.too-large");
  // The file reader checks the size before reading.
  const std::string file = ::testing::TempDir() + "/bifa-traces-limit.json";
  { std::ofstream(file, std::ios::binary) << text; }
  EXPECT_EQ(codeOf(readTraces(file)), "json.too-large");
  std::remove(file.c_str());
}

// Issue 12: an expert states a stroke's name; phase 1 takes it, says so,
// and still reports the learned namer's top 3.
TEST(Traces, StatedNamesAreReadKeptAndHonoured) {
  const TracesLoad load = parseTraces(R"({"format":"bifa-traces/1","characters":[{"id":"x","strokes":[
      {"points":[[100,200],[300,196]],"name":"提"},
      {"points":[[200,60],[201,200],[202,340]]}]}]})");
  ASSERT_TRUE(load.ok());
  ASSERT_EQ(load.document.characters.size(), 1u);
  const CharacterTraces& c = load.document.characters[0];
  EXPECT_EQ(c.strokes[0].statedName, StrokeClass::Ti);
  EXPECT_FALSE(c.strokes[1].statedName);
  // Written back and read again, the name is kept.
  const TracesLoad again = parseTraces(writeTraces({c}));
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(again.document.characters[0].strokes[0].statedName, StrokeClass::Ti);
  EXPECT_FALSE(again.document.characters[0].strokes[1].statedName);

  auto model = test::shippedModel();
  ASSERT_TRUE(model);
  const CharacterAnalysis a = Analyzer(model).analyze(c);
  ASSERT_EQ(a.strokes.size(), 2u);
  EXPECT_EQ(a.strokes[0].name, StrokeClass::Ti);
  EXPECT_EQ(a.strokes[0].namedBy, NamedBy::Stated);
  EXPECT_EQ(a.strokes[0].confidence, 1.0);
  EXPECT_EQ(a.segments[std::size_t(a.strokes[0].firstSegment)].code, SegmentCode::F1) << "a 提's code";
  EXPECT_EQ(a.strokes[0].alternatives[0].name, StrokeClass::Heng) << "the learned namer still says 横";
  EXPECT_EQ(a.strokes[1].namedBy, NamedBy::Learned);
  EXPECT_EQ(a.strokes[1].name, a.strokes[1].alternatives[0].name);
  EXPECT_EQ(float(a.strokes[1].confidence), a.strokes[1].alternatives[0].probability);
  for (const StrokeResult& r : a.strokes) {
    EXPECT_GE(r.alternatives[0].probability, r.alternatives[1].probability);
    EXPECT_GE(r.alternatives[1].probability, r.alternatives[2].probability);
    EXPECT_NE(r.alternatives[0].name, r.alternatives[1].name);
  }
  const CharacterAnalysis h = Analyzer().analyze(c);
  EXPECT_EQ(h.strokes[0].namedBy, NamedBy::Stated);
  EXPECT_EQ(h.strokes[1].namedBy, NamedBy::HandRules);
}

TEST(Traces, SyntaxErrorNamesLineAndColumn) {
  const TracesLoad load = parseTraces("{\"format\": \"bifa-traces/1\",\n  \"characters\": [}", "t.json");
  ASSERT_FALSE(load.ok());
  EXPECT_EQ(load.diagnostics[0].where.file, "t.json");
  EXPECT_EQ(load.diagnostics[0].where.line, 2);
  EXPECT_EQ(load.diagnostics[0].where.column, 18);
}

TEST(Traces, FrameScalesIntoTheCopybookFrameAndRoundTrips) {
  const TracesLoad load = readTraces(kData + "/engine/bad-traces/ok-frame-800.json");
  ASSERT_TRUE(load.ok());
  const CharacterTraces& c = load.document.characters.at(0);
  EXPECT_EQ(c.id, "7");  // a non-string id is kept as its JSON text
  EXPECT_DOUBLE_EQ(c.strokes[0].points[1].x, 200);
  EXPECT_EQ(c.strokes[0].pressure.size(), 2u);
  const TracesLoad again = parseTraces(writeTraces(load.document.characters));
  ASSERT_TRUE(again.ok());
  ASSERT_EQ(again.document.characters.size(), 1u);
  EXPECT_EQ(again.document.characters[0].strokes[0].points, c.strokes[0].points);
  EXPECT_EQ(again.document.characters[0].strokes[0].pressure, c.strokes[0].pressure);
}

TEST(Traces, OutlinesAreScaledFlattenedAndRoundTrip) {
  // Frame 200: everything doubles into the 400 frame. The first stroke is a
  // rectangle with a square hole (two subpaths, relative commands too), the
  // second a curve, the third has no outline.
  const std::string text = R"({"format": "bifa-traces/1", "frame": [200, 200], "characters": [{"id": "o", "strokes": [
    {"points": [[10, 10], [90, 10]], "outline": "M 5 5 H 95 V 15 L 5 15 Z m 40 2 l 4 0 l 0 4 l -4 0 z"},
    {"points": [[10, 50], [90, 50]], "outline": "M 10 45 Q 50 35 90 45 L 90 55 L 10 55 Z"},
    {"points": [[10, 80], [90, 80]]}]}]})";
  const TracesLoad load = parseTraces(text, "o.json");
  ASSERT_TRUE(load.ok()) << (load.diagnostics.empty() ? "" : format(load.diagnostics[0]));
  const std::vector<Trajectory>& s = load.document.characters.at(0).strokes;
  ASSERT_EQ(s.size(), 3u);
  ASSERT_EQ(s[0].outline.size(), 2u);
  EXPECT_EQ(s[0].outline[0], Polyline({{10, 10}, {190, 10}, {190, 30}, {10, 30}}));
  EXPECT_EQ(s[0].outline[1], Polyline({{90, 14}, {98, 14}, {98, 22}, {90, 22}}));
  ASSERT_EQ(s[1].outline.size(), 1u);
  EXPECT_GT(s[1].outline[0].size(), 6u);  // the curve is flattened into several pieces
  EXPECT_EQ(s[1].outline[0].front(), Point(20, 90));
  const auto top = std::min_element(s[1].outline[0].begin(), s[1].outline[0].end(),
                                    [](Point a, Point b) { return a.y < b.y; });
  EXPECT_NEAR(top->y, 80.0, 0.5);  // the quadratic's apex: halfway to its control point 70
  EXPECT_TRUE(s[2].outline.empty());
  // Written as M/L/Z and read back point for point.
  const std::string written = writeTraces(load.document.characters);
  EXPECT_NE(written.find("\"outline\": \"M 10 10 L 190 10 L 190 30 L 10 30 Z M 90 14"), std::string::npos) << written;
  const TracesLoad again = parseTraces(written);
  ASSERT_TRUE(again.ok());
  for (std::size_t i = 0; i < s.size(); ++i)
    EXPECT_EQ(again.document.characters[0].strokes[i].outline, s[i].outline) << i;
  EXPECT_EQ(writeTraces(again.document.characters), written);
}

TEST(Analyzer, SegmentsAreCappedAtTheAttributeDomain) {
  // 40 横折 (two segments each): 32 fill the 64 segments STRKN and NTH may
  // count (attributes.h kMaxSegments); the rest are not analysed, with one
  // diagnostic, and no attribute leaves its domain.
  CharacterTraces many;
  for (int i = 0; i < 40; ++i) {
    const double d = 2.0 * i;
    many.strokes.push_back(line({{40 + d, 40 + d}, {200 + d, 40 + d}, {280 + d, 40 + d}, {280 + d, 200 + d}, {280 + d, 340}}));
    many.strokes.back().statedName = StrokeClass::HengZhe;
  }
  const CharacterAnalysis a = Analyzer().analyze(many);
  EXPECT_TRUE(hasCode(a.diagnostics, "traces.too-many-segments"));
  ASSERT_EQ(a.strokes.size(), 40u);
  EXPECT_TRUE(a.strokes[31].valid);
  EXPECT_FALSE(a.strokes[32].valid);
  EXPECT_EQ(a.segments.size(), 64u);
  for (const Segment& s : a.segments) {
    EXPECT_LE(s.attributes.strkn, kMaxSegments);
    EXPECT_LE(s.attributes.nth, kMaxSegments);
  }
}

TEST(Analyzer, TenThousandStrokesAreCappedNotCrashed) {
  CharacterTraces many;
  for (int i = 0; i < 10000; ++i) many.strokes.push_back(line({{10.0 + i % 300, 10}, {10.0 + i % 300, 100}}));
  const CharacterAnalysis a = Analyzer().analyze(many);
  EXPECT_TRUE(hasCode(a.diagnostics, "traces.too-many-strokes"));
  ASSERT_EQ(a.strokes.size(), 10000u);
  EXPECT_TRUE(a.strokes[63].valid);
  EXPECT_FALSE(a.strokes[64].valid);
}

// seed 000 §4.3.1: rings by length, sectors by direction, deviation last.
TEST(DirectionGraph, TableOfStraightSegments) {
  struct Case { double angleDeg, length; const char* code; } cases[] = {
      {0, 200, "A1"},   {10, 40, "A1"},  {-90, 200, "B1"}, {-90, 90, "F5"},  {-90, 40, "E2"},
      {-45, 200, "D1"}, {-50, 40, "E1"}, {-20, 70, "E1"},  {-135, 200, "C1"}, {-135, 90, "F2"},
      {-135, 40, "E3"}, {40, 40, "E4"},  {40, 90, "F1"},   {120, 30, "F3"},  {175, 30, "F3"},
      {175, 150, "C1"},
  };
  for (const Case& c : cases) {
    const double a = c.angleDeg * M_PI / 180;
    // y up in the graph, y down in the frame.
    const Polyline seg{{200, 200}, {200 + c.length * std::cos(a) / 2, 200 - c.length * std::sin(a) / 2},
                       {200 + c.length * std::cos(a), 200 - c.length * std::sin(a)}};
    EXPECT_EQ(name(classifySegment(seg)), c.code) << c.angleDeg << "deg, " << c.length << " px";
  }
}

TEST(DirectionGraph, DeviationSeparatesOverlappingSectors) {
  // A vertical that bows sideways is an arc (G1), not a straight B1.
  const Polyline straight{{200, 50}, {200, 200}, {200, 350}};
  const Polyline bowed{{200, 50}, {240, 200}, {200, 350}};
  EXPECT_EQ(classifySegment(straight), SegmentCode::B1);
  EXPECT_EQ(classifySegment(bowed), SegmentCode::G1);
  // Left-falling strokes order by deviation: C1 < C2 < C3.
  const Polyline c1{{300, 50}, {200, 150}, {100, 250}};
  const Polyline c3{{300, 50}, {270, 200}, {100, 250}};
  EXPECT_EQ(classifySegment(c1), SegmentCode::C1);
  EXPECT_EQ(classifySegment(c3), SegmentCode::C3);
}

// 口 as the seed traces it: B1 A1 B1 A1 (§4.3.2.2), with touch relations.
TEST(Attributes, SquareMouthByHandRules) {
  CharacterTraces kou;
  kou.strokes.push_back(line({{100, 100}, {100, 200}, {100, 300}}));
  kou.strokes.push_back(line({{100, 100}, {200, 100}, {300, 100}, {300, 200}, {300, 300}}));
  kou.strokes.push_back(line({{100, 300}, {200, 300}, {300, 300}}));
  const CharacterAnalysis a = Analyzer().analyze(kou);
  ASSERT_FALSE(hasErrors(a.diagnostics));
  ASSERT_EQ(a.strokes.size(), 3u);
  EXPECT_EQ(a.strokes[0].name, StrokeClass::Shu);
  EXPECT_EQ(a.strokes[1].name, StrokeClass::HengZhe);
  EXPECT_EQ(a.strokes[2].name, StrokeClass::Heng);
  ASSERT_EQ(a.segments.size(), 4u);
  const char* codes[] = {"B1", "A1", "B1", "A1"};
  for (int i = 0; i < 4; ++i) {
    const SegmentAttributes& s = a.segments[i].attributes;
    EXPECT_EQ(name(a.segments[i].code), codes[i]);
    EXPECT_EQ(s.strkn, 4);
    EXPECT_EQ(s.nth, i + 1);
    EXPECT_NEAR(s.maxX, 200, 1e-9);
    EXPECT_NEAR(s.maxY, 200, 1e-9);
  }
  const SegmentAttributes& left = a.segments[0].attributes;
  EXPECT_EQ(left.symbol(Attr::HEAD), "A1H");  // the top 横's head
  EXPECT_EQ(left.symbol(Attr::TAIL), "A1H");  // the bottom 横's head
  EXPECT_EQ(left.symbol(Attr::BEFORE1), "NULL");
  EXPECT_EQ(left.symbol(Attr::NEXT1), "A1");
  EXPECT_EQ(left.symbol(Attr::NEXT2), "B1");
  const SegmentAttributes& right = a.segments[2].attributes;
  EXPECT_EQ(right.symbol(Attr::HEAD), "A1T");  // the corner of 横折
  EXPECT_EQ(right.symbol(Attr::TAIL), "A1T");  // the bottom 横's tail
  EXPECT_NEAR(right.headX, 300, 1e-9);
  EXPECT_NEAR(right.lengY, 200, 1e-9);
  EXPECT_NEAR(right.lengX, 0, 1e-9);
  EXPECT_EQ(a.segments[3].attributes.symbol(Attr::BEFORE2), "A1");
}

TEST(Attributes, NoTouchBeyondTheTolerance) {
  CharacterTraces two;
  two.strokes.push_back(line({{100, 100}, {300, 100}}));
  two.strokes.push_back(line({{200, 130}, {200, 300}}));  // 30 px below the 横
  AnalyzerOptions o;
  const CharacterAnalysis far = Analyzer(nullptr, o).analyze(two);
  EXPECT_EQ(far.segments[1].attributes.symbol(Attr::HEAD), "NULL");
  o.touchTolerance = 35;
  const CharacterAnalysis near = Analyzer(nullptr, o).analyze(two);
  EXPECT_EQ(near.segments[1].attributes.symbol(Attr::HEAD), "A1B");
}

TEST(Perturb, DeterministicAndBounded) {
  CharacterTraces c;
  c.strokes.push_back(line({{100, 100}, {300, 100}}));
  c.strokes.push_back(line({{200, 50}, {200, 350}}));
  const CharacterTraces a = perturb(c, 42), b = perturb(c, 42), d = perturb(c, 43);
  EXPECT_EQ(a.strokes[0].points, b.strokes[0].points);
  EXPECT_NE(a.strokes[0].points, d.strokes[0].points);
  for (const auto& s : a.strokes) {
    EXPECT_GE(s.points.size(), 5u);
    EXPECT_LE(s.points.size(), 200u);
  }
  // The 横 stays within scale, rotation, wobble and jitter of its place.
  for (const Point& p : a.strokes[0].points) EXPECT_NEAR(p.y, 100, 25);
}

TEST(StrokeModel, BadModelFilesAreRejected) {
  Diagnostics diags;
  EXPECT_FALSE(StrokeModel::load("/nonexistent/model.txt", diags));
  const std::string path = ::testing::TempDir() + "/bad_model.txt";
  { std::ofstream(path) << "bifa-phase1-mlp/1\n124 8 26\n0.5 0.25\n"; }
  EXPECT_FALSE(StrokeModel::load(path, diags));
  { std::ofstream(path) << "something else\n"; }
  EXPECT_FALSE(StrokeModel::load(path, diags));
  EXPECT_EQ(diags.size(), 3u);
  EXPECT_EQ(diags.back().where.line, 1);
}

TEST(StrokeModel, TrainingIsDeterministic) {
  std::vector<TrainingSample> samples;
  for (int i = 0; i < 200; ++i) {
    TrainingSample s{};
    for (int k = 0; k < kFeatureCount; ++k) s.features[k] = float(std::sin(i * 0.37 + k));
    s.label = StrokeClass(i % 3);
    samples.push_back(s);
  }
  TrainingOptions o;
  o.hidden = 8;
  o.epochs = 3;
  const auto sampler = [&](int, std::vector<TrainingSample>& out) { out = samples; };
  const StrokeModel a = StrokeModel::train(sampler, o), b = StrokeModel::train(sampler, o);
  for (const auto& s : samples) EXPECT_EQ(a.predict(s.features), b.predict(s.features));
  const std::string path = ::testing::TempDir() + "/tiny_model.txt";
  Diagnostics diags;
  ASSERT_TRUE(a.save(path, diags));
  const auto c = StrokeModel::load(path, diags);
  ASSERT_TRUE(c);
  for (int k = 0; k < kStrokeClassCount; ++k)
    EXPECT_NEAR(a.predict(samples[5].features)[k], c->predict(samples[5].features)[k], 1e-5);
}

// ---- On the real corpus, with the shipped model ----------------------------

TEST(Phase1Golden, NamesAndCodes) {
  auto model = test::shippedModel();
  ASSERT_TRUE(model) << "missing " << test::shippedModelPath();
  const Analyzer analyzer(model);
  std::ifstream in(kData + "/engine/golden_phase1.tsv");
  ASSERT_TRUE(in);
  std::string row;
  int cases = 0;
  while (std::getline(in, row)) {
    if (row.empty() || row[0] == '#') continue;
    const auto cells = splitOn(row, '\t');
    ASSERT_EQ(cells.size(), 2u);
    const corpus::CharacterLoad load = corpus::loadCharacter(BIFA_DATA_DIR, cells[0]);
    ASSERT_TRUE(load.character) << cells[0];
    const CharacterAnalysis a = analyzer.analyze(corpus::tracesOf(*load.character));
    const std::vector<std::string> fixed = splitOn(cells[1], ';');
    ASSERT_EQ(fixed.size(), a.strokes.size()) << cells[0];
    for (std::size_t i = 0; i < fixed.size(); ++i) {
      const auto eq = fixed[i].find('=');
      const StrokeResult& r = a.strokes[i];
      EXPECT_EQ(std::string(name(r.name)), fixed[i].substr(0, eq)) << cells[0] << " stroke " << i + 1;
      std::string codes;
      for (int k = 0; k < r.segmentCount; ++k)
        codes += (k ? " " : "") + std::string(name(a.segments[r.firstSegment + k].code));
      EXPECT_EQ(codes, fixed[i].substr(eq + 1)) << cells[0] << " stroke " << i + 1;
    }
    ++cases;
  }
  EXPECT_GE(cases, 15);
}

// The issue's bar, as a behaviour: >= 99.0% on TEST, <= 1 point lost to
// hand-trace perturbations. Counts, not time.
TEST(Phase1Accuracy, TestSplitMeetsTheBar) {
  auto model = test::shippedModel();
  ASSERT_TRUE(model);
  const Analyzer analyzer(model);
  corpus::CorpusOptions o;
  o.split = corpus::Split::Test;
  const corpus::CorpusLoad load = corpus::loadCorpus(BIFA_DATA_DIR, o);
  ASSERT_TRUE(load.ok());
  long total = 0, clean = 0, perturbed = 0;
  for (const auto& ch : load.characters) {
    const CharacterTraces t = corpus::tracesOf(ch);
    const CharacterAnalysis a = analyzer.analyze(t);
    const CharacterAnalysis p = analyzer.analyze(perturb(t, perturbSeed(1, ch.codePoint)));
    for (std::size_t i = 0; i < ch.strokes.size(); ++i) {
      ++total;
      clean += a.strokes[i].name == *ch.strokes[i].type;
      perturbed += p.strokes[i].name == *ch.strokes[i].type;
    }
  }
  ASSERT_EQ(total, 14475);
  const double accuracy = 100.0 * double(clean) / double(total),
               perturbedAccuracy = 100.0 * double(perturbed) / double(total);
  EXPECT_GE(accuracy, 99.0);
  EXPECT_LE(accuracy - perturbedAccuracy, 1.0);
  RecordProperty("accuracy", std::to_string(accuracy));
}
