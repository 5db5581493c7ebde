#pragma once
// SVG-style paths parsed into contours and flattened: the subset that
// hanzi-writer-data's outlines (M L Q C Z) and KanjiVG's centre lines (M C S)
// use, with H and V, in absolute and relative forms.
#include "bifa/geometry/diagnostic.h"
#include "bifa/geometry/polyline.h"
#include "bifa/geometry/transform.h"

#include <string_view>
#include <vector>

namespace bifa::geometry {

enum class SegmentKind { Line, Quad, Cubic };

struct PathSegment {
  SegmentKind kind = SegmentKind::Line;
  Point c1{}, c2{};  // control points (c1 for Quad; c1, c2 for Cubic)
  Point to{};
};

struct Contour {
  Point start{};
  std::vector<PathSegment> segments;
  bool closed = false;
};

using Path = std::vector<Contour>;

struct PathParseResult {
  Path path;              // the contours read before the first error
  Diagnostics diagnostics;  // offsets are byte offsets into the text
  [[nodiscard]] bool ok() const { return !hasErrors(diagnostics); }
};

[[nodiscard]] PathParseResult parsePath(std::string_view text);
Path transformed(const Path& path, const Affine& map);
// Flattens each contour into a closed polygon; curves are split until the
// chord error is below tolerance (same units as the path), into at most 4,096
// pieces a curve.
[[nodiscard]] std::vector<Polyline> flatten(const Path& path, double tolerance = 0.25);
// One contour as an open polyline from its start, every point kept (a
// single straight segment gives two points); the contour's closing edge, if
// any, is not added.
[[nodiscard]] Polyline flattenContour(const Contour& contour, double tolerance = 0.25);

}  // namespace bifa::geometry
