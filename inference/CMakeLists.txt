# bifa::inference: style packs and phase-2 inference (seed 000 §4.3.2): a
# character's trajectories -> phase 1 -> attributes -> compiled grid rules in
# a sandboxed CLIPS session, with the grids reference evaluator beside it for
# differential checks, explanations and why-not. Qt-free.
bifa_add_library(inference
  SOURCES src/style_pack.cpp src/inferencer.cpp src/coverage.cpp src/inference_json.cpp
  PUBLIC_DEPS bifa::engine bifa::grids
  PRIVATE_DEPS bifa::json)
