#pragma once
// Phase 1 measured against labels (`bifa eval phase1`): accuracy overall and
// per class, the confusions, and the characters whose two label sources
// disagree on stroke order. One home for the metrics, so the CLI, the tests
// and the workbench count the same way.
#include "bifa/engine/analysis.h"
#include "bifa/engine/stroke_model.h"
#include "bifa/engine/stroke_names.h"

#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace bifa::engine {

struct LabelledCharacter {
  std::string text;                 // a display label (the character), for the confusion examples
  CharacterTraces traces;
  std::vector<StrokeClass> labels;  // one per stroke: the truth
  // Strokes to count (empty = all): a stress transform counts the strokes it
  // changed (stress.h).
  std::vector<bool> counted;
  std::uint64_t key = 0;  // a stable number per character (its code point): seeds its augmentation
};

struct Phase1Evaluation {
  long total = 0;       // strokes counted
  long right = 0;       // the analyzer's name is the label
  long rulesRight = 0;  // the hand rules' name is the label
  // Context checks (AnalyzerOptions::contextChecks): strokes they renamed,
  // of which the namer's own name was wrong and the new one right (fixed),
  // or the other way round (broken).
  long contextRenamed = 0, contextFixed = 0, contextBroken = 0;
  std::vector<std::string> contextExamples;  // the characters of the renamed strokes, in order
  // The hand rules' tie-break (AnalyzerOptions::ruleTieBreak): strokes it
  // renamed, fixed and broke, counted as the context checks are.
  long tieBreaks = 0, tieBreakFixed = 0, tieBreakBroken = 0;
  // The learned namer's top 3 holds the label.
  long top3Right = 0;
  // Strokes where the learned namer and the hand rules give different names,
  // by the learned namer's probability for its name (under 0.6, 0.6 to 0.9,
  // 0.9 and over): how many, and how many each of the two gets right.
  struct Disagreement {
    long strokes = 0, learnedRight = 0, rulesRight = 0;
  };
  std::array<Disagreement, 3> disagreements{};
  std::array<long, kStrokeClassCount> perTotal{}, perRight{};
  // (truth, predicted or -1 for a rejected stroke) -> the characters' texts.
  std::map<std::pair<int, int>, std::vector<std::string>> confusions;
  // Characters with two wrong strokes named as each other's labels: the two
  // label sources disagree on stroke order, not the namer on shape.
  std::vector<std::string> orderSuspects;
  double seconds = 0;   // time spent in Analyzer::analyze

  [[nodiscard]] double accuracy() const { return total ? double(right) / double(total) : 0.0; }
  [[nodiscard]] double classAccuracy(StrokeClass c) const {
    const long n = perTotal[std::size_t(c)];
    return n ? double(perRight[std::size_t(c)]) / double(n) : 0.0;
  }
  // The confusions, most frequent first (ties in key order).
  [[nodiscard]] std::vector<std::pair<std::pair<int, int>, std::vector<std::string>>> topConfusions() const;
};

// How `bifa train phase1` augments TRAIN (docs/phase1.md). Epoch 0 is
// clean; in later epochs, 3 characters in 4 are perturbed like hand traces
// (perturb.h), and before that a share of the hooked strokes get their hook
// scaled about its corner (stress.h, hookCorner) by a factor drawn
// log-uniformly from [hookMin, hookMax]: people trace hooks shorter than the
// corpus's medians, and the name must not hang on a hook's length.
struct Phase1Augmentation {
  double hookShare = 0.75;  // 0 turns hook scaling off (and rebuilds the model before issue 12)
  double hookMin = 0.3;
  double hookMax = 1.6;
};

// The training samples of one epoch: every labelled stroke that the
// analyzer accepts, in order, augmented as above. Deterministic.
[[nodiscard]] std::vector<TrainingSample> phase1TrainingEpoch(const Analyzer& features,
                                                              const std::vector<LabelledCharacter>& train, int epoch,
                                                              const Phase1Augmentation& augmentation = {});

// Runs the analyzer on every character and counts. Characters whose label
// count differs from their stroke count are skipped.
[[nodiscard]] Phase1Evaluation evaluatePhase1(const Analyzer& analyzer, const std::vector<LabelledCharacter>& characters);

// One stress transform (stress.h) measured against its baseline in the same
// run: `stressed` counts only the strokes the transform changed, and `clean`
// the same strokes untransformed. Character c of `clean` is transformed with
// seed c, so a run repeats exactly. Characters the transform leaves alone
// are not counted. nullopt for an unknown transform name.
struct StressEvaluation {
  Phase1Evaluation stressed, clean;
};
[[nodiscard]] std::optional<StressEvaluation> evaluateUnderStress(const Analyzer& analyzer,
                                                                  const std::vector<LabelledCharacter>& clean,
                                                                  std::string_view transform);

// The shipped model's recipe: trains on `train` with phase1TrainingEpoch's
// augmentation. `onEpoch(epoch, samples)` is told each epoch's sample count
// (progress for a front-end; may be empty). Deterministic, so `bifa train
// phase1` with the defaults rebuilds engine/models/phase1_mlp.txt.
[[nodiscard]] StrokeModel trainPhase1(const std::vector<LabelledCharacter>& train, const TrainingOptions& options,
                                      const Phase1Augmentation& augmentation = {},
                                      const std::function<void(int epoch, std::size_t samples)>& onEpoch = {});

}  // namespace bifa::engine
