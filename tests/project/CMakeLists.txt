find_package(SQLite3 REQUIRED)
bifa_add_test(project_test SOURCES project_test.cpp DEPS bifa::project SQLite::SQLite3)
# The migration test builds a v1 file from the library's own migration list.
target_include_directories(project_test PRIVATE ${PROJECT_SOURCE_DIR}/project/src)
