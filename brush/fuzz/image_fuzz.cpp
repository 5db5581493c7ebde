// libFuzzer target image_fuzz (docs/fuzzing.md; run: scripts/fuzz image_fuzz).
// The work and the invariants are in image_fuzz_entry.h, which the replay
// test shares.
#include "image_fuzz_entry.h"

#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (!bifa::fuzz::image_fuzz::fuzzOne(data, size)) std::abort();  // an invariant broke: keep the input
  return 0;
}
