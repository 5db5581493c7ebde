#pragma once
// The copybook (seed 000 §3.1, §5: a 400x400, 256-grey image of the model
// character): a Kai glyph rendered with FreeType from the Debian Kai fonts,
// or a scanned PNG. Also text labels (style codes) for sheets.
#include "bifa/geometry/diagnostic.h"
#include "bifa/geometry/raster.h"

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace bifa::brush {

// Debian's Kai fonts (fonts-arphic-ukai, fonts-arphic-gkai00mp), in order of
// preference; only those that exist are returned.
[[nodiscard]] std::vector<std::string> defaultKaiFonts();

// Glyph placement. Defaults:
//   size       400    output image side, px (1..8192)
//   emFill     0.95   em box side as a fraction of size (a small margin)
//   centreInk  false  false: the font's em box is centred in the image (the
//                     glyph keeps its designed position, like the hanzi
//                     frame); true: the glyph's ink box is centred instead
struct GlyphOptions {
  int size = 400;
  double emFill = 0.95;
  bool centreInk = false;
};

// A FreeType face. Movable, not copyable; a closed Font renders nothing.
class Font {
public:
  Font();
  ~Font();
  Font(Font&&) noexcept;
  Font& operator=(Font&&) noexcept;
  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;

  // Opens face `faceIndex` of a font file (ukai.ttc holds several faces).
  // Error "copybook.font-error" on failure; the Font is then closed.
  [[nodiscard]] Diagnostics open(const std::string& path, int faceIndex = 0);
  bool isOpen() const;
  [[nodiscard]] bool hasGlyph(char32_t codePoint) const;

  // Renders one code point as ink (255 = black) into a new size x size image.
  // Errors: "copybook.no-font", "copybook.missing-glyph", "brush.bad-size";
  // `image` is left untouched on error.
  [[nodiscard]] Diagnostics renderGlyph(char32_t codePoint, geometry::GreyImage& image, const GlyphOptions& options = {}) const;

  // Draws UTF-8 text with its baseline starting at (x, baselineY), pixel
  // size `pixelSize`, ink combined with max(). Returns the advance in px.
  // Unknown code points are skipped; invalid UTF-8 bytes are skipped.
  int drawText(geometry::GreyImage& image, std::string_view utf8, int x, int baselineY, int pixelSize,
               std::uint8_t ink = 255) const;

private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

// Decodes UTF-8 into code points (invalid bytes are skipped).
std::u32string decodeUtf8(std::string_view utf8);

// The first of defaultKaiFonts() that opens; nullopt when none does.
[[nodiscard]] std::optional<Font> openDefaultKaiFont();
// The first of defaultKaiFonts() whose path contains `prefer` and opens,
// else openDefaultKaiFont(). E.g. "gkai00mp": AR PL KaitiM GB, the source of
// hanzi-writer-data's outlines.
[[nodiscard]] std::optional<Font> openKaiFont(std::string_view prefer);

// The copybook pane for a label: the Kai glyph when `label` is one
// character and the font has it, else a blank size x size image. A display
// aid beside the result only: rendering never sees it (the honesty rule).
[[nodiscard]] geometry::GreyImage copybookGlyph(std::string_view label, const Font* font, int size);

// Loads a scan (PNG, JPEG or PGM, see readImage) as ink (255 - luminance). With size > 0 it is scaled to
// fit size x size (aspect kept, box filter / bilinear) and centred on white.
[[nodiscard]] Diagnostics loadScan(const std::string& path, geometry::GreyImage& image, int size = 400);

// Scales an image to fit w x h, aspect kept, centred (bilinear; area average
// when shrinking).
[[nodiscard]] geometry::GreyImage fitImage(const geometry::GreyImage& image, int width, int height);

}  // namespace bifa::brush
