#include "bifa/brush/gif.h"

#include "bifa/geometry/file_io.h"

#include <cstddef>

namespace bifa::brush {
namespace {

void put16(std::string& out, int v) {
  out += char(v & 0xff);
  out += char((v >> 8) & 0xff);
}

// Codes packed least significant bit first (GIF89a appendix F), then cut
// into data sub-blocks of at most 255 bytes, ended by an empty block.
class CodeWriter {
 public:
  void write(int code, int bits) {
    acc_ |= std::uint32_t(code) << fill_;
    fill_ += bits;
    while (fill_ >= 8) {
      bytes_ += char(acc_ & 0xff);
      acc_ >>= 8;
      fill_ -= 8;
    }
  }
  void finishInto(std::string& out) {
    if (fill_ > 0) bytes_ += char(acc_ & 0xff);
    for (std::size_t at = 0; at < bytes_.size(); at += 255) {
      const std::size_t n = std::min<std::size_t>(255, bytes_.size() - at);
      out += char(n);
      out.append(bytes_, at, n);
    }
    out += char(0);
  }

 private:
  std::string bytes_;
  std::uint32_t acc_ = 0;
  int fill_ = 0;
};

// LZW over 8-bit indices. The string table is a trie: child[prefix * 256 +
// k] is the code of prefix + k, valid while its stamp is the current
// generation, so a clear code empties the table without touching memory.
class LzwEncoder {
 public:
  LzwEncoder() : child_(std::size_t(kTableSize) * 256), stamp_(std::size_t(kTableSize) * 256, 0) {}

  void encode(const std::vector<std::uint8_t>& pixels, std::string& out) {
    CodeWriter w;
    reset();
    w.write(kClear, bits_);
    if (pixels.empty()) {
      w.write(kEnd, bits_);
      w.finishInto(out);
      return;
    }
    int prefix = pixels[0];
    for (std::size_t i = 1; i < pixels.size(); ++i) {
      const int k = pixels[i];
      const std::size_t slot = std::size_t(prefix) * 256 + std::size_t(k);
      if (stamp_[slot] == generation_) {
        prefix = child_[slot];
        continue;
      }
      w.write(prefix, bits_);
      child_[slot] = std::uint16_t(next_);
      stamp_[slot] = generation_;
      ++next_;
      // The decoder adds each entry one code later than this side, so the
      // width grows once the entry just added needs the wider code.
      if (next_ > (1 << bits_) && bits_ < 12) ++bits_;
      if (next_ == kTableSize) {
        w.write(kClear, bits_);
        reset();
      }
      prefix = k;
    }
    w.write(prefix, bits_);
    w.write(kEnd, bits_);
    w.finishInto(out);
  }

 private:
  static constexpr int kClear = 256, kEnd = 257, kTableSize = 4096;
  void reset() {
    ++generation_;
    next_ = kEnd + 1;
    bits_ = 9;
  }
  std::vector<std::uint16_t> child_;
  std::vector<std::uint32_t> stamp_;
  std::uint32_t generation_ = 0;
  int next_ = kEnd + 1;
  int bits_ = 9;
};

std::string framesProblem(const std::vector<geometry::GreyImage>& frames, const GifOptions& options) {
  if (frames.empty()) return "no frame to write";
  if (options.delayCentiseconds < 0 || options.delayCentiseconds > 65535) return "the delay must be 0..65535 cs";
  const int w = frames[0].width, h = frames[0].height;
  if (w < 1 || h < 1 || w > kMaxGifSide || h > kMaxGifSide)
    return "a GIF frame is 1.." + std::to_string(kMaxGifSide) + " px a side, not " + std::to_string(w) + " x " +
           std::to_string(h);
  for (std::size_t f = 0; f < frames.size(); ++f)
    if (frames[f].width != w || frames[f].height != h || frames[f].pixels.size() != std::size_t(w) * std::size_t(h))
      return "frame " + std::to_string(f + 1) + " is not the first frame's " + std::to_string(w) + " x " +
             std::to_string(h) + " px";
  return {};
}

}  // namespace

std::string encodeGif(const std::vector<geometry::GreyImage>& frames, const GifOptions& options) {
  std::string out = "GIF89a";
  const int w = frames.at(0).width, h = frames[0].height;
  put16(out, w);
  put16(out, h);
  out += char(0xF7);  // a global table of 2^(7+1) colours, 8 bits of colour resolution
  out += char(0);     // background index: paper
  out += char(0);     // no aspect ratio
  for (int i = 0; i < 256; ++i) out.append(3, char(255 - i));  // index = ink
  if (options.loop) {
    out += "\x21\xFF\x0B";
    out += "NETSCAPE2.0";
    out += "\x03\x01";
    put16(out, 0);  // repeat forever
    out += char(0);
  }
  LzwEncoder lzw;
  for (const geometry::GreyImage& frame : frames) {
    out += "\x21\xF9\x04";
    out += char(0x04);  // disposal: leave in place (each frame covers the whole image)
    put16(out, options.delayCentiseconds);
    out += char(0);  // no transparent index
    out += char(0);
    out += char(0x2C);
    put16(out, 0);
    put16(out, 0);
    put16(out, w);
    put16(out, h);
    out += char(0);  // no local table, not interlaced
    out += char(8);  // LZW minimum code size
    lzw.encode(frame.pixels, out);
  }
  out += char(0x3B);
  return out;
}

Diagnostics writeGif(const std::string& path, const std::vector<geometry::GreyImage>& frames,
                     const GifOptions& options) {
  if (const std::string problem = framesProblem(frames, options); !problem.empty()) {
    Diagnostic d;
    d.code = "image.bad-frames";
    d.message = problem;
    d.where.file = path;
    return {d};
  }
  return geometry::writeFileAtomic(path, encodeGif(frames, options));
}

}  // namespace bifa::brush
