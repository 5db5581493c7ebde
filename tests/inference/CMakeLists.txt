bifa_add_test(inference_test
  SOURCES style_pack_test.cpp inferencer_test.cpp golden_test.cpp differential_test.cpp fuzz_replay_test.cpp
          coverage_test.cpp clips_lexer_test.cpp pack_test.cpp stock_clips_test.cpp grid_diff_test.cpp
  DEPS bifa::inference bifa::corpus bifa::json)
# fuzz_replay_test.cpp replays pack_fuzz's inputs (inference/fuzz, docs/fuzzing.md).
target_link_libraries(inference_test PRIVATE bifa::brush)
target_include_directories(inference_test PRIVATE ${PROJECT_SOURCE_DIR}/inference/fuzz ${PROJECT_SOURCE_DIR}/geometry/fuzz)
