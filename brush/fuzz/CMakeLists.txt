# profiles_fuzz: profiles.json (brush::parseStylePack) and its writer.
# image_fuzz: copybook images (brush::readImage: PNG, JPEG, PGM). See docs/fuzzing.md.
bifa_add_fuzzer(profiles_fuzz SOURCES profiles_fuzz.cpp DEPS bifa::brush bifa::json)
bifa_add_fuzzer(image_fuzz SOURCES image_fuzz.cpp DEPS bifa::brush)
