# bifa::shapes — seed 001's shape stack, the stroke-transfer half: skeletal
# strokes and their deformation (§3.4), curve correspondence (§3.5),
# stroke transfer (§3.7) and curve interpolation (§6.4).
# Qt-free; links geometry only (brush is allowed, not needed yet).
bifa_add_library(shapes
  SOURCES src/skeleton.cpp src/deform.cpp src/correspondence.cpp src/transfer.cpp src/interpolate.cpp
  PUBLIC_DEPS bifa::geometry)
