// bifa stylize | eval stylize: seed 001's data-driven stylizer, the
// rule-free baseline (§2.3 stage B, §3.6, §3.7; issue 17). See
// docs/shapes.md "The data-driven stylizer".
#include "commands.h"
#include "support.h"

#include "bifa/brush/image_io.h"
#include "bifa/brush/layout.h"
#include "bifa/brush/svg.h"
#include "bifa/engine/traces_io.h"
#include "bifa/pipeline/fidelity.h"
#include "bifa/pipeline/pipeline.h"
#include "bifa/shapes/stylize.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <cmath>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>

namespace bifa::cli {
namespace {

namespace fs = std::filesystem;
using geometry::GreyImage;
using Clock = std::chrono::steady_clock;

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// A corpus character as a library character: each stroke's outline (one
// polygon; a stroke whose outline is several stays out of the samples, see
// buildLibrary) and its median as the axis.
shapes::LibraryCharacter libraryCharacter(const corpus::CorpusCharacter& ch) {
  shapes::LibraryCharacter out;
  out.label = ch.text;
  for (const corpus::CorpusStroke& s : ch.strokes) {
    const std::vector<geometry::Polyline> polys = corpus::outlinePolygons(s, 400.0);
    out.strokes.push_back({polys.size() == 1 ? polys[0] : geometry::Polyline{}, s.median});
  }
  return out;
}

// `size` of the n characters, evenly spread: floor((2j+1)·n / 2k), j < k.
template <class T>
std::vector<const T*> spread(const std::vector<T>& all, int size) {
  std::vector<const T*> out;
  const std::size_t n = all.size(), k = size <= 0 ? n : std::min(n, std::size_t(size));
  for (std::size_t j = 0; j < k; ++j) out.push_back(&all[size <= 0 ? j : (2 * j + 1) * n / (2 * k)]);
  return out;
}

struct LibrarySpec {
  std::string name = "corpus:train";
  int size = 0;  // corpus:train only: this many TRAIN characters, evenly spread (0: all)
};

// The library: "corpus:train" (TRAIN characters of hanzi-writer-data, never
// TEST), or a style pack with samples (each sample a one-stroke character).
// `only`, when set, is the TRAIN characters to take instead of all of them
// (eval on TRAIN keeps the scored ones out of the library).
std::optional<shapes::StylizeLibrary> loadLibrary(const Context& ctx, const LibrarySpec& spec, int& exitCode,
                                                  const std::vector<const corpus::CorpusCharacter*>* only = nullptr) {
  std::vector<shapes::LibraryCharacter> chars;
  if (spec.name == "corpus:train") {
    std::vector<corpus::CorpusCharacter> train;
    if (!only) {
      corpus::CorpusOptions co;
      co.split = corpus::Split::Train;  // the library never holds a TEST character
      corpus::CorpusLoad load = corpus::loadCorpus(ctx.dataDir, co);
      printDiagnostics(load.diagnostics);
      train = std::move(load.characters);
      for (const corpus::CorpusCharacter* ch : spread(train, spec.size)) chars.push_back(libraryCharacter(*ch));
    } else {
      for (const corpus::CorpusCharacter* const* ch : spread(*only, spec.size)) chars.push_back(libraryCharacter(**ch));
    }
    if (chars.empty()) {
      std::cerr << "bifa: error: no TRAIN characters in " << ctx.dataDir.string() << " (run scripts/setup)\n";
      exitCode = 1;
      return std::nullopt;
    }
  } else if (endsWith(spec.name, ".json")) {
    // A traces file whose strokes carry outlines (bifa trace writes them):
    // each character is a library character, each outline a sample on its
    // stroke's points. A stroke with no outline, or one of several polygons,
    // stays in its character's graph and is never transferred.
    const engine::TracesLoad load = engine::readTraces(spec.name);
    printDiagnostics(load.diagnostics, true);
    if (!load.ok()) {
      exitCode = 1;
      return std::nullopt;
    }
    std::size_t outlines = 0;
    for (const engine::CharacterTraces& t : load.document.characters) {
      shapes::LibraryCharacter ch;
      ch.label = t.id;
      for (const engine::Trajectory& s : t.strokes) {
        ch.strokes.push_back({s.outline.size() == 1 ? s.outline[0] : geometry::Polyline{}, s.points});
        outlines += s.outline.size() == 1;
      }
      chars.push_back(std::move(ch));
    }
    if (outlines == 0) {
      std::cerr << "bifa: error: " << spec.name
                << ": no stroke has a one-polygon \"outline\" to stylize with (bifa trace writes them)\n";
      exitCode = 1;
      return std::nullopt;
    }
  } else {
    pipeline::StyleLoad load = pipeline::loadStyle(spec.name, ctx.stylesDir);
    printDiagnostics(load.diagnostics, true);
    if (!load.style) {
      std::cerr << "bifa: error: --library must be corpus:train, a traces file with outlines or a style pack with samples (got '" << spec.name
                << "')\n";
      const bool notFound = std::any_of(load.diagnostics.begin(), load.diagnostics.end(),
                                        [](const Diagnostic& d) { return d.code == "pack.not-found"; });
      exitCode = notFound ? 2 : 1;
      return std::nullopt;
    }
    for (const auto& [code, samples] : load.style->samples)
      for (std::size_t k = 0; k < samples.size(); ++k) chars.push_back({code + " s" + std::to_string(k + 1), {samples[k]}});
    if (chars.empty()) {
      std::cerr << "bifa: error: the pack '" << spec.name << "' has no sample strokes to stylize with\n";
      exitCode = 1;
      return std::nullopt;
    }
  }
  shapes::LibraryBuild build = shapes::buildLibrary(chars);
  printDiagnostics(build.diagnostics, true);
  return std::move(build.library);
}

std::vector<geometry::Polyline> curvesOf(const engine::CharacterTraces& t) {
  std::vector<geometry::Polyline> out;
  for (const engine::Trajectory& s : t.strokes) out.push_back(s.points);
  return out;
}

std::vector<pipeline::Outline> outlinesOf(const shapes::Stylized& s) {
  std::vector<pipeline::Outline> out;
  for (const shapes::StylizedStroke& k : s.strokes) out.push_back(k.outline);
  return out;
}

// What each stroke was drawn with, for the report and the SVG.
std::string drawnWith(const shapes::StylizeLibrary& lib, const shapes::StylizedStroke& s) {
  if (s.fallback) return "round pen (fallback)";
  if (s.entry < 0) return "nothing (degenerate)";
  const shapes::LibraryEntry& e = lib.entries[std::size_t(s.entry)];
  std::ostringstream o;
  o << lib.labels[std::size_t(e.character)] << ":" << e.stroke + 1;
  if (s.promoted) o << " (promoted)";
  return o.str();
}

std::string safeName(const std::string& id, std::size_t index) {
  std::string out;
  for (unsigned char c : id) out += (c == '/' || c == '\\' || c == ':' || c < 0x20) ? '_' : char(c);
  if (out.empty() || out == "." || out == "..") out = "char" + std::to_string(index + 1);
  return out;
}

void drawSvg(brush::SvgWriter& doc, const shapes::StylizeLibrary& lib, const shapes::Stylized& s,
             const engine::CharacterTraces& t, int size) {
  brush::CharacterMeta meta;
  meta.id = meta.text = t.id;
  meta.width = meta.height = size;
  doc.beginCharacter(meta);
  const double k = size / 400.0;
  for (std::size_t i = 0; i < s.strokes.size(); ++i) {
    brush::StrokeMeta m;
    m.index = int(i);
    m.type = "stylized";
    m.style = drawnWith(lib, s.strokes[i]);
    std::vector<geometry::Polyline> outline = s.strokes[i].outline;
    for (geometry::Polyline& p : outline)
      for (geometry::Point& q : p) q *= k;
    doc.stroke(m, outline);
  }
  doc.endCharacter();
}

// --weight NAME=VALUE: one of components.h's SimilarityWeights.
bool setWeight(shapes::SimilarityWeights& w, const std::string& spec) {
  const std::map<std::string, double*> fields{
      {"correspondence", &w.correspondence}, {"unmatched-point", &w.unmatchedPoint}, {"intersects", &w.intersects},
      {"unmatched-intersect", &w.unmatchedIntersect}, {"other-dots", &w.otherDots}, {"unmatched-dot", &w.unmatchedDot},
      {"aspect", &w.aspect}, {"area", &w.area}, {"length", &w.length}, {"dot", &w.dot}, {"join", &w.join},
      {"hook", &w.hook}};
  const std::size_t eq = spec.find('=');
  const auto it = fields.find(spec.substr(0, eq));
  if (eq == std::string::npos || it == fields.end()) return false;
  try {
    std::size_t used = 0;
    const double v = std::stod(spec.substr(eq + 1), &used);
    if (used != spec.size() - eq - 1 || !(v >= 0) || !std::isfinite(v)) return false;
    *it->second = v;
  } catch (const std::exception&) {
    return false;
  }
  return true;
}

bool setWeights(shapes::SimilarityWeights& w, const std::vector<std::string>& specs) {
  for (const std::string& s : specs)
    if (!setWeight(w, s)) {
      std::cerr << "bifa: error: --weight wants NAME=VALUE (VALUE >= 0) with NAME one of correspondence, "
                   "unmatched-point, intersects, unmatched-intersect, other-dots, unmatched-dot, aspect, area, length, "
                   "dot, join, hook (got '" << s << "')\n";
      return false;
    }
  return true;
}

struct StylizeArgs {
  std::string input;
  LibrarySpec library;
  int size = 400;
  bool svg = false;
  std::string output;
  std::vector<std::string> weights;
};

int runStylize(const Context& ctx, const StylizeArgs& a) {
  shapes::StylizeOptions options;
  if (!setWeights(options.weights, a.weights)) return 2;
  int size = a.size;
  if (!checkSizeOption(size)) return 2;
  const bool toDir = endsWith(a.output, "/") || fs::is_directory(a.output);
  const bool svg = endsWith(a.output, ".svg");
  if (!toDir && !svg && !endsWith(a.output, ".png")) {
    std::cerr << "bifa: error: -o must end in .png, .svg or / (a folder)\n";
    return 2;
  }
  std::vector<engine::CharacterTraces> traces;
  if (!loadInput(ctx, a.input, traces) && traces.empty()) return 1;
  int failed = 0;
  const std::optional<shapes::StylizeLibrary> lib = loadLibrary(ctx, a.library, failed);
  if (!lib) return failed;
  std::fprintf(stderr, "bifa: library %s: %zu characters, %zu strokes (%zu samples)\n", a.library.name.c_str(),
               lib->labels.size(), lib->entries.size(), lib->usable);
  if (toDir) fs::create_directories(a.output);
  bool bad = false;
  std::vector<GreyImage> images;
  brush::SvgWriter doc(size * int(std::max<std::size_t>(1, traces.size())), size);
  for (std::size_t i = 0; i < traces.size(); ++i) {
    const shapes::Stylized s = shapes::stylizeCharacter(*lib, curvesOf(traces[i]), options);
    printDiagnostics(s.diagnostics, false, traces[i].id);
    bad = bad || !s.ok();
    std::printf("%s:", traces[i].id.c_str());
    for (std::size_t k = 0; k < s.strokes.size(); ++k) std::printf(" %zu=%s", k + 1, drawnWith(*lib, s.strokes[k]).c_str());
    std::printf("\n");
    const GreyImage image = pipeline::outlineRaster(outlinesOf(s), size);
    if (toDir) {
      const fs::path stem = fs::path(a.output) / safeName(traces[i].id, i);
      bad = !writeImage(stem.string() + ".png", image) || bad;
      if (a.svg) {
        brush::SvgWriter one(size, size);
        drawSvg(one, *lib, s, traces[i], size);
        bad = !writeOutput(stem.string() + ".svg", one.document()) || bad;
      }
    } else if (svg) {
      doc.setOffset({double(i) * size, 0.0});
      drawSvg(doc, *lib, s, traces[i], size);
    } else {
      images.push_back(image);
    }
  }
  if (toDir) return bad ? 1 : 0;
  if (svg) return writeOutput(a.output, doc.document()) && !bad ? 0 : 1;
  if (images.empty()) return 1;
  return writeImage(a.output, characterRow(std::move(images), size)) && !bad ? 0 : 1;
}

struct EvalArgs {
  std::string split = "test";
  LibrarySpec library;
  int size = 256;
  int limit = 0;
  std::string compare = "kai-ref,kai-samples";
  shapes::StylizeOptions options;
  std::vector<std::string> weights;
};

std::vector<std::string> splitList(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

std::vector<pipeline::Outline> referenceOf(const corpus::CorpusCharacter& ch) {
  std::vector<pipeline::Outline> out;
  for (const corpus::CorpusStroke& s : ch.strokes) out.push_back(corpus::outlinePolygons(s, 400.0));
  return out;
}

// `bifa eval stylize`: mean character IoU of the stylizer's output against
// the reference outlines, beside the rule-based packs on the same characters,
// and the time per character. On TEST the library is TRAIN (all of it, or
// --library-size of it evenly spread); on TRAIN (for choosing settings) the
// odd-numbered TRAIN characters are scored with a library of the
// even-numbered ones, so no character is in its own library.
int runEvalStylize(const Context& ctx, const EvalArgs& a) {
  if (a.split != "test" && a.split != "train") {
    std::cerr << "bifa: error: --split must be test or train\n";
    return 2;
  }
  shapes::StylizeOptions options = a.options;
  if (!setWeights(options.weights, a.weights)) return 2;
  int size = a.size;
  if (!checkSizeOption(size)) return 2;
  corpus::CorpusOptions co;
  co.split = a.split == "test" ? corpus::Split::Test : corpus::Split::Train;
  corpus::CorpusLoad load = corpus::loadCorpus(ctx.dataDir, co);
  printDiagnostics(load.diagnostics);
  if (load.characters.empty()) {
    std::cerr << "bifa: error: no characters loaded from " << ctx.dataDir.string() << "\n";
    return 1;
  }
  std::vector<const corpus::CorpusCharacter*> scored, libraryChars;
  for (std::size_t i = 0; i < load.characters.size(); ++i)
    (a.split == "train" && i % 2 == 0 ? libraryChars : scored).push_back(&load.characters[i]);
  if (a.limit > 0 && scored.size() > std::size_t(a.limit)) scored.resize(std::size_t(a.limit));
  int failed = 0;
  const auto t0 = Clock::now();
  const std::optional<shapes::StylizeLibrary> lib =
      loadLibrary(ctx, a.library, failed, a.split == "train" && a.library.name == "corpus:train" ? &libraryChars : nullptr);
  if (!lib) return failed;
  const double buildSecs = std::chrono::duration<double>(Clock::now() - t0).count();
  std::vector<double> iou, ms;
  std::size_t strokes = 0, fallbacks = 0, promoted = 0;
  for (const corpus::CorpusCharacter* ch : scored) {
    const std::vector<geometry::Polyline> curves = curvesOf(tracesOf(*ch));
    const std::clock_t c0 = std::clock();
    const shapes::Stylized s = shapes::stylizeCharacter(*lib, curves, options);
    ms.push_back(1000.0 * double(std::clock() - c0) / CLOCKS_PER_SEC);
    for (const shapes::StylizedStroke& k : s.strokes) {
      ++strokes;
      fallbacks += k.fallback ? 1 : 0;
      promoted += k.promoted ? 1 : 0;
    }
    iou.push_back(geometry::iou(pipeline::outlineRaster(outlinesOf(s), size), pipeline::outlineRaster(referenceOf(*ch), size)));
  }
  const pipeline::Summary sum = pipeline::summarize(iou);
  const pipeline::Summary time = pipeline::summarize(ms);
  std::printf("stylize on %s: %zu characters at %dx%d, library %s (%zu characters, %zu strokes, %zu samples; built in %.1f s)\n",
              a.split.c_str(), sum.count, size, size, a.library.name.c_str(), lib->labels.size(), lib->entries.size(),
              lib->usable, buildSecs);
  std::printf("  mean %.4f  median %.4f  min %.4f   (IoU of ink >= 128 vs the union of reference outlines)\n", sum.mean,
              sum.median, sum.min);
  std::printf("  time per character: mean %.2f ms, median %.2f ms (CPU time of stylizeCharacter alone)\n", time.mean,
              time.median);
  std::printf("  %zu strokes: %zu promoted, %zu fallbacks (round pen)\n", strokes, promoted, fallbacks);
  for (const std::string& pack : splitList(a.compare)) {
    pipeline::StyleLoad style = pipeline::loadStyle(pack, ctx.stylesDir);
    printDiagnostics(style.diagnostics, true);
    if (!style.style) return 2;
    pipeline::PipelineBuild build = pipeline::Pipeline::create(std::move(*style.style), makeAnalyzer());
    printDiagnostics(build.diagnostics, true);
    if (!build.pipeline) return 1;
    std::vector<double> packIou, packMs;
    for (const corpus::CorpusCharacter* ch : scored) {
      const engine::CharacterTraces traces = tracesOf(*ch);
      const std::vector<pipeline::Outline> reference = referenceOf(*ch);
      const std::clock_t c0 = std::clock();
      const pipeline::StyledCharacter styled = build.pipeline->style(traces);
      const pipeline::CharacterScore score = pipeline::scoreCharacter(styled, build.pipeline->styleInfo(), reference, size);
      packMs.push_back(1000.0 * double(std::clock() - c0) / CLOCKS_PER_SEC);
      packIou.push_back(score.iou);
    }
    const pipeline::Summary ps = pipeline::summarize(packIou);
    std::printf("  beside it, rule-based '%s' on the same characters: mean %.4f  median %.4f  min %.4f  (%.2f ms CPU a "
                "character: phases 1-2, render at the size, fill of the reference, IoU)\n",
                pack.c_str(), ps.mean, ps.median, ps.min, pipeline::summarize(packMs).mean);
  }
  return 0;
}

void addLibraryOptions(CLI::App* cmd, LibrarySpec& spec, std::vector<std::string>& weights) {
  cmd->add_option("--weight", weights, "NAME=VALUE: a weight of the similarity (docs/shapes.md), repeatable");
  cmd->add_option("--library", spec.name,
                  "corpus:train (the TRAIN characters' outlines and medians), a traces file whose strokes have outlines "
                  "(bifa trace -o), or a style pack with samples (kai-samples)")
      ->capture_default_str();
  cmd->add_option("--library-size", spec.size, "corpus:train only: this many TRAIN characters, evenly spread (0: all)")
      ->capture_default_str();
}

}  // namespace

void addStylizeCommands(CLI::App& app, Context& ctx) {
  auto sa = std::make_shared<StylizeArgs>();
  auto* st = app.add_subcommand("stylize", "the data-driven stylizer: library strokes matched and transferred (seed 001)");
  st->add_option("input", sa->input, "characters (looked up in the corpus) or a bifa-traces/1 .json file")->required();
  addLibraryOptions(st, sa->library, sa->weights);
  st->add_option("--size", sa->size, "output px per character")->capture_default_str();
  st->add_flag("--svg", sa->svg, "with -o DIR/: also DIR/<id>.svg");
  st->add_option("-o,--output", sa->output, "out.png, out.svg or DIR/ (one DIR/<id>.png per character)")->required();
  st->callback([&ctx, sa] { ctx.exitCode = runStylize(ctx, *sa); });

  CLI::App* eval = evalCommand(app);
  auto ea = std::make_shared<EvalArgs>();
  auto* es = eval->add_subcommand("stylize", "fidelity and speed of the data-driven stylizer, beside rule-based packs");
  es->add_option("--split", ea->split, "test (library: TRAIN) or train (odd TRAIN characters, library: the even ones)")
      ->capture_default_str();
  addLibraryOptions(es, ea->library, ea->weights);
  es->add_option("--size", ea->size, "raster side, px")->capture_default_str();
  es->add_option("--limit", ea->limit, "score only the first N characters of the split (0: all)")->capture_default_str();
  es->add_option("--shortlist", ea->options.shortlist, "library strokes given the full similarity per curve (0: all)")
      ->capture_default_str();
  es->add_option("--promotion-gain", ea->options.promotionGain, "promotion's gain (0: no promotion)")->capture_default_str();
  es->add_option("--compare", ea->compare, "rule-based packs scored on the same characters, comma-separated (\"\": none)")
      ->capture_default_str();
  es->callback([&ctx, ea] { ctx.exitCode = runEvalStylize(ctx, *ea); });
}

}  // namespace bifa::cli
