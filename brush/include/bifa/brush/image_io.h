#pragma once
// Image files for GreyImage: PNG through libpng, JPEG (read only) through
// libjpeg(-turbo), binary PGM. GreyImage holds ink (0 none, 255 full); files
// hold paper-white luminance, so writing stores 255 - ink and reading
// converts any PNG (grey, RGB, palette, 16-bit, alpha over white) or JPEG
// (grey, YCbCr, RGB) to ink = 255 - luminance. Failures leave `image`
// untouched and return an Error naming the file ("image.io-error",
// "image.bad-png", "image.bad-jpeg", "image.bad-pgm",
// "image.unknown-format"). Images above kMaxImageSide px a side or
// kMaxImagePixels px in all are refused from their header, before anything
// is allocated ("image.too-large"). A damaged but decodable JPEG
// (truncated, corrupt data) is read, with a Warning "image.jpeg-damaged"
// carrying libjpeg's message. The readers never throw (std::bad_alloc
// aside) and never print.
#include "bifa/geometry/diagnostic.h"
#include "bifa/geometry/raster.h"

#include <cstdint>
#include <string>

namespace bifa::brush {

// The largest image any reader accepts: 16384 px a side (a 600 dpi scan of
// a 69 cm sheet), and 64 Mi px in all (64 MiB of grey).
inline constexpr int kMaxImageSide = 16384;
inline constexpr std::int64_t kMaxImagePixels = std::int64_t(1) << 26;

[[nodiscard]] Diagnostics writePng(const std::string& path, const geometry::GreyImage& image);
Diagnostics readPng(const std::string& path, geometry::GreyImage& image);
[[nodiscard]] Diagnostics readJpeg(const std::string& path, geometry::GreyImage& image);

// Any of the three, told apart by the file's first bytes (not its name):
// a copybook scan may be a PNG or a JPEG.
[[nodiscard]] Diagnostics readImage(const std::string& path, geometry::GreyImage& image);

// Binary PGM (P5) of the ink image, same white-paper convention; for goldens.
[[nodiscard]] Diagnostics writePgm(const std::string& path, const geometry::GreyImage& image);
Diagnostics readPgm(const std::string& path, geometry::GreyImage& image);

}  // namespace bifa::brush
