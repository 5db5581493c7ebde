# The .bifa project file. SQLite stays inside src/ and is linked PRIVATE.
find_package(SQLite3 REQUIRED)
bifa_add_library(project
  SOURCES src/project.cpp src/grid_rows.cpp
  PUBLIC_DEPS bifa::geometry bifa::grids
  PRIVATE_DEPS SQLite::SQLite3 bifa::json)
