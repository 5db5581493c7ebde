# project_fuzz: the .bifa project file opened read-only, and everything in it
# read back (docs/fuzzing.md).
bifa_add_fuzzer(project_fuzz SOURCES project_fuzz.cpp DEPS bifa::project bifa::grids bifa::engine bifa::brush)
