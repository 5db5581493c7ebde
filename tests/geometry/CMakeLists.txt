bifa_add_test(geometry_test SOURCES geometry_test.cpp DEPS bifa::geometry)
