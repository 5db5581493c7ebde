bifa_add_library(geometry
  SOURCES src/diagnostic.cpp src/polyline.cpp src/transform.cpp src/path.cpp src/raster.cpp src/file_io.cpp src/ray.cpp src/style_code_list.cpp
  PUBLIC_DEPS glm::glm)

# bifa::json: the one JSON entry point (bifa/json/reader.h). A library of its
# own beside geometry, so that geometry itself stays on GLM alone.
bifa_add_library(json
  SOURCES src/json_reader.cpp src/json_writer.cpp
  PUBLIC_DEPS bifa::geometry nlohmann_json::nlohmann_json)
