// bifa interpolate: in-between strokes and characters by curve
// correspondence and stroke transfer (seed 001 §6.4, §3.5, §3.7; issue 17).
// See docs/shapes.md#bifa-interpolate.
#include "commands.h"
#include "support.h"

#include "bifa/brush/gif.h"
#include "bifa/brush/image_io.h"
#include "bifa/brush/svg.h"
#include "bifa/geometry/raster.h"
#include "bifa/shapes/interpolate.h"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <numbers>
#include <optional>

namespace bifa::cli {
namespace {

// The animated preview: frames from a to b when --frames is not given, and
// each frame's time on screen (the round trip of 46 frames takes 3.7 s).
constexpr int kGifFrames = 24;
constexpr int kGifDelayCs = 8;

struct InterpolateArgs {
  std::string a, b;
  double t = 0.5;
  int frames = 0;
  std::string output;
};

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// "永" (every stroke) or "永:2" (stroke 2, 1-based), looked up in the corpus.
// The outline and median of each stroke are a sample and its axis; nothing
// else of the character reaches the shapes library.
std::optional<std::vector<shapes::SampleStroke>> loadStrokes(const Context& ctx, const std::string& spec) {
  std::string text = spec;
  int stroke = 0;
  if (const auto colon = spec.rfind(':'); colon != std::string::npos && colon + 1 < spec.size()) {
    text = spec.substr(0, colon);
    try {
      std::size_t used = 0;
      stroke = std::stoi(spec.substr(colon + 1), &used);
      if (used != spec.size() - colon - 1 || stroke < 1) throw std::invalid_argument("stroke");
    } catch (const std::exception&) {
      std::cerr << "bifa: error: '" << spec << "': a stroke is CHAR:N with N >= 1\n";
      return std::nullopt;
    }
  }
  const corpus::CharacterLoad load = corpus::loadCharacter(ctx.dataDir, text);
  printDiagnostics(load.diagnostics, true, text);
  if (!load.character) return std::nullopt;
  const auto& strokes = load.character->strokes;
  if (stroke > int(strokes.size())) {
    std::cerr << "bifa: error: " << text << " has " << strokes.size() << " strokes, not " << stroke << "\n";
    return std::nullopt;
  }
  std::vector<shapes::SampleStroke> out;
  for (int i = 0; i < int(strokes.size()); ++i) {
    if (stroke && i != stroke - 1) continue;
    Diagnostics ds;
    std::vector<geometry::Polyline> polys = corpus::outlinePolygons(strokes[std::size_t(i)], 400, &ds);
    printDiagnostics(ds, true, text);
    if (polys.empty()) {
      std::cerr << "bifa: error: " << text << ": stroke " << i + 1 << " has no outline\n";
      return std::nullopt;
    }
    // A stroke outline is one contour; keep the largest if the path has more.
    std::size_t best = 0;
    for (std::size_t p = 1; p < polys.size(); ++p)
      if (polys[p].size() > polys[best].size()) best = p;
    out.push_back({polys[best], strokes[std::size_t(i)].median});
  }
  return out;
}

// Issue 17's corner measure on one pair of axes: the sharpest turn (window
// 5% of the pair's mean length) of both ends and of the halfway curve by
// correspondence and naively. Kept = within 10° of the ends' mean.
void printCorners(int index, const geometry::Polyline& a, const geometry::Polyline& b) {
  const double window = 0.05 * 0.5 * (geometry::length(a) + geometry::length(b));
  const double deg = 180 / std::numbers::pi;
  const double ends = 0.5 * (shapes::sharpestTurn(a, window).angle + shapes::sharpestTurn(b, window).angle);
  const shapes::Interpolation corr = shapes::interpolateCurves(a, b, 0.5);
  const shapes::Interpolation naive = shapes::interpolateCurvesNaive(a, b, 0.5);
  if (!corr.ok() || !naive.ok()) return;
  const double c = shapes::sharpestTurn(corr.curve, window).angle, n = shapes::sharpestTurn(naive.curve, window).angle;
  auto verdict = [&](double v) { return std::abs(v - ends) <= 10 / deg ? "kept" : "rounded"; };
  std::printf("%6d %10.1f %16.1f %-8s %10.1f %-8s\n", index + 1, ends * deg, c * deg, verdict(c), n * deg, verdict(n));
}

int runInterpolate(const Context& ctx, const InterpolateArgs& o) {
  if (!(o.t >= 0 && o.t <= 1)) {
    std::cerr << "bifa: error: --t must lie in [0, 1]\n";
    return 2;
  }
  if (o.frames == 1 || o.frames < 0 || o.frames > 100) {
    std::cerr << "bifa: error: --frames must be 2..100\n";
    return 2;
  }
  const bool svg = endsWith(o.output, ".svg"), gif = endsWith(o.output, ".gif");
  if (!svg && !gif && !endsWith(o.output, ".png")) {
    std::cerr << "bifa: error: -o must end in .svg, .png or .gif\n";
    return 2;
  }
  const auto a = loadStrokes(ctx, o.a);
  const auto b = a ? loadStrokes(ctx, o.b) : std::nullopt;
  if (!a || !b) return 1;
  if (a->size() != b->size()) {
    std::cerr << "bifa: error: " << o.a << " has " << a->size() << " strokes and " << o.b << " " << b->size()
              << "; interpolation needs the same count\n";
    return 1;
  }
  // A GIF is an animation: --frames N of them (24 when not given).
  const int frames = gif && o.frames == 0 ? kGifFrames : o.frames;
  std::vector<double> ts;
  if (frames >= 2)
    for (int f = 0; f < frames; ++f) ts.push_back(double(f) / (frames - 1));
  else
    ts.push_back(o.t);

  std::printf("%6s %10s %16s %-8s %10s %-8s\n", "stroke", "ends (°)", "halfway corr.", "", "naive", "");
  for (std::size_t s = 0; s < a->size(); ++s) printCorners(int(s), (*a)[s].axis, (*b)[s].axis);

  const int size = 400;
  const int width = gif ? size : size * int(ts.size());
  brush::SvgWriter doc(width, size);
  geometry::GreyImage image(width, size);
  std::vector<geometry::GreyImage> animation;
  bool failed = false;
  for (std::size_t f = 0; f < ts.size(); ++f) {
    std::vector<geometry::Polyline> outlines;
    brush::CharacterMeta meta;
    meta.id = "t=" + std::to_string(ts[f]).substr(0, 5);
    doc.setOffset({double(f) * size, 0.0});
    doc.beginCharacter(meta);
    for (std::size_t s = 0; s < a->size(); ++s) {
      const shapes::StrokeInterpolation in = shapes::interpolateStrokes((*a)[s], (*b)[s], ts[f]);
      printDiagnostics(in.diagnostics, true, "stroke " + std::to_string(s + 1));
      if (!in.ok()) {
        failed = true;
        continue;
      }
      brush::StrokeMeta sm;
      sm.index = int(s);
      doc.stroke(sm, {in.outline});
      geometry::Polyline shifted = in.outline;
      if (!gif)
        for (auto& p : shifted) p.x += double(f) * size;
      outlines.push_back(std::move(shifted));
    }
    doc.endCharacter();
    if (gif) {
      animation.emplace_back(size, size);
      geometry::fillPolygons(animation.back(), outlines);
    } else {
      geometry::fillPolygons(image, outlines);
    }
  }
  if (svg) return writeOutput(o.output, doc.document()) && !failed ? 0 : 1;
  if (gif) {
    // There and back (a..b..a), so the loop has no jump.
    for (std::size_t f = animation.size() - 1; f-- > 1;) animation.push_back(animation[f]);
    const Diagnostics ds = brush::writeGif(o.output, animation, {kGifDelayCs, true});
    printDiagnostics(ds);
    if (hasErrors(ds)) return 1;
    std::cerr << "bifa: wrote " << o.output << " (" << animation.size() << " frames of " << size << "x" << size
              << ", looping a to b and back)\n";
    return failed ? 1 : 0;
  }
  const Diagnostics ds = brush::writePng(o.output, image);
  printDiagnostics(ds);
  if (hasErrors(ds)) return 1;
  std::cerr << "bifa: wrote " << o.output << " (" << image.width << "x" << image.height << ")\n";
  return failed ? 1 : 0;
}

}  // namespace

void addShapesCommands(CLI::App& app, Context& ctx) {
  auto o = std::make_shared<InterpolateArgs>();
  auto* cmd = app.add_subcommand(
      "interpolate", "in-between strokes or characters by curve correspondence and stroke transfer (seed 001 §6.4)");
  cmd->add_option("a", o->a, "the first: a character (looked up in the corpus) or CHAR:N for its stroke N")->required();
  cmd->add_option("b", o->b, "the second, with the same stroke count")->required();
  cmd->add_option("--t", o->t, "where between a (0) and b (1)")->capture_default_str();
  cmd->add_option("--frames", o->frames,
                  "N frames from a to b (2..100), instead of --t: side by side in .svg and .png, animated in .gif "
                  "(default 24 there)");
  cmd->add_option("-o,--output", o->output, "out.svg, out.png or out.gif (an animation from a to b and back)")
      ->required();
  cmd->callback([o, &ctx] { ctx.exitCode = runInterpolate(ctx, *o); });
}

}  // namespace bifa::cli
