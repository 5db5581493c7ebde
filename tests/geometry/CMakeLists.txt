bifa_add_test(geometry_test SOURCES geometry_test.cpp file_io_test.cpp ray_test.cpp DEPS bifa::geometry)
bifa_add_test(json_reader_test SOURCES json_reader_test.cpp DEPS bifa::json)
