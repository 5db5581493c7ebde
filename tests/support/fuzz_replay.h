#pragma once
// Replays a fuzz target's committed inputs through the target's own entry
// point, fuzzOne (docs/fuzzing.md), so that every crash once found stays
// fixed and the seeds keep passing the invariants:
//   tests/data/<module>/fuzz-corpus/<target>/seeds    hand-made seeds
//   tests/data/<module>/fuzz-corpus/<target>/crashes  inputs that crashed (scripts/fuzz)
//   tests/data/<module>/fuzz-corpus/<target>/corpus   the minimised corpus (scripts/fuzz merge)
// Every file is an input except notes (*.md) and the scripts that made
// seeds (*.py, *.sh).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace bifa::test {

using FuzzEntry = bool (*)(const std::uint8_t* data, std::size_t size);

// Runs every input of the target through fuzzOne, EXPECT_TRUE on each;
// returns how many were run.
inline std::size_t replayFuzzCorpus(const std::string& module, const std::string& target, FuzzEntry fuzzOne) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(BIFA_TEST_DATA) / module / "fuzz-corpus" / target;
  EXPECT_TRUE(fs::is_directory(dir / "seeds")) << dir;
  std::size_t files = 0;
  for (const char* part : {"seeds", "crashes", "corpus"}) {
    if (!fs::is_directory(dir / part)) continue;
    std::vector<fs::path> paths;
    for (const auto& e : fs::recursive_directory_iterator(dir / part)) {
      const auto ext = e.path().extension();
      if (e.is_regular_file() && ext != ".md" && ext != ".py" && ext != ".sh") paths.push_back(e.path());
    }
    std::sort(paths.begin(), paths.end());
    for (const fs::path& p : paths) {
      std::ifstream in(p, std::ios::binary);
      const std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      EXPECT_TRUE(fuzzOne(reinterpret_cast<const std::uint8_t*>(data.data()), data.size())) << p;
      ++files;
    }
  }
  return files;
}

}  // namespace bifa::test
