#include "bifa/pipeline/pipeline.h"

#include "bifa/brush/svg.h"
#include "bifa/engine/codes.h"
#include "bifa/inference/inferencer.h"
#include "bifa/inference/pack.h"
#include "bifa/shapes/sample_choice.h"
#include "bifa/shapes/samples.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace bifa::pipeline {
namespace {

Diagnostic error(std::string code, std::string message) {
  Diagnostic d;
  d.code = std::move(code);
  d.message = std::move(message);
  return d;
}

void append(Diagnostics& to, const Diagnostics& from) { to.insert(to.end(), from.begin(), from.end()); }

std::string joinRules(const std::vector<std::string>& rules) {
  std::string out;
  for (const std::string& r : rules) out += (out.empty() ? "" : "+") + r;
  return out;
}

}  // namespace

StyleLoad loadStyle(const std::string& nameOrDir, const std::filesystem::path& stylesDir) {
  StyleLoad out;
  inference::StylePackLoad rules = inference::loadStylePack(nameOrDir, stylesDir);
  append(out.diagnostics, rules.diagnostics);
  if (!rules.ok()) return out;
  if (rules.pack.profilesPath.empty()) {
    out.diagnostics.push_back(
        error("pipeline.no-profiles", "style pack '" + rules.pack.name + "' has no profiles.json: nothing to draw with"));
    return out;
  }
  brush::StylePackParseResult profiles = brush::loadStylePack(rules.pack.profilesPath.string(), rules.pack.codes);
  append(out.diagnostics, profiles.diagnostics);
  if (!profiles.ok()) return out;
  SampleLibrary samples;
  if (!rules.pack.samplesPath.empty()) {
    // The sample brush (issue 17): any error in the samples file fails the
    // style, as a bad profiles file does.
    shapes::SamplesLoad read = shapes::readSamples(rules.pack.samplesPath);
    append(out.diagnostics, read.diagnostics);
    if (!read.ok()) return out;
    for (shapes::SampleEntry& e : read.document.samples) {
      if (e.code.empty()) {
        Diagnostic d = error("pipeline.sample-without-code",
                             "a sample in " + rules.pack.samplesPath.string() + " names no style code; ignored");
        d.severity = Severity::Warning;
        d.where.file = rules.pack.samplesPath.string();
        out.diagnostics.push_back(std::move(d));
        continue;
      }
      samples[e.code].push_back(std::move(e.stroke));
    }
  }
  Style s;
  s.samples = std::move(samples);
  s.name = rules.pack.name;
  s.rules = std::move(rules.pack);
  s.profiles = std::move(profiles.pack);
  out.style = std::move(s);
  return out;
}

std::optional<Style> styleFromPack(inference::PackVerification& verified, Diagnostics& diagnostics) {
  const std::string* profilesText = verified.tree.find("profiles.json");
  if (!profilesText) {
    diagnostics.push_back(error("pipeline.no-profiles", "the pack has no profiles.json: nothing to draw with"));
    return std::nullopt;
  }
  brush::StylePackParseResult profiles = brush::parseStylePack(*profilesText, "profiles.json", verified.pack.codes);
  append(diagnostics, profiles.diagnostics);
  if (!profiles.ok()) return std::nullopt;
  Style style;
  if (const std::string* samplesText = verified.tree.find("samples/samples.json")) {
    shapes::SamplesLoad read = shapes::parseSamples(*samplesText, "samples/samples.json");
    append(diagnostics, read.diagnostics);
    if (!read.ok()) return std::nullopt;
    // As loadStyle: a sample naming no code serves none.
    for (shapes::SampleEntry& e : read.document.samples)
      if (!e.code.empty()) style.samples[e.code].push_back(std::move(e.stroke));
  }
  style.name = verified.pack.name;
  style.rules = std::move(verified.pack);
  style.profiles = std::move(profiles.pack);
  return style;
}

Pipeline::Pipeline(Style style, engine::Analyzer analyzer, std::unique_ptr<inference::Inferencer> inferencer)
    : m_style(std::move(style)), m_analyzer(std::move(analyzer)), m_inferencer(std::move(inferencer)) {}
Pipeline::~Pipeline() = default;
Pipeline::Pipeline(Pipeline&&) noexcept = default;
Pipeline& Pipeline::operator=(Pipeline&&) noexcept = default;

PipelineBuild Pipeline::create(Style style, engine::Analyzer analyzer) {
  PipelineBuild out;
  inference::InferencerBuild build = inference::Inferencer::create(style.rules, analyzer);
  append(out.diagnostics, build.diagnostics);
  std::unique_ptr<inference::Inferencer> inf;
  if (build.inferencer) {
    inf = std::make_unique<inference::Inferencer>(std::move(*build.inferencer));
  } else {
    // Phase 2 unavailable: seed 000 §4.3 still gives every segment its base
    // code from phase 1, and every pack has a base-code profile.
    Diagnostic d = error("pipeline.no-rules", "the grid of '" + style.name +
                                                  "' did not compile or load; every segment uses its base code");
    d.severity = Severity::Warning;
    out.diagnostics.push_back(d);
  }
  out.pipeline = Pipeline(std::move(style), std::move(analyzer), std::move(inf));
  return out;
}

StyledCharacter Pipeline::style(const engine::CharacterTraces& traces) {
  StyledCharacter out;
  out.id = traces.id;
  out.trajectories = int(traces.strokes.size());
  engine::CharacterAnalysis analysis;
  std::vector<inference::SegmentStyle> styles;
  if (m_inferencer) {
    inference::CharacterInference r = m_inferencer->infer(traces);
    append(out.diagnostics, r.analysis.diagnostics);
    append(out.diagnostics, r.diagnostics);
    analysis = std::move(r.analysis);
    styles = std::move(r.segments);
  } else {
    analysis = m_analyzer.analyze(traces);
    append(out.diagnostics, analysis.diagnostics);
  }
  out.segments.reserve(analysis.segments.size());
  for (std::size_t k = 0; k < analysis.segments.size(); ++k) {
    const engine::Segment& seg = analysis.segments[k];
    StyledSegment s;
    s.stroke = seg.stroke;
    s.statedName = analysis.strokes[std::size_t(seg.stroke)].namedBy == engine::NamedBy::Stated;
    s.type = std::string(engine::name(seg.code));
    s.points = seg.points;
    s.style = s.type;
    s.fallback = true;
    if (k < styles.size()) {
      const inference::SegmentStyle& st = styles[k];
      if (st.style) {
        s.style = *st.style;
        s.rule = joinRules(st.rules);
        s.fallback = false;
      } else if (!st.styles.empty()) {
        // Conflicting rules (seed 000 §4.3.2: the first conclusion wins, as
        // CLIPS's agenda fires it first); the first fired rule concluded it.
        s.style = st.styles.front();
        s.rule = st.rules.empty() ? "" : st.rules.front();
      }
    }
    out.segments.push_back(std::move(s));
  }
  out.strokes = std::move(analysis.strokes);
  // Corners inside one trajectory (compound strokes such as 横折): both
  // sides of the cut know the turn, for profiles with join deltas.
  for (std::size_t k = 1; k < out.segments.size(); ++k) {
    StyledSegment& a = out.segments[k - 1];
    StyledSegment& b = out.segments[k];
    if (a.stroke != b.stroke) continue;
    const double turn = brush::joinTurn(a.points, b.points);
    a.end = {true, turn};
    b.start = {true, turn};
  }
  return out;
}

brush::CharacterInput brushInput(const StyledCharacter& styled, const std::string& text) {
  brush::CharacterInput c;
  c.meta.id = styled.id;
  c.meta.text = text;
  c.trajectories = styled.trajectories;
  c.strokes.reserve(styled.segments.size());
  for (std::size_t k = 0; k < styled.segments.size(); ++k) {
    const StyledSegment& s = styled.segments[k];
    c.strokes.push_back({s.points, {int(k), s.type, s.style, s.rule, s.statedName}, s.start, s.end});
  }
  return c;
}

bool checkSize(int& size, Diagnostics& diagnostics) {
  int h = size;
  const bool ok = brush::checkOutputSize(size, h, diagnostics);
  return ok;
}

namespace {

// The sample brush in front of any sink: the profile brush sweeps every
// segment; a segment whose style code has samples has its outline replaced
// by the transferred sample's before the sink sees it.
struct SampleSink : brush::StrokeSink {
  brush::StrokeSink& target;
  const StyledCharacter& styled;
  const SampleLibrary& samples;
  double scale;
  std::vector<int>* used;
  Diagnostics& diagnostics;
  SampleSink(brush::StrokeSink& t, const StyledCharacter& c, const SampleLibrary& s, double k, std::vector<int>* u,
             Diagnostics& d)
      : target(t), styled(c), samples(s), scale(k), used(u), diagnostics(d) {}
  void beginCharacter(const brush::CharacterMeta& c) override { target.beginCharacter(c); }
  void stroke(const brush::StrokeMeta& m, const std::vector<brush::Polyline>& o) override {
    std::vector<brush::Polyline> t = transferred(m);
    // The raster fills one character's outlines together with the non-zero
    // rule: a transferred outline wound against the profile brush's would
    // cancel it where they overlap (a hole at the crossing), so it takes the
    // winding of the profile's outline for the same segment.
    if (!t.empty() && (signedArea(t[0]) > 0) != (windingOf(o) > 0)) std::reverse(t[0].begin(), t[0].end());
    target.stroke(m, t.empty() ? o : t);
  }
  void endCharacter() override { target.endCharacter(); }
  static double signedArea(const geometry::Polyline& p) {
    double a = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const geometry::Point& u = p[i];
      const geometry::Point& v = p[(i + 1) % p.size()];
      a += u.x * v.y - v.x * u.y;
    }
    return 0.5 * a;
  }
  // The profile brush's winding for this stroke: the sign of its largest
  // polygon's area (positive when it drew nothing).
  static double windingOf(const std::vector<brush::Polyline>& o) {
    double best = 0;
    for (const geometry::Polyline& p : o) {
      const double a = signedArea(p);
      if (std::abs(a) > std::abs(best)) best = a;
    }
    return best == 0 ? 1.0 : best;
  }
  // The sample brush's outline for segment m.index, or {} for the profile's.
  std::vector<brush::Polyline> transferred(const brush::StrokeMeta& m) const {
    if (samples.empty() || m.index < 0 || std::size_t(m.index) >= styled.segments.size()) return {};
    const auto it = samples.find(m.style);
    if (it == samples.end() || it->second.empty()) return {};
    const StyledSegment& segment = styled.segments[std::size_t(m.index)];
    // A sample is a whole stroke, caps at both ends: it goes on a segment that
    // is a whole trajectory; the pieces of a compound stroke keep their
    // profiles and joins (docs/shapes.md, "The sample brush").
    if (segment.start.joined || segment.end.joined) return {};
    const geometry::Polyline& points = segment.points;
    const shapes::SampleChoice pick = shapes::chooseSample(it->second, points);
    shapes::Transfer t;
    if (pick.index >= 0) t = shapes::transferStroke(it->second[std::size_t(pick.index)], points);
    if (pick.index < 0 || t.outline.size() < 3) {
      Diagnostic d = error("pipeline.sample-fallback", "segment " + std::to_string(m.index + 1) + " (" + m.style +
                                                           "): no sample transfers onto it; drawn by its profile");
      d.severity = Severity::Warning;
      diagnostics.push_back(std::move(d));
      return {};
    }
    if (used && std::size_t(m.index) < used->size()) (*used)[std::size_t(m.index)] = pick.index;
    geometry::Polyline outline = std::move(t.outline);
    for (geometry::Point& p : outline) p *= scale;
    return {std::move(outline)};
  }
};

Rendered renderWith(const StyledCharacter& styled, const brush::ProfileSet& profiles, const SampleLibrary* samples,
                    int size, bool withSvg, std::vector<int>* samplesUsed) {
  Rendered out;
  if (samplesUsed) samplesUsed->assign(styled.segments.size(), -1);
  if (!checkSize(size, out.diagnostics)) return out;
  const brush::CharacterInput input = brushInput(styled);
  brush::RenderOptions options;
  options.width = options.height = size;
  // One sweep, two sinks: the raster and the SVG see the same outlines.
  struct Tee : brush::StrokeSink {
    brush::RasterCanvas raster;
    brush::SvgWriter svg;
    bool withSvg;
    Tee(int n, bool s) : raster(n, n), svg(n, n), withSvg(s) {}
    void beginCharacter(const brush::CharacterMeta& c) override {
      raster.beginCharacter(c);
      if (withSvg) svg.beginCharacter(c);
    }
    void stroke(const brush::StrokeMeta& m, const std::vector<brush::Polyline>& o) override {
      raster.stroke(m, o);
      if (withSvg) svg.stroke(m, o);
    }
    void endCharacter() override {
      raster.endCharacter();
      if (withSvg) svg.endCharacter();
    }
  } tee(size, withSvg);
  if (samples && !samples->empty()) {
    SampleSink sink(tee, styled, *samples, size / 400.0, samplesUsed, out.diagnostics);
    append(out.diagnostics, brush::renderCharacter(input, profiles, options, sink));
  } else {
    append(out.diagnostics, brush::renderCharacter(input, profiles, options, tee));
  }
  out.image = tee.raster.takeImage();
  if (withSvg) out.svg = tee.svg.document();
  return out;
}

}  // namespace

Diagnostics drawStyled(const StyledCharacter& styled, const Style& style, const brush::RenderOptions& options,
                       brush::StrokeSink& sink, const std::string& text) {
  Diagnostics out;
  const brush::CharacterInput input = brushInput(styled, text);
  SampleSink wrap(sink, styled, style.samples, options.width / 400.0, nullptr, out);
  append(out, brush::renderCharacter(input, style.profiles, options, wrap));
  return out;
}

Rendered renderStyled(const StyledCharacter& styled, const brush::ProfileSet& profiles, int size, bool withSvg) {
  return renderWith(styled, profiles, nullptr, size, withSvg, nullptr);
}

Rendered renderStyled(const StyledCharacter& styled, const Style& style, int size, bool withSvg,
                      std::vector<int>* samplesUsed) {
  return renderWith(styled, style.profiles, &style.samples, size, withSvg, samplesUsed);
}

std::vector<brush::SheetLabel> segmentLabels(const StyledCharacter& styled, int size) {
  std::vector<brush::SheetLabel> labels;
  const double k = size / 400.0;
  for (const StyledSegment& s : styled.segments) {
    if (s.points.empty()) continue;
    const geometry::Point mid = geometry::pointAt(s.points, 0.5 * geometry::length(s.points));
    std::string text = s.style;
    if (!s.rule.empty()) text += " " + s.rule;
    // Beside the stroke, not on it: a few px right of and below its middle.
    labels.push_back({{mid.x * k + 6.0, mid.y * k + 4.0}, text});
  }
  return labels;
}

geometry::GreyImage characterSheet(const StyledCharacter& styled, const engine::CharacterTraces& traces,
                                   const geometry::GreyImage& copybook, const geometry::GreyImage& result,
                                   const brush::Font* font, const std::string& resultTitle,
                                   const std::string& copybookTitle, Diagnostics& diagnostics) {
  std::vector<geometry::Polyline> lines;
  for (const engine::Trajectory& t : traces.strokes) lines.push_back(t.points);
  brush::Sheet sheet;
  sheet.paneSize = 400;
  sheet.copybook = copybook;
  sheet.result = result;
  sheet.trajectories = brush::drawTrajectories(lines, 400);
  sheet.labels = segmentLabels(styled, 400);
  sheet.titles[0] = copybookTitle;
  sheet.titles[1] = resultTitle;
  return brush::composeSheet(sheet, font, diagnostics);
}

geometry::GreyImage copybookPage(Pipeline& pipeline, const Style& style,
                                 const std::vector<engine::CharacterTraces>& characters, const PageOptions& options,
                                 const brush::Font* font, Diagnostics& diagnostics) {
  int cell = options.cellSize;
  if (!checkSize(cell, diagnostics)) return {};
  const auto located = [&diagnostics](const Diagnostics& from, std::size_t i) {
    for (Diagnostic d : from) {
      if (d.where.path.empty()) d.where.path = "characters[" + std::to_string(i) + "]";
      diagnostics.push_back(std::move(d));
    }
  };
  std::vector<geometry::GreyImage> cells, copy;
  for (std::size_t i = 0; i < characters.size(); ++i) {
    const StyledCharacter styled = pipeline.style(characters[i]);
    located(styled.diagnostics, i);
    Rendered r = renderStyled(styled, style, cell, /*withSvg=*/false);
    located(r.diagnostics, i);
    cells.push_back(std::move(r.image));
    if (options.withCopybook) copy.push_back(brush::copybookGlyph(characters[i].id, font, cell));
  }
  brush::PageLayout layout;
  layout.cellSize = cell;
  layout.flow = brush::PageFlow::ColumnsRightToLeft;
  layout.perLine = brush::perLineFor(int(cells.size()), std::max(1, options.columns));
  layout.guide = options.guide;
  geometry::GreyImage page = brush::composePage(cells, layout, diagnostics);
  // Seed Figure 5.5: the original page on the left, the result on the right.
  if (options.withCopybook) page = brush::sideBySide(brush::composePage(copy, layout, diagnostics), page);
  return page;
}

}  // namespace bifa::pipeline
