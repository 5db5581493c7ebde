find_package(SQLite3 REQUIRED)
# fuzz_replay_test.cpp replays project_fuzz's inputs (project/fuzz, docs/fuzzing.md),
# which read a project's grids, traces and profiles with their own libraries.
bifa_add_test(project_test SOURCES project_test.cpp fuzz_replay_test.cpp grid_rows_test.cpp
  DEPS bifa::project SQLite::SQLite3 bifa::grids bifa::engine bifa::brush)
target_include_directories(project_test PRIVATE ${PROJECT_SOURCE_DIR}/project/fuzz ${PROJECT_SOURCE_DIR}/geometry/fuzz)
# The migration test builds a v1 file from the library's own migration list.
target_include_directories(project_test PRIVATE ${PROJECT_SOURCE_DIR}/project/src)
