#include "bifa/brush/image_io.h"

#include <png.h>

#include <cstring>
#include <fstream>
#include <sstream>

namespace bifa::brush {
namespace {

Diagnostics fail(const std::string& code, const std::string& message, const std::string& path) {
  Diagnostic d;
  d.code = code;
  d.message = message;
  d.where.file = path;
  return {d};
}

}  // namespace

Diagnostics writePng(const std::string& path, const geometry::GreyImage& image) {
  if (image.width <= 0 || image.height <= 0) return fail("image.bad-size", "cannot write an empty image", path);
  // libpng's simplified API (png_image, libpng >= 1.6): no setjmp in our code.
  std::vector<std::uint8_t> luminance(image.pixels.size());
  for (std::size_t i = 0; i < luminance.size(); ++i) luminance[i] = std::uint8_t(255 - image.pixels[i]);
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  png.width = png_uint_32(image.width);
  png.height = png_uint_32(image.height);
  png.format = PNG_FORMAT_GRAY;
  if (!png_image_write_to_file(&png, path.c_str(), 0, luminance.data(), image.width, nullptr))
    return fail("image.io-error", std::string("cannot write PNG: ") + png.message, path);
  return {};
}

Diagnostics readPng(const std::string& path, geometry::GreyImage& image) {
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path.c_str()))
    return fail("image.bad-png", std::string("cannot read PNG: ") + png.message, path);
  png.format = PNG_FORMAT_GRAY;  // alpha is composed over the white background below
  if (png.width == 0 || png.height == 0 || png.width > 65536 || png.height > 65536) {
    png_image_free(&png);
    return fail("image.bad-png", "PNG size out of range", path);
  }
  std::vector<std::uint8_t> buffer(PNG_IMAGE_SIZE(png));
  png_color white{255, 255, 255};
  if (!png_image_finish_read(&png, &white, buffer.data(), 0, nullptr)) {
    const std::string msg = png.message;
    png_image_free(&png);
    return fail("image.bad-png", "cannot decode PNG: " + msg, path);
  }
  geometry::GreyImage out(static_cast<int>(png.width), static_cast<int>(png.height));
  for (std::size_t i = 0; i < out.pixels.size(); ++i) out.pixels[i] = std::uint8_t(255 - buffer[i]);
  image = std::move(out);
  return {};
}

Diagnostics writePgm(const std::string& path, const geometry::GreyImage& image) {
  std::ofstream out(path, std::ios::binary);
  out << "P5\n" << image.width << ' ' << image.height << "\n255\n";
  for (std::uint8_t v : image.pixels) out.put(char(255 - v));
  if (!out) return fail("image.io-error", "cannot write PGM", path);
  return {};
}

Diagnostics readPgm(const std::string& path, geometry::GreyImage& image) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return fail("image.io-error", "cannot read PGM", path);
  std::string magic;
  int w = 0, h = 0, maxv = 0;
  in >> magic >> w >> h >> maxv;
  in.get();
  if (magic != "P5" || w <= 0 || h <= 0 || w > 65536 || h > 65536 || maxv != 255)
    return fail("image.bad-pgm", "not an 8-bit binary PGM", path);
  geometry::GreyImage out(w, h);
  in.read(reinterpret_cast<char*>(out.pixels.data()), std::streamsize(out.pixels.size()));
  if (!in) return fail("image.bad-pgm", "PGM is truncated", path);
  for (std::uint8_t& v : out.pixels) v = std::uint8_t(255 - v);
  image = std::move(out);
  return {};
}

}  // namespace bifa::brush
