# pack_fuzz: pack.json (inference::parsePackMetadata) and "bifa-pack/1"
# bundles (inference::parseBundle, exportBundle). See docs/fuzzing.md.
bifa_add_fuzzer(pack_fuzz SOURCES pack_fuzz.cpp DEPS bifa::inference bifa::brush bifa::json)
# clips_fuzz: the CLIPS tokenizer and the rules allowlist of bifa pack verify
# (inference::tokenizeClips, checkRules). manifest_fuzz: bifa-pack/2's
# manifest.json (inference::parseManifest) and .zip packs (readPackZip).
bifa_add_fuzzer(clips_fuzz SOURCES clips_fuzz.cpp DEPS bifa::inference)
bifa_add_fuzzer(manifest_fuzz SOURCES manifest_fuzz.cpp DEPS bifa::inference)
