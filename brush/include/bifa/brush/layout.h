#pragma once
// Page layouts (seed 000 §5, Figures 5.1 and 5.5): a copybook page of N
// character images, and the side-by-side sheet copybook | result |
// trajectories. All images are ink (0 none, 255 black), composed with max().
#include "bifa/brush/copybook.h"
#include "bifa/geometry/diagnostic.h"
#include "bifa/geometry/polyline.h"
#include "bifa/geometry/raster.h"

#include <string>
#include <vector>

namespace bifa::brush {

// Practice-grid guides drawn in each cell.
enum class Guide {
  None,
  Tian,  // 田字格: border plus the central cross
  Mi,    // 米字格: 田字格 plus both diagonals (dashed)
  Jiu,   // 九宮格: border plus a 3 x 3 grid
};

enum class PageFlow {
  ColumnsRightToLeft,  // traditional: top to bottom, columns from the right
  RowsLeftToRight,     // modern: left to right, rows from the top
};

// Defaults:
//   cellSize  400  px per character cell (cells are scaled to fit)
//   perLine   5    cells per column (ColumnsRightToLeft) or per row
//   gap       16   px between cells
//   margin    40   px around the page
//   guideInk  60   grey of guide lines; borders use borderInk (110)
struct PageLayout {
  int cellSize = 400;
  int perLine = 5;
  int gap = 16;
  int margin = 40;
  PageFlow flow = PageFlow::ColumnsRightToLeft;
  Guide guide = Guide::None;
  std::uint8_t guideInk = 60;
  std::uint8_t borderInk = 110;
};

// cells per line so that N cells fill `lines` columns (or rows); >= 1.
[[nodiscard]] int perLineFor(int cellCount, int lines);

// Lays the cells out; an empty cell list gives a margin-only page. Bad sizes
// (cellSize <= 0, page > 8192) give an Error "layout.bad-size" and 0x0.
[[nodiscard]] geometry::GreyImage composePage(const std::vector<geometry::GreyImage>& cells, const PageLayout& layout,
                                Diagnostics& diagnostics);

// Images one above the other, left-aligned, `gap` px apart, on white (ink 0).
[[nodiscard]] geometry::GreyImage stackVertically(const std::vector<geometry::GreyImage>& images, int gap = 16);
// `left` and `right` side by side, top-aligned, `gap` px apart, on white
// (seed Figure 5.5: the original page beside the result).
[[nodiscard]] geometry::GreyImage sideBySide(const geometry::GreyImage& left, const geometry::GreyImage& right,
                                             int gap = 40);
// Draws `guide` over a whole square image with max(), as a page cell does
// (PageLayout's default inks). Non-square images get it over their width.
void overlayGuide(geometry::GreyImage& image, Guide guide, std::uint8_t ink = 60, std::uint8_t borderInk = 110);

// Draws a guide into the square [x, x+size) x [y, y+size).
void drawGuide(geometry::GreyImage& image, int x, int y, int size, Guide guide, std::uint8_t ink,
               std::uint8_t borderInk);

// A straight line of the given width (px), anti-aliased, ink with max().
void drawLine(geometry::GreyImage& image, geometry::Point a, geometry::Point b, double width, std::uint8_t ink);

// The trajectories pane: each polyline scaled from the frame (frameSize) to
// size x size, drawn `width` px wide, with a dot at its start.
[[nodiscard]] geometry::GreyImage drawTrajectories(const std::vector<geometry::Polyline>& trajectories, int size,
                                     double frameSize = 400.0, double width = 2.0, std::uint8_t ink = 200);

struct SheetLabel {
  geometry::Point at;  // in the pane's pixels (result pane), baseline-left
  std::string text;    // e.g. "A1b · rule-12"
};

// Seed Figure 5.1's three panes. Panes are scaled to paneSize; labels go on
// the result pane (unless labelResult is false) and, when labelBoth, also on
// the trajectories pane.
struct Sheet {
  geometry::GreyImage copybook, result, trajectories;
  std::vector<SheetLabel> labels;
  std::string titles[3] = {"copybook", "result", "trajectories"};
  int paneSize = 400;
  int gap = 16;
  int labelSize = 14;  // px
  bool labelBoth = true;
  bool labelResult = true;
};

// Composes the sheet; `font` may be null or closed (no text then).
[[nodiscard]] geometry::GreyImage composeSheet(const Sheet& sheet, const Font* font, Diagnostics& diagnostics);

}  // namespace bifa::brush
