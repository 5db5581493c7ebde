#include "bifa/brush/image_io.h"

#include "bifa/geometry/file_io.h"

#include <png.h>

#include <algorithm>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

// jpeglib.h needs FILE and size_t declared before it (<cstdio> above).
#include <jpeglib.h>

namespace bifa::brush {
namespace {

Diagnostics fail(const std::string& code, const std::string& message, const std::string& path) {
  Diagnostic d;
  d.code = code;
  d.message = message;
  d.where.file = path;
  return {d};
}

// The size check every reader makes from the header, before it allocates:
// a 50-byte file can claim 65536 x 65536 px (4 GiB).
bool sizeAllowed(std::uint64_t width, std::uint64_t height) {
  return width >= 1 && height >= 1 && width <= std::uint64_t(kMaxImageSide) && height <= std::uint64_t(kMaxImageSide) &&
         width * height <= std::uint64_t(kMaxImagePixels);
}

Diagnostics tooLarge(std::uint64_t width, std::uint64_t height, const std::string& path) {
  return fail("image.too-large",
              "image of " + std::to_string(width) + " x " + std::to_string(height) + " px; the limit is " +
                  std::to_string(kMaxImageSide) + " px a side and " + std::to_string(kMaxImagePixels) + " px in all",
              path);
}

// libjpeg reports errors through error_exit, which must not return; the
// decoder below longjmps back (libjpeg's own example, jpeg-6b example.c). No
// C++ object is created between the setjmp and a possible longjmp in
// decodeJpeg, and the pixels live in the caller's vector.
struct JpegError {
  jpeg_error_mgr mgr;
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX];
  char warning[JMSG_LENGTH_MAX];  // the first warning (corrupt or truncated data)
};

extern "C" void jpegErrorExit(j_common_ptr cinfo) {
  JpegError* e = reinterpret_cast<JpegError*>(cinfo->err);
  (*cinfo->err->format_message)(cinfo, e->message);
  std::longjmp(e->jump, 1);
}

// Libraries never print: the first warning is kept for a diagnostic
// (level -1: corrupt data, e.g. "Premature end of JPEG file"; >= 0: trace).
extern "C" void jpegWarning(j_common_ptr cinfo, int level) {
  JpegError* e = reinterpret_cast<JpegError*>(cinfo->err);
  if (level < 0 && e->warning[0] == '\0') (*cinfo->err->format_message)(cinfo, e->warning);
}

// Decodes to 8-bit grey luminance. false: `message` says why.
// `warning`: libjpeg's first corrupt-data warning ("" if none); the image
// is still decoded (libjpeg pads a truncated file with grey).
// `tooBig`: the header's size is above the limits (width and height then
// hold it, and nothing was allocated).
bool decodeJpeg(std::FILE* file, std::vector<std::uint8_t>& pixels, int& width, int& height, std::string& message,
                std::string& warning, bool& tooBig) {
  jpeg_decompress_struct cinfo;
  JpegError err;
  cinfo.err = jpeg_std_error(&err.mgr);
  err.mgr.error_exit = jpegErrorExit;
  err.mgr.emit_message = jpegWarning;
  err.message[0] = '\0';
  err.warning[0] = '\0';
  if (setjmp(err.jump)) {
    message = err.message;
    jpeg_destroy_decompress(&cinfo);
    return false;
  }
  jpeg_create_decompress(&cinfo);
  jpeg_stdio_src(&cinfo, file);
  jpeg_read_header(&cinfo, TRUE);
  if (!sizeAllowed(cinfo.image_width, cinfo.image_height)) {
    std::snprintf(err.message, sizeof err.message, "JPEG size %ux%u out of range", unsigned(cinfo.image_width),
                  unsigned(cinfo.image_height));
    tooBig = true;
    width = int(cinfo.image_width);
    height = int(cinfo.image_height);
    message = err.message;
    jpeg_destroy_decompress(&cinfo);
    return false;
  }
  // libjpeg converts YCbCr and grey to luminance itself; CMYK cannot be and
  // fails in jpeg_start_decompress with a message that says so.
  cinfo.out_color_space = JCS_GRAYSCALE;
  jpeg_start_decompress(&cinfo);
  width = int(cinfo.output_width);
  height = int(cinfo.output_height);
  pixels.resize(std::size_t(width) * std::size_t(height));
  while (cinfo.output_scanline < cinfo.output_height) {
    JSAMPROW row = pixels.data() + std::size_t(cinfo.output_scanline) * std::size_t(width);
    jpeg_read_scanlines(&cinfo, &row, 1);
  }
  jpeg_finish_decompress(&cinfo);
  jpeg_destroy_decompress(&cinfo);
  warning = err.warning;
  return true;
}

}  // namespace

Diagnostics readJpeg(const std::string& path, geometry::GreyImage& image) {
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (!file) return fail("image.io-error", "cannot open JPEG", path);
  std::vector<std::uint8_t> pixels;
  int w = 0, h = 0;
  std::string message, warning;
  bool tooBig = false;
  const bool ok = decodeJpeg(file, pixels, w, h, message, warning, tooBig);
  std::fclose(file);
  if (!ok && tooBig) return tooLarge(std::uint64_t(w), std::uint64_t(h), path);
  if (!ok) return fail("image.bad-jpeg", "cannot decode JPEG: " + message, path);
  geometry::GreyImage out(w, h);
  for (std::size_t i = 0; i < out.pixels.size(); ++i) out.pixels[i] = std::uint8_t(255 - pixels[i]);
  image = std::move(out);
  if (warning.empty()) return {};
  Diagnostics ds = fail("image.jpeg-damaged", "JPEG decoded with damage: " + warning, path);
  ds[0].severity = Severity::Warning;
  return ds;
}

Diagnostics readImage(const std::string& path, geometry::GreyImage& image) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return fail("image.io-error", "cannot open image", path);
  unsigned char magic[8] = {};
  in.read(reinterpret_cast<char*>(magic), sizeof magic);
  const std::streamsize got = in.gcount();
  in.close();
  if (got >= 8 && std::memcmp(magic, "\x89PNG\r\n\x1a\n", 8) == 0) return readPng(path, image);
  if (got >= 3 && magic[0] == 0xFF && magic[1] == 0xD8 && magic[2] == 0xFF) return readJpeg(path, image);
  if (got >= 2 && magic[0] == 'P' && magic[1] == '5') return readPgm(path, image);
  std::ostringstream bytes;
  bytes << std::hex;
  for (std::streamsize i = 0; i < std::min<std::streamsize>(got, 4); ++i) bytes << (i ? " " : "") << int(magic[i]);
  return fail("image.unknown-format",
              "not a PNG, JPEG or binary PGM image (first bytes: " + (got ? bytes.str() : std::string("none")) + ")",
              path);
}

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
  // Encoded in memory, then written atomically like every output
  // (geometry/file_io.h): a failed write never leaves half a PNG.
  png_alloc_size_t size = 0;
  if (!png_image_write_get_memory_size(png, size, 0, luminance.data(), image.width, nullptr))
    return fail("image.io-error", std::string("cannot encode PNG: ") + png.message, path);
  std::string bytes(size, '\0');
  if (!png_image_write_to_memory(&png, bytes.data(), &size, 0, luminance.data(), image.width, nullptr))
    return fail("image.io-error", std::string("cannot encode PNG: ") + png.message, path);
  bytes.resize(size);
  const Diagnostics written = geometry::writeFileAtomic(path, bytes);
  if (!written.empty()) return fail("image.io-error", written.front().message, path);
  return {};
}

Diagnostics readPng(const std::string& path, geometry::GreyImage& image) {
  // Read the file whole and walk its chunks before libpng sees it: libpng
  // allocates a chunk's claimed length before reading it, so a 41-byte file
  // claiming a 2 GiB text chunk cost 2 GiB (found by image_fuzz).
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    if (!in) return fail("image.io-error", "cannot open PNG", path);
    std::ostringstream ss;
    ss << in.rdbuf();
    bytes = ss.str();
  }
  if (bytes.size() < 8 || std::memcmp(bytes.data(), "\x89PNG\r\n\x1a\n", 8) != 0)
    return fail("image.bad-png", "not a PNG file (bad signature)", path);
  for (std::size_t at = 8; at < bytes.size();) {
    if (bytes.size() - at < 12) return fail("image.bad-png", "a chunk is cut short at byte " + std::to_string(at), path);
    const auto* b = reinterpret_cast<const unsigned char*>(bytes.data() + at);
    const std::uint64_t length = (std::uint64_t(b[0]) << 24) | (std::uint64_t(b[1]) << 16) | (std::uint64_t(b[2]) << 8) | b[3];
    if (length > bytes.size() - at - 12)
      return fail("image.bad-png",
                  "the chunk at byte " + std::to_string(at) + " claims " + std::to_string(length) +
                      " bytes, more than the file holds",
                  path);
    if (std::memcmp(b + 4, "IEND", 4) == 0) break;
    at += 12 + std::size_t(length);
  }
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&png, bytes.data(), bytes.size()))
    return fail("image.bad-png", std::string("cannot read PNG: ") + png.message, path);
  png.format = PNG_FORMAT_GRAY;  // alpha is composed over the white background below
  if (!sizeAllowed(png.width, png.height)) {
    const std::uint64_t w = png.width, h = png.height;
    png_image_free(&png);
    return tooLarge(w, h, path);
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
  std::string bytes = "P5\n" + std::to_string(image.width) + ' ' + std::to_string(image.height) + "\n255\n";
  for (std::uint8_t v : image.pixels) bytes += char(255 - v);
  const Diagnostics written = geometry::writeFileAtomic(path, bytes);
  if (!written.empty()) return fail("image.io-error", written.front().message, path);
  return {};
}

Diagnostics readPgm(const std::string& path, geometry::GreyImage& image) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return fail("image.io-error", "cannot read PGM", path);
  std::string magic;
  int w = 0, h = 0, maxv = 0;
  in >> magic >> w >> h >> maxv;
  in.get();
  if (magic != "P5" || w <= 0 || h <= 0 || maxv != 255 || !in)
    return fail("image.bad-pgm", "not an 8-bit binary PGM", path);
  if (!sizeAllowed(std::uint64_t(w), std::uint64_t(h))) return tooLarge(std::uint64_t(w), std::uint64_t(h), path);
  // Allocate only what the file holds: a short file is refused before the image is made.
  const std::streampos start = in.tellg();
  in.seekg(0, std::ios::end);
  const std::streamoff left = in.tellg() - start;
  in.seekg(start);
  if (left < std::streamoff(std::int64_t(w) * h)) return fail("image.bad-pgm", "PGM is truncated", path);
  geometry::GreyImage out(w, h);
  in.read(reinterpret_cast<char*>(out.pixels.data()), std::streamsize(out.pixels.size()));
  if (!in) return fail("image.bad-pgm", "PGM is truncated", path);
  for (std::uint8_t& v : out.pixels) v = std::uint8_t(255 - v);
  image = std::move(out);
  return {};
}

}  // namespace bifa::brush
