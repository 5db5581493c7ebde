bifa_add_test(brush_test
  SOURCES profile_test.cpp context_test.cpp stroke_test.cpp output_test.cpp copybook_test.cpp
  DEPS bifa::brush)
