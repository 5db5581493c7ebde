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
#include <map>
#include <string>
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

}  // namespace bifa::engine
