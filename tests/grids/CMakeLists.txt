bifa_add_test(grids_test
  SOURCES condition_test.cpp csv_test.cpp csv_file_test.cpp evaluator_test.cpp compiler_test.cpp comment_test.cpp fuzz_replay_test.cpp style_codes_test.cpp
  DEPS bifa::grids)
# fuzz_replay_test.cpp replays grids_fuzz's inputs through grids/fuzz/grids_fuzz_entry.h.
target_include_directories(grids_test PRIVATE ${PROJECT_SOURCE_DIR}/grids/fuzz ${PROJECT_SOURCE_DIR}/geometry/fuzz)
