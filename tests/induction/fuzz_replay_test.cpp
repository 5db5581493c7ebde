// Replays labels_fuzz's seeds, crashes and corpus through its entry point
// (docs/fuzzing.md; tests/support/fuzz_replay.h). The floor is the seeds,
// the crash files and the committed corpus today: lower it only when
// `scripts/fuzz merge` shrinks the corpus.
#include "fuzz_replay.h"
#include "labels_fuzz_entry.h"

TEST(FuzzReplay, Labels) {
  EXPECT_GE(bifa::test::replayFuzzCorpus("induction", "labels_fuzz", bifa::fuzz::labels_fuzz::fuzzOne), 128u);
}
