// Replays kanjivg_fuzz's seeds, crashes and corpus through its entry point
// (docs/fuzzing.md; tests/support/fuzz_replay.h). The floor is the seeds today.
#include "fuzz_replay.h"
#include "kanjivg_fuzz_entry.h"

TEST(FuzzReplay, KanjiVG) {
  EXPECT_GE(bifa::test::replayFuzzCorpus("corpus", "kanjivg_fuzz", bifa::fuzz::kanjivg_fuzz::fuzzOne), 4u);
}
