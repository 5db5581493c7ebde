// Replays pack_fuzz's seeds, crashes and corpus through its entry point
// (docs/fuzzing.md; tests/support/fuzz_replay.h). The floor is the seeds plus
// the committed corpus today: lower it only when `scripts/fuzz merge` shrinks the corpus.
#include "fuzz_replay.h"
#include "pack_fuzz_entry.h"

TEST(FuzzReplay, Pack) {
  EXPECT_GE(bifa::test::replayFuzzCorpus("inference", "pack_fuzz", bifa::fuzz::pack_fuzz::fuzzOne), 329u);
}
