#pragma once
// The learned namer of phase 1: a small multi-layer perceptron over a fixed
// feature vector of one trajectory (shape, position, and its place among the
// character's other trajectories). Trained on TRAIN strokes only, with the
// perturbations of perturb.h as augmentation; built by `bifa train phase1`.
#include "bifa/engine/stroke_names.h"
#include "bifa/geometry/diagnostic.h"
#include "bifa/geometry/polyline.h"

#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace bifa::engine {

// What a stroke's features may use besides its own trajectory: the other
// trajectories of the same character, by position and order only.
struct StrokeContext {
  int index = 0;            // 0-based writing order
  int count = 1;            // strokes in the character
  geometry::Box characterBox;  // bounding box of all the character's trajectories
  double longestStroke = 1;    // largest arc length among them, px
};

inline constexpr int kFeatureCount = 124;
using FeatureVector = std::array<float, kFeatureCount>;

// Features of a cleaned trajectory (>= 2 distinct points, 400 frame).
FeatureVector strokeFeatures(const geometry::Polyline& points, const StrokeContext& context);

struct TrainingOptions {
  int hidden = 160;       // hidden units
  int epochs = 40;
  int batch = 64;
  double learningRate = 2e-3;  // Adam
  double weightDecay = 1e-5;
  std::uint64_t seed = 1000;
};

struct TrainingSample {
  FeatureVector features;
  StrokeClass label;
};

class StrokeModel {
 public:
  StrokeModel() = default;
  // Class probabilities for a feature vector.
  std::array<float, kStrokeClassCount> predict(const FeatureVector& features) const;
  StrokeClass classify(const FeatureVector& features, float* confidence = nullptr) const;

  // Trains a fresh model. `sampler(epoch, out)` fills the samples of one
  // epoch, so augmentation can differ per epoch. Deterministic for a
  // deterministic sampler and options.seed.
  using Sampler = std::function<void(int epoch, std::vector<TrainingSample>& out)>;
  static StrokeModel train(const Sampler& sampler, const TrainingOptions& options);

  // Text format "bifa-phase1-mlp/1": header, sizes, then weights as decimal
  // floats; see docs/phase1.md. load() fails with a diagnostic naming the file
  // and line; the model is then left empty (isEmpty()).
  [[nodiscard]] bool save(const std::filesystem::path& file, Diagnostics& diagnostics) const;
  static std::optional<StrokeModel> load(const std::filesystem::path& file, Diagnostics& diagnostics);
  // The same from the file's text (a model built into a library, as
  // bifa::embed does); `source` names it in the diagnostics.
  static std::optional<StrokeModel> parse(std::string_view text, const std::string& source, Diagnostics& diagnostics);
  [[nodiscard]] bool isEmpty() const { return m_hidden == 0; }
  int hidden() const { return m_hidden; }

 private:
  int m_hidden = 0;
  std::vector<float> m_mean, m_scale;  // feature standardisation
  std::vector<float> m_w1, m_b1;       // hidden x features, hidden
  std::vector<float> m_w2, m_b2;       // classes x hidden, classes
  // The same weights transposed (features x hidden, hidden x classes) and
  // zero-padded to whole vectors, so the inner loop runs over independent
  // outputs and vectorises without reordering any sum; rebuilt by train()
  // and load().
  std::vector<float> m_w1t, m_b1p, m_w2t, m_b2p;
  static std::optional<StrokeModel> read(std::istream& in, const std::string& source, Diagnostics& diagnostics);
  [[nodiscard]] int paddedHidden() const;
  void buildTransposed();
};

}  // namespace bifa::engine
