#pragma once
// Test helper: a profile range from its six plain values (the context slopes
// stay zero), so tables of ranges read as in docs/stroke-profile.md.
#include "bifa/brush/profile.h"

namespace bifa::brush::testing {

inline ProfileRange range(double from, double to, double deviation, double major, double minor, double angle) {
  ProfileRange r;
  r.from = from, r.to = to, r.deviation = deviation, r.major = major, r.minor = minor, r.angle = angle;
  return r;
}

}  // namespace bifa::brush::testing
