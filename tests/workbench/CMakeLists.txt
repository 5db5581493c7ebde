find_package(Qt6 REQUIRED COMPONENTS Test)
# The Qt grid model under QAbstractItemModelTester; links Qt Core, Gui and Test only.
bifa_add_test(grid_model_test SOURCES grid_model_test.cpp DEPS bifa_workbench_models Qt6::Test)
