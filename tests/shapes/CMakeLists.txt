bifa_add_test(shapes_trace_test
  SOURCES vectorize_test.cpp decompose_test.cpp trace_thin_test.cpp trace_order_test.cpp trace_kai_test.cpp
  DEPS bifa::shapes bifa::brush bifa::corpus)
