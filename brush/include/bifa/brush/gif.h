#pragma once
// Animated GIF (GIF89a) of grey ink frames: the preview of `bifa
// interpolate --frames N -o out.gif`, which a README or a browser shows
// without a player. One global palette of 256 greys, index = ink (0 paper
// white, 255 black), so a GreyImage is written pixel for pixel, losslessly;
// LZW coding as the GIF89a specification gives it (min code size 8, codes up
// to 12 bits, a clear code when the table is full). Deterministic: the same
// frames give the same bytes.
#include "bifa/geometry/diagnostic.h"
#include "bifa/geometry/raster.h"

#include <cstdint>
#include <string>
#include <vector>

namespace bifa::brush {

struct GifOptions {
  int delayCentiseconds = 8;  // each frame's time on screen, 0..65535
  bool loop = true;           // forever (the NETSCAPE2.0 extension); false plays once
};

// The largest side a GIF can state (its fields are 16 bits).
inline constexpr int kMaxGifSide = 65535;

// The GIF file's bytes. Precondition: `frames` is non-empty, every frame
// has the first frame's size, 1..kMaxGifSide a side, and pixels.size() ==
// width * height (writeGif checks this and reports it instead).
[[nodiscard]] std::string encodeGif(const std::vector<geometry::GreyImage>& frames, const GifOptions& options = {});

// encodeGif to `path` (written atomically). Errors: "image.bad-frames" (no
// frame, frames of different sizes, a side out of range, a delay out of
// range), "image.io-error".
[[nodiscard]] Diagnostics writeGif(const std::string& path, const std::vector<geometry::GreyImage>& frames,
                                   const GifOptions& options = {});

}  // namespace bifa::brush
