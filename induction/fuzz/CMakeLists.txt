# labels_fuzz: the bifa-labels CSV reader, its writer, the snapshot form and
# induction on what it reads (docs/fuzzing.md).
bifa_add_fuzzer(labels_fuzz SOURCES labels_fuzz.cpp DEPS bifa::induction)
