// bifa trace: a copybook scan becomes traced strokes (seed 001 §2.3 stage
// A; issue 16). See docs/tracing.md. The tracer sees only the pixels.
#include "commands.h"
#include "support.h"

#include "bifa/brush/image_io.h"
#include "bifa/engine/traces_io.h"
#include "bifa/shapes/trace.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <iostream>

namespace bifa::cli {
namespace {

namespace fs = std::filesystem;

struct TraceArgs {
  std::string input;
  std::string output;
  std::string svg;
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
  trace->callback([&ctx, ta] { ctx.exitCode = runTrace(*ta); });
}

}  // namespace bifa::cli
