# kanjivg_fuzz_replay_test.cpp replays kanjivg_fuzz's inputs (corpus/fuzz, docs/fuzzing.md).
bifa_add_test(corpus_test SOURCES corpus_test.cpp kanjivg_test.cpp kanjivg_fuzz_replay_test.cpp DEPS bifa::corpus)
target_include_directories(corpus_test PRIVATE ${PROJECT_SOURCE_DIR}/corpus/fuzz ${PROJECT_SOURCE_DIR}/geometry/fuzz)
