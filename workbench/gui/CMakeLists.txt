find_package(Qt6 REQUIRED COMPONENTS Widgets Charts)
qt_standard_project_setup()

# The grid model alone (Qt Core/Gui), so tests can link it without a window.
qt_add_library(bifa_workbench_models STATIC grid_table_model.cpp grid_table_model.h)
target_include_directories(bifa_workbench_models PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bifa_workbench_models PUBLIC Qt6::Gui bifa::grids)
bifa_apply_options(bifa_workbench_models)

# The application shell's parts that tests drive without a window: the
# exception-safe event loop and the grid autosave.
qt_add_library(bifa_workbench_app STATIC safe_application.cpp safe_application.h autosave.cpp autosave.h)
target_include_directories(bifa_workbench_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bifa_workbench_app PUBLIC Qt6::Widgets bifa::grids)
bifa_apply_options(bifa_workbench_app)

# The window and its panels, as a library so that the widget tests drive the
# same window the application shows.
qt_add_library(bifa_workbench_ui STATIC
  main_window.cpp main_window.h character_panel.cpp character_panel.h
  log_panel.cpp log_panel.h refresh_worker.cpp refresh_worker.h gallery_panel.cpp gallery_panel.h
  tracing_panel.cpp tracing_panel.h codes_panel.cpp codes_panel.h profile_panel.cpp profile_panel.h validation_panel.cpp validation_panel.h charts_panel.cpp charts_panel.h
  label_bar.cpp label_bar.h ask_panel.cpp ask_panel.h)
target_include_directories(bifa_workbench_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bifa_workbench_ui PUBLIC bifa_workbench_models bifa_workbench_app Qt6::Widgets Qt6::Charts
  bifa::workbench_session bifa::pipeline bifa::inference bifa::validation bifa::project bifa::brush bifa::corpus)
bifa_apply_options(bifa_workbench_ui)

qt_add_executable(bifa-workbench main.cpp)
target_link_libraries(bifa-workbench PRIVATE bifa_workbench_ui)
target_compile_definitions(bifa-workbench PRIVATE
  BIFA_DEFAULT_DATA_DIR="${BIFA_DATA_DIR}"
  BIFA_DEFAULT_STYLES_DIR="${PROJECT_SOURCE_DIR}/styles"
  BIFA_DEFAULT_MODEL="${PROJECT_SOURCE_DIR}/engine/models/phase1_mlp.txt")
bifa_apply_options(bifa-workbench)
