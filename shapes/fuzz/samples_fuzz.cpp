// libFuzzer target samples_fuzz (docs/fuzzing.md; run: scripts/fuzz samples_fuzz).
// The work and the invariants are in samples_fuzz_entry.h, which the replay
// test shares.
#include "samples_fuzz_entry.h"

#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (!bifa::fuzz::samples_fuzz::fuzzOne(data, size)) std::abort();  // an invariant broke: keep the input
  return 0;
}
