// libFuzzer target: condition parser and CSV reader (issue 3, "fuzz it").
// Build: cmake -DBIFA_FUZZ=ON with clang; run: scripts/fuzz-grids.
#include "fuzz_entry.h"

#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (!bifa::grids::fuzzOne(data, size)) std::abort();  // an invariant broke: keep the input
  return 0;
}
