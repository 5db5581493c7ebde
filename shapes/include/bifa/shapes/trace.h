#pragma once
// The whole of stage A (seed 001 §2.3, steps 1-4) in one call: an ink image
// becomes strokes, each with its outline, its central axis running in the
// writing direction, and a place in a plausible writing order.
//
// Writing direction and order follow the standard rules, as far as a
// tracer that sees only pixels can apply them (issue 16, step 4):
//   direction  a stroke whose axis chord is at least as wide as it is tall
//              runs left to right (横, 提, 捺); any other runs top to
//              bottom (竖, 撇, 点);
//   order      top to bottom, then left to right, by the axis's start
//              (the key is start.y + start.x, the weight of x chosen on
//              TRAIN among 0.5, 1 and 1.5: a stroke starting well to the
//              right may follow one starting a little lower);
//              then a horizontal stroke whose axis crosses a vertical one
//              is moved just before it (横 before a crossing 竖, as in 十);
//   components strokes cut from one connected piece of ink are written
//              together, and a component goes before another that lies to
//              its right or below it (left component before right, top
//              before bottom: 氵 before 工 in 江); components neither left
//              nor above any other left come in the order of their first
//              stroke; a component whose box holds the centre of a smaller
//              one (an enclosure, 国) holds back its horizontal strokes
//              below the inside until the inside is written (the closing
//              横 last).
// Within one component the closing bottom stroke of 口 comes last by the
// first rule. Apart from that weight the rules were written down, not fitted;
// docs/tracing.md gives what they score.
//
// Frame as in vectorize.h: pixels, y down.
#include "bifa/geometry/diagnostic.h"
#include "bifa/geometry/polyline.h"
#include "bifa/geometry/raster.h"
#include "bifa/shapes/decompose.h"
#include "bifa/shapes/thin.h"
#include "bifa/shapes/vectorize.h"

#include <vector>

namespace bifa::shapes {

struct TraceOptions {
  VectorizeOptions vectorize;
  DecomposeOptions decompose;
  ThinOptions thin;
};

struct TracedStroke {
  Shape outline;                // the decomposed stroke (clockwise outer)
  geometry::Polyline axis;      // central axis, in the writing direction
  std::vector<double> widths;   // section length at each axis point, px
  int component = 0;            // the connected ink it was cut from (Decomposition::component)
};

struct Trace {
  int width = 0;                      // the image's size, px
  int height = 0;
  int level = 0;                      // the threshold used
  std::vector<TracedStroke> strokes;  // in writing order
  std::vector<DecompositionStep> steps;
  double decomposeWork = 0.0;         // Decomposition::work (DecomposeOptions::maxWork bounds it)
  double thinPairs = 0.0;             // CentralAxis::pairsScored, summed over the strokes
  Diagnostics diagnostics;            // of every stage, in order
  [[nodiscard]] bool ok() const { return !hasErrors(diagnostics); }
};

// Reverses `axis` (and `widths`, when given and the same size) if needed so
// that it runs in the writing direction above.
void orientAxis(geometry::Polyline& axis, std::vector<double>* widths = nullptr);

// The writing order of strokes whose axes are already oriented: indices
// into `strokes`, first stroke first.
[[nodiscard]] std::vector<int> writingOrder(const std::vector<TracedStroke>& strokes);

// vectorize -> decompose -> centralAxis per stroke -> orientAxis ->
// writingOrder. Errors from vectorize or decompose leave `strokes` empty;
// a stroke whose thinning fails is dropped with its diagnostics.
[[nodiscard]] Trace traceImage(const geometry::GreyImage& image, const TraceOptions& options = {});

}  // namespace bifa::shapes
