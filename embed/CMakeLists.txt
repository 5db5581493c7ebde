# bifa::embed — the C embedding API (bifa/bifa.h, issue 15; docs/embedding.md).
# A shared library that links every Bifa module and their static
# dependencies (CLIPS's libclips.a, ...) PRIVATE and exports only the
# bifa_* functions, so a consumer links this one library and needs nothing
# else: no Bifa C++ headers, no CLIPS, no libzip at link time.
set(_bifa_model_cpp ${CMAKE_CURRENT_BINARY_DIR}/phase1_model_data.cpp)
set(_bifa_model_txt ${PROJECT_SOURCE_DIR}/engine/models/phase1_mlp.txt)
add_custom_command(
  OUTPUT ${_bifa_model_cpp}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${_bifa_model_txt} -DOUTPUT=${_bifa_model_cpp} -DSYMBOL=kPhase1Model
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_text.cmake
  DEPENDS ${_bifa_model_txt} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_text.cmake
  COMMENT "Building the phase-1 model into bifa::embed")

add_library(bifa_embed SHARED src/bifa.cpp ${_bifa_model_cpp})
add_library(bifa::embed ALIAS bifa_embed)
target_include_directories(bifa_embed PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(bifa_embed PRIVATE bifa::pipeline bifa::inference bifa::engine bifa::brush bifa::shapes)
target_compile_definitions(bifa_embed PRIVATE BIFA_EMBED_BUILDING BIFA_VERSION_STRING="${PROJECT_VERSION}")
# Only BIFA_API symbols leave the library; --exclude-libs keeps the static
# archives' symbols (Bifa's modules, CLIPS) out of its dynamic symbol table,
# so they cannot clash with a consumer's own CLIPS or GLM.
set_target_properties(bifa_embed PROPERTIES
  OUTPUT_NAME bifa
  C_VISIBILITY_PRESET hidden CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
  VERSION ${PROJECT_VERSION} SOVERSION 1
  EXPORT_NAME embed)
target_link_options(bifa_embed PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:LINKER:--exclude-libs,ALL>)
bifa_apply_options(bifa_embed)
