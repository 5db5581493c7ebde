find_package(Qt6 REQUIRED COMPONENTS Gui Test)
# The Qt grid model under QAbstractItemModelTester; links Qt Core, Gui and Test only.
bifa_add_test(grid_model_test SOURCES grid_model_test.cpp DEPS bifa_workbench_models Qt6::Test)

# The whole window, offscreen: opens the Yan pack, infers 永, saves a screenshot.
bifa_add_test(workbench_smoke_test SOURCES workbench_smoke_test.cpp DEPS Qt6::Gui)
add_dependencies(workbench_smoke_test bifa-workbench)

# The exception-safe event loop and the grid autosave (issue 18).
find_package(Qt6 REQUIRED COMPONENTS Widgets)
bifa_add_test(safe_application_test SOURCES safe_application_test.cpp DEPS bifa_workbench_app Qt6::Widgets)

# The workbench's result pane and `bifa render` give the same pixels (issue 13).
bifa_add_test(same_pixels_test SOURCES same_pixels_test.cpp DEPS bifa::brush bifa::corpus bifa::engine)
add_dependencies(same_pixels_test bifa-workbench bifa)

# The window in-process (issue 14): edits, undo/redo, row commands, a
# validation jump, a fix proposal, the log, projects; asserts on the model,
# the selection and the result pane's pixels.
bifa_add_test(window_test SOURCES window_test.cpp DEPS bifa_workbench_ui Qt6::Test)

# Autosave to the project survives a real SIGKILL of the workbench (issue 14).
bifa_add_test(crash_recovery_test SOURCES crash_recovery_test.cpp DEPS bifa::project bifa::grids)
add_dependencies(crash_recovery_test bifa-workbench)

# The code editor (issue 19): add, rename and retire a style code with undo;
# the edited list saved to a project and an exported pack.
bifa_add_test(codes_editor_test SOURCES codes_editor_test.cpp DEPS bifa_workbench_ui Qt6::Test)
