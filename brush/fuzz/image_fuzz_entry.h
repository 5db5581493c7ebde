#pragma once
// Fuzz entry of image_fuzz (docs/fuzzing.md): copybook images, read by
// brush::readImage (PNG through libpng, JPEG through libjpeg, binary PGM),
// which takes a path: the input's bytes are written to a file of this
// process's own (fuzz_checks.h, scratchPath) and read from there. Shared by
// the libFuzzer target (image_fuzz.cpp) and the replay test
// (tests/brush/fuzz_replay_test.cpp). The input is the whole file.
//
// Invariants (false = broken, the fuzzer saves the input):
//   - diagnostics follow fuzz_checks.h and name the file;
//   - on an error the image is left untouched (brush/image_io.h);
//   - an image read has 1..kMaxImageSide px a side, at most kMaxImagePixels
//     in all, and width * height pixels;
//   - writePng -> readImage and writePgm -> readImage give the same pixels
//     (both lossless, 8-bit grey), for images up to 1 Mpx.
#include "fuzz_checks.h"

#include "bifa/brush/image_io.h"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <system_error>

namespace bifa::fuzz::image_fuzz {

// This process's scratch files; removed at exit.
struct Scratch {
  std::string input, png, pgm;
  Scratch() : input(scratchPath("image", ".in")), png(scratchPath("image", ".png")), pgm(scratchPath("image", ".pgm")) {}
  ~Scratch() {
    std::error_code ec;
    for (const std::string* p : {&input, &png, &pgm}) std::filesystem::remove(*p, ec);
  }
};

inline const Scratch& scratch() {
  static const Scratch s;
  return s;
}

inline bool writeBytes(const std::string& path, const std::uint8_t* data, std::size_t size) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) return false;
  const bool ok = (size == 0 || std::fwrite(data, 1, size, f) == size);
  return std::fclose(f) == 0 && ok;
}

inline geometry::GreyImage sentinel() {
  geometry::GreyImage s(3, 2);
  for (std::size_t i = 0; i < s.pixels.size(); ++i) s.pixels[i] = std::uint8_t(17 * i + 5);
  return s;
}

inline bool same(const geometry::GreyImage& a, const geometry::GreyImage& b) {
  return a.width == b.width && a.height == b.height && a.pixels == b.pixels;
}

// Reads `path` and checks the contract; `image` is what was read (or the sentinel).
inline bool readChecked(const std::string& path, std::size_t size, geometry::GreyImage& image, bool& ok) {
  image = sentinel();
  const Diagnostics d = brush::readImage(path, image);
  if (!checkDiagnostics(d, size, path)) return false;
  for (const Diagnostic& x : d)
    if (x.where.file != path) return broken("image diagnostic does not name the file", &x);
  ok = !hasErrors(d);
  if (!ok) {
    if (!same(image, sentinel())) return broken("a failed read changed the image", &d.front());
    return true;
  }
  if (image.width < 1 || image.height < 1 || image.width > brush::kMaxImageSide ||
      image.height > brush::kMaxImageSide ||
      std::int64_t(image.width) * std::int64_t(image.height) > brush::kMaxImagePixels)
    return broken("an image read is larger than kMaxImageSide / kMaxImagePixels allow");
  if (image.pixels.size() != std::size_t(image.width) * std::size_t(image.height))
    return broken("an image read has not width * height pixels");
  return true;
}

inline bool fuzzOne(const std::uint8_t* data, std::size_t size) {
  const Scratch& s = scratch();
  if (!writeBytes(s.input, data, size)) return broken("cannot write the scratch file " + s.input);
  geometry::GreyImage image;
  bool ok = false;
  if (!readChecked(s.input, size, image, ok)) return false;
  if (!ok || image.pixels.size() > (std::size_t(1) << 20)) return true;

  for (const bool png : {true, false}) {
    const std::string& out = png ? s.png : s.pgm;
    const Diagnostics w = png ? brush::writePng(out, image) : brush::writePgm(out, image);
    if (hasErrors(w)) return broken(png ? "writePng failed" : "writePgm failed", &w.front());
    geometry::GreyImage back;
    bool backOk = false;
    if (!readChecked(out, std::size_t(-1) / 2, back, backOk)) return false;
    if (!backOk) return broken(png ? "writePng output does not read back" : "writePgm output does not read back");
    if (!same(back, image)) return broken(png ? "writePng -> readImage changed the pixels" : "writePgm -> readImage changed the pixels");
  }
  return true;
}

}  // namespace bifa::fuzz::image_fuzz
