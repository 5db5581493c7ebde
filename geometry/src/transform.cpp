#include "bifa/geometry/transform.h"

#include <cmath>

namespace bifa::geometry {

Polyline Affine::apply(const Polyline& line) const {
  Polyline out;
  out.reserve(line.size());
  for (const Point& p : line) out.push_back(apply(p));
  return out;
}

Affine Affine::then(const Affine& n) const {
  return {n.a * a + n.b * c, n.a * b + n.b * d, n.c * a + n.d * c, n.c * b + n.d * d,
          n.a * tx + n.b * ty + n.tx, n.c * tx + n.d * ty + n.ty};
}

Affine Affine::scale(double sx, double sy) { return {sx, 0, 0, sy, 0, 0}; }
Affine Affine::translate(double x, double y) { return {1, 0, 0, 1, x, y}; }
Affine Affine::rotate(double r) { return {std::cos(r), -std::sin(r), std::sin(r), std::cos(r), 0, 0}; }
Affine Affine::rotateAbout(Point c, double r) {
  return translate(-c.x, -c.y).then(rotate(r)).then(translate(c.x, c.y));
}
Affine Affine::scaleAbout(Point c, double s) {
  return translate(-c.x, -c.y).then(scale(s, s)).then(translate(c.x, c.y));
}

Affine hanziToCopybook(double size) {
  // x' = x * size/1024, y' = (900 - y) * size/1024
  const double k = size / 1024.0;
  return {k, 0, 0, -k, 0, 900.0 * k};
}

}  // namespace bifa::geometry
