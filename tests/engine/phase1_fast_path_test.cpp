// Phase 1's fast paths against plain references, bit for bit: the speed
// work on the analyzer must not change a single answer (docs/phase1.md,
// "Speed"). Equality here is exact, not within a tolerance.
#include "bifa/corpus/corpus.h"
#include "bifa/engine/analysis.h"
#include "bifa/engine/perturb.h"
#include "bifa/engine/segmentation.h"
#include "bifa/engine/stroke_model.h"

#include "arc_p.h"  // engine/src: the measured arc-length walks
#include "shipped_model.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

using namespace bifa;
using namespace bifa::engine;
using geometry::Point;
using geometry::Polyline;

namespace {

// The MLP read straight from its bifa-phase1-mlp/1 file and evaluated with
// the plain loops: row-major weights, every hidden unit (active or not)
// summed into every logit, in index order.
struct PlainMlp {
  int features = 0, hidden = 0, classes = 0;
  std::vector<float> mean, scale, w1, b1, w2, b2;

  bool read(const std::string& path) {
    std::ifstream in(path);
    std::string header;
    std::getline(in, header);
    if (!(in >> features >> hidden >> classes)) return false;
    const std::size_t F = std::size_t(features), H = std::size_t(hidden), C = std::size_t(classes);
    for (auto [v, n] : {std::pair{&mean, F}, {&scale, F}, {&w1, H * F}, {&b1, H}, {&w2, C * H}, {&b2, C}}) {
      v->resize(n);
      for (float& x : *v)
        if (!(in >> x)) return false;
    }
    return features == kFeatureCount && classes == kStrokeClassCount;
  }

  std::array<float, kStrokeClassCount> predict(const FeatureVector& x) const {
    std::vector<float> xs(static_cast<std::size_t>(features)), h(static_cast<std::size_t>(hidden));
    for (int i = 0; i < features; ++i) xs[i] = (x[i] - mean[i]) * scale[i];
    for (int j = 0; j < hidden; ++j) {
      float a = b1[j];
      for (int i = 0; i < features; ++i) a += w1[std::size_t(j) * features + i] * xs[i];
      h[j] = a > 0 ? a : 0;
    }
    std::array<float, kStrokeClassCount> out{};
    for (int c = 0; c < classes; ++c) {
      float a = b2[c];
      for (int j = 0; j < hidden; ++j) a += w2[std::size_t(c) * hidden + j] * h[j];
      out[c] = a;
    }
    float maxLogit = -1e30f;
    for (float v : out) maxLogit = std::max(maxLogit, v);
    float sum = 0;
    for (float& v : out) sum += (v = std::exp(v - maxLogit));
    for (float& v : out) v /= sum;
    return out;
  }
};

std::vector<FeatureVector> corpusFeatures(const Analyzer& analyzer, int every) {
  corpus::CorpusOptions o;
  o.split = corpus::Split::Test;
  const corpus::CorpusLoad load = corpus::loadCorpus(BIFA_DATA_DIR, o);
  EXPECT_TRUE(load.ok());
  std::vector<FeatureVector> out;
  for (std::size_t c = 0; c < load.characters.size(); c += std::size_t(every)) {
    const CharacterTraces t = corpus::tracesOf(load.characters[c]);
    for (const CharacterTraces& u : {t, perturb(t, perturbSeed(1, load.characters[c].codePoint))})
      for (const auto& f : analyzer.features(u))
        if (f) out.push_back(*f);
  }
  return out;
}

}  // namespace

// The shipped model on every TEST stroke, clean and perturbed.
TEST(MlpKernel, ShippedModelEqualsThePlainLoopsBitForBit) {
  const auto model = test::shippedModel();
  ASSERT_TRUE(model);
  PlainMlp plain;
  ASSERT_TRUE(plain.read(test::shippedModelPath().string()));
  const std::vector<FeatureVector> features = corpusFeatures(Analyzer(model), 1);
  ASSERT_GT(features.size(), 28000u);
  int differ = 0;
  for (const FeatureVector& f : features) differ += model->predict(f) != plain.predict(f);
  EXPECT_EQ(differ, 0) << "of " << features.size() << " strokes";
}

// Hidden sizes that are not whole vectors or whole blocks exercise the
// padding and the block split.
TEST(MlpKernel, OddHiddenSizesEqualThePlainLoopsBitForBit) {
  const std::vector<FeatureVector> features = corpusFeatures(Analyzer(), 25);
  std::vector<TrainingSample> samples;
  for (std::size_t i = 0; i < features.size(); ++i) samples.push_back({features[i], StrokeClass(i % kStrokeClassCount)});
  for (int hidden : {1, 13, 83, 161}) {
    TrainingOptions o;
    o.hidden = hidden;
    o.epochs = 1;
    const auto sampler = [&](int, std::vector<TrainingSample>& out) { out = samples; };
    const StrokeModel trained = StrokeModel::train(sampler, o);
    // save() writes 9 significant digits: the floats read back exactly.
    const std::string path = ::testing::TempDir() + "/odd_model_" + std::to_string(hidden) + ".txt";
    Diagnostics diags;
    ASSERT_TRUE(trained.save(path, diags));
    PlainMlp plain;
    ASSERT_TRUE(plain.read(path));
    int differ = 0;
    for (const FeatureVector& f : features) differ += trained.predict(f) != plain.predict(f);
    EXPECT_EQ(differ, 0) << "hidden " << hidden << ", of " << features.size() << " strokes";
  }
}

namespace {

// The TEST characters' traces, clean and perturbed (every `every`-th).
std::vector<CharacterTraces> corpusTraces(int every) {
  corpus::CorpusOptions o;
  o.split = corpus::Split::Test;
  const corpus::CorpusLoad load = corpus::loadCorpus(BIFA_DATA_DIR, o);
  EXPECT_TRUE(load.ok());
  std::vector<CharacterTraces> out;
  for (std::size_t c = 0; c < load.characters.size(); c += std::size_t(every)) {
    out.push_back(corpus::tracesOf(load.characters[c]));
    out.push_back(perturb(out.back(), perturbSeed(1, load.characters[c].codePoint)));
  }
  return out;
}

bool same(const Polyline& a, const std::vector<Point>& b) { return a == b; }

}  // namespace

// arc_p.h's walks against geometry::, on the cleaned strokes and on their
// 2 px resamplings (the two lines phase 1 walks).
TEST(ArcWalks, EqualGeometryOnTheCorpus) {
  int lines = 0, differ = 0;
  std::vector<double> seg;
  for (const CharacterTraces& t : corpusTraces(3))
    for (const Trajectory& tr : t.strokes) {
      const Polyline cleaned = geometry::dedupe(tr.points, 1e-6);
      if (cleaned.size() < 2) continue;
      for (const Polyline& line : {cleaned, strokeGeometry(cleaned).points}) {
        ++lines;
        detail::measureSegments(line, seg);
        const double total = detail::measuredLength(seg);
        differ += total != geometry::length(line);
        for (int n : {2, 3, 6, 24, int(line.size()) + 7}) {
          std::vector<Point> out(static_cast<std::size_t>(n));
          detail::resampleMeasured(line, seg, total, n, out.data());
          differ += !same(geometry::resample(line, n), out);
          for (auto [s0, s1] : {std::pair{0.0, 0.2 * total}, {0.75 * total, total}, {-1.0, total + 1}}) {
            detail::resampleRangeMeasured(line, seg, s0, s1, n, out.data());
            differ += !same(geometry::resampleRange(line, s0, s1, n), out);
          }
        }
        for (double s : {-1.0, 0.0, 0.2 * total, 0.5 * total, 0.8 * total, total, total + 1})
          differ += detail::pointAtMeasured(line, seg, s) != geometry::pointAt(line, s);
      }
    }
  EXPECT_GT(lines, 10000);
  EXPECT_EQ(differ, 0) << "of " << lines << " lines";
}

// The attribute set's touches (HEAD, TAIL) against the plain search: every
// other segment's 24-point copy, geometry::distanceToPolyline for the
// distance, geometry::projectArcLength for the part. And the segments'
// length, deviation and extents against geometry::.
TEST(Touches, EqualThePlainSearchOnTheCorpus) {
  const Analyzer analyzer = test::shippedAnalyzer();
  const double tol = analyzer.options().touchTolerance;
  int segments = 0, touches = 0, differ = 0;
  for (const CharacterTraces& t : corpusTraces(2)) {
    const CharacterAnalysis a = analyzer.analyze(t);
    std::vector<Polyline> copies;
    for (const Segment& s : a.segments)
      copies.push_back(s.points.size() > 24 ? geometry::resample(s.points, 24) : s.points);
    const auto plain = [&](Point p, int self) {
      Touch best;
      double bestDistance = std::numeric_limits<double>::infinity();
      for (std::size_t k = 0; k < copies.size(); ++k) {
        const geometry::Box box = geometry::bounds(a.segments[k].points);
        if (int(k) == self || p.x < box.min.x - tol || p.x > box.max.x + tol || p.y < box.min.y - tol ||
            p.y > box.max.y + tol)
          continue;
        const double d = geometry::distanceToPolyline(p, copies[k]);
        if (d > tol || d >= bestDistance) continue;
        bestDistance = d;
        const double u = geometry::projectArcLength(p, copies[k]), length = geometry::length(copies[k]);
        const double end = std::max(tol, 0.15 * length);
        best.touches = true;
        best.code = a.segments[k].code;
        best.segment = int(k);
        best.part = u <= end ? Part::Head : u >= length - end ? Part::Tail : Part::Body;
      }
      return best;
    };
    for (std::size_t i = 0; i < a.segments.size(); ++i) {
      const Segment& s = a.segments[i];
      ++segments;
      for (const auto& [touch, p] : {std::pair{s.attributes.head, s.points.front()}, {s.attributes.tail, s.points.back()}}) {
        const Touch want = plain(p, int(i));
        touches += want.touches;
        differ += !(touch == want) || touch.segment != want.segment;
      }
      const geometry::Box box = geometry::bounds(s.points);
      differ += s.length != geometry::length(s.points);
      differ += s.attributes.lengX != std::min(box.width(), 400.0) || s.attributes.lengY != std::min(box.height(), 400.0);
      const Point d = s.points.back() - s.points.front();
      double dev = 0;
      for (const Point& q : s.points)
        dev = std::max(dev, std::abs((q.x - s.points.front().x) * d.y - (q.y - s.points.front().y) * d.x));
      const double chord = std::sqrt(d.x * d.x + d.y * d.y);
      differ += s.deviation != (chord > 0 ? dev / (chord * chord) : 0);
    }
  }
  EXPECT_GT(touches, 10000);
  EXPECT_EQ(differ, 0) << "of " << segments << " segments";
}
