#pragma once
// Phase 2 inference (seed 000 §4.3.2): per character, phase 1 and the
// attribute set (engine::Analyzer), then the style pack's grid compiled to
// CLIPS and run in a sandboxed engine::RuleSession. For every segment: its
// style (or none), the fired rule ids in firing order, and flags for no style
// or several styles. The grids reference evaluator runs the same grid
// directly, for differential checks (issue 3, "A reference evaluator").
//
// Honesty rule: an Inferencer sees trajectories (CharacterTraces, whose id is
// an opaque label) and the pack, never a character's identity.
#include "bifa/engine/analysis.h"
#include "bifa/engine/rule_session.h"
#include "bifa/grids/evaluator.h"
#include "bifa/inference/style_pack.h"

#include <optional>
#include <span>
#include <string>
#include <vector>

namespace bifa::inference {

// One segment's conclusion.
struct SegmentStyle {
  // The style when exactly one distinct style was concluded (one rule, or
  // several agreeing rules); nullopt when no rule fired or rules conflict.
  std::optional<std::string> style;
  std::vector<std::string> styles;  // distinct concluded styles, in order of first firing
  std::vector<std::string> rules;   // fired row ids ("r12"); CLIPS: firing order, reference: row order
  engine::Outcome outcome = engine::Outcome::NoStyle;
  bool operator==(const SegmentStyle&) const = default;
};

struct CharacterInference {
  engine::CharacterAnalysis analysis;  // phase 1 + attributes
  std::vector<SegmentStyle> segments;  // one per analysis.segments, same order
  // Analyzer diagnostics are in analysis.diagnostics; these are the rule
  // session's ("rules.no-style", "rules.several-styles", ...; paths "segments[i]").
  Diagnostics diagnostics;
  bool complete = true;  // false: the CLIPS run did not complete (see RuleSession)
};

struct InferencerOptions {
  engine::RuleSessionOptions session;  // firing limit, fact-assert path
};

// A disagreement between the CLIPS result and the reference for one segment.
struct Disagreement {
  int segment = 0;
  SegmentStyle clips;
  SegmentStyle reference;
};

struct InferencerBuild;

// Owns the pack, its compiled CLIPS text and one RuleSession holding it.
// Movable, not copyable (the session is). One thread at a time.
class Inferencer {
 public:
  // Compiles the pack's grid (grids::compileToClips) and loads it into a
  // fresh session. Fails (nullopt) on any Error diagnostic.
  [[nodiscard]] static InferencerBuild create(RulePack pack, engine::Analyzer analyzer, InferencerOptions options = {});

  // Analyzer -> segments' attributes -> RuleSession::classify.
  [[nodiscard]] CharacterInference infer(const engine::CharacterTraces& traces);
  // The CLIPS step alone, for attributes already computed. One SegmentStyle
  // per input, in input order; diagnostics/complete as in CharacterInference.
  [[nodiscard]] std::vector<SegmentStyle> classify(std::span<const engine::SegmentAttributes> segments,
                                     Diagnostics* diagnostics = nullptr, bool* complete = nullptr);
  // The grids reference evaluator on the same grid: one SegmentStyle per
  // input; `rules` in row order.
  [[nodiscard]] std::vector<SegmentStyle> reference(std::span<const engine::SegmentAttributes> segments) const;

  // Explanation: for each rule of `fired` (row ids, in the given order), each
  // non-don't-care cell's condition and the segment's value that met it.
  // Ids that name no row are skipped.
  [[nodiscard]] std::vector<grids::RowExplanation> explain(const engine::SegmentAttributes& segment,
                                             const std::vector<std::string>& fired) const;
  // Why-not: the other rows of the same INPUT that did not match, in row
  // order, each with its first failing cell and by how much.
  [[nodiscard]] std::vector<grids::NearMiss> whyNot(const engine::SegmentAttributes& segment) const;

  const RulePack& pack() const { return m_pack; }
  const std::string& clips() const { return m_clips; }  // the compiled rules as loaded
  const engine::Analyzer& analyzer() const { return m_analyzer; }

 private:
  Inferencer(RulePack pack, engine::Analyzer analyzer, std::string clips, engine::RuleSession session);
  RulePack m_pack;
  engine::Analyzer m_analyzer;
  std::string m_clips;
  engine::RuleSession m_session;
};

struct InferencerBuild {
  std::optional<Inferencer> inferencer;  // nullopt when the grid did not compile or load
  Diagnostics diagnostics;               // compile.* and rules.* (load) diagnostics
};

// The grids reference evaluator's styles for `segments` under `grid`, as
// Inferencer::reference gives them (`rules` in row order), without a CLIPS
// session: for front-ends that style many segments under a grid being edited.
[[nodiscard]] std::vector<SegmentStyle> referenceStyles(const grids::Grid& grid,
                                                        std::span<const engine::SegmentAttributes> segments);

// The attributes of every segment of an analysis, in order.
[[nodiscard]] std::vector<engine::SegmentAttributes> segmentAttributes(const engine::CharacterAnalysis& analysis);

// Exact comparison (issue 3: "the styles and fired rows match exactly"):
// the same outcome, the same distinct styles as a set, and the same fired
// rows as a multiset (CLIPS fires in agenda order, the reference lists rows
// in row order; a row firing twice for one segment would differ). Empty when
// they agree. Precondition: equal sizes (a size mismatch reports every extra
// segment).
[[nodiscard]] std::vector<Disagreement> compare(const std::vector<SegmentStyle>& clips, const std::vector<SegmentStyle>& reference);

}  // namespace bifa::inference
