bifa_add_test(induction_test
  SOURCES labels_test.cpp induce_test.cpp differential_test.cpp cli_test.cpp fuzz_replay_test.cpp
  DEPS bifa::induction bifa::corpus)
# The threshold table tests the internal chooseThreshold (induction/src/tree_p.h).
target_include_directories(induction_test PRIVATE ${PROJECT_SOURCE_DIR}/induction/src ${PROJECT_SOURCE_DIR}/tests/support
  ${PROJECT_SOURCE_DIR}/induction/fuzz ${PROJECT_SOURCE_DIR}/geometry/fuzz)
# fuzz_replay_test.cpp replays labels_fuzz's inputs through induction/fuzz/labels_fuzz_entry.h.
# cli_test.cpp runs the built CLI (BIFA_BIN_DIR/bifa).
add_dependencies(induction_test bifa)
