#pragma once
// Stage A, steps 1-2 of seed 001 §2.3: a copybook scan (ink image) is
// thresholded, cleaned of specks and vectorized with libpotrace (seed 001
// §4.1) into closed contours.
//
// Frame: image pixels, y down, origin at the top-left corner of pixel
// (0, 0); pixel (x, y) covers [x, x+1) x [y, y+1), so a contour runs along
// pixel edges before potrace smooths it. Orientation follows seed 001 §4.3:
// outer contours are clockwise as seen on screen (positive shoelace area in
// this y-down frame), holes anticlockwise (negative area). Walking along any
// contour, the ink is on the right.
//
// The tracer sees only pixels (the honesty rule of issue 16): nothing here
// knows which character an image shows.
#include "bifa/geometry/diagnostic.h"
#include "bifa/geometry/polyline.h"
#include "bifa/geometry/raster.h"

#include <cstdint>
#include <vector>

namespace bifa::shapes {

// The largest image vectorize() accepts: 8192 px a side and 32 Mi px in all.
// A copybook character is a few hundred px; a larger scan should be cut into
// characters first. Larger images are refused ("vectorize.too-large") before
// anything is allocated.
inline constexpr int kMaxTraceSide = 8192;
inline constexpr std::int64_t kMaxTracePixels = std::int64_t(1) << 25;

// Parameters, with their defaults:
//   level         -1    ink threshold: a pixel is ink when its value >= level
//                       (1..255); -1 picks the level by Otsu's method
//   minSpeckArea  8     ink components (8-connected) and holes of fewer
//                       pixels than this are removed before tracing (0: keep all)
//   alphaMax      1.0   potrace's corner threshold (0: polygon, 1.334: no corners)
//   optimizeCurve true  potrace's curve optimisation
//   optTolerance  0.2   its tolerance, px
//   flatness      0.25  chord error when the curves are flattened, px
struct VectorizeOptions {
  int level = -1;
  int minSpeckArea = 8;
  double alphaMax = 1.0;
  bool optimizeCurve = true;
  double optTolerance = 0.2;
  double flatness = 0.25;
};

// One connected piece of ink: a clockwise outer contour and the
// anticlockwise holes inside it. Contours are closed polygons without the
// repeated first point.
struct Shape {
  geometry::Polyline outer;
  std::vector<geometry::Polyline> holes;
};

struct Vectorization {
  int level = 0;              // the threshold used (Otsu's or the given one)
  int specksRemoved = 0;      // ink components and holes removed as specks
  std::vector<Shape> shapes;  // sorted by the top-left of their bounds (y, then x)
  Diagnostics diagnostics;
  [[nodiscard]] bool ok() const { return !hasErrors(diagnostics); }
};

// Otsu's threshold of an ink image: the level (1..255) that maximises the
// between-class variance of {value < level} and {value >= level}. A uniform
// image (one grey value only) gives 128.
[[nodiscard]] int otsuLevel(const geometry::GreyImage& image);

// Thresholds, removes specks and vectorizes. Errors: "vectorize.empty-image"
// (0 px), "vectorize.too-large", "vectorize.bad-option" (level outside
// -1 or 1..255, negative sizes), "vectorize.potrace-failed"; shapes are then
// empty. Graceful results, each with a Warning: "vectorize.no-ink" (nothing
// is ink after cleaning: no shapes), "vectorize.all-ink" (every pixel is
// ink: one shape, the image frame, which usually means an inverted scan).
// specksRemoved > 0 adds an Info "vectorize.specks-removed".
[[nodiscard]] Vectorization vectorize(const geometry::GreyImage& image, const VectorizeOptions& options = {});

// Signed shoelace area in the y-down frame: > 0 for a clockwise contour.
[[nodiscard]] double signedArea(const geometry::Polyline& contour);

}  // namespace bifa::shapes
