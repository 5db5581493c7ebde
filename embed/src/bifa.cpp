// The C embedding API (bifa/bifa.h, issue 15) over bifa::inference (pack
// verification), bifa::pipeline (phases 1 and 2, the brush) and
// bifa::engine (the traces reader). Every entry point catches everything:
// no C++ exception may unwind into a C caller.
#include "bifa/bifa.h"

#include "bifa/brush/render.h"
#include "bifa/brush/svg.h"
#include "bifa/engine/analysis_json.h"
#include "bifa/engine/stroke_model.h"
#include "bifa/engine/traces_io.h"
#include "bifa/inference/pack.h"
#include "bifa/pipeline/pipeline.h"
#include "bifa/shapes/samples.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <new>
#include <optional>
#include <string>
#include <vector>

namespace bifa::embed {
extern const unsigned char kPhase1Model[];
extern const std::size_t kPhase1ModelSize;
}  // namespace bifa::embed

// The objects behind the header's handles. Each result owns the storage its
// public struct points into, so one *_free releases all of it.
struct bifa_pack {
  std::shared_ptr<const bifa::pipeline::Style> style;  // shared with the characters it styles
  std::optional<bifa::pipeline::Pipeline> pipeline;
  std::string name;
  std::string diagnostics;
};

struct bifa_character_priv {
  std::shared_ptr<const bifa::pipeline::Style> style;  // the brush bifa_render draws with
  bifa::pipeline::StyledCharacter styled;
  std::vector<bifa_stroke> strokes;
  std::vector<bifa_segment> segments;
  std::vector<std::string> names;  // backing for bifa_stroke::name
  std::string diagnostics;
};

struct bifa_rendering_priv {
  bifa::geometry::GreyImage image;
  std::vector<std::string> paths;
  std::vector<const char*> pathPointers;
  std::string svg;
};

struct bifa_traces_priv {
  bifa::engine::TracesDocument document;
  std::vector<std::vector<bifa_point>> points;
  std::vector<std::vector<bifa_trajectory>> trajectories;
  std::vector<std::string> names;
  std::vector<bifa_traced_character> characters;
};

namespace {

using bifa::Diagnostic;
using bifa::Diagnostics;
using bifa::Severity;

// Copies `text` into the fixed buffer, cut at a UTF-8 boundary (never in
// the middle of a multi-byte character) so the message stays valid UTF-8.
bifa_error makeError(bifa_status status, const std::string& text) {
  bifa_error e;
  e.status = status;
  std::size_t n = std::min(text.size(), std::size_t(BIFA_MESSAGE_SIZE - 1));
  if (n < text.size())
    while (n > 0 && (static_cast<unsigned char>(text[n]) & 0xC0) == 0x80) --n;
  std::memcpy(e.message, text.data(), n);
  e.message[n] = '\0';
  return e;
}

bifa_error ok() { return makeError(BIFA_OK, ""); }

// One diagnostic a line, the CLI's format ("file:line: error: message [code]").
std::string joined(const Diagnostics& diagnostics, bool errors) {
  std::string out;
  for (const Diagnostic& d : diagnostics) {
    if ((d.severity == Severity::Error) != errors) continue;
    out += (out.empty() ? "" : "\n") + bifa::format(d);
  }
  return out;
}

// Runs `body` and turns any escaping exception into BIFA_ERROR_INTERNAL.
template <typename Body>
bifa_error guarded(Body&& body) noexcept {
  try {
    return body();
  } catch (const std::bad_alloc&) {
    return makeError(BIFA_ERROR_INTERNAL, "out of memory");
  } catch (const std::exception& e) {
    return makeError(BIFA_ERROR_INTERNAL, std::string("internal error: ") + e.what());
  } catch (...) {
    return makeError(BIFA_ERROR_INTERNAL, "internal error");
  }
}

// The pipeline's Style from a verified tree: verification already read and
// checked every file, so nothing is read from disk twice (a zip has no disk
// paths at all).
std::optional<bifa::pipeline::Style> styleFrom(bifa::inference::PackVerification& v, Diagnostics& diagnostics) {
  const std::string* profilesText = v.tree.find("profiles.json");
  if (!profilesText) {
    diagnostics.push_back({Severity::Error, "pipeline.no-profiles", "the pack has no profiles.json", {}});
    return std::nullopt;
  }
  bifa::brush::StylePackParseResult profiles = bifa::brush::parseStylePack(*profilesText, "profiles.json", v.pack.codes);
  diagnostics.insert(diagnostics.end(), profiles.diagnostics.begin(), profiles.diagnostics.end());
  if (!profiles.ok()) return std::nullopt;
  bifa::pipeline::Style style;
  if (const std::string* samplesText = v.tree.find("samples/samples.json")) {
    bifa::shapes::SamplesLoad read = bifa::shapes::parseSamples(*samplesText, "samples/samples.json");
    diagnostics.insert(diagnostics.end(), read.diagnostics.begin(), read.diagnostics.end());
    if (!read.ok()) return std::nullopt;
    // As pipeline::loadStyle: a sample naming no code serves none.
    for (bifa::shapes::SampleEntry& e : read.document.samples)
      if (!e.code.empty()) style.samples[e.code].push_back(std::move(e.stroke));
  }
  style.name = v.pack.name;
  style.rules = std::move(v.pack);
  style.profiles = std::move(profiles.pack);
  return style;
}

// The learned namer built into the library (`bifa infer`'s default model).
bifa::engine::Analyzer builtInAnalyzer(Diagnostics& diagnostics) {
  const std::string_view text(reinterpret_cast<const char*>(bifa::embed::kPhase1Model), bifa::embed::kPhase1ModelSize);
  std::optional<bifa::engine::StrokeModel> model =
      bifa::engine::StrokeModel::parse(text, "phase1_mlp.txt (built in)", diagnostics);
  if (!model) return bifa::engine::Analyzer(nullptr);
  return bifa::engine::Analyzer(std::make_shared<const bifa::engine::StrokeModel>(std::move(*model)));
}

// Entry-point cleaning of one trajectory (the analyzer's own checks follow).
std::string badTrajectory(const bifa_trajectory& t, std::size_t index) {
  const std::string where = "strokes[" + std::to_string(index) + "]";
  if (t.point_count < 2) return where + ": " + std::to_string(t.point_count) + " point(s); a stroke needs at least 2";
  if (!t.points) return where + ": points is NULL";
  for (std::size_t i = 0; i < t.point_count; ++i) {
    if (!std::isfinite(t.points[i].x) || !std::isfinite(t.points[i].y))
      return where + ".points[" + std::to_string(i) + "]: not a finite number";
    if (t.pressure && !std::isfinite(t.pressure[i])) return where + ".pressure[" + std::to_string(i) + "]: not a finite number";
  }
  if (t.name && !bifa::engine::strokeClassFromName(t.name)) return where + ": unknown stated name \"" + t.name + "\"";
  return {};
}

bifa::engine::Trajectory toTrajectory(const bifa_trajectory& t) {
  bifa::engine::Trajectory out;
  out.points.reserve(t.point_count);
  for (std::size_t i = 0; i < t.point_count; ++i) out.points.emplace_back(t.points[i].x, t.points[i].y);
  if (t.pressure) out.pressure.assign(t.pressure, t.pressure + t.point_count);
  if (t.name) out.statedName = bifa::engine::strokeClassFromName(t.name);
  return out;
}

// The public view of a styled character; every pointer goes into `p`.
void fillCharacter(bifa_character_priv& p, bifa_character& c) {
  const bifa::pipeline::StyledCharacter& s = p.styled;
  p.names.reserve(s.strokes.size());
  for (const bifa::engine::StrokeResult& r : s.strokes) p.names.emplace_back(r.valid ? bifa::engine::name(r.name) : "");
  for (std::size_t k = 0; k < s.strokes.size(); ++k) {
    const bifa::engine::StrokeResult& r = s.strokes[k];
    p.strokes.push_back({p.names[k].c_str(), bifa::engine::namedByName(r.namedBy), r.confidence,
                         std::size_t(r.firstSegment), std::size_t(r.segmentCount)});
  }
  for (const bifa::pipeline::StyledSegment& g : s.segments)
    p.segments.push_back({std::size_t(g.stroke), g.type.c_str(), g.style.c_str(), g.rule.c_str(), g.fallback ? 1 : 0});
  p.diagnostics = joined(s.diagnostics, false);
  c.strokes = p.strokes.data();
  c.stroke_count = p.strokes.size();
  c.segments = p.segments.data();
  c.segment_count = p.segments.size();
  c.diagnostics = p.diagnostics.c_str();
}

// The raster, the SVG document and each segment's path data from one sweep,
// so the three always show the same outlines (as pipeline::renderStyled).
struct Tee : bifa::brush::StrokeSink {
  bifa::brush::RasterCanvas raster;
  bifa::brush::SvgWriter svg;
  std::vector<std::string> paths;
  explicit Tee(int n, std::size_t segments) : raster(n, n), svg(n, n), paths(segments) {}
  void beginCharacter(const bifa::brush::CharacterMeta& c) override {
    raster.beginCharacter(c);
    svg.beginCharacter(c);
  }
  void stroke(const bifa::brush::StrokeMeta& m, const std::vector<bifa::brush::Polyline>& outline) override {
    raster.stroke(m, outline);
    svg.stroke(m, outline);
    if (m.index < 0 || std::size_t(m.index) >= paths.size()) return;
    std::string& d = paths[std::size_t(m.index)];
    char buf[64];
    for (const bifa::brush::Polyline& poly : outline) {
      for (std::size_t i = 0; i < poly.size(); ++i) {
        std::snprintf(buf, sizeof buf, "%s%s%.2f %.2f", d.empty() ? "" : " ", i == 0 ? "M" : "L", poly[i].x, poly[i].y);
        d += buf;
      }
      if (!poly.empty()) d += " Z";
    }
  }
  void endCharacter() override {
    raster.endCharacter();
    svg.endCharacter();
  }
};

}  // namespace

extern "C" {

int bifa_version(void) { return BIFA_API_VERSION; }

const char* bifa_version_string(void) { return BIFA_VERSION_STRING; }

bifa_error bifa_open(const char* path, bifa_pack** out) {
  if (!out) return makeError(BIFA_ERROR_ARGUMENT, "bifa_open: out is NULL");
  *out = nullptr;
  if (!path) return makeError(BIFA_ERROR_ARGUMENT, "bifa_open: path is NULL");
  return guarded([&]() -> bifa_error {
    // Loading a pack always verifies it first (issue 15), the same call as
    // `bifa pack verify`.
    bifa::inference::PackVerification v = bifa::inference::verifyPack(path);
    if (!v.ok()) return makeError(BIFA_ERROR_PACK, std::string(path) + ": refused\n" + joined(v.diagnostics, true));
    Diagnostics diagnostics = v.diagnostics;
    std::optional<bifa::pipeline::Style> style = styleFrom(v, diagnostics);
    if (!style) return makeError(BIFA_ERROR_PACK, std::string(path) + ": refused\n" + joined(diagnostics, true));
    bifa::engine::Analyzer analyzer = builtInAnalyzer(diagnostics);
    if (hasErrors(diagnostics)) return makeError(BIFA_ERROR_INTERNAL, joined(diagnostics, true));
    auto pack = std::make_unique<bifa_pack>();
    pack->style = std::make_shared<const bifa::pipeline::Style>(*style);
    bifa::pipeline::PipelineBuild build = bifa::pipeline::Pipeline::create(std::move(*style), std::move(analyzer));
    diagnostics.insert(diagnostics.end(), build.diagnostics.begin(), build.diagnostics.end());
    // Verification ran these very rules in a session already: a pipeline
    // without rules here would answer otherwise than `bifa infer`.
    if (!build.pipeline || !build.pipeline->hasRules())
      return makeError(BIFA_ERROR_PACK, std::string(path) + ": the rules did not load\n" + joined(diagnostics, true));
    pack->pipeline = std::move(build.pipeline);
    pack->name = pack->style->name;
    pack->diagnostics = joined(diagnostics, false);
    *out = pack.release();
    return ok();
  });
}

void bifa_close(bifa_pack* pack) { delete pack; }

const char* bifa_pack_name(const bifa_pack* pack) { return pack ? pack->name.c_str() : ""; }

const char* bifa_pack_diagnostics(const bifa_pack* pack) { return pack ? pack->diagnostics.c_str() : ""; }

bifa_error bifa_style(bifa_pack* pack, const bifa_trajectory* strokes, size_t stroke_count, bifa_character** out) {
  if (!out) return makeError(BIFA_ERROR_ARGUMENT, "bifa_style: out is NULL");
  *out = nullptr;
  if (!pack) return makeError(BIFA_ERROR_ARGUMENT, "bifa_style: pack is NULL");
  if (stroke_count > 0 && !strokes) return makeError(BIFA_ERROR_ARGUMENT, "bifa_style: strokes is NULL");
  return guarded([&]() -> bifa_error {
    bifa::engine::CharacterTraces traces;
    for (std::size_t k = 0; k < stroke_count; ++k) {
      const std::string bad = badTrajectory(strokes[k], k);
      if (!bad.empty()) return makeError(BIFA_ERROR_TRAJECTORY, bad);
      traces.strokes.push_back(toTrajectory(strokes[k]));
    }
    auto priv = std::make_unique<bifa_character_priv>();
    priv->styled = pack->pipeline->style(traces);
    // A stroke phase 1 rejects (far outside the frame, too many strokes)
    // would leave a hole in the answer: refuse, as `bifa infer` exits 1.
    if (hasErrors(priv->styled.diagnostics))
      return makeError(BIFA_ERROR_TRAJECTORY, joined(priv->styled.diagnostics, true));
    priv->style = pack->style;
    auto character = std::make_unique<bifa_character>();
    fillCharacter(*priv, *character);
    character->priv = priv.release();
    *out = character.release();
    return ok();
  });
}

void bifa_character_free(bifa_character* character) {
  if (!character) return;
  delete character->priv;
  delete character;
}

bifa_error bifa_render(const bifa_character* character, int size, bifa_rendering** out) {
  if (!out) return makeError(BIFA_ERROR_ARGUMENT, "bifa_render: out is NULL");
  *out = nullptr;
  if (!character || !character->priv) return makeError(BIFA_ERROR_ARGUMENT, "bifa_render: character is NULL");
  return guarded([&]() -> bifa_error {
    Diagnostics diagnostics;
    if (!bifa::pipeline::checkSize(size, diagnostics)) return makeError(BIFA_ERROR_RENDER, joined(diagnostics, true));
    const bifa_character_priv& c = *character->priv;
    bifa::brush::RenderOptions options;
    options.width = options.height = size;
    Tee tee(size, c.styled.segments.size());
    Diagnostics drawn = bifa::pipeline::drawStyled(c.styled, *c.style, options, tee);
    diagnostics.insert(diagnostics.end(), drawn.begin(), drawn.end());
    if (hasErrors(diagnostics)) return makeError(BIFA_ERROR_RENDER, joined(diagnostics, true));
    auto priv = std::make_unique<bifa_rendering_priv>();
    priv->image = tee.raster.takeImage();
    priv->svg = tee.svg.document();
    priv->paths = std::move(tee.paths);
    for (const std::string& p : priv->paths) priv->pathPointers.push_back(p.c_str());
    auto r = std::make_unique<bifa_rendering>();
    r->size = size;
    r->pixels = priv->image.pixels.data();
    r->paths = priv->pathPointers.data();
    r->path_count = priv->paths.size();
    r->svg = priv->svg.c_str();
    r->priv = priv.release();
    *out = r.release();
    return ok();
  });
}

void bifa_rendering_free(bifa_rendering* rendering) {
  if (!rendering) return;
  delete rendering->priv;
  delete rendering;
}

bifa_error bifa_traces_read(const char* path, bifa_traces** out) {
  if (!out) return makeError(BIFA_ERROR_ARGUMENT, "bifa_traces_read: out is NULL");
  *out = nullptr;
  if (!path) return makeError(BIFA_ERROR_ARGUMENT, "bifa_traces_read: path is NULL");
  return guarded([&]() -> bifa_error {
    bifa::engine::TracesLoad load = bifa::engine::readTraces(path);
    if (!load.ok()) return makeError(BIFA_ERROR_TRACES, joined(load.diagnostics, true));
    auto priv = std::make_unique<bifa_traces_priv>();
    priv->document = std::move(load.document);
    const auto& characters = priv->document.characters;
    // Sized before any pointer is taken: the vectors never reallocate after.
    std::size_t strokeTotal = 0;
    for (const auto& c : characters) strokeTotal += c.strokes.size();
    priv->points.reserve(strokeTotal);
    priv->names.reserve(strokeTotal);
    priv->trajectories.resize(characters.size());
    for (std::size_t i = 0; i < characters.size(); ++i) {
      for (const bifa::engine::Trajectory& t : characters[i].strokes) {
        std::vector<bifa_point>& pts = priv->points.emplace_back();
        for (const bifa::geometry::Point& p : t.points) pts.push_back({p.x, p.y});
        const std::string& name = priv->names.emplace_back(t.statedName ? bifa::engine::name(*t.statedName) : "");
        priv->trajectories[i].push_back({pts.data(), pts.size(), t.pressure.empty() ? nullptr : t.pressure.data(),
                                         t.statedName ? name.c_str() : nullptr});
      }
      priv->characters.push_back(
          {characters[i].id.c_str(), priv->trajectories[i].data(), priv->trajectories[i].size()});
    }
    auto traces = std::make_unique<bifa_traces>();
    traces->characters = priv->characters.data();
    traces->character_count = priv->characters.size();
    traces->priv = priv.release();
    *out = traces.release();
    return ok();
  });
}

void bifa_traces_free(bifa_traces* traces) {
  if (!traces) return;
  delete traces->priv;
  delete traces;
}

}  // extern "C"
