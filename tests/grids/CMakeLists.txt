bifa_add_test(grids_test
  SOURCES condition_test.cpp csv_test.cpp evaluator_test.cpp compiler_test.cpp fuzz_corpus_test.cpp
  DEPS bifa::grids)
target_include_directories(grids_test PRIVATE ${PROJECT_SOURCE_DIR}/grids/fuzz)
