# End-to-end: runs the built `bifa` binary as a user would.
bifa_add_test(cli_test SOURCES cli_test.cpp codes_cli_test.cpp DEPS bifa::json bifa::engine)
add_dependencies(cli_test bifa)
