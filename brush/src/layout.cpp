#include "bifa/brush/layout.h"

#include "bifa/brush/render.h"
#include "bifa/brush/stroke.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace bifa::brush {
namespace {

void blitMax(geometry::GreyImage& dst, const geometry::GreyImage& src, int x0, int y0) {
  for (int y = 0; y < src.height; ++y) {
    const int dy = y0 + y;
    if (dy < 0 || dy >= dst.height) continue;
    for (int x = 0; x < src.width; ++x) {
      const int dx = x0 + x;
      if (dx < 0 || dx >= dst.width) continue;
      dst.at(dx, dy) = std::max(dst.at(dx, dy), src.at(x, y));
    }
  }
}

geometry::GreyImage fitted(const geometry::GreyImage& img, int size) {
  return img.width == size && img.height == size ? img : fitImage(img, size, size);
}

Diagnostic badSize(const std::string& message) {
  Diagnostic d;
  d.code = "layout.bad-size";
  d.message = message;
  return d;
}

}  // namespace

int perLineFor(int cellCount, int lines) {
  if (lines <= 0) return std::max(1, cellCount);
  return std::max(1, (cellCount + lines - 1) / lines);
}

void drawLine(geometry::GreyImage& image, geometry::Point a, geometry::Point b, double width, std::uint8_t ink) {
  geometry::Point d = b - a;
  const double len = glm::length(d);
  d = len > 1e-9 ? d / len : geometry::Point{1.0, 0.0};
  const geometry::Point n = geometry::Point{-d.y, d.x} * (0.5 * std::max(width, 0.1));
  fillNonZero(image, {{a - n, b - n, b + n, a + n}}, ink);
}

void drawGuide(geometry::GreyImage& img, int x, int y, int size, Guide guide, std::uint8_t ink, std::uint8_t border) {
  if (guide == Guide::None || size <= 0) return;
  const double x0 = x + 0.5, y0 = y + 0.5, x1 = x + size - 0.5, y1 = y + size - 0.5;
  const double xm = 0.5 * (x0 + x1), ym = 0.5 * (y0 + y1);
  const double lw = std::max(1.0, size / 300.0);
  drawLine(img, {x0, y0}, {x1, y0}, 2 * lw, border);
  drawLine(img, {x1, y0}, {x1, y1}, 2 * lw, border);
  drawLine(img, {x1, y1}, {x0, y1}, 2 * lw, border);
  drawLine(img, {x0, y1}, {x0, y0}, 2 * lw, border);
  const auto dashed = [&](geometry::Point a, geometry::Point b) {
    const double len = glm::length(b - a), dash = std::max(4.0, size / 40.0);
    for (double s = 0; s < len; s += 2 * dash)
      drawLine(img, a + (b - a) * (s / len), a + (b - a) * (std::min(len, s + dash) / len), lw, ink);
  };
  if (guide == Guide::Jiu) {
    for (int k = 1; k < 3; ++k) {
      const double fx = x0 + (x1 - x0) * k / 3.0, fy = y0 + (y1 - y0) * k / 3.0;
      dashed({fx, y0}, {fx, y1});
      dashed({x0, fy}, {x1, fy});
    }
    return;
  }
  dashed({xm, y0}, {xm, y1});
  dashed({x0, ym}, {x1, ym});
  if (guide == Guide::Mi) {
    dashed({x0, y0}, {x1, y1});
    dashed({x1, y0}, {x0, y1});
  }
}

geometry::GreyImage composePage(const std::vector<geometry::GreyImage>& cells, const PageLayout& l,
                                Diagnostics& diagnostics) {
  if (l.cellSize <= 0 || l.perLine <= 0 || l.gap < 0 || l.margin < 0) {
    diagnostics.push_back(badSize("page layout needs cellSize > 0, perLine > 0, gap and margin >= 0"));
    return {};
  }
  const int n = int(cells.size());
  const int lines = std::max(1, (n + l.perLine - 1) / l.perLine);
  const int along = std::min(std::max(n, 1), l.perLine);
  const bool columns = l.flow == PageFlow::ColumnsRightToLeft;
  const int cols = columns ? lines : along, rows = columns ? along : lines;
  const long w = 2L * l.margin + long(cols) * l.cellSize + long(cols - 1) * l.gap;
  const long h = 2L * l.margin + long(rows) * l.cellSize + long(rows - 1) * l.gap;
  if (w > kMaxOutputSize || h > kMaxOutputSize) {
    diagnostics.push_back(badSize("page of " + std::to_string(w) + "x" + std::to_string(h) + " exceeds " +
                                  std::to_string(kMaxOutputSize) + " px; use fewer or smaller cells"));
    return {};
  }
  geometry::GreyImage page(static_cast<int>(w), static_cast<int>(h));
  for (int i = 0; i < n; ++i) {
    const int line = i / l.perLine, pos = i % l.perLine;
    // Traditional flow: the first column is the rightmost one.
    const int col = columns ? cols - 1 - line : pos, row = columns ? pos : line;
    const int x = l.margin + col * (l.cellSize + l.gap), y = l.margin + row * (l.cellSize + l.gap);
    drawGuide(page, x, y, l.cellSize, l.guide, l.guideInk, l.borderInk);
    blitMax(page, fitted(cells[std::size_t(i)], l.cellSize), x, y);
  }
  return page;
}

geometry::GreyImage drawTrajectories(const std::vector<geometry::Polyline>& trajectories, int size, double frameSize,
                                     double width, std::uint8_t ink) {
  geometry::GreyImage img(std::clamp(size, 0, kMaxOutputSize), std::clamp(size, 0, kMaxOutputSize));
  const double k = frameSize > 0 ? img.width / frameSize : 1.0;
  for (const geometry::Polyline& t : trajectories) {
    if (t.empty()) continue;
    for (std::size_t i = 1; i < t.size(); ++i) drawLine(img, t[i - 1] * k, t[i] * k, width, ink);
    fillNonZero(img, {footprintPolygon({t.front() * k, 2.0 * width, 2.0 * width, 0.0})}, ink);
  }
  return img;
}

geometry::GreyImage composeSheet(const Sheet& s, const Font* font, Diagnostics& diagnostics) {
  if (s.paneSize <= 0 || s.gap < 0) {
    diagnostics.push_back(badSize("sheet needs paneSize > 0 and gap >= 0"));
    return {};
  }
  const bool text = font && font->isOpen();
  const int titleH = text ? std::max(12, s.labelSize) * 2 : 0;
  const long w = 3L * s.paneSize + 4L * s.gap, h = long(s.paneSize) + 2L * s.gap + titleH;
  if (w > kMaxOutputSize || h > kMaxOutputSize) {
    diagnostics.push_back(badSize("sheet exceeds " + std::to_string(kMaxOutputSize) + " px"));
    return {};
  }
  geometry::GreyImage sheet(static_cast<int>(w), static_cast<int>(h));
  const geometry::GreyImage* panes[3] = {&s.copybook, &s.result, &s.trajectories};
  for (int k = 0; k < 3; ++k) {
    const int x = s.gap + k * (s.paneSize + s.gap), y = s.gap + titleH;
    drawGuide(sheet, x, y, s.paneSize, Guide::Tian, 40, 110);
    if (panes[k]->width > 0) blitMax(sheet, fitted(*panes[k], s.paneSize), x, y);
    if (text) font->drawText(sheet, s.titles[k], x, s.gap + titleH * 3 / 4, std::max(12, s.labelSize), 255);
    if (text && ((k == 1 && s.labelResult) || (k == 2 && s.labelBoth)))
      for (const SheetLabel& lab : s.labels)
        font->drawText(sheet, lab.text, x + int(lab.at.x), y + int(lab.at.y), s.labelSize, 230);
  }
  return sheet;
}

geometry::GreyImage stackVertically(const std::vector<geometry::GreyImage>& images, int gap) {
  int w = 0, h = 0;
  for (const geometry::GreyImage& i : images) w = std::max(w, i.width), h += i.height + (h ? gap : 0);
  geometry::GreyImage out(w, h);
  int y = 0;
  for (const geometry::GreyImage& i : images) {
    for (int r = 0; r < i.height; ++r)
      std::copy_n(i.pixels.begin() + std::ptrdiff_t(r) * i.width, i.width,
                  out.pixels.begin() + std::ptrdiff_t(y + r) * w);
    y += i.height + gap;
  }
  return out;
}

geometry::GreyImage sideBySide(const geometry::GreyImage& a, const geometry::GreyImage& b, int gap) {
  geometry::GreyImage out(a.width + gap + b.width, std::max(a.height, b.height));
  for (int r = 0; r < a.height; ++r)
    std::copy_n(a.pixels.begin() + std::ptrdiff_t(r) * a.width, a.width,
                out.pixels.begin() + std::ptrdiff_t(r) * out.width);
  for (int r = 0; r < b.height; ++r)
    std::copy_n(b.pixels.begin() + std::ptrdiff_t(r) * b.width, b.width,
                out.pixels.begin() + std::ptrdiff_t(r) * out.width + a.width + gap);
  return out;
}

void overlayGuide(geometry::GreyImage& image, Guide guide, std::uint8_t ink, std::uint8_t borderInk) {
  if (guide == Guide::None || image.width <= 0) return;
  drawGuide(image, 0, 0, image.width, guide, ink, borderInk);
}

}  // namespace bifa::brush
