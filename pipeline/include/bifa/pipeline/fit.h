#pragma once
// Fitting stroke profiles by measurement (issue 4, "kai-ref"): for each style
// code, the deviation, the ellipse radii and the orientation per percentage
// range (seed 000 §4.1) that maximise IoU with the reference outlines of the
// TRAIN strokes the rules assign to that code.
//
// Method (docs/rendering.md, "Fitting kai-ref"):
//   1. Measure: at each range's midpoint along every segment of the code,
//      cast rays across the travel direction to the stroke's outline (half
//      widths left and right -> radius across travel and deviation), and
//      along it at both ends (overhang -> radius along travel). A trimmed
//      least-squares line per value over the segments, in log2 of the
//      segment's length and of its character's stroke count, gives the
//      first profile and its context slopes (medians when slopes are off).
//   2. Refine: coordinate descent on each parameter, objective = the mean
//      over the sampled strokes (all its segments, each with its code's
//      current profile, rendered at `fitScale` of the 400 frame) of the
//      stroke's share of its character's IoU: 1 - 10 * (pixels it gets wrong
//      outside the other strokes' outlines) / (its character's union area),
//      when FitStroke::character is given (characterObjective), else its own
//      IoU against its outline.
//      A step that improves is repeated while it keeps improving. The join
//      deltas (brush::ProfileRange::joinedStart / joinedEnd) start at zero
//      and are found here only, on the knots nearest a joined end of codes
//      with enough joined segments in their sample. All codes are refined
//      `rounds` times, since the segments of one compound stroke carry
//      different codes.
//   3. Knot context: at each knot of every segment of the code, the residual
//      of the measured half-width and offset against the profile as drawn is
//      regressed on the knot's context terms (brush::contextTerms: room on
//      either side, touch gap, place, direction) and on the length and
//      stroke-count terms; the slopes go into the ranges (byContext,
//      byLength, byStrokes) and their mean effect comes off the values, so
//      the level step 2 found is kept. Then `contextRounds` more rounds of
//      step 2, with the context applied.
// Deterministic: samples are taken in input order with a fixed stride, no
// randomness, no threads.
#include "bifa/codes/style_code_list.h"
#include "bifa/brush/profile.h"
#include "bifa/geometry/diagnostic.h"
#include "bifa/pipeline/fidelity.h"
#include "bifa/pipeline/pipeline.h"

#include <memory>
#include <string>
#include <vector>

namespace bifa::pipeline {

// A TRAIN stroke with its styled segments (phase 1 + 2) and its outline.
struct FitStroke {
  std::vector<StyledSegment> segments;  // the segments of this stroke, writing order
  Outline outline;                      // 400 frame
  int characterStrokes = 0;             // trajectories of its character (press law); 0 = unknown
  // The reference outlines of all strokes of its character, this one at
  // `index` (optional): with them the objective is the stroke's share of
  // its character's IoU (see FitOptions::characterObjective).
  std::shared_ptr<const std::vector<Outline>> character;
  int index = -1;
  // All styled segments of its character (optional): the neighbours that
  // the context slopes measure (brush/context.h).
  std::shared_ptr<const std::vector<StyledSegment>> characterSegments;
};

// Defaults:
//   knots          0 3 10 30 50 70 90 97 100   range bounds, percent (8 ranges)
//   maxStrokes     160    strokes per code in the descent (fixed stride over all)
//   minStrokes     8      fewer: the code takes its base code's profile
//   passes         3      coordinate-descent passes (steps halve each pass)
//   maxRepeats     8      extra steps of one parameter while each improves
//   joinKnots      3      knots at each joined end that get join deltas
//   rounds         2      refinement rounds over all codes
//   fitScale       0.5    raster px per frame px while refining (a 200 px character)
//   characterObjective true  step 2 scores a stroke's share of its character's IoU
//   anchoredEnds   10     percent at each end whose ranges keep their px size
//                         (brush::StrokeProfile::anchoredEnds)
//   contextSlopes  true   step 3
//   contextRounds  1      step-2 rounds after step 3
//   slopes         true   also measure each range's context slopes (per doubling
//                         of segment length and of stroke count,
//                         brush::ProfileRange::byLength / byStrokes)
struct FitOptions {
  bool slopes = true;
  std::vector<double> bounds = {0, 3, 10, 30, 50, 70, 90, 97, 100};
  int maxStrokes = 160;
  int minStrokes = 8;
  int passes = 3;
  int maxRepeats = 8;
  int joinKnots = 3;
  int rounds = 2;
  double fitScale = 0.5;
  bool characterObjective = true;
  double anchoredEnds = 10.0;
  bool contextSlopes = true;
  int contextRounds = 1;
  // The style codes to give a profile besides the base codes and those of
  // the strokes: the rules pack's list (issue 19; Figure 4.5 by default).
  codes::StyleCodeList codes;
};

// Where a code's profile in FitResult::pack comes from.
enum class ProfileSource {
  Fitted,    // fitted from its TRAIN samples (steps 1-3)
  Base,      // too few samples: copied from its base code's fitted profile
  Template,  // copied from the template pack (its own code's profile, else its base code's)
  None,      // in neither: the code has no profile in the pack
};

// "fitted", "base", "template", "none" (what bifa fit-profiles prints).
const char* sourceName(ProfileSource source);

struct CodeFit {
  std::string code;
  int segments = 0;       // TRAIN segments styled with it
  int strokes = 0;        // strokes used in the descent
  double measuredIou = 0;  // objective after step 1
  double fittedIou = 0;    // after step 2
  ProfileSource source = ProfileSource::None;
};

struct FitResult {
  brush::ProfileSet pack;  // every code of FitOptions::codes plus the base codes
  std::vector<CodeFit> codes;  // sorted by code
  Diagnostics diagnostics;
};

// Fits a pack named `name`. `templatePack` supplies the brush parameters and
// profiles for codes with no TRAIN samples at all (base code absent too).
[[nodiscard]] FitResult fitProfiles(const std::vector<FitStroke>& strokes, const brush::ProfileSet& templatePack,
                      const std::string& name, const FitOptions& options = {});

// The fit's input from one styled TRAIN character: one FitStroke per stroke
// that has segments and an outline, with its character's outlines and
// segments shared for the character objective and the context slopes.
// `outlines`: one per trajectory, in order (reference outlines, 400 frame).
[[nodiscard]] std::vector<FitStroke> fitStrokes(const StyledCharacter& styled, std::vector<Outline> outlines);

}  // namespace bifa::pipeline
