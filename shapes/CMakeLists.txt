# bifa::shapes — seed 001's shape stack, the stroke-transfer half: skeletal
# strokes and their deformation (§3.4), curve correspondence (§3.5),
# stroke transfer (§3.7) and curve interpolation (§6.4).
# Qt-free; links geometry, and json PRIVATE for the bifa-samples/1 reader
# (brush is allowed, not needed yet).
bifa_add_library(shapes
  SOURCES src/skeleton.cpp src/deform.cpp src/correspondence.cpp src/transfer.cpp src/interpolate.cpp
          src/samples.cpp src/json_locate.cpp src/sample_choice.cpp
  PUBLIC_DEPS bifa::geometry
  PRIVATE_DEPS bifa::json)
