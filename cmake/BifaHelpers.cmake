# bifa_add_library(<module> SOURCES ... [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
# Gives every core library the same warnings, sanitizer option and the
# bifa::<module> alias, so no target copies flags by hand.
function(bifa_apply_options target)
  target_compile_options(${target} PRIVATE
    $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion>
    # GCC 12 reports -Wrestrict on std::string concatenation in libstdc++
    # itself (GCC bug 105329), a false positive that buries real warnings.
    $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
  if(BIFA_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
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
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
endfunction()
