# pack_fuzz: pack.json (inference::parsePackMetadata) and "bifa-pack/1"
# bundles (inference::parseBundle, exportBundle). See docs/fuzzing.md.
bifa_add_fuzzer(pack_fuzz SOURCES pack_fuzz.cpp DEPS bifa::inference bifa::brush bifa::json)
