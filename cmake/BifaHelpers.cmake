# bifa_add_library(<module> SOURCES ... [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
# Gives every core library the same warnings, sanitizer / fuzzing options and the
# bifa::<module> alias, so no target copies flags by hand.
function(bifa_apply_options target)
  target_compile_options(${target} PRIVATE
    $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion>
    # GCC 12 reports -Wrestrict on std::string concatenation in libstdc++
    # itself (GCC bug 105329), a false positive that buries real warnings.
    $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>
    $<$<BOOL:${BIFA_WERROR}>:-Werror>)
  if(BIFA_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
  if(BIFA_FUZZ)
    # Coverage instrumentation for libFuzzer in every Bifa target, so that
    # the fuzzers see the branches of the readers they drive. UB aborts
    # (-fno-sanitize-recover), so libFuzzer saves the input as a crash.
    target_compile_options(${target} PRIVATE ${BIFA_FUZZ_COMPILE_FLAGS})
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()

# bifa_add_fuzzer(<name> SOURCES ... DEPS ...): a libFuzzer target (docs/fuzzing.md).
# Only with -DBIFA_FUZZ=ON (clang); does nothing otherwise. The target's
# folder (<module>/fuzz, with its <name>_entry.h) and geometry/fuzz (the
# shared invariant checks) are on its include path; BIFA_SOURCE_DIR is
# defined as for the tests. Every fuzzer is a dependency of `bifa-fuzzers`.
function(bifa_add_fuzzer name)
  if(NOT BIFA_FUZZ)
    return()
  endif()
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/geometry/fuzz)
  target_compile_definitions(${name} PRIVATE BIFA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  bifa_apply_options(${name})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  if(TARGET bifa-fuzzers)
    add_dependencies(bifa-fuzzers ${name})
  endif()
endfunction()

function(bifa_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(bifa_${name} STATIC ${ARG_SOURCES})
  add_library(bifa::${name} ALIAS bifa_${name})
  target_include_directories(bifa_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                          PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(bifa_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  set_target_properties(bifa_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  bifa_apply_options(bifa_${name})
endfunction()

function(bifa_add_executable name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS})
  bifa_apply_options(${name})
endfunction()

# bifa_add_test(<unit> SOURCES ... DEPS ...): one gtest executable per module.
function(bifa_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  target_compile_definitions(${name} PRIVATE
    BIFA_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data"
    BIFA_DATA_DIR="${BIFA_DATA_DIR}"
    BIFA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    BIFA_BIN_DIR="${PROJECT_BINARY_DIR}/bin")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  bifa_apply_options(${name})
  # Sanitized builds run several times slower: the corpus differentials
  # need more than the release build's 15 minutes there.
  if(BIFA_SANITIZE)
    set(_bifa_test_timeout 5400)
  else()
    set(_bifa_test_timeout 900)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT ${_bifa_test_timeout})
endfunction()
