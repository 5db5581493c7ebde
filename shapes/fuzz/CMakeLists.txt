# decompose_fuzz: seed 001 stage A on generated shapes (shapes::traceImage,
# decompose, centralAxis). samples_fuzz: bifa-samples/1 (shapes::parseSamples)
# and stroke transfer of what it reads. See docs/fuzzing.md.
bifa_add_fuzzer(decompose_fuzz SOURCES decompose_fuzz.cpp DEPS bifa::shapes)
bifa_add_fuzzer(samples_fuzz SOURCES samples_fuzz.cpp DEPS bifa::shapes bifa::json)
