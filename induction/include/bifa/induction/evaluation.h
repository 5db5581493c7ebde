#pragma once
// Can induction recover an expert's grid? (issue 19, "Measured"). The
// expert grid labels the TRAIN segments, induction proposes rows from those
// labels, and the proposal is compared with the expert on TEST segments;
// then again with a share of the TRAIN labels flipped (a tired expert), and
// as a learning curve, random picks against `ask` picks. `bifa eval induce`
// prints it. The segments carry only attributes and a display label: the
// character's identity never reaches induction (the honesty rule).
#include "bifa/grids/grid.h"
#include "bifa/induction/induce.h"
#include "bifa/validation/validate.h"

#include <cstdint>
#include <vector>

namespace bifa::induction {

struct RecoveryOptions {
  InductionOptions induction;
  double flipShare = 0.02;   // share of TRAIN labels flipped to another style of the same INPUT
  std::uint64_t seed = 1;    // flips, random picks and the ask rounds' exploration
  std::vector<std::size_t> budgets = {50, 100, 200, 500, 1000, 2000, 5000};  // learning-curve points, ascending
  std::size_t askStart = 20; // the ask curve starts from this many random picks, then rounds of an eighth more
  bool curve = true;
};

struct CurvePoint {
  std::size_t labels = 0;
  double randomAgreement = 0;  // percent of TEST segments, labels picked at random
  double askAgreement = 0;     // the same, picked by ask() rounds
};

struct RecoveryReport {
  std::size_t trainSegments = 0, testSegments = 0;  // with exactly one expert style
  std::size_t agreeing = 0;                         // TEST segments where the induced grid says the expert's style
  double agreement = 0;                             // percent
  std::size_t rows = 0, cells = 0, expertRows = 0, expertCells = 0;  // cellCount()
  std::size_t overlaps = 0, gaps = 0;               // validateGrid(induced) findings
  std::size_t corpusNone = 0, corpusSeveral = 0;    // TRAIN + TEST segments with no / several induced styles
  std::size_t differential = 0;                     // TEST segments where the tree and grids::evaluate differ
  // 2% flipped:
  std::size_t flipped = 0;
  std::size_t noisyAgreeing = 0;
  double noisyAgreement = 0;
  std::size_t suspicious = 0;       // labels the noisy induction contradicts
  std::size_t flippedSuspicious = 0;  // of those, flipped ones
  std::vector<CurvePoint> curve;
  grids::Grid induced;              // from the clean TRAIN labels
  Induction induction;              // the same, with its trees and reports
  std::vector<Example> trainExamples;  // the clean TRAIN labels, in input order
};

// `train` and `test` are corpus segments (validation::labeledSegments);
// segments the expert grid does not style exactly once are left out.
[[nodiscard]] RecoveryReport evaluateRecovery(const grids::Grid& expert, const std::vector<validation::LabeledVector>& train,
                                              const std::vector<validation::LabeledVector>& test,
                                              const RecoveryOptions& options = {});

// The examples the expert grid labels: one per segment it styles exactly once.
[[nodiscard]] std::vector<Example> labelWithGrid(const grids::Grid& expert, const std::vector<validation::LabeledVector>& segments);

}  // namespace bifa::induction
