#pragma once
// Corpus coverage of a style pack's rules (seed 000 §4.3.2; issue 6): over
// many characters, how often exactly one style, no style or several styles
// was concluded, how often each rule fired, per INPUT code, and which
// characters the gaps and conflicts hit. `bifa infer --corpus` prints it; the
// workbench charts it.
#include "bifa/engine/codes.h"
#include "bifa/inference/inferencer.h"

#include <array>
#include <map>
#include <string>
#include <vector>

namespace bifa::inference {

// One character's share of gaps (or conflicts): `count` of its `segments`.
struct CharacterTally {
  std::string label;
  int count = 0;
  int segments = 0;
};

struct CodeTally {
  long segments = 0;
  long noStyle = 0;
  long conflicting = 0;
};

struct CorpusCoverage {
  long characters = 0;
  long incomplete = 0;      // characters whose CLIPS run did not complete
  long segments = 0;
  long single = 0;          // one rule fired
  long agreeing = 0;        // several rules, one style
  long none = 0;            // no rule fired
  long conflicting = 0;     // several styles
  long disagreements = 0;   // segments where CLIPS and the reference evaluator differ (add with a checker)
  std::map<std::string, long> firings;                     // row id -> segments it fired on
  std::array<CodeTally, engine::kSegmentCodeCount> byCode{};  // by phase-1 INPUT code
  std::vector<CharacterTally> gaps, conflicts;             // one per character, in the order added

  // Counts one character's result. With `checker`, also compares every
  // segment with checker->reference (the differential check).
  void add(const std::string& label, const CharacterInference& result, const Inferencer* checker = nullptr);
  // The same for styles already computed (e.g. by referenceStyles):
  // `codes[i]` is segment i's phase-1 code, `styles[i]` its outcome.
  void add(const std::string& label, const std::vector<engine::SegmentCode>& codes,
           const std::vector<SegmentStyle>& styles, bool complete = true);

  // Percent of all segments; 0 when there are none.
  [[nodiscard]] double percent(long n) const { return segments ? 100.0 * double(n) / double(segments) : 0.0; }
};

// The `n` tallies with the highest count, highest first; ties keep their
// order (the corpus's code-point order); tallies of 0 are left out.
[[nodiscard]] std::vector<CharacterTally> mostAffected(std::vector<CharacterTally> tallies, int n);

}  // namespace bifa::inference
