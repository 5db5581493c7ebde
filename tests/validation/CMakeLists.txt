bifa_add_test(validation_test
  SOURCES table_test.cpp differential_test.cpp known_test.cpp
  DEPS bifa::validation)
