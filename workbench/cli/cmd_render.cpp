// bifa render | page | fit-profiles | eval fidelity: the brush end of the
// pipeline (seed 000 §4.1, §5; issue 4). See docs/rendering.md.
#include "commands.h"
#include "support.h"

#include "bifa/brush/copybook.h"
#include "bifa/brush/image_io.h"
#include "bifa/brush/layout.h"
#include "bifa/brush/svg.h"
#include "bifa/pipeline/fidelity.h"
#include "bifa/pipeline/fit.h"
#include "bifa/pipeline/pipeline.h"
#include "bifa/shapes/samples.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <set>

namespace bifa::cli {
namespace {

namespace fs = std::filesystem;
using geometry::GreyImage;

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// On failure `exitCode` is 2 when no such pack exists (a usage error) and 1
// when the pack exists but does not load (bad input).
std::optional<pipeline::Pipeline> makePipeline(const Context& ctx, const std::string& style, int& exitCode) {
  pipeline::StyleLoad load = pipeline::loadStyle(style, ctx.stylesDir);
  printDiagnostics(load.diagnostics, true);
  const bool notFound = std::any_of(load.diagnostics.begin(), load.diagnostics.end(),
                                    [](const Diagnostic& d) { return d.code == "pack.not-found"; });
  if (!load.style) {
    exitCode = notFound ? 2 : 1;
    std::cerr << "bifa: error: cannot use style '" << style << "' (packs live in " << ctx.stylesDir.string() << ")\n";
    return std::nullopt;
  }
  pipeline::PipelineBuild build = pipeline::Pipeline::create(std::move(*load.style), makeAnalyzer());
  printDiagnostics(build.diagnostics);
  return std::move(build.pipeline);
}

void printRenderDiagnostics(const Diagnostics& ds, const std::string& id) { printDiagnostics(ds, true, id); }

std::optional<brush::Guide> parseGuide(const std::string& g) {
  if (g.empty() || g == "none") return brush::Guide::None;
  if (g == "mi") return brush::Guide::Mi;
  if (g == "jiu") return brush::Guide::Jiu;
  if (g == "tian") return brush::Guide::Tian;
  return std::nullopt;
}

GreyImage makeSheet(const pipeline::StyledCharacter& styled, const engine::CharacterTraces& traces,
                    const GreyImage& copybook, const GreyImage& result, const brush::Font* font,
                    const std::string& resultTitle, const std::string& copybookTitle = "copybook") {
  Diagnostics ds;
  GreyImage out = pipeline::characterSheet(styled, traces, copybook, result, font, resultTitle, copybookTitle, ds);
  printDiagnostics(ds);
  return out;
}

// A file-name-safe form of a traces id (ids are opaque labels).
std::string safeName(const std::string& id, std::size_t index) {
  std::string out;
  for (unsigned char c : id) out += (c == '/' || c == '\\' || c == ':' || c < 0x20) ? '_' : char(c);
  if (out.empty() || out == "." || out == "..") out = "char" + std::to_string(index + 1);
  return out;
}

struct RenderArgs {
  std::string input;
  std::string style = "yan";
  int size = 400;
  std::string grid;
  bool sheet = false;
  std::string copybook;  // a scan (PNG/JPEG/PGM) or a folder of <id>.<ext> scans
  std::string output;
};

// The scan for one character's copybook pane: `spec` itself when it is a
// file, else spec/<id>.png|.jpg|.jpeg|.pgm. "" when a folder has none.
std::string scanFor(const std::string& spec, const std::string& id) {
  if (!fs::is_directory(spec)) return spec;
  for (const char* ext : {".png", ".jpg", ".jpeg", ".pgm"}) {
    const fs::path p = fs::path(spec) / (id + ext);
    if (fs::is_regular_file(p)) return p.string();
  }
  return "";
}

int runRender(const Context& ctx, const RenderArgs& a) {
  if (!a.copybook.empty() && !a.sheet) std::cerr << "bifa: warning: --copybook is used by --sheet only; ignored\n";
  const auto guide = parseGuide(a.grid);
  if (!guide) {
    std::cerr << "bifa: error: --grid must be mi, jiu or tian (got '" << a.grid << "')\n";
    return 2;
  }
  int size = a.size;
  if (!checkSizeOption(size)) return 2;
  std::vector<engine::CharacterTraces> traces;
  if (!loadInput(ctx, a.input, traces) && traces.empty()) return 1;
  int styleFailed = 0;
  auto pipe = makePipeline(ctx, a.style, styleFailed);
  if (!pipe) return styleFailed;
  const std::optional<brush::Font> font = brush::openDefaultKaiFont();
  const bool toDir = endsWith(a.output, "/") || fs::is_directory(a.output);
  const bool svg = endsWith(a.output, ".svg");
  if (toDir) fs::create_directories(a.output);
  if (!toDir && !svg && !endsWith(a.output, ".png")) {
    std::cerr << "bifa: error: -o must end in .png, .svg or / (a folder)\n";
    return 2;
  }

  bool failed = false;
  std::vector<GreyImage> images;
  brush::SvgWriter doc(size * int(std::max<std::size_t>(1, traces.size())), size);
  brush::RenderOptions ro;
  ro.width = ro.height = size;
  for (std::size_t i = 0; i < traces.size(); ++i) {
    const pipeline::StyledCharacter styled = pipe->style(traces[i]);
    printRenderDiagnostics(styled.diagnostics, traces[i].id);
    if (svg && !a.sheet) {
      doc.setOffset({double(i) * size, 0.0});
      const Diagnostics ds = pipeline::drawStyled(styled, pipe->styleInfo(), ro, doc, traces[i].id);
      printRenderDiagnostics(ds, traces[i].id);
      failed = failed || hasErrors(ds);
      continue;
    }
    pipeline::Rendered r = pipeline::renderStyled(styled, pipe->styleInfo(), a.sheet ? 400 : size, false);
    printRenderDiagnostics(r.diagnostics, traces[i].id);
    failed = failed || hasErrors(r.diagnostics);
    GreyImage img = std::move(r.image);
    if (a.sheet) {
      // Seed 000 §5: the copybook is a glyph of the Kai font, or a scan of
      // the master's page when the user has one (issue 4).
      GreyImage copy;
      std::string copyTitle = "copybook";
      const std::string scan = a.copybook.empty() ? "" : scanFor(a.copybook, traces[i].id);
      if (!scan.empty()) {
        const Diagnostics ds = brush::loadScan(scan, copy, 400);
        printDiagnostics(ds);
        if (hasErrors(ds)) {
          failed = true;
          continue;
        }
        copyTitle = "copybook (" + fs::path(scan).filename().string() + ")";
      } else {
        if (!a.copybook.empty())
          std::cerr << "bifa: warning: " << traces[i].id << ": no scan " << traces[i].id << ".png|.jpg|.jpeg|.pgm in "
                    << a.copybook << "; the Kai glyph stands in\n";
        copy = brush::copybookGlyph(traces[i].id, font ? &*font : nullptr, 400);
      }
      img = makeSheet(styled, traces[i], copy, img, font ? &*font : nullptr, "result (" + pipe->styleInfo().name + ")",
                      copyTitle);
    } else {
      brush::overlayGuide(img, *guide);
    }
    if (toDir) {
      failed = !writeImage((fs::path(a.output) / (safeName(traces[i].id, i) + ".png")).string(), img) || failed;
    } else {
      images.push_back(std::move(img));
    }
  }
  if (toDir) return failed ? 1 : 0;
  if (svg) {
    if (a.sheet) std::cerr << "bifa: warning: --sheet writes PNG only; wrote the characters instead\n";
    const Diagnostics ds = doc.write(a.output);
    printDiagnostics(ds);
    if (!hasErrors(ds)) std::cerr << "bifa: wrote " << a.output << "\n";
    return hasErrors(ds) || failed ? 1 : 0;
  }
  if (images.empty()) return 1;
  GreyImage out = a.sheet && images.size() > 1 ? brush::stackVertically(images) : characterRow(std::move(images), size);
  return writeImage(a.output, out) && !failed ? 0 : 1;
}

struct PageArgs {
  std::string text;
  std::string style = "yan";
  int columns = 3;
  int cell = 400;
  std::string grid;
  bool copybook = false;
  std::string output;
};

int runPage(const Context& ctx, const PageArgs& a) {
  const auto guide = parseGuide(a.grid);
  if (!guide) {
    std::cerr << "bifa: error: --grid must be mi, jiu or tian\n";
    return 2;
  }
  if (a.columns < 1) {
    std::cerr << "bifa: error: --columns must be at least 1\n";
    return 2;
  }
  int cell = a.cell;
  if (!checkSizeOption(cell)) return 2;
  std::vector<engine::CharacterTraces> traces;
  if (!loadInput(ctx, a.text, traces) && traces.empty()) return 1;
  int styleFailed = 0;
  auto pipe = makePipeline(ctx, a.style, styleFailed);
  if (!pipe) return styleFailed;
  const std::optional<brush::Font> font = a.copybook ? brush::openDefaultKaiFont() : std::nullopt;
  pipeline::PageOptions options;
  options.columns = a.columns;
  options.cellSize = cell;
  options.guide = *guide;
  options.withCopybook = a.copybook;
  Diagnostics ds;
  const GreyImage page = pipeline::copybookPage(*pipe, pipe->styleInfo(), traces, options, font ? &*font : nullptr, ds);
  printDiagnostics(ds, true);
  if (hasErrors(ds)) return 1;
  return writeImage(a.output, page) ? 0 : 1;
}

// TRAIN (or TEST for scoring) characters through phases 1-2, with outlines.
struct Scored {
  const corpus::CorpusCharacter* character;
  pipeline::StyledCharacter styled;
  std::vector<pipeline::Outline> outlines;
};

std::vector<pipeline::Outline> outlinesOf(const corpus::CorpusCharacter& ch) {
  std::vector<pipeline::Outline> out;
  for (const corpus::CorpusStroke& s : ch.strokes) out.push_back(corpus::outlinePolygons(s, 400.0));
  return out;
}

struct FitArgs {
  std::string rules = "yan";
  std::string output = "styles/kai-ref";
  int maxStrokes = pipeline::FitOptions{}.maxStrokes;
  int passes = pipeline::FitOptions{}.passes;
  int rounds = pipeline::FitOptions{}.rounds;
  int contextRounds = pipeline::FitOptions{}.contextRounds;
};

int runFit(const Context& ctx, const FitArgs& a) {
  const auto t0 = std::chrono::steady_clock::now();
  int styleFailed = 0;
  auto pipe = makePipeline(ctx, a.rules, styleFailed);
  if (!pipe) return styleFailed;
  corpus::CorpusOptions co;
  co.split = corpus::Split::Train;  // never TEST (corpus.h: nothing shipped is fitted on TEST)
  corpus::CorpusLoad load = corpus::loadCorpus(ctx.dataDir, co);
  printDiagnostics(load.diagnostics);
  if (load.characters.empty()) {
    std::cerr << "bifa: error: no TRAIN characters in " << ctx.dataDir.string() << " (run scripts/setup)\n";
    return 1;
  }
  std::vector<pipeline::FitStroke> strokes;
  for (const corpus::CorpusCharacter& ch : load.characters) {
    std::vector<pipeline::FitStroke> more = pipeline::fitStrokes(pipe->style(tracesOf(ch)), outlinesOf(ch));
    std::move(more.begin(), more.end(), std::back_inserter(strokes));
  }
  const auto t1 = std::chrono::steady_clock::now();
  std::fprintf(stderr, "bifa: %zu TRAIN characters, %zu strokes through phases 1-2 with '%s' (%.1f s)\n",
               load.characters.size(), strokes.size(), a.rules.c_str(), std::chrono::duration<double>(t1 - t0).count());
  pipeline::FitOptions fo;
  fo.maxStrokes = a.maxStrokes;
  fo.passes = a.passes;
  fo.rounds = a.rounds;
  fo.contextRounds = a.contextRounds;
  fo.codes = pipe->styleInfo().rules.codes;
  const std::string name = fs::path(a.output).filename().string().empty() ? "kai-ref" : fs::path(a.output).filename().string();
  pipeline::FitResult fit = pipeline::fitProfiles(strokes, pipe->styleInfo().profiles, name, fo);
  printDiagnostics(fit.diagnostics);
  if (hasErrors(fit.diagnostics)) return 1;
  const auto t2 = std::chrono::steady_clock::now();
  std::printf("%-5s %8s %7s %9s %9s  %s\n", "code", "segments", "strokes", "measured", "fitted", "source");
  for (const pipeline::CodeFit& c : fit.codes)
    std::printf("%-5s %8d %7d %9.4f %9.4f  %s\n", c.code.c_str(), c.segments, c.strokes, c.measuredIou, c.fittedIou,
                pipeline::sourceName(c.source));
  std::fprintf(stderr, "bifa: fitted in %.1f s\n", std::chrono::duration<double>(t2 - t1).count());

  fs::create_directories(a.output);
  const fs::path out(a.output);
  if (!writeOutput(out / "profiles.json", brush::toJson(fit.pack))) return 1;
  // pack.json: the grid stays the rules pack's (docs/style-pack.md, "grid"
  // relative to the pack folder), so kai-ref is "Yan's rules, fitted brush".
  inference::RulePack meta;
  meta.name = name;
  meta.description = "Kai reference pack: profiles fitted by `bifa fit-profiles --style-rules " + a.rules +
                     "` to the AR PL Kai outlines of the TRAIN strokes (hanzi-writer-data); rules from " + a.rules + ".";
  meta.version = "1.0.0";
  meta.master = "AR PL Kai (reference outlines)";
  const fs::path grid = fs::relative(fs::absolute(pipe->styleInfo().rules.gridPath), fs::absolute(out));
  // The rules' own style codes travel with their grid (issue 19).
  std::string codesFile;
  if (pipe->styleInfo().rules.declaresCodes()) {
    meta.codesCsv = pipe->styleInfo().rules.codesCsv;
    codesFile = fs::relative(fs::absolute(pipe->styleInfo().rules.codesPath), fs::absolute(out)).generic_string();
  }
  return writeOutput(out / "pack.json", inference::packMetadataJson(meta, grid.generic_string(), "profiles.json", codesFile))
             ? 0
             : 1;
}

struct BuildSamplesArgs {
  std::string rules = "yan";
  std::string profiles = "kai-ref";
  std::string output = "styles/kai-samples";
  int perCode = 8;
  int check = 64;  // TRAIN characters per code in the check
  int limit = 0;   // the first N TRAIN characters only (0: all); for tests
};

// A TRAIN stroke that could serve as a sample (runBuildSamples).
struct SampleCandidate {
  shapes::SampleEntry entry;
  std::size_t character = 0;  // into TrainCharacters
};
using SampleCandidates = std::map<std::string, std::vector<SampleCandidate>>;
// The TRAIN characters the candidates come from, styled by the rules, with
// their reference outlines: the check draws them whole.
struct TrainCharacter {
  pipeline::StyledCharacter styled;
  std::vector<pipeline::Outline> outlines;
};
using TrainCharacters = std::vector<TrainCharacter>;

// Every TRAIN stroke that phase 1 leaves one segment, whose outline is one
// simple polygon that checkSample accepts, by the rules' style code.
SampleCandidates collectCandidates(pipeline::Pipeline& pipe, const corpus::CorpusLoad& load, int limit,
                                   TrainCharacters& characters, std::size_t& strokes) {
  SampleCandidates candidates;
  for (const corpus::CorpusCharacter& ch : load.characters) {
    if (limit > 0 && characters.size() >= std::size_t(limit)) break;
    characters.push_back({pipe.style(tracesOf(ch)), outlinesOf(ch)});
    const pipeline::StyledCharacter& styled = characters.back().styled;
    for (std::size_t i = 0; i < ch.strokes.size(); ++i) {
      ++strokes;
      const pipeline::StyledSegment* only = nullptr;
      int count = 0;
      for (const pipeline::StyledSegment& seg : styled.segments)
        if (seg.stroke == int(i)) {
          only = &seg;
          ++count;
        }
      if (count != 1 || only->style.empty()) continue;
      const std::vector<geometry::Polyline> polys = corpus::outlinePolygons(ch.strokes[i], 400.0);
      if (polys.size() != 1) continue;
      shapes::SampleEntry e;
      e.code = only->style;
      e.stroke = {polys[0], only->points};
      if (hasErrors(shapes::checkSample(e.stroke))) continue;
      char id[32];
      std::snprintf(id, sizeof id, "U+%04X:%zu", unsigned(ch.codePoint), i + 1);
      e.id = id;
      candidates[e.code].push_back({std::move(e), characters.size() - 1});
    }
  }
  return candidates;
}

// Chooses each code's samples into `doc` and prints the table; returns the
// codes that keep them. `style` draws the check (its samples are replaced).
std::size_t chooseSamples(const SampleCandidates& candidates, const TrainCharacters& characters, pipeline::Style& check,
                          int perCode, int checkCount, shapes::SamplesDocument& doc) {
  // Per code: k samples evenly spread. Then the check, on TRAIN still: up to
  // `checkCount` TRAIN characters that hold one of the code's other
  // candidates (evenly spread; none that holds a chosen sample, which would
  // be drawn by its own outline) are drawn whole at 256 px twice, with the
  // code's samples and with the fallback's profiles alone, and scored like
  // the goal (bifa eval fidelity: character IoU against the union of the
  // reference outlines). The code keeps its samples only when they score
  // higher. A stroke scored alone misses what a character sees: a sampled
  // stroke as thick as its source's may beat the profile on its own outline
  // and still spill over its neighbours' (corpus 什: 0.867 against 0.930).
  std::printf("%-6s %10s %6s %6s %8s %8s  %s\n", "code", "candidates", "chosen", "check", "sample", "profile", "kept");
  std::size_t codesKept = 0;
  for (const auto& [code, list] : candidates) {
    const std::size_t n = list.size(), k = std::min(n, std::size_t(perCode));
    std::vector<std::size_t> chosen;
    for (std::size_t j = 0; j < k; ++j) chosen.push_back((2 * j + 1) * n / (2 * k));
    std::set<std::size_t> chosenCharacters;
    for (std::size_t i : chosen) chosenCharacters.insert(list[i].character);
    std::vector<std::size_t> others;  // characters, each once, in corpus order
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t c = list[i].character;
      if (!chosenCharacters.count(c) && (others.empty() || others.back() != c)) others.push_back(c);
    }
    const std::size_t h = std::min<std::size_t>(others.size(), std::size_t(checkCount));
    pipeline::Style& style = check;
    style.samples.clear();
    for (std::size_t i : chosen) style.samples[code].push_back(list[i].entry.stroke);
    double bySample = 0, byProfile = 0;
    for (std::size_t j = 0; j < h; ++j) {
      const TrainCharacter& c = characters[others[(2 * j + 1) * others.size() / (2 * h)]];
      bySample += pipeline::scoreCharacter(c.styled, style, c.outlines, 256).iou;
      byProfile += pipeline::scoreCharacter(c.styled, style.profiles, c.outlines, 256).iou;
    }
    const bool keep = h > 0 && bySample > byProfile;
    if (keep) {
      ++codesKept;
      for (std::size_t i : chosen) doc.samples.push_back(list[i].entry);
    }
    std::printf("%-6s %10zu %6zu %6zu %8.4f %8.4f  %s\n", code.c_str(), n, k, h, h ? bySample / double(h) : 0.0,
                h ? byProfile / double(h) : 0.0, keep ? "samples" : "profile");
  }
  return codesKept;
}

// The pack folder: samples/samples.json, pack.json (the rules' grid and the
// fallback's profiles by relative path, and "samples") and LICENSE.md.
bool writeSamplesPack(const BuildSamplesArgs& a, const shapes::SamplesDocument& doc, const pipeline::Pipeline& pipe,
                      const inference::StylePackLoad& fallback) {
  const fs::path out(a.output);
  fs::create_directories(out / "samples");
  if (!writeOutput(out / "samples" / "samples.json", shapes::writeSamples(doc))) return false;
  inference::RulePack meta;
  meta.name = out.filename().string().empty() ? "kai-samples" : out.filename().string();
  meta.description = "Kai sample brush: per style code up to " + std::to_string(a.perCode) +
                     " sample strokes of the TRAIN corpus (hanzi-writer-data), drawn by stroke transfer; codes "
                     "without samples use the profiles of " + fallback.pack.name + "; rules from " + a.rules +
                     ". Built by `bifa build-samples`.";
  meta.version = "1.0.0";
  meta.master = "AR PL Kai (reference outlines)";
  const auto rel = [&](const fs::path& p) { return fs::relative(fs::absolute(p), fs::absolute(out)).generic_string(); };
  std::string json = inference::packMetadataJson(meta, rel(pipe.styleInfo().rules.gridPath),
                                                 rel(fallback.pack.profilesPath));
  // pack.json's "samples" key (docs/style-pack.md), before the closing brace.
  const std::size_t close = json.rfind('}');
  const std::size_t last = json.find_last_not_of(" \n", close - 1);
  json = json.substr(0, last + 1) + ",\n \"samples\": \"samples/samples.json\"\n}\n";
  if (!writeOutput(out / "pack.json", json)) return false;
  const std::string license =
      "# Licence of the samples\n\n"
      "`samples/samples.json` holds stroke outlines and medians taken from\n"
      "[hanzi-writer-data](https://github.com/chanind/hanzi-writer-data), which derives\n"
      "them from the AR PL KaitiM GB and AR PL KaitiM Big5 fonts by Arphic Technology.\n"
      "They are distributed, as modified data of those fonts, under the\n"
      "Arphic Public License: its text is ARPHICPL.TXT beside this file in the\n"
      "shipped styles/kai-samples (Debian ships it in fonts-arphic-ukai, under\n"
      "/usr/share/doc/fonts-arphic-ukai/license/). The rest of this folder\n"
      "(pack.json, BUILD.txt) is Bifa's own.\n";
  return writeOutput(out / "LICENSE.md", license);
}

// `bifa build-samples` (issue 17, docs/shapes.md "The sample brush"): the
// sample brush's pack from TRAIN strokes only. A stroke is a sample when
// phase 1 leaves it one segment and its outline is one simple polygon that
// checkSample accepts; the rules' style code of that segment is the code it
// serves, the segment's points its axis. Per code, at most `perCode` of the
// candidates (in corpus order) are chosen, evenly spread: candidate
// floor((2j+1)·n / (2k)) for j < k = min(perCode, n); a code keeps them only
// when they beat the fallback's profile on up to `check` TRAIN characters
// holding its other candidates (mean character IoU at 256 px, the measure of
// bifa eval fidelity).
int runBuildSamples(const Context& ctx, const BuildSamplesArgs& a) {
  if (a.perCode < 1 || a.perCode > 1000) {
    std::cerr << "bifa: error: --per-code must be in 1..1000\n";
    return 2;
  }
  if (a.check < 1 || a.check > 100000) {
    std::cerr << "bifa: error: --check must be in 1..100000\n";
    return 2;
  }
  int styleFailed = 0;
  auto pipe = makePipeline(ctx, a.rules, styleFailed);
  if (!pipe) return styleFailed;
  const inference::StylePackLoad fallback = inference::loadStylePack(a.profiles, ctx.stylesDir);
  printDiagnostics(fallback.diagnostics);
  if (!fallback.ok() || fallback.pack.profilesPath.empty()) {
    std::cerr << "bifa: error: the pack '" << a.profiles << "' gives no profiles for the fallback\n";
    return fallback.ok() ? 1 : 2;
  }
  corpus::CorpusOptions co;
  co.split = corpus::Split::Train;  // never TEST: the samples are scored on TEST
  corpus::CorpusLoad load = corpus::loadCorpus(ctx.dataDir, co);
  printDiagnostics(load.diagnostics);
  if (load.characters.empty()) {
    std::cerr << "bifa: error: no TRAIN characters in " << ctx.dataDir.string() << " (run scripts/setup)\n";
    return 1;
  }
  // The check on TRAIN (below) draws the fallback's profiles.
  pipeline::StyleLoad check = pipeline::loadStyle(a.profiles, ctx.stylesDir);
  printDiagnostics(check.diagnostics);
  if (!check.style) return 1;
  TrainCharacters characters;
  std::size_t strokes = 0;
  const SampleCandidates candidates = collectCandidates(*pipe, load, a.limit, characters, strokes);
  shapes::SamplesDocument doc;
  doc.source = "hanzi-writer-data (outlines and medians from the AR PL KaitiM GB / Big5 fonts, Arphic Public "
               "License; see LICENSE.md): TRAIN strokes only, one segment each, coded by the rules of '" +
               a.rules + "'; built by bifa build-samples --per-code " + std::to_string(a.perCode) +
               " --check " + std::to_string(a.check) +
               (a.limit > 0 ? " --limit " + std::to_string(a.limit) : "");
  const std::size_t codesKept = chooseSamples(candidates, characters, *check.style, a.perCode, a.check, doc);
  std::fprintf(stderr, "bifa: %zu TRAIN characters, %zu strokes; %zu samples for %zu of %zu style codes\n",
               characters.size(),
               strokes, doc.samples.size(), codesKept, candidates.size());
  return writeSamplesPack(a, doc, *pipe, fallback) ? 0 : 1;
}

struct FidelityArgs {
  std::string split = "test";
  std::string style = "kai-ref";
  int size = 256;
  int worst = 20;
  std::string worstDir;
  bool perType = true;
};

int runFidelity(const Context& ctx, const FidelityArgs& a) {
  if (a.split != "test" && a.split != "train" && a.split != "all") {
    std::cerr << "bifa: error: --split must be test, train or all\n";
    return 2;
  }
  int size = a.size;
  if (!checkSizeOption(size)) return 2;
  int styleFailed = 0;
  auto pipe = makePipeline(ctx, a.style, styleFailed);
  if (!pipe) return styleFailed;
  corpus::CorpusOptions co;
  if (a.split == "test") co.split = corpus::Split::Test;
  if (a.split == "train") co.split = corpus::Split::Train;
  corpus::CorpusLoad load = corpus::loadCorpus(ctx.dataDir, co);
  printDiagnostics(load.diagnostics);
  if (load.characters.empty()) {
    std::cerr << "bifa: error: no characters loaded from " << ctx.dataDir.string() << "\n";
    return 1;
  }
  const auto t0 = std::chrono::steady_clock::now();
  pipeline::FidelityTally tally;
  for (const corpus::CorpusCharacter& ch : load.characters) {
    std::vector<std::string> types;
    for (const corpus::CorpusStroke& s : ch.strokes) types.push_back(s.type ? std::string(engine::name(*s.type)) : "?");
    tally.add(pipeline::scoreCharacter(pipe->style(tracesOf(ch)), pipe->styleInfo(), outlinesOf(ch), size,
                                       a.perType),
              types);
  }
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const pipeline::Summary sum = tally.summary();
  std::printf("fidelity of '%s' on %s: %zu characters at %dx%d (IoU of ink >= 128 vs the union of reference outlines)\n",
              pipe->styleInfo().name.c_str(), a.split.c_str(), sum.count, size, size);
  std::printf("  mean %.4f  median %.4f  min %.4f   (%.1f s, %.0f chars/s incl. phases 1-2)\n", sum.mean, sum.median,
              sum.min, secs, double(sum.count) / secs);
  if (a.perType) {
    std::printf("  per stroke type (stroke alone vs its outline):\n  %-22s %6s %7s %7s\n", "type", "count", "mean",
                "median");
    for (const auto& [t, s] : tally.perType()) std::printf("  %-22s %6zu %7.4f %7.4f\n", t.c_str(), s.count, s.mean, s.median);
  }
  const std::vector<std::size_t> worstOnes = tally.worst(a.worst);
  const int worst = int(worstOnes.size());
  std::printf("  worst %d:", worst);
  for (std::size_t k : worstOnes) std::printf(" %s %.3f", load.characters[k].text.c_str(), tally.characterIou[k]);
  std::printf("\n");
  if (!a.worstDir.empty() && worst > 0) {
    fs::create_directories(a.worstDir);
    const std::optional<brush::Font> font = brush::openDefaultKaiFont();
    for (int k = 0; k < worst; ++k) {
      const corpus::CorpusCharacter& ch = load.characters[worstOnes[std::size_t(k)]];
      const engine::CharacterTraces t = tracesOf(ch);
      const pipeline::StyledCharacter styled = pipe->style(t);
      const pipeline::CharacterScore s = pipeline::scoreCharacter(styled, pipe->styleInfo(), outlinesOf(ch), 400);
      char title[96];
      std::snprintf(title, sizeof title, "result (%s) IoU %.3f", pipe->styleInfo().name.c_str(), tally.characterIou[worstOnes[std::size_t(k)]]);
      // With a sample brush, each sampled segment's label names the sample
      // drawn: "sN" is the Nth sample of its code in the pack's file order.
      std::vector<int> used;
      (void)pipeline::renderStyled(styled, pipe->styleInfo(), 400, false, &used);
      pipeline::StyledCharacter shown = styled;
      for (std::size_t j = 0; j < used.size() && j < shown.segments.size(); ++j)
        if (used[j] >= 0) shown.segments[j].rule += " s" + std::to_string(used[j] + 1);
      const GreyImage sheet = makeSheet(shown, t, s.reference, s.rendered, font ? &*font : nullptr, title,
                                        "reference outlines");
      char file[64];
      std::snprintf(file, sizeof file, "%02d_U+%04X.png", k + 1, unsigned(ch.codePoint));
      if (!writeImage((fs::path(a.worstDir) / file).string(), sheet)) return 1;
    }
  }
  return 0;
}

}  // namespace

void addRenderCommands(CLI::App& app, Context& ctx) {
  auto ra = std::make_shared<RenderArgs>();
  auto* render = app.add_subcommand("render", "draw characters: phase 1, phase 2, the brush (PNG, SVG, sheets)");
  render->add_option("input", ra->input, "characters (looked up in the corpus) or a bifa-traces/1 .json file")->required();
  render->add_option("--style", ra->style, "style pack: yan, liu, kai-ref or a folder")->capture_default_str();
  render->add_option("--size", ra->size, "output px per character (1..8192; larger is clamped)")->capture_default_str();
  render->add_option("--grid", ra->grid, "practice-grid guides: mi, jiu or tian");
  render->add_flag("--sheet", ra->sheet, "side-by-side sheet: copybook | result | trajectories, with style codes and rules");
  render->add_option("--copybook", ra->copybook,
                     "with --sheet: the copybook pane from a scan (PNG, JPEG or PGM file; or a folder of <id>.png|.jpg|.jpeg|.pgm) instead of the Kai glyph");
  render->add_option("-o,--output", ra->output, "out.png, out.svg or DIR/ (one DIR/<id>.png per character)")->required();
  render->callback([&ctx, ra] { ctx.exitCode = runRender(ctx, *ra); });

  auto pa = std::make_shared<PageArgs>();
  auto* page = app.add_subcommand("page", "a copybook page: columns right to left (seed Figure 5.5)");
  page->add_option("text", pa->text, "the characters, in reading order")->required();
  page->add_option("--style", pa->style, "style pack")->capture_default_str();
  page->add_option("--columns", pa->columns, "number of columns")->capture_default_str();
  page->add_option("--cell", pa->cell, "px per character cell")->capture_default_str();
  page->add_option("--grid", pa->grid, "guides in each cell: mi, jiu or tian");
  page->add_flag("--with-copybook", pa->copybook, "put the Kai copybook page on the left, as in seed Figure 5.5");
  page->add_option("-o,--output", pa->output, "page.png")->required();
  page->callback([&ctx, pa] { ctx.exitCode = runPage(ctx, *pa); });

  auto fa = std::make_shared<FitArgs>();
  auto* fit = app.add_subcommand("fit-profiles", "fit a pack's profiles to TRAIN reference outlines (deterministic)");
  fit->add_option("--style-rules", fa->rules, "the pack whose rules assign the style codes")->capture_default_str();
  fit->add_option("-o,--output", fa->output, "pack folder to write (profiles.json, pack.json)")->capture_default_str();
  fit->add_option("--max-strokes", fa->maxStrokes, "strokes per code in the refinement")->capture_default_str();
  fit->add_option("--passes", fa->passes, "coordinate-descent passes")->capture_default_str();
  fit->add_option("--rounds", fa->rounds, "refinement rounds over all codes")->capture_default_str()->check(CLI::Range(1, 10));
  fit->add_option("--context-rounds", fa->contextRounds, "refinement rounds after the knot context slopes")
      ->capture_default_str()
      ->check(CLI::Range(0, 10));
  fit->callback([&ctx, fa] { ctx.exitCode = runFit(ctx, *fa); });

  auto ba = std::make_shared<BuildSamplesArgs>();
  auto* bs = app.add_subcommand("build-samples", "build a sample-brush pack from TRAIN strokes (deterministic)");
  bs->add_option("--style-rules", ba->rules, "the pack whose rules assign the style codes")->capture_default_str();
  bs->add_option("--profiles-from", ba->profiles, "the pack whose profiles draw codes without samples")
      ->capture_default_str();
  bs->add_option("-o,--output", ba->output, "pack folder to write (pack.json, samples/samples.json, LICENSE.md)")
      ->capture_default_str();
  bs->add_option("--per-code", ba->perCode, "samples kept per style code")->capture_default_str();
  bs->add_option("--check", ba->check, "TRAIN characters per code that decide whether it keeps its samples")
      ->capture_default_str();
  bs->add_option("--limit", ba->limit, "use only the first N TRAIN characters (0: all)")->capture_default_str();
  bs->callback([&ctx, ba] { ctx.exitCode = runBuildSamples(ctx, *ba); });

  CLI::App* eval = evalCommand(app);
  auto ea = std::make_shared<FidelityArgs>();
  auto* fid = eval->add_subcommand("fidelity", "IoU of rendered characters vs their reference outlines");
  fid->add_option("--split", ea->split, "test, train or all")->capture_default_str();
  fid->add_option("--style", ea->style, "style pack")->capture_default_str();
  fid->add_option("--size", ea->size, "raster side, px")->capture_default_str();
  fid->add_option("--worst", ea->worst, "how many worst characters to list")->capture_default_str();
  fid->add_option("--worst-dir", ea->worstDir, "write the worst characters' sheets here");
  fid->callback([&ctx, ea] { ctx.exitCode = runFidelity(ctx, *ea); });
}

}  // namespace bifa::cli
