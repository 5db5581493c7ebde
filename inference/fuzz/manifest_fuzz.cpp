// libFuzzer target manifest_fuzz (docs/fuzzing.md; run: scripts/fuzz manifest_fuzz).
// The work and the invariants are in manifest_fuzz_entry.h, which the replay
// test shares.
#include "manifest_fuzz_entry.h"

#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (!bifa::fuzz::manifest_fuzz::fuzzOne(data, size)) std::abort();  // an invariant broke: keep the input
  return 0;
}
