#pragma once
// The render pipeline (seed 000 Figure 4.1, modules 1-5; §5): trajectories ->
// phase 1 (engine::Analyzer: segments with base codes) -> phase 2
// (inference::Inferencer: a style code and the rule that chose it, per
// segment) -> the brush (bifa::brush: outline, raster, SVG).
//
// Frames: traces are in the 400x400 copybook frame, y down (seed 000 §3.1);
// outputs are `size` x `size` px with the frame scaled by size / 400.
//
// Honesty rule: the pipeline sees trajectories and the pack only, never a
// character's identity (CharacterTraces::id is an opaque label).
#include "bifa/brush/layout.h"
#include "bifa/brush/profile.h"
#include "bifa/brush/render.h"
#include "bifa/engine/analysis.h"
#include "bifa/geometry/diagnostic.h"
#include "bifa/geometry/raster.h"
#include "bifa/inference/style_pack.h"
#include "bifa/shapes/transfer.h"

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace bifa::inference {
class Inferencer;
struct PackVerification;
}

namespace bifa::pipeline {

// One segment after phase 2: what the brush draws.
struct StyledSegment {
  int stroke = 0;              // index of the trajectory it comes from
  std::string type;            // phase-1 base code, e.g. "A1"
  std::string style;           // phase-2 style code, e.g. "A1b"; == type when no rule gave one
  std::string rule;            // the rule id(s) that chose it, e.g. "r12" or "r3+r7"; "" if none
  bool fallback = false;       // true: no single style concluded (no rule, conflict, or no rules at all)
  geometry::Polyline points;   // the segment's piece of the trajectory, 400 frame
  // Joined ends: where the previous / next segment of the same trajectory
  // meets this one at a phase-1 corner (brush::joinTurn gives the turn).
  brush::EndJoin start, end;
  bool statedName = false;  // its trajectory's name was stated in the traces (engine::NamedBy::Stated)
};

struct StyledCharacter {
  std::string id;                       // the traces' opaque label
  std::vector<StyledSegment> segments;  // writing order
  int trajectories = 0;                 // the traces' stroke count (the brush's press law)
  Diagnostics diagnostics;              // analyzer + rule session diagnostics
  std::vector<engine::StrokeResult> strokes;  // phase 1's name of each trajectory, in input order
};

// The sample brush (issue 17): sample strokes per style code, in the 400
// frame, from the pack's bifa-samples/1 file. A style code with samples is
// drawn by stroke transfer (shapes::transferStroke) of the sample chosen by
// the segment's shape (shapes::chooseSample); a code without falls back to
// its profile.
using SampleLibrary = std::map<std::string, std::vector<shapes::SampleStroke>>;

// A loaded style: the rules (inference pack: grid), the brush profiles and
// the sample strokes (empty for a pack without samples).
struct Style {
  std::string name;
  inference::RulePack rules;   // grid and paths
  brush::ProfileSet profiles;    // profiles.json of the pack
  SampleLibrary samples;         // samples/samples.json of the pack, by style code
};

struct StyleLoad {
  std::optional<Style> style;
  // pack.* (rules), profile.* (brush), samples.* / shapes.* / json.* (the
  // samples file); Error "pipeline.no-profiles"; Warning
  // "pipeline.sample-without-code" (a sample serving no code, ignored)
  Diagnostics diagnostics;
};

// `nameOrDir`: a pack name under stylesDir ("yan", "liu", "kai-ref") or a
// folder. Fails (nullopt) on a pack or profile error, when the pack has no
// profiles file, or on any error in its samples file (a pack loads whole or
// not at all; the diagnostic names the file, line and column). Unknown names
// give pack.not-found.
[[nodiscard]] StyleLoad loadStyle(const std::string& nameOrDir, const std::filesystem::path& stylesDir);

// The Style of a pack that inference::verifyPack accepted, from its verified
// tree (profiles.json, and samples/samples.json when present), so nothing is
// read from disk twice (a zip has no disk paths). Moves `verified.pack` out.
// nullopt, with the reason in `diagnostics` (pipeline.no-profiles, profile.*,
// samples.*), when a file does not parse.
[[nodiscard]] std::optional<Style> styleFromPack(inference::PackVerification& verified, Diagnostics& diagnostics);

struct PipelineBuild;

// Owns the analyzer, the inferencer (CLIPS session) and the profiles.
// Movable, not copyable; one thread at a time (the rule session).
class Pipeline {
 public:
  // Builds the inferencer from the style's grid. When the grid does not
  // compile or load, the pipeline still works with every segment styled by
  // its base code (Warning "pipeline.no-rules"), see StyledSegment::fallback.
  [[nodiscard]] static PipelineBuild create(Style style, engine::Analyzer analyzer);
  ~Pipeline();
  Pipeline(Pipeline&&) noexcept;
  Pipeline& operator=(Pipeline&&) noexcept;

  // Phases 1 and 2.
  StyledCharacter style(const engine::CharacterTraces& traces);
  const Style& styleInfo() const { return m_style; }
  [[nodiscard]] bool hasRules() const { return m_inferencer != nullptr; }

 private:
  Pipeline(Style style, engine::Analyzer analyzer, std::unique_ptr<inference::Inferencer> inferencer);
  Style m_style;
  engine::Analyzer m_analyzer;
  std::unique_ptr<inference::Inferencer> m_inferencer;
};

struct PipelineBuild {
  std::optional<Pipeline> pipeline;
  Diagnostics diagnostics;
};

// The brush's input for a styled character: one StrokeInput per segment,
// meta = {index, type, style, rule}. `id`/`text` go into CharacterMeta.
brush::CharacterInput brushInput(const StyledCharacter& styled, const std::string& text = "");

// Output size check at the entry point: Error "brush.bad-size" for <= 0;
// > 8192 is clamped to 8192 with a Warning "brush.size-clamped".
[[nodiscard]] bool checkSize(int& size, Diagnostics& diagnostics);

struct Rendered {
  geometry::GreyImage image;  // size x size ink (0 none, 255 black); 0x0 on a bad size
  std::string svg;            // one <g> for the character, one <path> per segment with metadata
  Diagnostics diagnostics;
};

// The brush stage alone: raster (fast outline fill) and SVG of a styled
// character at `size` px. `withSvg` false skips the SVG text.
[[nodiscard]] Rendered renderStyled(const StyledCharacter& styled, const brush::ProfileSet& profiles, int size = 400,
                      bool withSvg = true);

// The same with the style's sample brush: a segment that is a whole
// trajectory (no joined end) and whose style code has samples gets the
// outline of shapes::transferStroke of the sample chosen by
// shapes::chooseSample on the segment's points, filled like the profile's
// outlines; every other segment (the pieces of a compound stroke among
// them) is drawn by its profile exactly as
// the overload above draws it. When a transfer fails the profile's outline
// stands (Warning "pipeline.sample-fallback"). Transfer sees the segment's
// points and the samples only (the honesty rule). `samplesUsed`, when not
// null, gets per segment the index of the sample drawn (into
// style.samples[segment.style]) or -1 for the profile.
[[nodiscard]] Rendered renderStyled(const StyledCharacter& styled, const Style& style, int size = 400,
                                    bool withSvg = true, std::vector<int>* samplesUsed = nullptr);

// brush::renderCharacter of brushInput(styled, text) with the style's sample
// brush in front of `sink` (as renderStyled above), for sinks of one's own
// (a multi-character SVG). Outlines reach the sink in the output frame
// (scaled by options.width / 400).
[[nodiscard]] Diagnostics drawStyled(const StyledCharacter& styled, const Style& style,
                                     const brush::RenderOptions& options, brush::StrokeSink& sink,
                                     const std::string& text = "");

// Ink image -> its text label positions for sheets: each segment's label
// "A1b r12" at its midpoint, in px of a `size` pane.
[[nodiscard]] std::vector<brush::SheetLabel> segmentLabels(const StyledCharacter& styled, int size);

// Seed Figure 5.1's sheet for one styled character: `copybook` | `result` |
// its trajectories, with each segment's style code and rule on the result
// and trajectory panes, all at 400 px a pane. `font` may be null (no text).
// Diagnostics: brush::composeSheet's.
[[nodiscard]] geometry::GreyImage characterSheet(const StyledCharacter& styled, const engine::CharacterTraces& traces,
                                                 const geometry::GreyImage& copybook, const geometry::GreyImage& result,
                                                 const brush::Font* font, const std::string& resultTitle,
                                                 const std::string& copybookTitle, Diagnostics& diagnostics);

// A copybook page (seed Figure 5.5): each character styled by `pipeline` and
// rendered with `style`'s profiles and samples (renderStyled) in
// a cell of `cellSize` px, columns right to left, `columns` of them, with
// `guide` in each cell; with `withCopybook`, the Kai copybook page (glyphs of
// the characters' ids from `font`) on the left. Diagnostics: each
// character's styling and rendering (path "characters[i]"), the layout's.
struct PageOptions {
  int columns = 3;
  int cellSize = 400;
  brush::Guide guide = brush::Guide::None;
  bool withCopybook = false;
};
[[nodiscard]] geometry::GreyImage copybookPage(Pipeline& pipeline, const Style& style,
                                               const std::vector<engine::CharacterTraces>& characters,
                                               const PageOptions& options, const brush::Font* font,
                                               Diagnostics& diagnostics);

}  // namespace bifa::pipeline
