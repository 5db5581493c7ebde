# `cmake --install` (issue 15): the embedding library bifa::embed with its
# C header, the `bifa` tools, the shipped style packs, and a CMake package
# so that consumers write `find_package(Bifa)` and link `Bifa::embed`
# (docs/embedding.md). The C++ module libraries are not installed: they are
# static, linked into libbifa and the tools, and their headers are not a
# stable interface; bifa/bifa.h is.
include(CMakePackageConfigHelpers)

install(TARGETS bifa_embed EXPORT BifaTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES embed/include/bifa/bifa.h embed/include/bifa/bifa.hpp
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/bifa)

set(_bifa_tools bifa)
if(TARGET bifa-workbench)
  list(APPEND _bifa_tools bifa-workbench)
endif()
if(TARGET bifa-bench)
  list(APPEND _bifa_tools bifa-bench)
endif()
install(TARGETS ${_bifa_tools} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The packs, so a consumer has one to open: <prefix>/share/bifa/styles/yan.
install(DIRECTORY styles/ DESTINATION ${CMAKE_INSTALL_DATADIR}/bifa/styles)
# The phase-1 model, which the installed tools read from the prefix.
install(FILES engine/models/phase1_mlp.txt DESTINATION ${CMAKE_INSTALL_DATADIR}/bifa/models)

install(EXPORT BifaTargets NAMESPACE Bifa:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Bifa)
configure_package_config_file(cmake/BifaConfig.cmake.in ${PROJECT_BINARY_DIR}/BifaConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Bifa
  PATH_VARS CMAKE_INSTALL_DATADIR)
# Same major version: the C header's contract (BIFA_API_VERSION) only
# changes incompatibly with the major release.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/BifaConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/BifaConfig.cmake ${PROJECT_BINARY_DIR}/BifaConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Bifa)
