// libFuzzer target decompose_fuzz (docs/fuzzing.md; run: scripts/fuzz decompose_fuzz).
// The work and the invariants are in decompose_fuzz_entry.h, which the
// replay test shares.
#include "decompose_fuzz_entry.h"

#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (!bifa::fuzz::decompose_fuzz::fuzzOne(data, size)) std::abort();  // an invariant broke: keep the input
  return 0;
}
