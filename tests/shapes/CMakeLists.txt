# transfer_corpus_test.cpp reads the real data (BIFA_DATA_DIR) through
# bifa::corpus; the library itself does not link it (the honesty rule).
bifa_add_test(shapes_test
  SOURCES skeleton_test.cpp deform_test.cpp correspondence_test.cpp transfer_synthetic_test.cpp transfer_corpus_test.cpp
          interpolate_test.cpp samples_test.cpp transfer_random_test.cpp stylize_test.cpp
  DEPS bifa::shapes bifa::corpus)
# fuzz_replay_test.cpp replays decompose_fuzz's and samples_fuzz's inputs (shapes/fuzz, docs/fuzzing.md).
bifa_add_test(shapes_trace_test
  SOURCES vectorize_test.cpp decompose_test.cpp trace_thin_test.cpp trace_order_test.cpp trace_kai_test.cpp trace_eval_test.cpp
          fuzz_replay_test.cpp trace_limits_test.cpp
  DEPS bifa::shapes bifa::brush bifa::corpus bifa::json)
target_include_directories(shapes_trace_test PRIVATE ${PROJECT_SOURCE_DIR}/shapes/fuzz ${PROJECT_SOURCE_DIR}/geometry/fuzz)
