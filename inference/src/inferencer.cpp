// Phase 2 inference (seed 000 §4.3.2.2, "Rules Design"; §3.2: the seed ran
// its grid in DRAMA, we run it in CLIPS) with the grids reference evaluator
// beside it (issue 3, "The engine").
#include "bifa/inference/inferencer.h"

#include "bifa/grids/compiler.h"

#include <algorithm>

namespace bifa::inference {

namespace {

engine::Outcome outcomeOf(std::size_t rules, std::size_t styles) {
  if (rules == 0) return engine::Outcome::NoStyle;
  if (rules == 1) return engine::Outcome::Single;
  return styles == 1 ? engine::Outcome::Agreeing : engine::Outcome::Conflicting;
}

void finish(SegmentStyle& s) {
  s.outcome = outcomeOf(s.rules.size(), s.styles.size());
  if (s.styles.size() == 1) s.style = s.styles[0];
}

const grids::Row* rowById(const grids::Grid& grid, const std::string& id) {
  // Row ids are "r<N>" with N the 1-based row number (grids/grid.h), so try
  // that index first; fall back to a scan for grids that were edited.
  if (id.size() > 1 && id[0] == 'r') {
    std::size_t n = 0;
    bool digits = true;
    for (std::size_t i = 1; i < id.size(); ++i) {
      if (id[i] < '0' || id[i] > '9') { digits = false; break; }
      n = n * 10 + std::size_t(id[i] - '0');
    }
    if (digits && n >= 1 && n <= grid.rows.size() && grid.rows[n - 1].id == id) return &grid.rows[n - 1];
  }
  for (const grids::Row& r : grid.rows)
    if (r.id == id) return &r;
  return nullptr;
}

}  // namespace

Inferencer::Inferencer(RulePack pack, engine::Analyzer analyzer, std::string clips, engine::RuleSession session)
    : m_pack(std::move(pack)), m_analyzer(std::move(analyzer)), m_clips(std::move(clips)), m_session(std::move(session)) {}

InferencerBuild Inferencer::create(RulePack pack, engine::Analyzer analyzer, InferencerOptions options) {
  InferencerBuild out;
  grids::CompileResult compiled = grids::compileToClips(pack.grid, compileOptionsFor(pack));
  out.diagnostics = std::move(compiled.diagnostics);
  if (hasErrors(out.diagnostics)) return out;
  engine::RuleSession session(options.session);
  Diagnostics loaded = session.load(compiled.clips, pack.name + ".clp");
  for (Diagnostic& d : loaded) out.diagnostics.push_back(std::move(d));
  if (hasErrors(out.diagnostics) || !session.isLoaded()) return out;
  out.inferencer.emplace(Inferencer(std::move(pack), std::move(analyzer), std::move(compiled.clips), std::move(session)));
  return out;
}

std::vector<engine::SegmentAttributes> segmentAttributes(const engine::CharacterAnalysis& analysis) {
  std::vector<engine::SegmentAttributes> out;
  out.reserve(analysis.segments.size());
  for (const engine::Segment& s : analysis.segments) out.push_back(s.attributes);
  return out;
}

std::vector<SegmentStyle> Inferencer::classify(std::span<const engine::SegmentAttributes> segments,
                                               Diagnostics* diagnostics, bool* complete) {
  engine::CharacterConclusions c = m_session.classify(segments);
  std::vector<SegmentStyle> out(segments.size());
  for (const engine::SegmentConclusions& sc : c.segments) {
    if (sc.segment < 0 || std::size_t(sc.segment) >= out.size()) continue;
    SegmentStyle& s = out[std::size_t(sc.segment)];
    for (const engine::Conclusion& k : sc.conclusions) {
      s.rules.push_back(k.rule);
      if (std::find(s.styles.begin(), s.styles.end(), k.style) == s.styles.end()) s.styles.push_back(k.style);
    }
  }
  for (SegmentStyle& s : out) finish(s);
  if (diagnostics)
    for (Diagnostic& d : c.diagnostics) diagnostics->push_back(std::move(d));
  if (complete) *complete = c.complete;
  return out;
}

CharacterInference Inferencer::infer(const engine::CharacterTraces& traces) {
  CharacterInference out;
  out.analysis = m_analyzer.analyze(traces);
  const std::vector<engine::SegmentAttributes> attributes = segmentAttributes(out.analysis);
  out.segments = classify(attributes, &out.diagnostics, &out.complete);
  return out;
}

std::vector<SegmentStyle> referenceStyles(const grids::Grid& grid, std::span<const engine::SegmentAttributes> segments) {
  const std::vector<engine::SegmentAttributes> copy(segments.begin(), segments.end());
  const std::vector<grids::SegmentMatch> matches = grids::evaluate(grid, copy);
  std::vector<SegmentStyle> out(matches.size());
  for (std::size_t i = 0; i < matches.size(); ++i) {
    out[i].rules = matches[i].ruleIds;
    out[i].styles = matches[i].styles;
    finish(out[i]);
  }
  return out;
}

std::vector<SegmentStyle> Inferencer::reference(std::span<const engine::SegmentAttributes> segments) const {
  return referenceStyles(m_pack.grid, segments);
}

std::vector<grids::RowExplanation> Inferencer::explain(const engine::SegmentAttributes& segment,
                                                       const std::vector<std::string>& fired) const {
  std::vector<grids::RowExplanation> out;
  for (const std::string& id : fired)
    if (const grids::Row* row = rowById(m_pack.grid, id)) out.push_back(grids::explain(*row, segment));
  return out;
}

std::vector<grids::NearMiss> Inferencer::whyNot(const engine::SegmentAttributes& segment) const {
  return grids::whyNot(m_pack.grid, segment);
}

std::vector<Disagreement> compare(const std::vector<SegmentStyle>& clips, const std::vector<SegmentStyle>& reference) {
  std::vector<Disagreement> out;
  const std::size_t n = std::max(clips.size(), reference.size());
  for (std::size_t i = 0; i < n; ++i) {
    const SegmentStyle none;
    const SegmentStyle& a = i < clips.size() ? clips[i] : none;
    const SegmentStyle& b = i < reference.size() ? reference[i] : none;
    bool same = i < clips.size() && i < reference.size() && a.outcome == b.outcome && a.style == b.style;
    if (same) {
      // Multisets: CLIPS fires in agenda order, the reference lists row order.
      std::vector<std::string> ra = a.rules, rb = b.rules, sa = a.styles, sb = b.styles;
      std::sort(ra.begin(), ra.end());
      std::sort(rb.begin(), rb.end());
      std::sort(sa.begin(), sa.end());
      std::sort(sb.begin(), sb.end());
      same = ra == rb && sa == sb;
    }
    if (!same) out.push_back({int(i), a, b});
  }
  return out;
}

}  // namespace bifa::inference
