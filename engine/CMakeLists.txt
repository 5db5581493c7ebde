bifa_add_library(engine
  SOURCES src/codes.cpp src/clips_contract.cpp
  PUBLIC_DEPS bifa::geometry)
