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

#include <vector>

namespace bifa::pipeline {

// One stroke's reference outline: closed polygons, 400 frame, non-zero fill.
using Outline = std::vector<geometry::Polyline>;

// The union of outlines filled at size x size (frame scaled by size / 400).
geometry::GreyImage outlineRaster(const std::vector<Outline>& outlines, int size);

struct CharacterScore {
  double iou = 0.0;                // character: rendered vs union of outlines
  std::vector<double> strokeIou;   // per input stroke (its segments vs its outline); empty unless asked
  geometry::GreyImage rendered;    // size x size
  geometry::GreyImage reference;   // size x size
};

// Scores one styled character against the outlines of its strokes (one per
// trajectory, same order). Strokes without an outline score against nothing.
// `perStroke`: also fill strokeIou (one more render per stroke).
CharacterScore scoreCharacter(const StyledCharacter& styled, const brush::StylePack& profiles,
                              const std::vector<Outline>& outlines, int size = 256, bool perStroke = false);

struct Summary {
  std::size_t count = 0;
  double mean = 0.0;
  double median = 0.0;  // of an even count: mean of the two middle values
  double min = 0.0;
};
Summary summarize(std::vector<double> values);

}  // namespace bifa::pipeline
