# The C embedding API (bifa/bifa.h): its unit tests against the built
# library, and the install test (cmake --install, then examples/embed built
# with find_package(Bifa) and run; docs/embedding.md).
bifa_add_test(embed_test SOURCES embed_test.cpp DEPS bifa::embed bifa::corpus bifa::engine bifa::json)
add_dependencies(embed_test bifa)

bifa_add_test(embed_install_test SOURCES install_test.cpp DEPS bifa::embed bifa::corpus bifa::engine bifa::json)
add_dependencies(embed_install_test bifa)
target_compile_definitions(embed_install_test PRIVATE
  BIFA_CMAKE_COMMAND="${CMAKE_COMMAND}"
  BIFA_CMAKE_GENERATOR="${CMAKE_GENERATOR}"
  BIFA_C_COMPILER="${CMAKE_C_COMPILER}"
  BIFA_BUILD_DIR="${PROJECT_BINARY_DIR}")
# cmake --install installs every tool: they must be built first.
foreach(tool bifa-workbench bifa-bench)
  if(TARGET ${tool})
    add_dependencies(embed_install_test ${tool})
  endif()
endforeach()
