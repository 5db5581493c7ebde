cmake_minimum_required(VERSION 3.25)
project(bifa VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Knowledge-engineering workbench for calligraphic style")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

option(BIFA_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
# CI builds with warnings as errors (.ci/run sets BIFA_WERROR=ON for scripts/build).
option(BIFA_WERROR "Treat compiler warnings as errors" OFF)
option(BIFA_BUILD_GUI "Build the Qt workbench (needs Qt6)" ON)
option(BIFA_BUILD_TESTS "Build the tests" ON)
option(BIFA_BUILD_BENCH "Build bifa-bench (needs Google Benchmark)" ON)
# libFuzzer targets (docs/fuzzing.md, scripts/fuzz): clang only; instruments
# every Bifa target with -fsanitize=fuzzer-no-link,address,undefined.
option(BIFA_FUZZ "Build the libFuzzer targets (clang only)" OFF)
if(BIFA_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "BIFA_FUZZ needs clang (CC=clang CXX=clang++)")
  endif()
  set(BIFA_FUZZ_COMPILE_FLAGS -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
      -fno-sanitize-recover=undefined)
  add_custom_target(bifa-fuzzers)
endif()

# Where scripts/setup unpacks the npm data (never committed).
set(BIFA_DATA_DIR "${PROJECT_SOURCE_DIR}/.cache/data" CACHE PATH "Corpus data folder")

include(GNUInstallDirs)
include(cmake/BifaHelpers.cmake)

find_package(glm REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)

if(BIFA_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  include(GoogleTest)
endif()

# Layers, bottom to top; each links only to the layers above it in this list
# (docs/architecture.md draws the graph). brush sits on geometry alone, so
# validation (witness drawings) and pipeline can both use it.
add_subdirectory(geometry)
add_subdirectory(engine)
add_subdirectory(brush)
add_subdirectory(grids)
add_subdirectory(validation)
add_subdirectory(induction)
add_subdirectory(inference)
add_subdirectory(project)
add_subdirectory(corpus)
add_subdirectory(shapes)
add_subdirectory(pipeline)
# The C embedding API (bifa/bifa.h): a shared library over pipeline.
add_subdirectory(embed)
add_subdirectory(workbench)
# One folder of libFuzzer targets per reader's module (bifa_add_fuzzer).
if(BIFA_FUZZ)
  foreach(module grids engine brush inference project corpus induction shapes)
    add_subdirectory(${module}/fuzz)
  endforeach()
endif()
if(BIFA_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(BIFA_BUILD_TESTS)
  add_subdirectory(tests)
endif()
# cmake --install: bifa::embed, its header, the tools, the packs, find_package(Bifa).
include(cmake/BifaInstall.cmake)
