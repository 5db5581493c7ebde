# bifa::inference: style packs and phase-2 inference (seed 000 §4.3.2): a
# character's trajectories -> phase 1 -> attributes -> compiled grid rules in
# a sandboxed CLIPS session, with the grids reference evaluator beside it for
# differential checks, explanations and why-not. Qt-free.
# bifa-pack/2 (issue 15): zip packs through Debian's libzip and SHA-256
# through OpenSSL's libcrypto, both PRIVATE (<zip.h> and <openssl/evp.h>
# appear only in src/pack_archive.cpp).
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
bifa_add_library(inference
  SOURCES src/style_pack.cpp src/inferencer.cpp src/coverage.cpp src/inference_json.cpp
          src/clips_lexer.cpp src/rules_allowlist.cpp src/pack_archive.cpp src/pack_manifest.cpp src/pack.cpp src/clips_facts.cpp src/grid_diff.cpp
  PUBLIC_DEPS bifa::engine bifa::grids
  PRIVATE_DEPS bifa::json PkgConfig::LIBZIP OpenSSL::Crypto)
