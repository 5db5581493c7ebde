// bifa trace: a copybook scan becomes traced strokes (seed 001 §2.3 stage
// A; issue 16). See docs/tracing.md. The tracer sees only the pixels.
#include "commands.h"
#include "support.h"

#include "bifa/brush/copybook.h"
#include "bifa/brush/image_io.h"
#include "bifa/engine/evaluation.h"
#include "bifa/engine/traces_io.h"
#include "bifa/shapes/trace.h"
#include "bifa/shapes/trace_eval.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>

namespace bifa::cli {
namespace {

namespace fs = std::filesystem;

struct TraceArgs {
  std::string input;
  std::string output;
  std::string svg;
  std::string steps;
  int level = -1;
  int minSpeck = 8;
  bool explain = false;
};

constexpr const char* kColours[] = {"#e41a1c", "#377eb8", "#4daf4a", "#984ea3",
                                    "#ff7f00", "#a65628", "#f781bf", "#17becf"};

// The overlay (issue 16, step 5): the strokes in colour over a grey copy
// of the traced shapes, each axis with its start marked and its number in
// writing order, and the corners of every cut the decomposition made.
std::string overlaySvg(const shapes::Trace& trace) {
  std::string out;
  char buffer[160];
  std::snprintf(buffer, sizeof buffer,
                "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%d\" height=\"%d\" viewBox=\"0 0 %d %d\">\n",
                trace.width, trace.height, trace.width, trace.height);
  out += buffer;
  out += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  auto path = [&](const geometry::Polyline& p) {
    std::string d;
    for (std::size_t i = 0; i < p.size(); ++i) {
      std::snprintf(buffer, sizeof buffer, "%s%.2f %.2f", i ? " L" : "M", p[i].x, p[i].y);
      d += buffer;
    }
    return d;
  };
  for (std::size_t i = 0; i < trace.strokes.size(); ++i) {
    const shapes::TracedStroke& s = trace.strokes[i];
    const char* colour = kColours[i % 8];
    std::string d = path(s.outline.outer) + " Z";
    for (const auto& h : s.outline.holes) d += " " + path(h) + " Z";
    out += "<path d=\"" + d + "\" fill=\"" + colour + "\" fill-opacity=\"0.35\" fill-rule=\"evenodd\" stroke=\"" +
           colour + "\" stroke-width=\"0.5\"/>\n";
    if (s.axis.size() >= 2) {
      out += "<path d=\"" + path(s.axis) + "\" fill=\"none\" stroke=\"" + colour + "\" stroke-width=\"1.2\"/>\n";
      std::snprintf(buffer, sizeof buffer, "<circle cx=\"%.2f\" cy=\"%.2f\" r=\"2\" fill=\"%s\"/>\n", s.axis.front().x,
                    s.axis.front().y, colour);
      out += buffer;
      std::snprintf(buffer, sizeof buffer,
                    "<text x=\"%.2f\" y=\"%.2f\" font-size=\"10\" font-family=\"sans-serif\" fill=\"black\">%zu</text>\n",
                    s.axis.front().x + 3, s.axis.front().y - 3, i + 1);
      out += buffer;
    }
  }
  for (const shapes::DecompositionStep& step : trace.steps) {
    for (const geometry::Point& c : step.corners) {
      std::snprintf(buffer, sizeof buffer,
                    "<rect x=\"%.2f\" y=\"%.2f\" width=\"3\" height=\"3\" fill=\"black\"><title>%s</title></rect>\n",
                    c.x - 1.5, c.y - 1.5, shapes::junctionName(step.kind));
      out += buffer;
    }
  }
  out += "</svg>\n";
  return out;
}

// --steps (issue 16, step 5): one picture per stage, as the seed's figures
// show the chain: 1-binary.png (the thresholded ink), 2-contours.svg (the
// potrace contours, holes in blue), 3-corners.svg (every inward corner),
// 4-cuts.svg (the corners each cut joined, by junction type),
// 5-strokes.svg (the decomposed strokes in colour), 6-axes.svg (their
// central axes) and 7-order.svg (axes numbered in writing order, start
// dot, end arrow). The contours and corners are recomputed here with the
// trace's own options; the picture is of the same pixels.
std::string svgPath(const geometry::Polyline& p, bool closed) {
  std::string d;
  char buffer[64];
  for (std::size_t i = 0; i < p.size(); ++i) {
    std::snprintf(buffer, sizeof buffer, "%s%.2f %.2f", i ? " L" : "M", p[i].x, p[i].y);
    d += buffer;
  }
  return closed ? d + " Z" : d;
}

// Text for an SVG element: <, > and & escaped (the steps' `why` has "->").
std::string xmlText(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else out += c;
  }
  return out;
}

std::string svgOpen(int w, int h) {
  char buffer[200];
  std::snprintf(buffer, sizeof buffer,
                "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%d\" height=\"%d\" viewBox=\"0 0 %d %d\">\n"
                "<rect width=\"100%%\" height=\"100%%\" fill=\"white\"/>\n",
                w, h, w, h);
  return buffer;
}

std::string shapeSvg(const shapes::Shape& shape, const char* fill, const char* stroke) {
  std::string d = svgPath(shape.outer, true);
  for (const auto& h : shape.holes) d += " " + svgPath(h, true);
  return "<path d=\"" + d + "\" fill=\"" + fill + "\" fill-rule=\"evenodd\" stroke=\"" + stroke +
         "\" stroke-width=\"0.6\"/>\n";
}

bool writeSteps(const fs::path& dir, const geometry::GreyImage& image, const shapes::TraceOptions& options,
                const shapes::Trace& trace) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  bool ok = true;
  char buffer[240];
  geometry::GreyImage binary(image.width, image.height, 0);
  for (std::size_t i = 0; i < image.pixels.size(); ++i) binary.pixels[i] = image.pixels[i] >= trace.level ? 255 : 0;
  const Diagnostics png = brush::writePng((dir / "1-binary.png").string(), binary);
  printDiagnostics(png);
  ok = ok && !hasErrors(png);

  shapes::VectorizeOptions vo = options.vectorize;
  vo.level = trace.level;
  const shapes::Vectorization v = shapes::vectorize(image, vo);
  std::string contours = svgOpen(trace.width, trace.height), corners = contours;
  for (const shapes::Shape& shape : v.shapes) {
    contours += "<path d=\"" + svgPath(shape.outer, true) + "\" fill=\"#eeeeee\" stroke=\"black\" stroke-width=\"0.8\"/>\n";
    for (const auto& h : shape.holes)
      contours += "<path d=\"" + svgPath(h, true) + "\" fill=\"white\" stroke=\"#1f5fbf\" stroke-width=\"0.8\"/>\n";
    corners += shapeSvg(shape, "#eeeeee", "black");
    for (const shapes::InwardCorner& c : shapes::inwardCorners(shape, shapes::strokeThickness(shape), options.decompose)) {
      std::snprintf(buffer, sizeof buffer,
                    "<circle cx=\"%.2f\" cy=\"%.2f\" r=\"2\" fill=\"#e41a1c\"><title>turn %.0f deg</title></circle>\n",
                    c.at.x, c.at.y, c.turn);
      corners += buffer;
    }
  }
  ok = writeOutput(dir / "2-contours.svg", contours + "</svg>\n") && ok;
  ok = writeOutput(dir / "3-corners.svg", corners + "</svg>\n") && ok;

  std::string cuts = svgOpen(trace.width, trace.height);
  for (const shapes::Shape& shape : v.shapes) cuts += shapeSvg(shape, "#eeeeee", "black");
  for (const shapes::DecompositionStep& step : trace.steps) {
    if (step.kind == shapes::JunctionKind::None || step.corners.empty()) continue;
    geometry::Polyline ring = step.corners;
    cuts += "<path d=\"" + svgPath(ring, ring.size() > 2) +
            "\" fill=\"none\" stroke=\"#e41a1c\" stroke-width=\"1\" stroke-dasharray=\"3 2\"><title>" +
            shapes::junctionName(step.kind) + ": " + xmlText(step.why) + "</title></path>\n";
    for (const geometry::Point& c : step.corners) {
      std::snprintf(buffer, sizeof buffer, "<rect x=\"%.2f\" y=\"%.2f\" width=\"4\" height=\"4\" fill=\"black\"/>\n",
                    c.x - 2, c.y - 2);
      cuts += buffer;
    }
    std::snprintf(buffer, sizeof buffer,
                  "<text x=\"%.2f\" y=\"%.2f\" font-size=\"10\" font-family=\"sans-serif\" fill=\"#e41a1c\">%s</text>\n",
                  step.corners.front().x + 4, step.corners.front().y - 4, shapes::junctionName(step.kind));
    cuts += buffer;
  }
  ok = writeOutput(dir / "4-cuts.svg", cuts + "</svg>\n") && ok;

  std::string strokes = svgOpen(trace.width, trace.height), axes = strokes, order = strokes;
  order += "<defs><marker id=\"arrow\" viewBox=\"0 0 10 10\" refX=\"8\" refY=\"5\" markerWidth=\"5\" "
           "markerHeight=\"5\" orient=\"auto\"><path d=\"M0 0 L10 5 L0 10 Z\"/></marker></defs>\n";
  for (std::size_t i = 0; i < trace.strokes.size(); ++i) {
    const shapes::TracedStroke& s = trace.strokes[i];
    const char* colour = kColours[i % 8];
    strokes += shapeSvg(s.outline, colour, "black");
    axes += shapeSvg(s.outline, "#e6e6e6", "#bbbbbb");
    order += shapeSvg(s.outline, "#f2f2f2", "#dddddd");
    if (s.axis.size() < 2) continue;
    axes += "<path d=\"" + svgPath(s.axis, false) + "\" fill=\"none\" stroke=\"" + colour +
            "\" stroke-width=\"1.5\"/>\n";
    order += "<path d=\"" + svgPath(s.axis, false) + "\" fill=\"none\" stroke=\"" + colour +
             "\" stroke-width=\"1.5\" marker-end=\"url(#arrow)\"/>\n";
    std::snprintf(buffer, sizeof buffer,
                  "<circle cx=\"%.2f\" cy=\"%.2f\" r=\"2.5\" fill=\"%s\"/>\n<text x=\"%.2f\" y=\"%.2f\" "
                  "font-size=\"11\" font-family=\"sans-serif\" fill=\"black\">%zu</text>\n",
                  s.axis.front().x, s.axis.front().y, colour, s.axis.front().x + 3, s.axis.front().y - 3, i + 1);
    order += buffer;
  }
  ok = writeOutput(dir / "5-strokes.svg", strokes + "</svg>\n") && ok;
  ok = writeOutput(dir / "6-axes.svg", axes + "</svg>\n") && ok;
  ok = writeOutput(dir / "7-order.svg", order + "</svg>\n") && ok;
  return ok;
}

bool isImageName(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".pgm";
}

int runTrace(const TraceArgs& a) {
  std::vector<fs::path> files;
  std::error_code ec;
  if (fs::is_directory(a.input, ec)) {
    for (const auto& entry : fs::directory_iterator(a.input, ec))
      if (entry.is_regular_file() && isImageName(entry.path())) files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    if (files.empty()) {
      std::cerr << "bifa: error: no .png, .jpg, .jpeg or .pgm file in " << a.input << "\n";
      return 1;
    }
  } else {
    files.push_back(a.input);
  }
  shapes::TraceOptions options;
  options.vectorize.level = a.level;
  options.vectorize.minSpeckArea = a.minSpeck;

  std::vector<engine::CharacterTraces> characters;
  bool failed = false;
  for (const fs::path& file : files) {
    const std::string id = file.stem().string();
    geometry::GreyImage image;
    const Diagnostics read = brush::readImage(file.string(), image);
    printDiagnostics(read, true, id);
    if (hasErrors(read)) {
      failed = true;
      continue;
    }
    const shapes::Trace trace = shapes::traceImage(image, options);
    printDiagnostics(trace.diagnostics, true, id);
    if (!trace.ok()) {
      failed = true;
      continue;
    }
    if (a.explain) {
      for (const shapes::DecompositionStep& step : trace.steps)
        std::cerr << "bifa: " << id << ": depth " << step.depth << " " << shapes::junctionName(step.kind) << ": "
                  << step.why << "\n";
    }
    if (!a.svg.empty()) {
      const bool toDir = files.size() > 1 || fs::is_directory(a.svg, ec);
      const fs::path target = toDir ? fs::path(a.svg) / (id + ".svg") : fs::path(a.svg);
      if (toDir) fs::create_directories(a.svg, ec);
      if (!writeOutput(target, overlaySvg(trace))) failed = true;
    }
    if (!a.steps.empty()) {
      const fs::path target = files.size() > 1 ? fs::path(a.steps) / id : fs::path(a.steps);
      if (!writeSteps(target, image, options, trace)) failed = true;
    }
    // bifa-traces/1 is written in the 400 frame: the image's longer side
    // maps to 400 (engine/traces_io.h).
    const double scale = 400.0 / double(std::max(trace.width, trace.height));
    engine::CharacterTraces out;
    out.id = id;
    int dropped = 0;
    for (const shapes::TracedStroke& s : trace.strokes) {
      if (s.axis.size() < 2) {
        ++dropped;
        continue;
      }
      engine::Trajectory t;
      for (const geometry::Point& p : s.axis) t.points.push_back(p * scale);
      // The decomposed stroke's shape rides along (the traces' "outline"):
      // what `bifa stylize --library` takes as a sample.
      t.outline.push_back(s.outline.outer);
      for (const geometry::Polyline& hole : s.outline.holes) t.outline.push_back(hole);
      for (geometry::Polyline& poly : t.outline)
        for (geometry::Point& p : poly) p *= scale;
      out.strokes.push_back(std::move(t));
    }
    if (dropped > 0)
      std::cerr << "bifa: " << id << ": warning: " << dropped << " blob(s) with no axis left out [trace.no-axis]\n";
    std::cerr << "bifa: " << id << ": " << out.strokes.size() << " strokes (threshold " << trace.level << ")\n";
    characters.push_back(std::move(out));
  }
  const std::string text = engine::writeTraces(characters);
  if (a.output.empty() || a.output == "-") {
    std::cout << text;
  } else if (!writeOutput(a.output, text)) {
    return 1;
  }
  return failed ? 1 : 0;
}


// ---- bifa eval trace ------------------------------------------------------
// The corpus end of the measurement (issue 16, "Measured on real data"):
// render a split's characters from the Kai font, trace the pixels, and
// score against hanzi-writer-data with shapes/trace_eval.h. The corpus picks
// and scores the characters; the tracer gets the pixels alone.

struct EvalTraceArgs {
  std::string split = "test";
  int size = 256;
  int limit = 0;      // 0: all; else the first N of the split (by code point)
  int every = 1;      // every k-th character of the split
  bool degrade = false;
  shapes::DegradeOptions degradeOptions;
  bool zhangSuen = true;
  std::string list;    // --list: one line per clean character (for diagnosis on TRAIN)
  std::string glyphs;  // --glyphs: the rendered PNG of every character whose count is wrong
};

// The corpus's 400 frame in the glyph image: Font::renderGlyph centres the
// em box (emFill of the side) and hanzi-writer-data's frame is that em box.
// One fixed map for every character (checked by TraceKai.TheCorpusFrameLiesOnTheGlyph).
struct GlyphFrame {
  double origin = 0.0;  // px of the 400 frame's (0, 0)
  double scale = 1.0;   // px per 400-frame unit
  geometry::Point toPixels(geometry::Point p) const { return {origin + scale * p.x, origin + scale * p.y}; }
  geometry::Point toFrame(geometry::Point p) const { return {(p.x - origin) / scale, (p.y - origin) / scale}; }
};
GlyphFrame glyphFrame(int size, double emFill = 0.95) {
  const double em = double(std::lround(size * emFill));
  return {0.5 * (size - em), em / 400.0};
}

struct EvalRun {
  shapes::TraceEvaluation figures;
  shapes::CharacterTraceScore last;  // the score of the character scored last
  std::vector<engine::LabelledCharacter> tracedPhase1, medianPhase1;  // matched strokes only
  std::vector<double> times;
  std::vector<double> work;   // Trace::decomposeWork per character
  std::vector<double> pairs;  // Trace::thinPairs per character
};

void scoreOne(const corpus::CorpusCharacter& character, const geometry::GreyImage& image, const GlyphFrame& frame,
              const shapes::DegradeOptions* degrade, bool zhangSuen, EvalRun& run) {
  const auto start = std::chrono::steady_clock::now();
  const shapes::Trace trace = shapes::traceImage(image);  // the pixels only
  run.times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  run.work.push_back(trace.decomposeWork);
  run.pairs.push_back(trace.thinPairs);
  // The reference in the image's frame (for a degraded scan, rotated as the
  // scan was, so the scoring undoes the rotation).
  auto place = [&](geometry::Point p) {
    const geometry::Point q = frame.toPixels(p);
    return degrade ? shapes::degradedPoint(q, image.width, image.height, *degrade) : q;
  };
  std::vector<shapes::ReferenceStroke> reference;
  for (const corpus::CorpusStroke& s : character.strokes) {
    shapes::ReferenceStroke r;
    for (const geometry::Point& p : s.median) r.median.push_back(place(p));
    r.outline = corpus::outlinePolygons(s, 400.0);
    for (auto& polygon : r.outline)
      for (auto& p : polygon) p = place(p);
    reference.push_back(std::move(r));
  }
  shapes::TraceScoreOptions so;
  so.morphologicalBaseline = zhangSuen;
  const shapes::CharacterTraceScore score = shapes::scoreTrace(trace.strokes, reference, image.width, image.height, so);
  run.figures.add(score);
  run.last = score;

  // Phase 1 on the traced axes (back in the clean 400 frame), labelled with
  // the matched reference strokes' cnchar names; beside it, the same
  // reference strokes' medians, the baseline in the same run.
  if (!character.labelled()) return;
  engine::LabelledCharacter traced, medians;
  traced.text = medians.text = character.text;
  traced.key = medians.key = character.codePoint;
  traced.traces.id = medians.traces.id = character.text;
  shapes::DegradeOptions undo;
  if (degrade) undo.rotationDegrees = -degrade->rotationDegrees;
  for (std::size_t t = 0; t < trace.strokes.size(); ++t) {
    const int r = score.referenceOf[t];
    if (r < 0 || trace.strokes[t].axis.size() < 2) continue;
    engine::Trajectory a, m;
    for (const geometry::Point& p : trace.strokes[t].axis)
      a.points.push_back(frame.toFrame(degrade ? shapes::degradedPoint(p, image.width, image.height, undo) : p));
    m.points = character.strokes[std::size_t(r)].median;
    traced.traces.strokes.push_back(std::move(a));
    medians.traces.strokes.push_back(std::move(m));
    traced.labels.push_back(*character.strokes[std::size_t(r)].type);
    medians.labels.push_back(*character.strokes[std::size_t(r)].type);
  }
  if (traced.labels.empty()) return;
  run.tracedPhase1.push_back(std::move(traced));
  run.medianPhase1.push_back(std::move(medians));
}

void printRun(const char* title, const EvalRun& run, const engine::Analyzer& analyzer) {
  const shapes::TraceEvaluation& e = run.figures;
  std::printf("%s: %ld characters\n", title, e.characters);
  std::printf("  stroke count equal to the reference: %.1f%% (%ld; fewer %ld, more %ld); traced - reference:",
              100.0 * e.countShare(), e.equal, e.fewer, e.more);
  for (const auto& [d, n] : e.countError) std::printf(" %+d:%ld", d, n);
  std::printf("\n  mean Chamfer, traced axis to reference median: %.2f px over %ld matched strokes\n", e.meanChamfer(),
              e.pairs);
  if (e.zhangSuenPairs)
    std::printf("  mean point-set Chamfer to the median over %ld strokes: Zhang-Suen skeleton of the stroke %.2f px, "
                "its contour-pair axis %.2f px\n",
                e.zhangSuenPairs, e.meanZhangSuen(), e.meanAxisPoints());
  std::printf("  mean outline IoU, decomposed stroke to reference stroke: %.3f\n", e.meanIou());
  std::printf("  writing order: %.1f%% of the %ld characters with the right count (%ld); pairs in order %.1f%% of %ld\n",
              100.0 * e.orderShare(), e.equal, e.inOrder, 100.0 * e.pairOrderShare(), e.orderPairs);
  const engine::Phase1Evaluation traced = engine::evaluatePhase1(analyzer, run.tracedPhase1);
  const engine::Phase1Evaluation medians = engine::evaluatePhase1(analyzer, run.medianPhase1);
  std::printf("  phase 1 on traced axes: %.2f%% (%ld/%ld) of matched labelled strokes; on their reference medians "
              "%.2f%% (%ld/%ld)\n",
              100.0 * traced.accuracy(), traced.right, traced.total, 100.0 * medians.accuracy(), medians.right,
              medians.total);
  const auto printWork = [](const char* what, std::vector<double> v, const char* unit, const char* limit,
                            double limitValue, const char* per) {
    std::sort(v.begin(), v.end());
    if (!v.empty())
      std::printf("  %s per character: median %.3g, max %.3g %s (%s %.3g%s)\n", what, v[v.size() / 2], v.back(), unit,
                  limit, limitValue, per);
  };
  printWork("decomposition work", run.work, "contour samples", "DecomposeOptions::maxWork",
            shapes::DecomposeOptions{}.maxWork, "");
  printWork("thinning work", run.pairs, "pairs scored", "ThinOptions::maxPairs", shapes::ThinOptions{}.maxPairs,
            " a stroke");
  std::vector<double> t = run.times;
  std::sort(t.begin(), t.end());
  if (!t.empty())
    std::printf("  traceImage per character: median %.2f ms, p95 %.2f ms (this machine, shared)\n",
                1000.0 * t[t.size() / 2], 1000.0 * t[std::min(t.size() - 1, t.size() * 95 / 100)]);
}

int runEvalTrace(const Context& ctx, const EvalTraceArgs& a) {
  if (a.split != "test" && a.split != "train") {
    std::cerr << "bifa: error: --split must be train or test\n";
    return 2;
  }
  if (a.size < 32 || a.size > 2048) {
    std::cerr << "bifa: error: --size must be 32..2048\n";
    return 2;
  }
  corpus::CorpusOptions co;
  co.split = a.split == "test" ? corpus::Split::Test : corpus::Split::Train;
  corpus::CorpusLoad load = corpus::loadCorpus(ctx.dataDir, co);
  printDiagnostics(load.diagnostics, true);
  if (!load.ok()) return 1;
  auto font = brush::openKaiFont("gkai00mp");
  if (!font) {
    std::cerr << "bifa: error: no Kai font installed (fonts-arphic-gkai00mp)\n";
    return 1;
  }
  const GlyphFrame frame = glyphFrame(a.size);
  brush::GlyphOptions glyph;
  glyph.size = a.size;
  const engine::Analyzer analyzer = makeAnalyzer();
  EvalRun clean, degraded;
  long used = 0;
  std::FILE* list = nullptr;
  if (!a.list.empty()) {
    list = std::fopen(a.list.c_str(), "w");
    if (!list) {
      std::cerr << "bifa: error: cannot write " << a.list << "\n";
      return 1;
    }
    std::fprintf(list, "# code point, character, traced strokes, reference strokes, in order\n");
  }
  if (!a.glyphs.empty()) fs::create_directories(a.glyphs);
  for (std::size_t i = 0; i < load.characters.size(); i += std::size_t(std::max(a.every, 1))) {
    if (a.limit > 0 && used >= a.limit) break;
    const corpus::CorpusCharacter& character = load.characters[i];
    geometry::GreyImage image;
    if (!font->renderGlyph(character.codePoint, image, glyph).empty()) continue;
    ++used;
    scoreOne(character, image, frame, nullptr, a.zhangSuen, clean);
    if (list)
      std::fprintf(list, "U+%04X\t%s\t%d\t%d\t%d\n", unsigned(character.codePoint), character.text.c_str(),
                   clean.last.traced, clean.last.reference, clean.last.inOrder ? 1 : 0);
    if (!a.glyphs.empty() && clean.last.traced != clean.last.reference) {
      char name[32];
      std::snprintf(name, sizeof name, "U+%04X.png", unsigned(character.codePoint));
      printDiagnostics(brush::writePng((fs::path(a.glyphs) / name).string(), image), false);
    }
    if (a.degrade) {
      shapes::DegradeOptions d = a.degradeOptions;
      d.seed = a.degradeOptions.seed * 1000003u + character.codePoint;  // per character, reproducible
      scoreOne(character, shapes::degradeScan(image, d), frame, &d, a.zhangSuen, degraded);
    }
  }
  if (list) std::fclose(list);
  if (used == 0) {
    std::cerr << "bifa: error: no character rendered\n";
    return 1;
  }
  std::printf("bifa eval trace: %s split%s, Kai glyphs at %d px\n", a.split.c_str(),
              a.every > 1 ? (", every " + std::to_string(a.every) + "th character").c_str() : "", a.size);
  printRun("clean glyphs", clean, analyzer);
  if (a.degrade) {
    const shapes::DegradeOptions& d = a.degradeOptions;
    char title[200];
    std::snprintf(title, sizeof title,
                  "degraded scans (rotation %.1f deg, blur sigma %.1f px, noise sigma %.0f, JPEG-like quality %d, "
                  "seed %llu)",
                  d.rotationDegrees, d.blurSigma, d.noiseSigma, d.jpegQuality, (unsigned long long)d.seed);
    printRun(title, degraded, analyzer);
  }
  return 0;
}

}  // namespace

void addTraceCommands(CLI::App& app, Context& ctx) {
  auto ta = std::make_shared<TraceArgs>();
  auto* trace = app.add_subcommand("trace", "trace a copybook scan into strokes (bifa-traces/1): threshold, potrace, "
                                            "decompose, thin, order (seed 001 stage A)");
  trace->add_option("input", ta->input, "a PNG, JPEG or PGM image, or a folder of them (one character each)")->required();
  trace->add_option("-o,--output", ta->output, "traces.json to write (default: standard output)");
  trace->add_option("--level", ta->level, "ink threshold 1..255 (default -1: Otsu)")->capture_default_str();
  trace->add_option("--min-speck", ta->minSpeck, "ink specks and holes under this many px are removed")
      ->capture_default_str();
  trace->add_flag("--explain", ta->explain, "print why the decomposition cut where it did");
  trace->add_option("--svg", ta->svg,
                    "overlay.svg: strokes in colour, axes, order and cut corners (a folder for a folder of images)");
  trace->add_option("--steps", ta->steps,
                    "DIR: one picture per stage (binary image, contours, inward corners, cuts, strokes, axes, "
                    "order); a folder per image for a folder of images");
  trace->callback([&ctx, ta] { ctx.exitCode = runTrace(*ta); });

  CLI::App* eval = evalCommand(app);
  auto ea = std::make_shared<EvalTraceArgs>();
  auto* et = eval->add_subcommand("trace", "trace Kai glyphs of a split and score them against hanzi-writer-data "
                                           "(stroke count, Chamfer, outline IoU, order, phase 1)");
  et->add_option("--split", ea->split, "test or train")->capture_default_str();
  et->add_option("--size", ea->size, "glyph side, px")->capture_default_str();
  et->add_option("--limit", ea->limit, "at most this many characters (0: all)")->capture_default_str();
  et->add_option("--every", ea->every, "every k-th character of the split")->capture_default_str();
  et->add_flag("!--no-zhang-suen", ea->zhangSuen, "leave out the Zhang-Suen baseline");
  et->add_option("--list", ea->list, "write one line per clean character: code point, character, traced and reference "
                                     "counts, in order (tune on TRAIN)");
  et->add_option("--glyphs", ea->glyphs, "write the rendered glyph of every character whose count is wrong, "
                                         "<DIR>/U+XXXX.png");
  et->add_flag("--degrade", ea->degrade, "also score degraded scans of the same glyphs");
  et->add_option("--rotate", ea->degradeOptions.rotationDegrees, "degrade: rotation, degrees")->capture_default_str();
  et->add_option("--blur", ea->degradeOptions.blurSigma, "degrade: Gaussian blur sigma, px")->capture_default_str();
  et->add_option("--noise", ea->degradeOptions.noiseSigma, "degrade: noise sigma, grey levels")->capture_default_str();
  et->add_option("--jpeg-quality", ea->degradeOptions.jpegQuality, "degrade: JPEG-like quality 1..100 (0: none)")
      ->capture_default_str();
  et->add_option("--seed", ea->degradeOptions.seed, "degrade: noise seed")->capture_default_str();
  et->callback([&ctx, ea] { ctx.exitCode = runEvalTrace(ctx, *ea); });
}

}  // namespace bifa::cli
