#include "bifa/brush/copybook.h"

#include "bifa/brush/image_io.h"
#include "bifa/brush/render.h"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace bifa::brush {

struct Font::Impl {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  ~Impl() {
    if (face) FT_Done_Face(face);
    if (library) FT_Done_FreeType(library);
  }
};

namespace {

Diagnostics fail(const std::string& code, const std::string& message, const std::string& file = "") {
  Diagnostic d;
  d.code = code;
  d.message = message;
  d.where.file = file;
  return {d};
}

// Copies a rendered FreeType bitmap with its top-left at (x0, y0), max().
void blit(geometry::GreyImage& image, const FT_Bitmap& bm, int x0, int y0, std::uint8_t ink) {
  for (unsigned r = 0; r < bm.rows; ++r) {
    const int y = y0 + int(r);
    if (y < 0 || y >= image.height) continue;
    const unsigned char* src = bm.buffer + std::ptrdiff_t(r) * bm.pitch;
    for (unsigned c = 0; c < bm.width; ++c) {
      const int x = x0 + int(c);
      if (x < 0 || x >= image.width || !src[c]) continue;
      const auto v = std::uint8_t((src[c] * int(ink) + 127) / 255);
      image.at(x, y) = std::max(image.at(x, y), v);
    }
  }
}

}  // namespace

std::vector<std::string> defaultKaiFonts() {
  std::vector<std::string> out;
  for (const char* p : {"/usr/share/fonts/truetype/arphic/ukai.ttc",
                        "/usr/share/fonts/truetype/arphic-gkai00mp/gkai00mp.ttf"}) {
    std::error_code ec;
    if (std::filesystem::exists(p, ec)) out.emplace_back(p);
  }
  return out;
}

Font::Font() = default;
Font::~Font() = default;
Font::Font(Font&&) noexcept = default;
Font& Font::operator=(Font&&) noexcept = default;

Diagnostics Font::open(const std::string& path, int faceIndex) {
  m_impl.reset();
  auto impl = std::make_unique<Impl>();
  if (FT_Init_FreeType(&impl->library)) return fail("copybook.font-error", "cannot initialise FreeType", path);
  if (FT_New_Face(impl->library, path.c_str(), faceIndex, &impl->face))
    return fail("copybook.font-error", "cannot open face " + std::to_string(faceIndex), path);
  m_impl = std::move(impl);
  return {};
}

bool Font::isOpen() const { return m_impl && m_impl->face; }

bool Font::hasGlyph(char32_t cp) const { return isOpen() && FT_Get_Char_Index(m_impl->face, FT_ULong(cp)) != 0; }

Diagnostics Font::renderGlyph(char32_t cp, geometry::GreyImage& image, const GlyphOptions& o) const {
  if (!isOpen()) return fail("copybook.no-font", "no font is open");
  Diagnostics ds;
  int w = o.size, h = o.size;
  if (!checkOutputSize(w, h, ds)) return ds;
  const FT_Face face = m_impl->face;
  const FT_UInt index = FT_Get_Char_Index(face, FT_ULong(cp));
  if (!index) {
    ds.push_back(fail("copybook.missing-glyph", "the font has no glyph for U+" + [&] {
      char b[16];
      std::snprintf(b, sizeof b, "%04X", unsigned(cp));
      return std::string(b);
    }())[0]);
    return ds;
  }
  const double fill = std::clamp(std::isfinite(o.emFill) ? o.emFill : 0.95, 0.05, 1.0);
  const int em = std::max(1, int(std::lround(w * fill)));
  if (FT_Set_Pixel_Sizes(face, 0, FT_UInt(em)) || FT_Load_Glyph(face, index, FT_LOAD_DEFAULT) ||
      FT_Render_Glyph(face->glyph, FT_RENDER_MODE_NORMAL))
    return fail("copybook.font-error", "FreeType cannot render the glyph");
  const FT_GlyphSlot g = face->glyph;
  geometry::GreyImage out(w, h);
  int x0 = 0, y0 = 0;
  if (o.centreInk) {
    x0 = (w - int(g->bitmap.width)) / 2;
    y0 = (h - int(g->bitmap.rows)) / 2;
  } else {
    // The em box: horizontally [0, advance), vertically the font's ascender
    // to descender scaled to one em (CJK faces design to this box).
    const double asc = face->ascender, desc = face->descender;  // font units, desc < 0
    const double baseline = asc - desc > 0 ? em * asc / (asc - desc) : em * 0.88;
    const double left = 0.5 * (w - em), top = 0.5 * (h - em);
    const double advance = double(g->advance.x) / 64.0;
    const double dx = 0.5 * (em - (advance > 0 ? advance : em));
    x0 = int(std::lround(left + dx)) + g->bitmap_left;
    y0 = int(std::lround(top + baseline)) - g->bitmap_top;
  }
  blit(out, g->bitmap, x0, y0, 255);
  image = std::move(out);
  return ds;
}

std::u32string decodeUtf8(std::string_view s) {
  std::u32string out;
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    int len = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 0;
    if (len == 0 || i + std::size_t(len) > s.size()) { ++i; continue; }
    char32_t cp = len == 1 ? c : len == 2 ? (c & 0x1F) : len == 3 ? (c & 0x0F) : (c & 0x07);
    bool ok = true;
    for (int k = 1; k < len; ++k) {
      const auto cc = static_cast<unsigned char>(s[i + std::size_t(k)]);
      if ((cc >> 6) != 2) { ok = false; break; }
      cp = (cp << 6) | (cc & 0x3F);
    }
    if (!ok) { ++i; continue; }
    out.push_back(cp);
    i += std::size_t(len);
  }
  return out;
}

int Font::drawText(geometry::GreyImage& image, std::string_view utf8, int x, int baselineY, int pixelSize,
                   std::uint8_t ink) const {
  if (!isOpen() || pixelSize <= 0 || pixelSize > kMaxOutputSize) return 0;
  const FT_Face face = m_impl->face;
  if (FT_Set_Pixel_Sizes(face, 0, FT_UInt(pixelSize))) return 0;
  double pen = x;
  for (char32_t cp : decodeUtf8(utf8)) {
    const FT_UInt index = FT_Get_Char_Index(face, FT_ULong(cp));
    if (!index || FT_Load_Glyph(face, index, FT_LOAD_RENDER)) continue;
    const FT_GlyphSlot g = face->glyph;
    blit(image, g->bitmap, int(std::lround(pen)) + g->bitmap_left, baselineY - g->bitmap_top, ink);
    pen += double(g->advance.x) / 64.0;
  }
  return int(std::lround(pen)) - x;
}

geometry::GreyImage fitImage(const geometry::GreyImage& src, int width, int height) {
  geometry::GreyImage out(std::max(0, width), std::max(0, height));
  if (src.width <= 0 || src.height <= 0 || width <= 0 || height <= 0) return out;
  const double k = std::min(double(width) / src.width, double(height) / src.height);
  const double ox = 0.5 * (width - k * src.width), oy = 0.5 * (height - k * src.height);
  // Area average over the source footprint of each output pixel (a box
  // filter); for enlargement this degenerates to nearest-ish sampling, fine
  // for scans that are usually larger than 400 px.
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const double sx0 = (x - ox) / k, sx1 = (x + 1 - ox) / k, sy0 = (y - oy) / k, sy1 = (y + 1 - oy) / k;
      const int ix0 = std::max(0, int(std::floor(sx0))), ix1 = std::min(src.width - 1, int(std::ceil(sx1)) - 1);
      const int iy0 = std::max(0, int(std::floor(sy0))), iy1 = std::min(src.height - 1, int(std::ceil(sy1)) - 1);
      if (ix1 < ix0 || iy1 < iy0) continue;
      long sum = 0, n = 0;
      for (int yy = iy0; yy <= iy1; ++yy)
        for (int xx = ix0; xx <= ix1; ++xx) { sum += src.at(xx, yy); ++n; }
      out.at(x, y) = std::uint8_t((sum + n / 2) / n);
    }
  return out;
}

Diagnostics loadScan(const std::string& path, geometry::GreyImage& image, int size) {
  geometry::GreyImage raw;
  Diagnostics ds = readImage(path, raw);
  if (hasErrors(ds)) return ds;
  if (size > 0) {
    int w = size, h = size;
    if (!checkOutputSize(w, h, ds)) return ds;
    image = fitImage(raw, w, h);
  } else {
    image = std::move(raw);
  }
  return ds;
}

std::optional<Font> openDefaultKaiFont() {
  for (const std::string& path : defaultKaiFonts()) {
    Font f;
    if (f.open(path).empty()) return f;
  }
  return std::nullopt;
}

std::optional<Font> openKaiFont(std::string_view prefer) {
  for (const std::string& path : defaultKaiFonts()) {
    if (path.find(prefer) == std::string::npos) continue;
    Font f;
    if (f.open(path).empty()) return f;
  }
  return openDefaultKaiFont();
}

geometry::GreyImage copybookGlyph(std::string_view label, const Font* font, int size) {
  geometry::GreyImage img(size, size);
  const std::u32string cps = decodeUtf8(label);
  if (font && cps.size() == 1) {
    GlyphOptions go;
    go.size = size;
    // A glyph the font lacks leaves the pane blank, as documented.
    (void)font->renderGlyph(cps[0], img, go);
  }
  return img;
}

}  // namespace bifa::brush
