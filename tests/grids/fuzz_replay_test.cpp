// Replays grids_fuzz's seeds, crashes and corpus through its entry point
// (docs/fuzzing.md; tests/support/fuzz_replay.h). The floor is the seeds plus
// the committed corpus today: lower it only when `scripts/fuzz merge` shrinks the corpus.
#include "fuzz_replay.h"
#include "grids_fuzz_entry.h"

TEST(FuzzReplay, Grids) {
  EXPECT_GE(bifa::test::replayFuzzCorpus("grids", "grids_fuzz", bifa::fuzz::grids_fuzz::fuzzOne), 156u);
}
