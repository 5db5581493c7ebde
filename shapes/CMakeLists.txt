# bifa::shapes — seed 001's shape stack. Qt-free; links PUBLIC only
# bifa::geometry.
#   stage A (§2.3): a copybook scan becomes contours (potrace), strokes
#     (decomposition, §3.2) and central axes (thinning, §3.3), in a writing
#     order: vectorize, decompose, thin, trace.
#   the stroke-transfer half: skeletal strokes and their deformation (§3.4),
#     curve correspondence (§3.5), stroke transfer (§3.7), curve
#     interpolation (§6.4), and the bifa-samples/1 reader (json PRIVATE).
#
# libpotrace (Debian libpotrace-dev) ships no CMake config; its pkg-config
# file is optional, so find_path / find_library do the work and pkg-config
# only adds hints where it exists.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(PC_POTRACE QUIET potrace)
endif()
find_path(POTRACE_INCLUDE_DIR potracelib.h HINTS ${PC_POTRACE_INCLUDE_DIRS})
find_library(POTRACE_LIBRARY NAMES potrace HINTS ${PC_POTRACE_LIBRARY_DIRS})
if(NOT POTRACE_INCLUDE_DIR OR NOT POTRACE_LIBRARY)
  message(FATAL_ERROR "libpotrace not found: install Debian's libpotrace-dev (scripts/setup does)")
endif()
add_library(bifa_potrace INTERFACE)
target_include_directories(bifa_potrace SYSTEM INTERFACE ${POTRACE_INCLUDE_DIR})
target_link_libraries(bifa_potrace INTERFACE ${POTRACE_LIBRARY})

bifa_add_library(shapes
  SOURCES src/vectorize.cpp src/decompose.cpp src/thin.cpp src/trace.cpp src/trace_eval.cpp
          src/skeleton.cpp src/deform.cpp src/correspondence.cpp src/transfer.cpp src/interpolate.cpp
          src/samples.cpp src/json_locate.cpp src/sample_choice.cpp
          src/components.cpp src/stylize.cpp
  PUBLIC_DEPS bifa::geometry
  PRIVATE_DEPS bifa_potrace bifa::json)
