bifa_add_test(shapes_trace_test
  SOURCES vectorize_test.cpp decompose_test.cpp
  DEPS bifa::shapes bifa::brush)
