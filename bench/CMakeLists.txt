find_package(benchmark REQUIRED)

# bifa-bench: Google Benchmark over the real corpus. `bifa-bench <group>`
# runs one group (phase1, brush, infer, validate, io, edit-loop, trace, induce, stylize); no group runs them all.
bifa_add_executable(bifa-bench
  SOURCES bench_main.cpp phase1_bench.cpp infer_bench.cpp validate_bench.cpp brush_bench.cpp io_bench.cpp edit_loop_bench.cpp trace_bench.cpp induce_bench.cpp stylize_bench.cpp
  DEPS bifa::engine bifa::corpus bifa::inference bifa::validation bifa::brush bifa::pipeline bifa::workbench_session bifa::shapes bifa::induction benchmark::benchmark nlohmann_json::nlohmann_json)
target_compile_definitions(bifa-bench PRIVATE
  BIFA_DATA_DIR="${BIFA_DATA_DIR}"
  BIFA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
