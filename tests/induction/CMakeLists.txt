bifa_add_test(induction_test
  SOURCES labels_test.cpp induce_test.cpp differential_test.cpp cli_test.cpp
  DEPS bifa::induction bifa::corpus)
# The threshold table tests the internal chooseThreshold (induction/src/tree_p.h).
target_include_directories(induction_test PRIVATE ${PROJECT_SOURCE_DIR}/induction/src ${PROJECT_SOURCE_DIR}/tests/support)
# cli_test.cpp runs the built CLI (BIFA_BIN_DIR/bifa).
add_dependencies(induction_test bifa)
