# bifa::brush — stroke model, profiles, renderers, writers, copybook, layout.
# Qt-free; links PUBLIC only bifa::geometry (style codes are plain strings).
find_package(PNG REQUIRED)
find_package(Freetype REQUIRED)
find_package(JPEG REQUIRED)

bifa_add_library(brush
  SOURCES src/profile.cpp src/profile_json.cpp src/context.cpp src/stroke.cpp src/fill.cpp src/render.cpp src/svg.cpp
          src/image_io.cpp src/gif.cpp src/copybook.cpp src/layout.cpp
  PUBLIC_DEPS bifa::geometry
  PRIVATE_DEPS bifa::json PNG::PNG JPEG::JPEG Freetype::Freetype)
