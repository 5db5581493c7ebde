bifa_add_test(pipeline_test
  SOURCES pipeline_test.cpp differential_test.cpp tally_test.cpp sample_brush_test.cpp style_codes_test.cpp
  DEPS bifa::pipeline bifa::corpus bifa::validation)
