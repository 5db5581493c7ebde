// Replays profiles_fuzz's and image_fuzz's seeds, crashes and corpus
// through their entry points (docs/fuzzing.md; tests/support/fuzz_replay.h).
// The floors are the seeds plus the committed corpus today: lower one only
// when `scripts/fuzz merge` shrinks that corpus.
#include "fuzz_replay.h"
#include "image_fuzz_entry.h"
#include "profiles_fuzz_entry.h"

TEST(FuzzReplay, Profiles) {
  EXPECT_GE(bifa::test::replayFuzzCorpus("brush", "profiles_fuzz", bifa::fuzz::profiles_fuzz::fuzzOne), 333u);
}

TEST(FuzzReplay, Image) {
  EXPECT_GE(bifa::test::replayFuzzCorpus("brush", "image_fuzz", bifa::fuzz::image_fuzz::fuzzOne), 49u);
}
