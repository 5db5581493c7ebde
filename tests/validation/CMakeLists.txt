bifa_add_test(validation_test
  SOURCES table_test.cpp differential_test.cpp known_test.cpp cli_test.cpp report_json_test.cpp conclusion_diff_test.cpp
  DEPS bifa::validation bifa::json)
# cli_test runs the built CLI (BIFA_BIN_DIR/bifa).
add_dependencies(validation_test bifa)
