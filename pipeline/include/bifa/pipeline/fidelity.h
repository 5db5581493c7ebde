#pragma once
// Fidelity (issue 4, "Fidelity, measured"): how much of a rendered character
// covers the reference outlines of its strokes. IoU of the two ink masks
// (value >= 128) on the same size x size raster. Outlines are used here and
// in fitting only; rendering never sees them.
//
// Frames: outlines and segments in the 400x400 copybook frame, y down.
#include "bifa/brush/profile.h"
#include "bifa/geometry/polyline.h"
#include "bifa/geometry/raster.h"
#include "bifa/pipeline/pipeline.h"

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace bifa::pipeline {

// One stroke's reference outline: closed polygons, 400 frame, non-zero fill.
using Outline = std::vector<geometry::Polyline>;

// The union of outlines filled at size x size (frame scaled by size / 400).
[[nodiscard]] geometry::GreyImage outlineRaster(const std::vector<Outline>& outlines, int size);

struct CharacterScore {
  double iou = 0.0;                // character: rendered vs union of outlines
  std::vector<double> strokeIou;   // per input stroke (its segments vs its outline); empty unless asked
  geometry::GreyImage rendered;    // size x size
  geometry::GreyImage reference;   // size x size
};

// Scores one styled character against the outlines of its strokes (one per
// trajectory, same order). Strokes without an outline score against nothing.
// `perStroke`: also fill strokeIou (one more render per stroke).
[[nodiscard]] CharacterScore scoreCharacter(const StyledCharacter& styled, const brush::ProfileSet& profiles,
                              const std::vector<Outline>& outlines, int size = 256, bool perStroke = false);
// The same drawn with the style's sample brush (renderStyled's Style overload).
[[nodiscard]] CharacterScore scoreCharacter(const StyledCharacter& styled, const Style& style,
                                            const std::vector<Outline>& outlines, int size = 256,
                                            bool perStroke = false);

struct Summary {
  std::size_t count = 0;
  double mean = 0.0;
  double median = 0.0;  // of an even count: mean of the two middle values
  double min = 0.0;
};
[[nodiscard]] Summary summarize(std::vector<double> values);

// Fidelity over many characters (`bifa eval fidelity`): every character's
// IoU, and every stroke's IoU under its type's name.
struct FidelityTally {
  std::vector<double> characterIou;                          // in the order added
  std::map<std::string, std::vector<double>> strokeIouByType;  // type name -> its strokes' IoU

  // One scored character; `strokeTypes` names the type of each stroke of
  // score.strokeIou (extra scores without a name count under "?").
  void add(const CharacterScore& score, const std::vector<std::string>& strokeTypes);
  [[nodiscard]] Summary summary() const { return summarize(characterIou); }
  // Per type, the types with most strokes first (ties by name).
  [[nodiscard]] std::vector<std::pair<std::string, Summary>> perType() const;
  // The `n` worst characters as indices in the order added, lowest IoU
  // first (ties: the earlier first).
  [[nodiscard]] std::vector<std::size_t> worst(int n) const;
};

}  // namespace bifa::pipeline
