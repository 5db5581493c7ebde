bifa_add_library(engine
  SOURCES src/codes.cpp src/clips_contract.cpp src/segmentation.cpp src/stroke_model.cpp
          src/perturb.cpp src/stress.cpp src/evaluation.cpp src/analysis.cpp src/analysis_json.cpp src/traces_io.cpp
  PUBLIC_DEPS bifa::geometry bifa::json)
# GCC may contract a * b + c into one FMA by default in C++ (unlike ISO C
# mode) wherever the target has FMA, as in the MLP's AVX-512 build (it did,
# for a 16-lane kernel): one rounding instead of two changes the shipped
# model's answers. The kernels must round exactly like the plain loops.
target_compile_options(bifa_engine PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-ffp-contract=off>)

# The rule session embeds CLIPS 6.30 (Debian libclips-dev: a static
# /usr/lib/libclips.a, no pkg-config file). clips.h stays inside
# src/rule_session.cpp; the library is linked PRIVATE.
find_path(CLIPS_INCLUDE_DIR clips/clips.h REQUIRED)
find_library(CLIPS_LIBRARY NAMES clips REQUIRED)
find_library(MATH_LIBRARY m)
target_sources(bifa_engine PRIVATE src/rule_session.cpp)
target_include_directories(bifa_engine SYSTEM PRIVATE ${CLIPS_INCLUDE_DIR})
target_link_libraries(bifa_engine PRIVATE ${CLIPS_LIBRARY} $<$<BOOL:${MATH_LIBRARY}>:${MATH_LIBRARY}>)
