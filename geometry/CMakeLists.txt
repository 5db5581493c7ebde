bifa_add_library(geometry
  SOURCES src/diagnostic.cpp src/polyline.cpp src/transform.cpp src/path.cpp src/raster.cpp
  PUBLIC_DEPS glm::glm)
