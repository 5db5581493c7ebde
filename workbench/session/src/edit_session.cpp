#include "bifa/workbench/edit_session.h"

#include "bifa/brush/layout.h"
#include "bifa/pipeline/fidelity.h"
#include "bifa/validation/witness_drawing.h"

#include <algorithm>
#include <chrono>

namespace bifa::workbench {
namespace {

double msSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

bool superseded(std::uint64_t generation, const std::atomic<std::uint64_t>* latest) {
  return latest && latest->load(std::memory_order_acquire) > generation;
}

}  // namespace

EditSession::EditSession(inference::RulePack rules, brush::ProfileSet profiles, engine::Analyzer analyzer,
                         std::filesystem::path corpusDir, pipeline::SampleLibrary samples)
    : m_rules(std::move(rules)),
      m_shippedProfiles(profiles),
      m_analyzer(std::move(analyzer)),
      m_corpusDir(std::move(corpusDir)) {
  m_draw.name = m_rules.name;
  m_draw.rules = m_rules;
  m_draw.profiles = std::move(profiles);
  m_draw.samples = std::move(samples);
}

void EditSession::setCodes(codes::StyleCodeList codes) {
  m_rules.codes = codes;
  m_draw.rules.codes = std::move(codes);
  m_lastGrid.reset();  // the same grid may compile otherwise now
  m_pipeline.reset();
}

Refresh EditSession::refresh(const grids::Grid& grid, const engine::CharacterTraces& traces,
                             std::uint64_t generation, const std::atomic<std::uint64_t>* latest) {
  Refresh out;
  out.generation = generation;
  const auto cancelled = [&] {
    out.cancelled = superseded(generation, latest);
    return out.cancelled;
  };
  if (cancelled()) return out;

  if (!m_lastGrid || *m_lastGrid != grid || !m_pipeline) {
    // The whole grid is recompiled: CLIPS has no cheaper way to change one
    // rule's conditions, and the Yan grid compiles in a few milliseconds.
    auto start = std::chrono::steady_clock::now();
    pipeline::Style style;
    style.name = m_rules.name;
    style.rules = m_rules;
    style.rules.grid = grid;
    style.profiles = m_draw.profiles;
    pipeline::PipelineBuild build = pipeline::Pipeline::create(std::move(style), m_analyzer);
    m_pipeline = std::move(build.pipeline);
    m_compileDiagnostics = std::move(build.diagnostics);
    m_lastGrid.reset();  // set only once the report matches it
    out.times.compile = msSince(start);
    if (cancelled()) return out;

    start = std::chrono::steady_clock::now();
    m_report = validation::validateGrid(grid);
    m_lastGrid = grid;
    out.gridChanged = true;
    out.times.validate = msSince(start);
  }
  out.compiled = m_pipeline && m_pipeline->hasRules();
  out.diagnostics = m_compileDiagnostics;
  out.report = m_report;
  if (!m_pipeline || traces.strokes.empty() || cancelled()) return out;

  auto start = std::chrono::steady_clock::now();
  out.styled = m_pipeline->style(traces);
  out.times.style = msSince(start);
  if (cancelled()) {
    out.styled.reset();
    return out;
  }
  start = std::chrono::steady_clock::now();
  pipeline::Rendered rendered = pipeline::renderStyled(*out.styled, m_draw, 400, /*withSvg=*/false);
  out.times.render = msSince(start);
  out.result = std::move(rendered.image);
  // The explanations use the reference evaluator, whose firings equal the
  // compiled rules' (the differential tests), on the same analysis.
  const engine::CharacterAnalysis analysis = m_analyzer.analyze(traces);
  if (analysis.segments.size() == out.styled->segments.size())
    for (const engine::Segment& segment : analysis.segments) {
      SegmentExplanation e;
      e.attributes = segment.attributes;
      for (const grids::Row& row : grid.rows)
        if (grids::rowMatches(row, segment.attributes)) e.fired.push_back(grids::explain(row, segment.attributes));
      e.nearMisses = grids::whyNot(grid, segment.attributes);
      out.explanations.push_back(std::move(e));
    }
  out.diagnostics.insert(out.diagnostics.end(), out.styled->diagnostics.begin(), out.styled->diagnostics.end());
  out.diagnostics.insert(out.diagnostics.end(), rendered.diagnostics.begin(), rendered.diagnostics.end());
  return out;
}

AskQueue EditSession::askQueue(const std::vector<induction::Example>& labels, std::size_t n) {
  const CorpusIndex& index = corpus();
  AskQueue out = workbench::askQueue(index, labels, n);
  out.diagnostics.insert(out.diagnostics.begin(), m_corpusDiagnostics.begin(), m_corpusDiagnostics.end());
  return out;
}

const CorpusIndex& EditSession::corpus() {
  if (!m_corpus) {
    if (m_corpusDir.empty()) m_corpus = CorpusIndex();
    else m_corpus = CorpusIndex::build(m_corpusDir, m_analyzer, m_corpusDiagnostics);
  }
  return *m_corpus;
}

namespace {

// The tile of one firing: the character styled by the grid, with the
// firing's segment forced to the row's style (so a conflicting segment is
// still drawn as this row would draw it), and that segment alone for the
// highlight.
GalleryTile drawTile(pipeline::Pipeline& pipeline, const pipeline::Style& draw, const CorpusIndex& index,
                     const RowFiring& firing, const std::string& style, const brush::Font* font, int size) {
  GalleryTile tile;
  tile.firing = firing;
  tile.character = index.text(firing.character);
  tile.segment = firing.segment;
  const engine::Segment& segment = index.analysis(firing.character).segments[std::size_t(firing.segment)];
  tile.stroke = segment.stroke;
  tile.type = std::string(engine::name(segment.code));
  tile.attributes = segment.attributes;
  const double scale = double(size) / 400.0;
  for (const geometry::Point& p : segment.points) tile.trajectory.push_back(p * scale);
  tile.copybook = brush::copybookGlyph(tile.character, font, size);
  pipeline::StyledCharacter styled = pipeline.style(index.traces(firing.character));
  if (firing.segment >= int(styled.segments.size())) return tile;
  pipeline::StyledSegment& own = styled.segments[std::size_t(firing.segment)];
  own.style = style;
  own.fallback = false;
  tile.rendered = pipeline::renderStyled(styled, draw, size, /*withSvg=*/false).image;
  pipeline::StyledCharacter alone = styled;
  alone.segments = {own};
  tile.segmentInk = pipeline::renderStyled(alone, draw, size, /*withSvg=*/false).image;
  return tile;
}

}  // namespace

GalleryPage EditSession::gallery(const grids::Grid& grid, const std::string& rowId, int page, int perPage, int size) {
  GalleryPage out;
  out.rowId = rowId;
  const CorpusIndex& index = corpus();
  out.diagnostics = m_corpusDiagnostics;
  const auto start = std::chrono::steady_clock::now();
  int row = -1;
  for (int r = 0; r < int(grid.rows.size()); ++r)
    if (grid.rows[std::size_t(r)].id == rowId) row = r;
  if (row < 0) return out;
  out.rowFound = true;
  out.style = grid.rows[std::size_t(row)].style;
  if (!m_lastGrid || *m_lastGrid != grid || !m_pipeline) (void)refresh(grid, {});
  if (!m_fontTried) {
    m_fontTried = true;
    m_font = brush::openDefaultKaiFont();
  }
  const std::vector<RowFiring> firings = rowFirings(index, grid, row);
  out.total = long(firings.size());
  out.conflicting = long(std::count_if(firings.begin(), firings.end(), [](const RowFiring& f) { return f.styles.size() > 1; }));
  perPage = std::max(1, perPage);
  out.pages = int((firings.size() + std::size_t(perPage) - 1) / std::size_t(perPage));
  out.page = std::clamp(page, 0, std::max(0, out.pages - 1));
  const std::size_t first = std::size_t(out.page) * std::size_t(perPage);
  for (std::size_t k = first; k < std::min(firings.size(), first + std::size_t(perPage)) && m_pipeline; ++k)
    out.tiles.push_back(drawTile(*m_pipeline, m_draw, index, firings[k], out.style, m_font ? &*m_font : nullptr, size));
  out.milliseconds = msSince(start);
  return out;
}

CorpusReport EditSession::corpusReport(const grids::Grid& grid) {
  const CorpusIndex& index = corpus();
  if (!m_vectors) m_vectors = corpusVectors(index);
  return workbench::corpusReport(index, *m_vectors, grid);
}

FindingPicture EditSession::findingPicture(const grids::Grid& grid, const validation::Finding& finding, int size) {
  FindingPicture out;
  if (!m_lastGrid || *m_lastGrid != grid || !m_pipeline) (void)refresh(grid, {});
  const std::string base(engine::name(finding.group));
  if (finding.witness) {
    // The witness as the brush draws a segment of its type, in each style
    // in dispute (or the base code of a gap), on a nine-grid.
    std::vector<std::string> styles = finding.styles.empty() ? std::vector<std::string>{base} : finding.styles;
    for (const std::string& style : styles) {
      pipeline::StyledCharacter witness;
      witness.trajectories = 1;
      pipeline::StyledSegment segment;
      segment.type = base;
      segment.style = style;
      segment.points = validation::witnessTrajectory(*finding.witness);
      witness.segments.push_back(std::move(segment));
      geometry::GreyImage image = pipeline::renderStyled(witness, m_draw, size, /*withSvg=*/false).image;
      brush::overlayGuide(image, brush::Guide::Jiu);
      out.witnesses.emplace_back(style, std::move(image));
    }
  }
  if (finding.corpus.examples.empty() || !m_pipeline) return out;
  // "永#3": the character and its 1-based segment (corpusVectors).
  out.exampleLabel = finding.corpus.examples.front();
  const std::size_t hash = out.exampleLabel.rfind('#');
  if (hash == std::string::npos) return out;
  const std::string text = out.exampleLabel.substr(0, hash);
  const int segment = std::atoi(out.exampleLabel.c_str() + hash + 1) - 1;
  const CorpusIndex& index = corpus();
  for (std::size_t c = 0; c < index.size(); ++c) {
    if (index.text(c) != text || segment < 0 || segment >= int(index.analysis(c).segments.size())) continue;
    RowFiring firing;
    firing.character = c;
    firing.segment = segment;
    const grids::SegmentMatch match = grids::evaluate(grid, {index.analysis(c).segments[std::size_t(segment)].attributes})[0];
    firing.rules = match.ruleIds;
    firing.styles = match.styles;
    if (!m_fontTried) {
      m_fontTried = true;
      m_font = brush::openDefaultKaiFont();
    }
    out.example = drawTile(*m_pipeline, m_draw, index, firing, finding.styles.empty() ? base : finding.styles[0],
                           m_font ? &*m_font : nullptr, size);
    break;
  }
  return out;
}

namespace {

// The TEST segments the grid styles with `code`, as (character, segment),
// in corpus order.
std::vector<std::pair<std::size_t, int>> testSegmentsOf(const CorpusIndex& index, const grids::Grid& grid,
                                                        const std::string& code) {
  std::vector<std::pair<std::size_t, int>> out;
  for (std::size_t c = 0; c < index.size(); ++c) {
    if (index.character(c).split() != corpus::Split::Test) continue;
    const std::vector<inference::SegmentStyle> styles =
        inference::referenceStyles(grid, inference::segmentAttributes(index.analysis(c)));
    for (int k = 0; k < int(styles.size()); ++k)
      if (styles[std::size_t(k)].style == code) out.emplace_back(c, k);
  }
  return out;
}

}  // namespace

CodeFidelity EditSession::codeFidelity(const grids::Grid& grid, const std::string& code, int maxStrokes, int size) {
  CodeFidelity out;
  out.code = code;
  if (!m_lastGrid || *m_lastGrid != grid || !m_pipeline) (void)refresh(grid, {});
  if (!m_pipeline) return out;
  const CorpusIndex& index = corpus();
  // One entry per stroke (a stroke may hold several segments of the code).
  std::vector<std::pair<std::size_t, int>> strokes;
  for (const auto& [c, k] : testSegmentsOf(index, grid, code)) {
    const std::pair<std::size_t, int> stroke{c, index.analysis(c).segments[std::size_t(k)].stroke};
    if (strokes.empty() || strokes.back() != stroke) strokes.push_back(stroke);
  }
  const std::size_t stride = std::max<std::size_t>(1, (strokes.size() + std::size_t(maxStrokes) - 1) / std::size_t(std::max(1, maxStrokes)));
  double shipped = 0, edited = 0;
  for (std::size_t i = 0; i < strokes.size(); i += stride) {
    const auto [c, stroke] = strokes[i];
    const corpus::CorpusCharacter& character = index.character(c);
    std::vector<pipeline::Outline> outlines;
    for (const corpus::CorpusStroke& s : character.strokes) outlines.push_back(corpus::outlinePolygons(s));
    const pipeline::StyledCharacter styled = m_pipeline->style(index.traces(c));
    const pipeline::CharacterScore a = pipeline::scoreCharacter(styled, m_shippedProfiles, outlines, size, true);
    const pipeline::CharacterScore b = pipeline::scoreCharacter(styled, m_draw.profiles, outlines, size, true);
    if (stroke >= int(a.strokeIou.size()) || stroke >= int(b.strokeIou.size())) continue;
    shipped += a.strokeIou[std::size_t(stroke)];
    edited += b.strokeIou[std::size_t(stroke)];
    ++out.strokes;
  }
  if (out.strokes > 0) {
    out.shipped = shipped / out.strokes;
    out.edited = edited / out.strokes;
  }
  return out;
}

ProfilePreview EditSession::profilePreview(const grids::Grid& grid, const std::string& code, int size) {
  ProfilePreview out;
  out.code = code;
  if (!m_lastGrid || *m_lastGrid != grid || !m_pipeline) (void)refresh(grid, {});
  if (!m_pipeline) return out;
  const CorpusIndex& index = corpus();
  const std::vector<std::pair<std::size_t, int>> segments = testSegmentsOf(index, grid, code);
  if (segments.empty()) return out;
  RowFiring firing;
  firing.character = segments.front().first;
  firing.segment = segments.front().second;
  if (!m_fontTried) {
    m_fontTried = true;
    m_font = brush::openDefaultKaiFont();
  }
  out.tile = drawTile(*m_pipeline, m_draw, index, firing, code, m_font ? &*m_font : nullptr, size);
  out.found = true;
  return out;
}

PageResult EditSession::page(const grids::Grid& grid, const std::string& text, const pipeline::PageOptions& options) {
  PageResult out;
  if (!m_lastGrid || *m_lastGrid != grid || !m_pipeline) (void)refresh(grid, {});
  if (!m_pipeline) return out;
  // One lookup per UTF-8 character (its lead byte gives its length).
  std::vector<std::string> texts;
  for (std::size_t i = 0; i < text.size();) {
    const auto lead = static_cast<unsigned char>(text[i]);
    const std::size_t n = lead < 0x80 ? 1 : lead < 0xE0 ? 2 : lead < 0xF0 ? 3 : 4;
    texts.push_back(text.substr(i, n));
    i += n;
  }
  std::vector<engine::CharacterTraces> characters;
  for (corpus::CharacterLoad& load : corpus::loadCharacters(m_corpusDir, texts)) {
    out.diagnostics.insert(out.diagnostics.end(), load.diagnostics.begin(), load.diagnostics.end());
    if (load.character) characters.push_back(corpus::tracesOf(*load.character));
  }
  if (!m_fontTried) {
    m_fontTried = true;
    m_font = brush::openDefaultKaiFont();
  }
  out.image = pipeline::copybookPage(*m_pipeline, m_draw, characters, options, m_font ? &*m_font : nullptr,
                                     out.diagnostics);
  return out;
}

}  // namespace bifa::workbench
