find_package(CLI11 REQUIRED)

# The CLI: core libraries only, no Qt.
bifa_add_executable(bifa
  SOURCES cli/main.cpp cli/cmd_phase1.cpp cli/support.cpp cli/cmd_grid.cpp cli/cmd_infer.cpp cli/cmd_pack.cpp cli/cmd_validate.cpp cli/cmd_render.cpp
          cli/cmd_shapes.cpp cli/cmd_stylize.cpp
          cli/cmd_trace.cpp
          cli/cmd_induce.cpp
          cli/cmd_codes.cpp
  DEPS bifa::engine bifa::grids bifa::validation bifa::induction bifa::brush bifa::corpus bifa::inference bifa::pipeline bifa::project bifa::shapes bifa::workbench_session CLI11::CLI11 bifa::json)
target_compile_definitions(bifa PRIVATE
  BIFA_DEFAULT_DATA_DIR="${BIFA_DATA_DIR}"
  BIFA_DEFAULT_STYLES_DIR="${PROJECT_SOURCE_DIR}/styles"
  BIFA_DEFAULT_MODEL="${PROJECT_SOURCE_DIR}/engine/models/phase1_mlp.txt")

add_subdirectory(session)

if(BIFA_BUILD_GUI)
  add_subdirectory(gui)
endif()
