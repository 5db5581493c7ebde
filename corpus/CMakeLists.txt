bifa_add_library(corpus
  SOURCES src/corpus.cpp src/kanjivg.cpp
  PUBLIC_DEPS bifa::geometry bifa::engine
  PRIVATE_DEPS bifa::json)
