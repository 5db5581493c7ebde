// Phase 1's fast paths against plain references, bit for bit: the speed
// work on the analyzer must not change a single answer (docs/phase1.md,
// "Speed"). Equality here is exact, not within a tolerance.
#include "bifa/corpus/corpus.h"
#include "bifa/engine/analysis.h"
#include "bifa/engine/perturb.h"
#include "bifa/engine/stroke_model.h"

#include "shipped_model.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

using namespace bifa;
using namespace bifa::engine;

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
    for (const CharacterTraces& u : {t, perturb(t, 1000003u + load.characters[c].codePoint)})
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
