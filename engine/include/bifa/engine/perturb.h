#pragma once
// How a hand trace differs from a clean median: the perturbation model used
// to test phase 1 (`bifa eval phase1 --perturb SEED`) and to augment its
// training. Deterministic for a given seed.
#include "bifa/engine/analysis.h"

#include <cstdint>

namespace bifa::engine {

struct PerturbOptions {
  double wobble = 2.0;       // max amplitude of a smooth lateral wobble, px
  double jitter = 0.5;       // sigma of independent point jitter, px
  int minPoints = 5;         // each stroke is resampled to a uniform count in
  int maxPoints = 200;       //   [minPoints, maxPoints]
  double scale = 0.05;       // uniform scale in [1 - scale, 1 + scale] ...
  double rotation = 3.0;     // ... and rotation in [-rotation, rotation] degrees,
                             //   both about the character's box centre
};

CharacterTraces perturb(const CharacterTraces& traces, std::uint64_t seed, const PerturbOptions& options = {});

// The seed of one character in a perturbed run: `bifa eval phase1 --perturb
// RUN` gives the character with key `key` (its code point in the corpus) the
// seed perturbSeed(RUN, key). The tests and training use the same formula,
// so a run named in a report can be repeated exactly.
[[nodiscard]] constexpr std::uint64_t perturbSeed(std::uint64_t run, std::uint64_t key) {
  return run * 1000003u + key;
}

}  // namespace bifa::engine
