// Replays the fuzz corpus (seeds and any crash inputs found by
// scripts/fuzz-grids) through the same entry point as the fuzzer.
#include "fuzz_entry.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

TEST(FuzzCorpus, ReplaysWithoutCrashing) {
  const fs::path dir = fs::path(BIFA_TEST_DATA) / "grids" / "fuzz-corpus";
  ASSERT_TRUE(fs::is_directory(dir)) << dir;
  std::size_t files = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file() || e.path().extension() == ".md") continue;
    std::ifstream in(e.path(), std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    const std::string data = s.str();
    // The entry point checks its own invariants (round trip, canonical text
    // reparse) and returns false when one is broken.
    EXPECT_TRUE(bifa::grids::fuzzOne(reinterpret_cast<const std::uint8_t*>(data.data()), data.size()))
        << e.path();
    ++files;
  }
  EXPECT_GE(files, 10u);
}
