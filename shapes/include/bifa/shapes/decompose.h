#pragma once
// Stage A, step 3 of seed 001 §2.3: shape decomposition (§3.2). A traced
// shape, the union of overlapping strokes, is cut at its junctions into
// strokes:
//   1. inward corners: where the contour turns away from the ink;
//   2. junction search: for each corner, its 7 nearest corners, and every
//      2, 3 or 4 of them with it, tested as a T, K or X junction with the
//      seed's criteria (X before K before T: an X is also a T);
//   3. the contour is cut a little before and after each corner (welding
//      artifacts), and the sections are joined by cubic Bézier bridges or,
//      for a branch, a closing line;
//   4. hollow shapes: a junction's corners may lie on the outer contour and
//      on holes; the sections are joined across contours and the result
//      sorted again into outers and holes, so one cut can open a hole.
//      A hole an X only passes (one corner, bridges on both sides) stays a
//      hole of the piece that still rings it, unless none does (the X opens
//      the ring); the stroke crossing a ring between two such holes is cut
//      at each crossing, and its pieces are united again at the end (one
//      stroke: 虫's 竖 through its 口);
//   5. recurse on each piece until no junction is left;
//   6. where no X, K or T is found, a corner joint (L): one inward corner
//      whose two arms both point into the sector no stroke turns from, or
//      a foot (┘) whose arms are long and point up and left (see below),
//      is cut straight across, from the corner through the ink.
// Every cut, and every piece that is kept because no junction was found,
// is a DecompositionStep that says why; so is each union of a crossing
// stroke's pieces (step 4: kind None, depth 0, "joined N pieces", or
// "kept apart" when they do not unite into one shape).
//
// Frame and orientation as in vectorize.h: pixels, y down, outer contours
// clockwise, holes anticlockwise, ink on the right of the running sense.
// The decomposition sees only the contours (the honesty rule of issue 16).
#include "bifa/geometry/diagnostic.h"
#include "bifa/geometry/polyline.h"
#include "bifa/shapes/vectorize.h"

#include <string>
#include <vector>

namespace bifa::shapes {

enum class JunctionKind { None, X, K, T, L };
[[nodiscard]] const char* junctionName(JunctionKind kind);

// Parameters, with their defaults (the angles and scales chosen on TRAIN
// characters, see docs/tracing.md; never on TEST). Lengths marked "x thickness" scale with
// the shape's stroke thickness (strokeThickness() below), so one set of
// parameters serves any resolution.
//   spacing          1.0   contour resampling step, px
//   cornerAngle      15    least inward turn of a corner, degrees
//   partnerAngle     10    least inward turn of a corner that may join a
//                          junction found from another corner, degrees (a
//                          soft corner: Kai strokes blend into each other)
//   cornerWindow     0.5   the turn is measured over +-(this x thickness) (>= 2 samples)
//   nearestCorners   7     corners searched around each corner (seed 001 §3.2)
//   maxBridgeAngle   80    largest angle between a bridge and the contour's
//                          velocity before or after it, degrees
//   maxBranchAngle   85    a branch's two sides: largest deviation from
//                          anti-parallel, and of the closing line from
//                          perpendicular to them, degrees
//   maxGap           3.0   longest bridge or closing line, x thickness
//   retreat          0.15  a bridge starts and ends this far from its corners,
//                          x thickness (seed 001 §3.2, segmentation: welding artifacts)
//   velocityReach    0.5   the contour's velocity at a cut is measured over
//                          this length, x thickness
//   xAngleRange      45    an X's four corners: every internal angle within
//                          90 +- this, degrees ("rectangular looking")
//   xSkewRange       50    an X may be skewed up to this (its internal angles
//   xSkewBridge      40    within 90 +- xSkewRange, degrees) if every bridge
//                          deviates at most xSkewBridge degrees from the
//                          contour at both ends: two strokes crossing at a
//                          narrow angle (扌's rising 提 through the 竖钩, or
//                          车's, the steep 横 of a 木 at a character's
//                          left) keep their edges
//                          straight through the crossing, where a skewed
//                          quadrilateral of corners that are no crossing
//                          (a 撇 and a 捺 leaving a stroke's side) has a
//                          bridge across the ink. xSkewRange at or under
//                          xAngleRange turns it off
//   kSideRatio       0.5   a K's two short sides: shorter / longer at least this
//   jointTurn        50    least inward turn of a corner joint (L), degrees;
//                          0 turns the rule off
//   jointSectorFrom  -30   a corner joint's two arms (the ink leaving the
//   jointSectorTo    155   corner, measured over jointReach) both point
//                          within this sector, degrees on screen (0 = +x,
//                          90 = down). A stroke turns at a corner only if it
//                          can enter the corner moving right, down or down-
//                          left (every stroke's body runs so; only hooks and
//                          the rising 提 run up, and they leave a corner,
//                          never enter one): so a corner whose two arms
//                          both point right-to-down-left, the top-left of
//                          口 (arms right and down) or the apex of 人 (down-
//                          left and down-right), is where two strokes meet,
//                          not where one turns. A rule of the stroke
//                          repertoire, not of any character.
//   jointReach       1.0   arm directions measured this far along the
//                          contour from the corner, x thickness
//   jointGap         5.0   a corner joint's cut, from the corner across the
//                          ink, is at most this long, x thickness (a foot's
//                          and every bridge's, maxGap): two strokes leaving
//                          a corner at a narrow angle overlap for several
//                          thicknesses above it (a 木's 撇 leaving its 丨
//                          just under the 横, cut from the 丨 by the X)
//   jointRisingSpread 75   a corner joint one of whose arms rises (points
//                          above the horizontal, as Kai's 横 does) needs its
//                          arms at least this far apart, degrees; 0 turns
//                          it off. Two strokes that start together leave
//                          each other at about a right angle (口's top-
//                          left) or both fall (人's apex, whose narrow arms
//                          do not rise); a rising edge meeting a falling one
//                          at a narrow angle is a 捺 or 点 leaving the side
//                          of a rising 横, or what a cut left of a junction.
//   footReach        2.0   the foot joint (┘), x thickness; 0 turns it off.
//   footTolerance    35    Where no X, K or T is found (with the corner
//   footOuterTurn    70    joints, sharpest corner first), an inward
//                          corner whose arms point up and left (each
//   footStraight     20    within footTolerance degrees), and still do
//                          footReach along the contour (each within
//                          footStraight degrees of its direction at
//                          jointReach), is where a bottom 横 runs into a
//                          横折's foot (日, 百): two strokes. The hooks that
//                          make the same corner (竖钩, 横折钩, 乚's hook)
//                          are short: footReach along, their arm has turned
//                          round the tip. The cut
//                          (across the ink as for a corner joint) must end
//                          where the outside turns outwards by at least
//                          footOuterTurn degrees (over +-jointReach), the
//                          ┘'s outer corner: at a 丄, or at a crossing's
//                          quadrant, the same arms' cut ends on a straight
//                          edge.
//   tSoftTurn        25    a T one of whose corners turns less than this
//   tSoftBridge      60    (degrees) needs its bridge within tSoftBridge
//                          degrees of the contour at both ends; 0 turns it
//                          off. A shallow dent on the outside of a 折 (the
//                          Kai shoulder, where the brush presses before
//                          turning) faces the turn's inner corner across
//                          the stroke: the "bridge" between them crosses the
//                          stroke instead of running along a trunk's edge
//                          (与, 句, 狗's 横折钩).
//   minPieceArea     1.0   a cut is refused if a piece (or a hole left
//                          outside every piece) is smaller than this x
//                          thickness^2: the tip of a stroke poking through
//                          another (扌's 提 just past the 竖钩) is no stroke
//   maxCuts          1000  cuts before giving up ("decompose.cut-limit")
//   maxCorners       256   a piece with more inward corners is kept uncut
//                          ("decompose.too-many-corners"): the search grows
//                          with corners x contour length, and a character
//                          has far fewer (a 10 x 10 grid of bars, 400
//                          corners, took 7 s)
//   maxWork          1e8   contour samples the search may visit in all, a
//                          piece costing its samples x (1 + its corners x
//                          nearestCorners); past it the remaining pieces are
//                          kept uncut ("decompose.work-limit"). The pixels
//                          of the rasters that unite a crossing stroke's
//                          pieces count too (past it they stay apart, with
//                          the same warning). Bounds the time on shapes no
//                          ink makes (self-crossing outlines millions of px
//                          long, or a thousand rings crossed); every 4th TRAIN
//                          glyph at 256 px needs 2.2e5 (median), 8.2e6 at
//                          most (bifa eval trace prints it)
struct DecomposeOptions {
  double spacing = 1.0;
  double cornerAngle = 15.0;
  double partnerAngle = 10.0;
  double cornerWindow = 0.5;
  int nearestCorners = 7;
  double maxBridgeAngle = 80.0;
  double maxBranchAngle = 85.0;
  double maxGap = 3.0;
  double retreat = 0.15;
  double velocityReach = 0.5;
  double xAngleRange = 45.0;
  double xSkewRange = 50.0;
  double xSkewBridge = 40.0;
  double kSideRatio = 0.5;
  double jointTurn = 50.0;
  double jointSectorFrom = -30.0;
  double jointSectorTo = 155.0;
  double jointReach = 1.0;
  double jointGap = 5.0;
  double jointRisingSpread = 75.0;
  double footReach = 2.0;
  double footTolerance = 35.0;
  double footOuterTurn = 70.0;
  double footStraight = 20.0;
  double tSoftTurn = 25.0;
  double tSoftBridge = 60.0;
  double minPieceArea = 1.0;
  int maxCuts = 1000;
  int maxCorners = 256;
  double maxWork = 1e8;
};

// An inward corner (seed 001 §3.2): a local extreme of the turn where the
// contour turns away from the ink by at least cornerAngle.
struct InwardCorner {
  int contour = 0;        // 0 = the outer contour, 1.. = holes in order
  int index = 0;          // sample index on the resampled contour
  geometry::Point at{};   // position, px
  double turn = 0.0;      // inward turn, degrees (> 0)
};

// Why one piece was cut (or kept). `corners` are in the junction's cycle
// order; `why` gives the criteria it passed, with their limits.
struct DecompositionStep {
  int depth = 0;           // recursion depth of the piece (0 = the input shape)
  JunctionKind kind = JunctionKind::None;  // None: kept, no junction found
  std::vector<geometry::Point> corners;
  double cost = 0.0;       // the junction's score, lower is better (radians)
  int pieces = 0;          // pieces the cut produced (1 for a kept piece)
  std::string why;
};

struct Decomposition {
  std::vector<Shape> strokes;  // each normally without holes; sorted by the top-left of their bounds
  std::vector<int> component;  // for each stroke, the index of the input shape (connected ink) it came from
  std::vector<DecompositionStep> steps;  // in the order the pieces were processed
  double thickness = 0.0;      // the stroke thickness used, px
  double work = 0.0;           // contour samples the search visited, and pixels the unions drew (DecomposeOptions::maxWork)
  Diagnostics diagnostics;
  [[nodiscard]] bool ok() const { return !hasErrors(diagnostics); }
};

// Mean stroke thickness of a shape, 2 x area / perimeter (exact for a long
// bar, whose ends do not count). 0 for a degenerate shape.
[[nodiscard]] double strokeThickness(const Shape& shape);

// The inward corners of every contour of `shape`, resampled at
// options.spacing, with the turn window tied to `thickness`.
[[nodiscard]] std::vector<InwardCorner> inwardCorners(const Shape& shape, double thickness,
                                                      const DecomposeOptions& options = {});

// Decomposes one shape, or every shape of a vectorization (their strokes
// and steps concatenated). Errors: "decompose.bad-option",
// "decompose.degenerate" (a contour with fewer than 3 points or no area;
// the shape is then skipped). Graceful results, each with a Warning:
// "decompose.cut-limit" (maxCuts reached: the pieces not yet processed are
// returned as they are), "decompose.work-limit" (maxWork reached, likewise), "decompose.too-many-corners" (a piece with over
// maxCorners inward corners is returned uncut), "decompose.hollow-stroke" (a stroke still has a
// hole: a ring with no junction, such as a traced O, is one hollow stroke).
[[nodiscard]] Decomposition decompose(const Shape& shape, const DecomposeOptions& options = {});
[[nodiscard]] Decomposition decompose(const std::vector<Shape>& shapes, const DecomposeOptions& options = {});

}  // namespace bifa::shapes
