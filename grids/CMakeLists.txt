# bifa::grids: repertory grids (seed 000 §2.3, Appendix) - model, condition
# language, CSV, reference evaluator and the CLIPS compiler. Qt-free.
bifa_add_library(grids
  SOURCES src/condition.cpp src/grid.cpp src/csv.cpp src/evaluator.cpp src/compiler.cpp
  PUBLIC_DEPS bifa::engine)

# libFuzzer target for the condition parser and the CSV reader
# (scripts/fuzz-grids). Needs clang: -fsanitize=fuzzer,address,undefined.
option(BIFA_FUZZ "Build the libFuzzer targets (clang only)" OFF)
if(BIFA_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "BIFA_FUZZ needs clang (CXX=clang++)")
  endif()
  set(_bifa_fuzz_flags -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  target_compile_options(bifa_grids PRIVATE ${_bifa_fuzz_flags})
  add_executable(grids_fuzz fuzz/grids_fuzz.cpp)
  target_link_libraries(grids_fuzz PRIVATE bifa::grids)
  target_compile_options(grids_fuzz PRIVATE -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer)
  target_link_options(grids_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
endif()
