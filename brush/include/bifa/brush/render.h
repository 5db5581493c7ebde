#pragma once
// Rendering characters: each stroke's trajectory plus its style code becomes
// an outline, emitted into an abstract StrokeSink (HOUSE_STYLE "Interfaces at
// the seams", after libmypaint's MyPaintSurface). Sinks here: RasterCanvas
// (anti-aliased grey raster), SvgWriter (one <path> per stroke, one <g> per
// character), RecordingSink (tests).
#include "bifa/brush/profile.h"
#include "bifa/brush/stroke.h"
#include "bifa/geometry/raster.h"

#include <string>
#include <vector>

namespace bifa::brush {

// Output sizes are clamped to this (Warning "brush.size-clamped").
inline constexpr int kMaxOutputSize = 8192;

struct StrokeMeta {
  int index = 0;      // 0-based stroke number in the character
  std::string type;   // segment code, e.g. "A1" (phase 1)
  std::string style;  // style code, e.g. "A1b" (phase 2); "" = base profile of `type`
  std::string rule;   // the rule that chose the style; "" if none
  bool statedName = false;  // the trajectory's name was stated in the traces, not found by phase 1
};

struct CharacterMeta {
  std::string id;    // e.g. a code point "U+6C38" or a traces id
  std::string text;  // UTF-8, e.g. "永"
  int width = 400;   // output size in px / SVG units
  int height = 400;
};

class StrokeSink {
public:
  virtual ~StrokeSink() = default;
  virtual void beginCharacter(const CharacterMeta& character) { (void)character; }
  // `outline`: closed polygons in the output frame; fill with non-zero
  // winding. Never empty for a drawn stroke.
  virtual void stroke(const StrokeMeta& meta, const std::vector<Polyline>& outline) = 0;
  virtual void endCharacter() {}
};

struct StrokeInput {
  Polyline trajectory;  // 400 frame, y down, in writing order
  StrokeMeta meta;      // index is set by renderCharacter from the position
  // Whether each end continues another segment of the same trajectory (for
  // profiles with join deltas, see adapted()); free ends by default. See
  // joinTurn() for the turn.
  EndJoin start, end;
};

// The turn from the end of `before` to the start of `after` (consecutive
// segments of one trajectory): the signed angle between their travel
// directions over the last / first `window` px, radians in (-pi, pi],
// positive clockwise on the y-down page. 0 when either is shorter than a
// point.
[[nodiscard]] double joinTurn(const Polyline& before, const Polyline& after, double window = 6.0);

struct CharacterInput {
  CharacterMeta meta;
  std::vector<StrokeInput> strokes;
  // Number of trajectories the character was traced with, for profiles with
  // context slopes (brush::adapted); strokes may be segments of fewer
  // trajectories. 0 = strokes.size().
  int trajectories = 0;
};

// Options for one character. Defaults: 400x400 output of the 400 frame.
struct RenderOptions {
  int width = 400;           // output px, 1..kMaxOutputSize
  int height = 400;
  double frameSize = 400.0;  // trajectory frame side; output = frame * width / frameSize
  SweepParams sweep;
  std::uint8_t ink = 255;  // ink value of full coverage (0 none .. 255 black)
};

// Frame -> output map for the options (uniform scale by width / frameSize,
// centred vertically if height differs).
geometry::Affine frameToOutput(const RenderOptions& options);

// Cleans the size at the entry point: Error "brush.bad-size" for <= 0 (false
// returned), Warning "brush.size-clamped" and clamp for > kMaxOutputSize.
[[nodiscard]] bool checkOutputSize(int& width, int& height, Diagnostics& diagnostics);

// Renders every stroke into the sink, each with its style's profile adapted
// to its length and the character's stroke count (brush::adapted; plain
// profiles as they are). A stroke whose style is unknown falls
// back to its base code (Warning) or is skipped (Error "profile.unknown-style");
// Location.path is "strokes[i]". The sink sees begin/end even if all fail.
[[nodiscard]] Diagnostics renderCharacter(const CharacterInput& character, const ProfileSet& pack, const RenderOptions& options,
                            StrokeSink& sink);

// Grey raster sink: collects a character's outlines and fills them as one
// union on endCharacter() (so overlapping strokes leave no AA seams).
class RasterCanvas : public StrokeSink {
public:
  explicit RasterCanvas(int width = 400, int height = 400, std::uint8_t ink = 255);
  void beginCharacter(const CharacterMeta& character) override;
  void stroke(const StrokeMeta& meta, const std::vector<Polyline>& outline) override;
  void endCharacter() override;
  const geometry::GreyImage& image() const { return m_image; }
  [[nodiscard]] geometry::GreyImage takeImage() { return std::move(m_image); }

private:
  geometry::GreyImage m_image;
  std::vector<Polyline> m_pending;
  std::uint8_t m_ink;
};

// Records what it is given (for tests and tools).
class RecordingSink : public StrokeSink {
public:
  struct Record {
    CharacterMeta character;
    std::vector<std::pair<StrokeMeta, std::vector<Polyline>>> strokes;
  };
  void beginCharacter(const CharacterMeta& character) override { m_records.push_back({character, {}}); }
  void stroke(const StrokeMeta& meta, const std::vector<Polyline>& outline) override {
    if (m_records.empty()) m_records.push_back({});
    m_records.back().strokes.emplace_back(meta, outline);
  }
  const std::vector<Record>& records() const { return m_records; }

private:
  std::vector<Record> m_records;
};

// Convenience: one character to a raster of options.width x options.height.
// On a bad size the image is empty (0x0) and the diagnostics say why.
struct RasterResult {
  geometry::GreyImage image;
  Diagnostics diagnostics;
};
[[nodiscard]] RasterResult renderRaster(const CharacterInput& character, const ProfileSet& pack, const RenderOptions& options = {});

// The same character with the stamping reference (slow twin).
[[nodiscard]] RasterResult renderRasterReference(const CharacterInput& character, const ProfileSet& pack,
                                   const RenderOptions& options = {});

}  // namespace bifa::brush
