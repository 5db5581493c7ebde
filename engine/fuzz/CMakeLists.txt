# traces_fuzz: the "bifa-traces/1" reader and phase 1 on what it reads (docs/fuzzing.md).
bifa_add_fuzzer(traces_fuzz SOURCES traces_fuzz.cpp DEPS bifa::engine bifa::json)
