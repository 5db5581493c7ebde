// The witness drawn as a stroke (issue 5, "Beyond the anchors"): a synthetic
// stroke of the witness's type, position and length, rendered with the pack's
// brush profiles (seed 000 §4.1), beside the copybook glyph of a real example.
#include "bifa/validation/witness_drawing.h"

#include "bifa/brush/copybook.h"
#include "bifa/brush/image_io.h"
#include "bifa/brush/layout.h"
#include "bifa/brush/render.h"
#include "bifa/geometry/file_io.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>

namespace bifa::validation {

using engine::SegmentCode;
using P2 = geometry::Point;  // validation::Point is a table point
using geometry::Polyline;

namespace {

// Direction of travel per code (x right, y down) and bow (fraction of the
// chord, to the writer's right); the directions of the seed's Figure 4.5 /
// docs/phase1.md's direction graph.
struct Shape {
  double dx = 1, dy = 0;  // signs of the extents
  double bow = 0;
  bool corner = false;    // B2: down, then right
  double minExtent = 60;
};

Shape shapeOf(SegmentCode c) {
  switch (c) {
    case SegmentCode::A1: return {1, -0.08, 0, false, 60};  // Kai horizontals rise a little
    case SegmentCode::B1: return {0.04, 1, 0, false, 60};
    case SegmentCode::B2: return {1, 1, 0, true, 60};
    case SegmentCode::C1: return {-1, 1, 0.02, false, 60};
    case SegmentCode::C2: return {-1, 1, 0.08, false, 60};
    case SegmentCode::C3: return {-1, 1, 0.16, false, 60};
    case SegmentCode::D1: return {1, 1, -0.03, false, 60};
    case SegmentCode::E1: return {1, 1, 0, false, 25};
    case SegmentCode::E2: return {0.2, 1, 0, false, 25};
    case SegmentCode::E3: return {-1, 1, 0, false, 25};
    case SegmentCode::E4: return {1, -1, 0, false, 25};
    case SegmentCode::F1: return {1, -1, 0, false, 30};
    case SegmentCode::F2: return {-1, 1, 0.04, false, 30};
    case SegmentCode::F3: return {-1, -1, 0, false, 25};
    case SegmentCode::F4: return {1, 1, 0, false, 30};
    case SegmentCode::F5: return {0.1, 1, 0, false, 30};
    case SegmentCode::G1: return {0.15, 1, -0.08, false, 60};
    case SegmentCode::H1: return {1, 1, -0.14, false, 60};
  }
  return {};
}

std::string htmlEscape(const std::string& s) {
  std::string out;
  for (char ch : s) {
    switch (ch) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      default: out += ch;
    }
  }
  return out;
}

// Pastes `src` into `dst` at (x, y) with max().
void paste(geometry::GreyImage& dst, const geometry::GreyImage& src, int x, int y) {
  for (int j = 0; j < src.height; ++j)
    for (int i = 0; i < src.width; ++i) {
      const int X = x + i, Y = y + j;
      if (X < 0 || Y < 0 || X >= dst.width || Y >= dst.height) continue;
      dst.at(X, Y) = std::max(dst.at(X, Y), src.at(i, j));
    }
}

std::string shortWitness(const engine::SegmentAttributes& s) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "head (%.0f, %.0f)  LENGX %.0f  LENGY %.0f  STRKN %d  NTH %d", s.headX, s.headY,
                s.lengX, s.lengY, s.strkn, s.nth);
  return buf;
}

}  // namespace

Polyline witnessTrajectory(const engine::SegmentAttributes& w, bool useTail) {
  const Shape sh = shapeOf(w.input);
  const P2 head{w.headX, w.headY};
  P2 v;
  if (useTail) {
    v = P2{w.tailX - w.headX, w.tailY - w.headY};
  } else {
    // Extents from the lengths, at least minExtent along the main axis.
    const double ex = std::abs(sh.dx) >= 0.5 ? std::max(w.lengX, sh.minExtent) : std::min(w.lengX, std::abs(sh.dx) * std::max(w.lengY, sh.minExtent));
    const double ey = std::abs(sh.dy) >= 0.5 ? std::max(w.lengY, sh.minExtent) : std::min(w.lengY, std::abs(sh.dy) * std::max(w.lengX, sh.minExtent));
    v = P2{(sh.dx < 0 ? -1 : 1) * ex, (sh.dy < 0 ? -1 : 1) * ey};
  }
  if (std::hypot(v.x, v.y) < 1) v = P2{sh.minExtent * (sh.dx < 0 ? -1 : 1), 0};
  Polyline line;
  if (sh.corner) {
    line = {head, P2{head.x, head.y + v.y}, P2{head.x + v.x, head.y + v.y}};
  } else {
    const int n = 24;
    const double len = std::hypot(v.x, v.y);
    // Writer's right of travel on a y-down page: (dx, dy) -> (-dy, dx).
    const P2 right{-v.y / len, v.x / len};
    for (int i = 0; i <= n; ++i) {
      const double t = double(i) / n, b = sh.bow * len * std::sin(std::numbers::pi * t);
      line.push_back(P2{head.x + v.x * t + right.x * b, head.y + v.y * t + right.y * b});
    }
  }
  // Shift into the frame (keeps the shape; clipping would change the length).
  const geometry::Box box = geometry::bounds(line);
  double sx = 0, sy = 0;
  if (box.min.x < 0) sx = -box.min.x;
  else if (box.max.x > 400) sx = 400 - box.max.x;
  if (box.min.y < 0) sy = -box.min.y;
  else if (box.max.y > 400) sy = 400 - box.max.y;
  for (P2& p : line) p = P2{p.x + sx, p.y + sy};
  return line;
}

namespace {

// Loads the pack that draws the stroke panes; false (its errors appended as
// "witness.bad-profiles") when it does not load.
bool loadPack(const std::string& path, brush::ProfileSet& pack, Diagnostics& diagnostics) {
  brush::StylePackParseResult parsed = brush::loadStylePack(path);
  for (Diagnostic d : parsed.diagnostics)
    if (d.severity == Severity::Error) {
      d.code = "witness.bad-profiles";
      diagnostics.push_back(std::move(d));
    }
  if (!parsed.ok()) return false;
  pack = std::move(parsed.pack);
  return true;
}

// Opens `path`, else the first default Kai font that opens; a Warning
// "witness.no-font" when none does (glyphs and labels are left out).
void openFont(brush::Font& font, const std::string& path, Diagnostics& diagnostics) {
  std::vector<std::string> candidates;
  if (!path.empty()) candidates.push_back(path);
  else candidates = brush::defaultKaiFonts();
  for (const std::string& f : candidates)
    if (font.open(f).empty() && font.isOpen()) break;
  if (!font.isOpen())
    diagnostics.push_back({Severity::Warning, "witness.no-font", "no Kai font: glyphs and labels are left out", {}});
}

// A finding's sheet: a title band of `header` px, one row of panes `pane`
// px square `gap` px apart, a label line of `footer` px under them.
struct SheetLayout {
  int pane = 320;
  int gap = 16, header = 64, footer = 28;
  int paneX(std::size_t k) const { return gap + int(k) * (pane + gap); }
};

// The stroke panes of finding f: `trajectory` drawn with each of `styles`
// (the pack's profiles, or a plain 6 px line without a pack), labelled with
// the style and its rule ids.
void drawStrokePanes(geometry::GreyImage& sheet, const SheetLayout& l, const Finding& f,
                     const std::vector<std::string>& styles, const Polyline& trajectory, const brush::ProfileSet* pack,
                     brush::Font& font) {
  const int P = l.pane;
  for (std::size_t k = 0; k < styles.size(); ++k) {
    const int x = l.paneX(k);
    geometry::GreyImage pane(P, P, 0);
    brush::drawGuide(pane, 0, 0, P, brush::Guide::Jiu, 50, 110);
    const std::string code(engine::name(f.group));
    if (pack) {
      brush::CharacterInput ch;
      ch.meta.id = "witness";
      brush::StrokeInput s;
      s.trajectory = trajectory;
      s.meta.type = code;
      s.meta.style = styles[k];
      ch.strokes.push_back(s);
      brush::RenderOptions ro;
      ro.width = ro.height = P;
      brush::RasterResult r = brush::renderRaster(ch, *pack, ro);
      if (r.image.width == P) paste(pane, r.image, 0, 0);
    } else {
      const double scale = P / 400.0;
      for (std::size_t j = 1; j < trajectory.size(); ++j)
        brush::drawLine(pane, P2{trajectory[j - 1].x * scale, trajectory[j - 1].y * scale},
                        P2{trajectory[j].x * scale, trajectory[j].y * scale}, 6, 255);
    }
    paste(sheet, pane, x, l.header);
    if (font.isOpen()) {
      std::string label = styles[k].empty() ? code + " (base profile: no row applies)" : styles[k];
      if (!styles[k].empty())
        for (std::size_t r = 0; r < f.rows.size(); ++r)
          if (r < f.ruleIds.size()) label += r == 0 ? "  " + f.ruleIds[r] : "," + f.ruleIds[r];
      font.drawText(sheet, label, x, l.header + P + 20, 16);
    }
  }
}

// The copybook glyph of f's first corpus example in the pane at x = gx;
// returns that example ("" when it has none).
std::string drawExample(geometry::GreyImage& sheet, const SheetLayout& l, const Finding& f, int gx, brush::Font& font) {
  const int P = l.pane;
  std::string example;
  if (!f.corpus.examples.empty()) {
    example = f.corpus.examples.front();
    const std::u32string cps = brush::decodeUtf8(example);
    if (!cps.empty() && font.isOpen()) {
      geometry::GreyImage glyph;
      brush::GlyphOptions go;
      go.size = P;
      if (font.renderGlyph(cps.front(), glyph, go).empty()) {
        brush::drawGuide(glyph, 0, 0, P, brush::Guide::Jiu, 50, 110);
        paste(sheet, glyph, gx, l.header);
      }
      font.drawText(sheet, "copybook: " + example, gx, l.header + P + 20, 16);
    }
  } else if (font.isOpen()) {
    font.drawText(sheet, "(no corpus example: run with --corpus)", gx, l.header + P / 2, 14);
  }
  return example;
}

// The index.html rows of drawing number `drawn` (finding f, file `name`).
std::string findingHtml(const ValidationReport& report, const Finding& f, std::size_t drawn, const std::string& name) {
  std::string html = "<tr><td><b>" + std::to_string(drawn) + ". " + htmlEscape(f.code) + " [" +
                     std::string(engine::name(f.group)) + "]</b><br>" + htmlEscape(f.message) +
                     "<br><code>witness: " + htmlEscape(segmentText(*f.witness)) + "</code>";
  if (report.ranked) {
    html += "<br>corpus: " + std::to_string(f.corpus.count) + " segments";
    for (const std::string& e : f.corpus.examples) html += " " + htmlEscape(e);
  }
  html += "</td></tr>\n<tr><td><img src=\"" + name + "\" alt=\"" + htmlEscape(f.code) + "\"></td></tr>\n";
  return html;
}

// The sheet of finding f: its stroke panes, its corpus example and its
// title; `example` gets the example shown.
geometry::GreyImage findingSheet(const ValidationReport& report, const Finding& f, const SheetLayout& l,
                                 const brush::ProfileSet* pack, brush::Font& font, std::string& example) {
  // Stroke panes: one per style (a gap: the INPUT's base profile).
  std::vector<std::string> styles = f.kind == FindingKind::Gap ? std::vector<std::string>{""} : f.styles;
  // Tail position when the region pins it and leaves the lengths free.
  bool useTail = false;
  if (f.region.columns.size() == 15) {
    const auto anyCol = [&](int c) { return f.region.columns[std::size_t(c)].any; };
    useTail = (!anyCol(2) || !anyCol(3)) && anyCol(6) && anyCol(7);
  }
  const Polyline trajectory = witnessTrajectory(*f.witness, useTail);
  const int panes = int(styles.size()) + 1;
  geometry::GreyImage sheet(l.gap + panes * (l.pane + l.gap), l.header + l.pane + l.footer + l.gap, 0);
  drawStrokePanes(sheet, l, f, styles, trajectory, pack, font);
  example = drawExample(sheet, l, f, l.paneX(styles.size()), font);
  if (font.isOpen()) {
    std::string title = std::string(severityName(f.severity)) + " " + f.code + " [" + std::string(engine::name(f.group)) + "]";
    if (report.ranked) title += "  " + std::to_string(f.corpus.count) + " corpus segments";
    font.drawText(sheet, title, l.gap, 26, 18);
    font.drawText(sheet, "witness: " + shortWitness(*f.witness), l.gap, 52, 14);
  }
  return sheet;
}

}  // namespace

WitnessDrawingResult drawWitnesses(const ValidationReport& report, const WitnessDrawingOptions& options) {
  WitnessDrawingResult out;
  std::error_code ec;
  std::filesystem::create_directories(options.directory, ec);
  if (ec) {
    out.diagnostics.push_back({Severity::Error, "witness.io-error", "cannot create " + options.directory.string() + ": " + ec.message(), {}});
    return out;
  }
  brush::ProfileSet pack;
  bool havePack = false;
  if (!options.profiles.empty()) {
    if (!loadPack(options.profiles, pack, out.diagnostics)) return out;
    havePack = true;
  }
  brush::Font font;
  openFont(font, options.font, out.diagnostics);
  SheetLayout layout;
  layout.pane = std::max(64, options.pane);
  std::string html =
      "<!doctype html>\n<meta charset=\"utf-8\">\n<title>Witnesses: " + htmlEscape(report.gridName) +
      "</title>\n<style>body{font-family:sans-serif}td{vertical-align:top;padding:6px}img{max-width:100%}</style>\n"
      "<h1>Witnesses of grid " + htmlEscape(report.gridName) + "</h1>\n<p>Each finding: a synthetic stroke at the "
      "witness (one pane per style), then the copybook glyph of a corpus character inside the region.</p>\n<table>\n";
  std::size_t drawn = 0;
  for (std::size_t i = 0; i < report.findings.size() && drawn < options.top; ++i) {
    const Finding& f = report.findings[i];
    if ((f.kind != FindingKind::Overlap && f.kind != FindingKind::Gap) || !f.witness) continue;
    ++drawn;
    std::string example;
    const geometry::GreyImage sheet = findingSheet(report, f, layout, havePack ? &pack : nullptr, font, example);
    char name[96];
    std::snprintf(name, sizeof name, "%02zu-%s-%s.png", drawn, f.kind == FindingKind::Gap ? "gap" : "overlap",
                  std::string(engine::name(f.group)).c_str());
    const Diagnostics w = brush::writePng((options.directory / name).string(), sheet);
    for (Diagnostic d : w) {
      if (d.severity == Severity::Error) d.code = "witness.io-error";
      out.diagnostics.push_back(std::move(d));
    }
    if (hasErrors(w)) return out;
    out.drawings.push_back({name, i, example});
    html += findingHtml(report, f, drawn, name);
  }
  html += "</table>\n";
  for (const Diagnostic& w : geometry::writeFileAtomic(options.directory / "index.html", html)) {
    out.diagnostics.push_back({Severity::Error, "witness.io-error", w.message, w.where});
    return out;
  }
  out.index = "index.html";
  return out;
}

}  // namespace bifa::validation
