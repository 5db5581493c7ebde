# bifa::grids: repertory grids (seed 000 §2.3, Appendix) - model, condition
# language, CSV, reference evaluator and the CLIPS compiler. Qt-free.
bifa_add_library(grids
  SOURCES src/condition.cpp src/grid.cpp src/csv.cpp src/evaluator.cpp src/compiler.cpp src/style_codes_csv.cpp
  PUBLIC_DEPS bifa::engine)


# libFuzzer target grids_fuzz: grids/fuzz, added by the top-level
# CMakeLists.txt with -DBIFA_FUZZ=ON (docs/fuzzing.md).
