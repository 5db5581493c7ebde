#pragma once
// Phase 1 (seed 000 §4.3.1) and the attribute set (§4.3.2.1): from the traced
// trajectories of one character to standard stroke names, simple segments
// with the seed's codes, and every segment's attributes.
//
// Honesty rule: nothing here sees a character's identity. Input is the
// trajectories (and their order) only.
#include "bifa/engine/attributes.h"
#include "bifa/engine/stroke_names.h"
#include "bifa/geometry/diagnostic.h"
#include "bifa/geometry/polyline.h"

#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace bifa::engine {

// One traced stroke in the 400x400 copybook frame (y down). Any sampling.
struct Trajectory {
  geometry::Polyline points;
  std::vector<double> pressure;  // optional; empty or one per point
  // The standard name an expert stated for this stroke (traces "name"):
  // phase 1 takes it instead of naming the stroke itself, and so do phase 2
  // and the brush, which read phase 1's names.
  std::optional<StrokeClass> statedName;
  // The stroke's shape, when the source has one (traces "outline"; a traced
  // scan's decomposed stroke): closed polygons in the same frame, the
  // closing edge implied, outer contour first. Phase 1, phase 2 and the
  // brush never read it; the stylizer takes it as a library sample.
  std::vector<geometry::Polyline> outline;
};

// A character's trajectories in writing order. `id` is an opaque label.
struct CharacterTraces {
  std::string id;
  std::vector<Trajectory> strokes;
};

// A simple segment: part of one trajectory between corners (or all of it).
struct Segment {
  int stroke = 0;          // index of the trajectory it comes from
  SegmentCode code = SegmentCode::A1;
  geometry::Polyline points;  // the segment's own piece of the trajectory
  double length = 0;       // arc length, px
  double deviation = 0;    // max distance from the chord / chord length
  SegmentAttributes attributes;
};

// Which namer gave StrokeResult::name.
// Context: the learned namer's next choice, because its first failed a
// context check (AnalyzerOptions::contextChecks).
// RulesTieBreak: the learned namer was unsure and the hand rules named its
// second choice, which was taken (AnalyzerOptions::ruleTieBreak).
enum class NamedBy : std::uint8_t { Learned, HandRules, Stated, Context, RulesTieBreak };

struct NameAlternative {
  StrokeClass name = StrokeClass::Heng;
  float probability = 0;
};

struct StrokeResult {
  StrokeClass name = StrokeClass::Heng;
  StrokeClass ruleName = StrokeClass::Heng;  // the hand rules' answer, when AnalyzerOptions::ruleNames
  double confidence = 0;   // the namer's probability for `name`, 0..1 (1 for hand rules and stated names)
  NamedBy namedBy = NamedBy::Learned;
  // The learned namer's three most probable names, best first (its own
  // answer first, even when the name was stated); all empty-probability when
  // the learned namer did not run.
  std::array<NameAlternative, 3> alternatives{};
  int firstSegment = 0;    // index into CharacterAnalysis::segments
  int segmentCount = 0;
  bool valid = true;       // false: trajectory rejected (see diagnostics)
};

struct CharacterAnalysis {
  std::string id;
  std::vector<StrokeResult> strokes;  // one per input trajectory, in input order
  std::vector<Segment> segments;      // all segments, writing order
  Diagnostics diagnostics;            // rejected strokes, clamps; paths like "strokes[3]"
};

struct AnalyzerOptions {
  // Which namer gives StrokeResult::name.
  enum class Namer { Learned, HandRules } namer = Namer::Learned;
  // Also run the hand-rule namer beside the learned one (StrokeResult::ruleName),
  // as the explainable baseline. Off, ruleName equals name.
  bool ruleNames = true;
  // HEAD/TAIL touch tolerance: a segment end touches another segment when it
  // lies within this distance of it (px, 400 frame). See docs/phase1.md.
  double touchTolerance = 12.0;
  // Coordinates beyond [-margin, 400+margin] are rejected as "far outside".
  double frameMargin = 200.0;
  // Strokes beyond this count are rejected (the character is still analysed up to it).
  int maxStrokes = 64;
  // Context checks on the learned namer's names (docs/phase1.md, "Context
  // checks"): a sweeping hooked stroke (斜钩|卧钩, 竖弯钩, 横斜钩, 弯钩,
  // 横折折折钩, 竖折折钩) is written at full size; a second stroke of the
  // same name that is under namesakeRatio of the longer one's arc length,
  // and under namesakeShare of the character box's diagonal, takes the
  // namer's best other name (NamedBy::Context, Info "phase1.context-renamed").
  bool contextChecks = true;
  double namesakeRatio = 0.35;
  double namesakeShare = 0.2;
  // The learned namer is unsure of a name whose probability is under this
  // (the workbench marks such strokes).
  double unsure = 0.9;
  // Where the learned namer is unsure and the hand rules' name is its second
  // choice, that name is taken (NamedBy::RulesTieBreak, confidence the
  // learned probability of it). Needs ruleNames. Docs: docs/phase1.md,
  // "Where the namers disagree".
  bool ruleTieBreak = true;
};

class StrokeModel;  // the learned namer; see stroke_model.h
struct StrokeGeometry;  // segmentation.h

// Analyses characters. Cheap to copy (shares the read-only model).
class Analyzer {
 public:
  // Hand rules only.
  Analyzer();
  explicit Analyzer(std::shared_ptr<const StrokeModel> model, AnalyzerOptions options = {});
  [[nodiscard]] CharacterAnalysis analyze(const CharacterTraces& traces) const;
  // The learned namer's input for every stroke (nullopt for a rejected
  // stroke), exactly as analyze() computes it; used to train the model.
  [[nodiscard]] std::vector<std::optional<std::array<float, 124>>> features(const CharacterTraces& traces) const;
  const AnalyzerOptions& options() const { return m_options; }
  [[nodiscard]] bool hasModel() const { return m_model != nullptr; }

 private:
  struct Prepared;
  Prepared prepare(const CharacterTraces& traces, Diagnostics& diagnostics) const;
  void checkNamesakes(const std::vector<StrokeGeometry>& geometries, CharacterAnalysis& result) const;
  std::shared_ptr<const StrokeModel> m_model;
  AnalyzerOptions m_options;
};

// An analyzer that names strokes with the model in `file`. When the model
// cannot be loaded, the load's diagnostics and a Warning
// "phase1.model-fallback" are appended, and the analyzer uses the hand rules
// (still with `options`): a front-end keeps working, and says why it is less
// accurate.
[[nodiscard]] Analyzer loadAnalyzer(const std::filesystem::path& file, Diagnostics& diagnostics,
                                    const AnalyzerOptions& options = {});

}  // namespace bifa::engine
