# grids_fuzz: the condition parser and the grid CSV reader (docs/fuzzing.md).
bifa_add_fuzzer(grids_fuzz SOURCES grids_fuzz.cpp DEPS bifa::grids)
