// Replays traces_fuzz's seeds, crashes and corpus through its entry point
// (docs/fuzzing.md; tests/support/fuzz_replay.h). The floor is the seeds plus
// the committed corpus today: lower it only when `scripts/fuzz merge` shrinks the corpus.
#include "fuzz_replay.h"
#include "traces_fuzz_entry.h"

TEST(FuzzReplay, Traces) {
  EXPECT_GE(bifa::test::replayFuzzCorpus("engine", "traces_fuzz", bifa::fuzz::traces_fuzz::fuzzOne), 347u);
}
