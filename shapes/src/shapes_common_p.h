#pragma once
// Small helpers the tracer's stages share (private to shapes/src).
#include "bifa/geometry/diagnostic.h"
#include "bifa/geometry/polyline.h"

#include <glm/geometric.hpp>

#include <cmath>
#include <string>

namespace bifa::shapes::detail {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDeg = kPi / 180.0;

inline Diagnostic makeDiagnostic(Severity severity, std::string code, std::string message) {
  Diagnostic d;
  d.severity = severity;
  d.code = std::move(code);
  d.message = std::move(message);
  return d;
}

// The z of a x b, and the signed angle from a to b (radians, positive
// clockwise on the y-down page).
inline double cross(geometry::Point a, geometry::Point b) { return a.x * b.y - a.y * b.x; }
inline double signedTurn(geometry::Point a, geometry::Point b) { return std::atan2(cross(a, b), glm::dot(a, b)); }

}  // namespace bifa::shapes::detail
