// libFuzzer target labels_fuzz (docs/fuzzing.md; run: scripts/fuzz labels_fuzz).
// The work and the invariants are in labels_fuzz_entry.h, which the replay
// test shares.
#include "labels_fuzz_entry.h"

#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (!bifa::fuzz::labels_fuzz::fuzzOne(data, size)) std::abort();  // an invariant broke: keep the input
  return 0;
}
