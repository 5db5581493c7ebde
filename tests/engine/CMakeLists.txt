# The rule session has its own executable: it links CLIPS and other engine
# tests should not wait on it.
bifa_add_test(rule_session_test SOURCES rule_session_test.cpp DEPS bifa::engine)

# Phase 1, the attribute set and the traces format; reads the corpus.
# traces_fuzz_replay_test.cpp replays traces_fuzz's inputs (engine/fuzz, docs/fuzzing.md).
bifa_add_test(phase1_test SOURCES phase1_test.cpp stress_test.cpp traces_fuzz_replay_test.cpp library_homes_test.cpp
  DEPS bifa::engine bifa::corpus bifa::json)
target_include_directories(phase1_test PRIVATE ${PROJECT_SOURCE_DIR}/engine/fuzz ${PROJECT_SOURCE_DIR}/geometry/fuzz)

# Phase 1's fast paths against plain references, bit for bit. The plain
# loops must round like the kernels they check: no FMA contraction.
bifa_add_test(phase1_fast_path_test SOURCES phase1_fast_path_test.cpp DEPS bifa::engine bifa::corpus)
target_compile_options(phase1_fast_path_test PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-ffp-contract=off>)
# It also checks engine internals (src/arc_p.h) against geometry::.
target_include_directories(phase1_fast_path_test PRIVATE ${PROJECT_SOURCE_DIR}/engine/src)
