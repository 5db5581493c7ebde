# kanjivg_fuzz: one KanjiVG SVG file (corpus::parseKanjiVG). See docs/fuzzing.md.
bifa_add_fuzzer(kanjivg_fuzz SOURCES kanjivg_fuzz.cpp DEPS bifa::corpus)
