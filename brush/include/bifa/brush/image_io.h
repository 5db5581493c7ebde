#pragma once
// PNG files for GreyImage, through libpng. GreyImage holds ink (0 none, 255
// full); files hold paper-white luminance, so writing stores 255 - ink and
// reading converts any PNG (grey, RGB, palette, 16-bit, alpha over white) to
// ink = 255 - luminance. Failures leave `image` untouched and return an Error
// ("image.io-error", "image.bad-png").
#include "bifa/geometry/diagnostic.h"
#include "bifa/geometry/raster.h"

#include <string>

namespace bifa::brush {

Diagnostics writePng(const std::string& path, const geometry::GreyImage& image);
Diagnostics readPng(const std::string& path, geometry::GreyImage& image);

// Binary PGM (P5) of the ink image, same white-paper convention; for goldens.
Diagnostics writePgm(const std::string& path, const geometry::GreyImage& image);
Diagnostics readPgm(const std::string& path, geometry::GreyImage& image);

}  // namespace bifa::brush
