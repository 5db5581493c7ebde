# The .bifa project file. SQLite stays inside src/ and is linked PRIVATE.
find_package(SQLite3 REQUIRED)
bifa_add_library(project
  SOURCES src/project.cpp
  PUBLIC_DEPS bifa::geometry
  PRIVATE_DEPS SQLite::SQLite3 bifa::json)
