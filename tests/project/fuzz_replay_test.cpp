// Replays project_fuzz's seeds, crashes and corpus through its entry point
// (docs/fuzzing.md; tests/support/fuzz_replay.h). The floor is the seeds plus
// the committed corpus today: lower it only when `scripts/fuzz merge` shrinks the corpus.
#include "fuzz_replay.h"
#include "project_fuzz_entry.h"

TEST(FuzzReplay, Project) {
  EXPECT_GE(bifa::test::replayFuzzCorpus("project", "project_fuzz", bifa::fuzz::project_fuzz::fuzzOne), 158u);
}
