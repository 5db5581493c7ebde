bifa_add_test(shapes_test
  SOURCES skeleton_test.cpp deform_test.cpp correspondence_test.cpp transfer_synthetic_test.cpp
  DEPS bifa::shapes)
