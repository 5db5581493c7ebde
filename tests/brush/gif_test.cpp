// The GIF writer checked against a plain decoder written here from the
// GIF89a specification (header, palette, extensions, LZW with a string table
// of whole strings): every frame must come back pixel for pixel.
#include "bifa/brush/gif.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace {

using bifa::geometry::GreyImage;

struct Decoded {
  int width = 0, height = 0;
  std::vector<std::uint8_t> palette;  // r g b per index
  bool loops = false;
  std::vector<int> delays;
  std::vector<std::vector<std::uint8_t>> frames;
  std::string error;
};

// The plainest LZW decoder: the table holds whole strings.
bool lzwDecode(const std::string& data, int minCode, std::size_t pixels, std::vector<std::uint8_t>& out) {
  const int clear = 1 << minCode, end = clear + 1;
  std::vector<std::vector<std::uint8_t>> table;
  auto resetTable = [&] {
    table.assign(std::size_t(end) + 1, {});
    for (int i = 0; i < clear; ++i) table[std::size_t(i)] = {std::uint8_t(i)};
  };
  resetTable();
  int bits = minCode + 1;
  std::size_t bitPos = 0;
  std::vector<std::uint8_t> previous;
  bool havePrevious = false;
  while (true) {
    if (bitPos + std::size_t(bits) > data.size() * 8) return false;  // ran out before the end code
    int code = 0;
    for (int b = 0; b < bits; ++b, ++bitPos)
      code |= ((std::uint8_t(data[bitPos / 8]) >> (bitPos % 8)) & 1) << b;
    if (code == clear) {
      resetTable();
      bits = minCode + 1;
      havePrevious = false;
      continue;
    }
    if (code == end) break;
    std::vector<std::uint8_t> entry;
    if (code < int(table.size()) && (code < clear || code > end)) {
      entry = table[std::size_t(code)];
    } else if (code == int(table.size()) && havePrevious) {
      entry = previous;
      entry.push_back(previous[0]);
    } else {
      return false;
    }
    if (havePrevious && table.size() < 4096) {
      std::vector<std::uint8_t> added = previous;
      added.push_back(entry[0]);
      table.push_back(std::move(added));
      if (table.size() == (std::size_t(1) << bits) && bits < 12) ++bits;
    }
    out.insert(out.end(), entry.begin(), entry.end());
    previous = std::move(entry);
    havePrevious = true;
  }
  return out.size() == pixels;
}

Decoded decodeGif(const std::string& g) {
  Decoded d;
  std::size_t at = 0;
  auto need = [&](std::size_t n) { return at + n <= g.size(); };
  auto u8 = [&] { return std::uint8_t(g[at++]); };
  auto u16 = [&] {
    const int v = std::uint8_t(g[at]) | (std::uint8_t(g[at + 1]) << 8);
    at += 2;
    return v;
  };
  auto blocks = [&](std::string& out) {
    while (true) {
      if (!need(1)) return false;
      const std::size_t n = u8();
      if (n == 0) return true;
      if (!need(n)) return false;
      out.append(g, at, n);
      at += n;
    }
  };
  if (g.compare(0, 6, "GIF89a") != 0) return d.error = "not GIF89a", d;
  at = 6;
  d.width = u16();
  d.height = u16();
  const std::uint8_t flags = u8();
  at += 2;
  if (!(flags & 0x80)) return d.error = "no global table", d;
  const std::size_t colours = std::size_t(2) << (flags & 7);
  d.palette.assign(g.begin() + std::ptrdiff_t(at), g.begin() + std::ptrdiff_t(at + 3 * colours));
  at += 3 * colours;
  int delay = -1;
  while (need(1)) {
    const std::uint8_t tag = u8();
    if (tag == 0x3B) return d;
    if (tag == 0x21) {
      const std::uint8_t label = u8();
      std::string body;
      if (!blocks(body)) return d.error = "truncated extension", d;
      if (label == 0xF9 && body.size() == 4) delay = std::uint8_t(body[1]) | (std::uint8_t(body[2]) << 8);
      if (label == 0xFF && body.compare(0, 11, "NETSCAPE2.0") == 0) d.loops = true;
      continue;
    }
    if (tag != 0x2C) return d.error = "unknown block", d;
    const int x = u16(), y = u16(), w = u16(), h = u16();
    const std::uint8_t local = u8();
    if (x != 0 || y != 0 || w != d.width || h != d.height || local != 0) return d.error = "partial frame", d;
    const int minCode = u8();
    std::string data;
    if (!blocks(data)) return d.error = "truncated image data", d;
    std::vector<std::uint8_t> pixels;
    if (!lzwDecode(data, minCode, std::size_t(w) * std::size_t(h), pixels)) return d.error = "bad LZW", d;
    d.frames.push_back(std::move(pixels));
    d.delays.push_back(delay);
  }
  d.error = "no trailer";
  return d;
}

GreyImage randomImage(int w, int h, std::uint32_t seed, int levels) {
  std::mt19937 rng(seed);
  GreyImage im(w, h);
  for (auto& p : im.pixels) p = std::uint8_t(std::uniform_int_distribution<int>(0, levels - 1)(rng) * (255 / std::max(1, levels - 1)));
  return im;
}

}  // namespace

TEST(Gif, FramesComeBackPixelForPixelFromAPlainDecoder) {
  // Table-driven: noise that fills the string table many times over (each
  // clear code), flat images whose strings grow long, a 1 x 1 frame, odd sizes.
  struct Case {
    int w, h, levels;
  };
  for (const Case c : {Case{1, 1, 256}, Case{3, 7, 2}, Case{64, 64, 256}, Case{400, 400, 1}, Case{333, 121, 4},
                       Case{200, 180, 256}}) {
    std::vector<GreyImage> frames;
    for (std::uint32_t f = 0; f < 3; ++f) frames.push_back(randomImage(c.w, c.h, f * 7919 + std::uint32_t(c.w), c.levels));
    const Decoded d = decodeGif(bifa::brush::encodeGif(frames, {12, true}));
    ASSERT_TRUE(d.error.empty()) << c.w << "x" << c.h << ": " << d.error;
    EXPECT_EQ(d.width, c.w);
    EXPECT_EQ(d.height, c.h);
    EXPECT_TRUE(d.loops);
    ASSERT_EQ(d.frames.size(), frames.size());
    for (std::size_t f = 0; f < frames.size(); ++f) {
      EXPECT_EQ(d.frames[f], frames[f].pixels) << c.w << "x" << c.h << " frame " << f;
      EXPECT_EQ(d.delays[f], 12);
    }
  }
}

TEST(Gif, ThePaletteMapsInkToGreyAndTheOutputIsDeterministic) {
  GreyImage im(20, 10);
  for (int x = 0; x < 20; ++x) im.at(x, 5) = 255;
  const std::string a = bifa::brush::encodeGif({im}, {8, false});
  EXPECT_EQ(a, bifa::brush::encodeGif({im}, {8, false}));
  const Decoded d = decodeGif(a);
  ASSERT_TRUE(d.error.empty()) << d.error;
  EXPECT_FALSE(d.loops);
  ASSERT_EQ(d.palette.size(), 768u);
  EXPECT_EQ(d.palette[0], 255);        // ink 0: paper white
  EXPECT_EQ(d.palette[3 * 255], 0);    // ink 255: black
  EXPECT_EQ(d.frames.at(0), im.pixels);
}

TEST(Gif, BadFramesAreRefusedWithADiagnostic) {
  const std::string path = ::testing::TempDir() + "/gif_bad.gif";
  std::filesystem::remove(path);
  struct Case {
    std::vector<GreyImage> frames;
    bifa::brush::GifOptions options;
    const char* says;
  };
  const std::vector<Case> cases{
      {{}, {}, "no frame"},
      {{GreyImage(4, 4), GreyImage(4, 5)}, {}, "frame 2"},
      {{GreyImage(0, 0)}, {}, "px a side"},
      {{GreyImage(70000, 1)}, {}, "px a side"},
      {{GreyImage(4, 4)}, {-1, true}, "delay"},
  };
  for (const Case& c : cases) {
    const bifa::Diagnostics ds = bifa::brush::writeGif(path, c.frames, c.options);
    ASSERT_EQ(ds.size(), 1u) << c.says;
    EXPECT_EQ(ds[0].code, "image.bad-frames");
    EXPECT_NE(ds[0].message.find(c.says), std::string::npos) << ds[0].message;
    EXPECT_EQ(ds[0].where.file, path);
    EXPECT_FALSE(std::filesystem::exists(path)) << "nothing is written";
  }
  ASSERT_TRUE(bifa::brush::writeGif(path, {GreyImage(4, 4)}).empty());
  std::ifstream in(path, std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  EXPECT_TRUE(decodeGif(bytes.str()).error.empty());
}
