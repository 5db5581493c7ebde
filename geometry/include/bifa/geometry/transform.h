#pragma once
// Affine maps between frames.
#include "bifa/geometry/polyline.h"

namespace bifa::geometry {

// p' = (a*x + b*y + tx, c*x + d*y + ty)
struct Affine {
  double a = 1, b = 0, c = 0, d = 1, tx = 0, ty = 0;
  Point apply(Point p) const { return {a * p.x + b * p.y + tx, c * p.x + d * p.y + ty}; }
  Polyline apply(const Polyline& line) const;
  Affine then(const Affine& next) const;  // next ∘ this
  static Affine scale(double sx, double sy);
  static Affine translate(double x, double y);
  static Affine rotate(double radians);
  static Affine rotateAbout(Point centre, double radians);
  static Affine scaleAbout(Point centre, double s);
};

// hanzi-writer-data's frame (1024 units, y up, top-left of the em box at
// (0, 900)) to the seed's copybook frame (size x size, y down, origin top-left).
Affine hanziToCopybook(double size = 400.0);

}  // namespace bifa::geometry
