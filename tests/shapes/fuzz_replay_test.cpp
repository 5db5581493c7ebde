// Replays decompose_fuzz's and samples_fuzz's seeds, crashes and corpus
// through their entry points (docs/fuzzing.md; tests/support/fuzz_replay.h).
// The floors are the seeds plus the committed corpus today: lower one only
// when `scripts/fuzz merge` shrinks that corpus.
#include "decompose_fuzz_entry.h"
#include "fuzz_replay.h"
#include "samples_fuzz_entry.h"

TEST(FuzzReplay, Decompose) {
  EXPECT_GE(bifa::test::replayFuzzCorpus("shapes", "decompose_fuzz", bifa::fuzz::decompose_fuzz::fuzzOne), 134u);
}

TEST(FuzzReplay, Samples) {
  EXPECT_GE(bifa::test::replayFuzzCorpus("shapes", "samples_fuzz", bifa::fuzz::samples_fuzz::fuzzOne), 319u);
}
