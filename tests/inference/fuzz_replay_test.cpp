// Replays pack_fuzz's (and clips_fuzz's, manifest_fuzz's) seeds, crashes and corpus through its entry point
// (docs/fuzzing.md; tests/support/fuzz_replay.h). The floor is the seeds plus
// the committed corpus today: lower it only when `scripts/fuzz merge` shrinks the corpus.
#include "clips_fuzz_entry.h"
#include "fuzz_replay.h"
#include "manifest_fuzz_entry.h"
#include "pack_fuzz_entry.h"

TEST(FuzzReplay, Pack) {
  EXPECT_GE(bifa::test::replayFuzzCorpus("inference", "pack_fuzz", bifa::fuzz::pack_fuzz::fuzzOne), 329u);
}

// clips_fuzz and manifest_fuzz (issue 15): seeds, crashes and the corpus merged from their 600 s runs.
TEST(FuzzReplay, Clips) {
  EXPECT_GE(bifa::test::replayFuzzCorpus("inference", "clips_fuzz", bifa::fuzz::clips_fuzz::fuzzOne), 166u);
}

TEST(FuzzReplay, Manifest) {
  EXPECT_GE(bifa::test::replayFuzzCorpus("inference", "manifest_fuzz", bifa::fuzz::manifest_fuzz::fuzzOne), 315u);
}
