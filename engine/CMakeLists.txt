bifa_add_library(engine
  SOURCES src/codes.cpp src/clips_contract.cpp src/segmentation.cpp src/stroke_model.cpp
          src/perturb.cpp src/analysis.cpp src/traces_io.cpp
  PUBLIC_DEPS bifa::geometry
  PRIVATE_DEPS nlohmann_json::nlohmann_json)

# The rule session embeds CLIPS 6.30 (Debian libclips-dev: a static
# /usr/lib/libclips.a, no pkg-config file). clips.h stays inside
# src/rule_session.cpp; the library is linked PRIVATE.
find_path(CLIPS_INCLUDE_DIR clips/clips.h REQUIRED)
find_library(CLIPS_LIBRARY NAMES clips REQUIRED)
find_library(MATH_LIBRARY m)
target_sources(bifa_engine PRIVATE src/rule_session.cpp)
target_include_directories(bifa_engine SYSTEM PRIVATE ${CLIPS_INCLUDE_DIR})
target_link_libraries(bifa_engine PRIVATE ${CLIPS_LIBRARY} $<$<BOOL:${MATH_LIBRARY}>:${MATH_LIBRARY}>)
