// The profile model: sampling, adaptation to a segment's context,
// validation and pack lookup. The file format is in profile_json.cpp.
#include "bifa/brush/profile.h"

#include "profile_p.h"

#include "bifa/brush/style_codes.h"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <utility>

namespace bifa::brush {

using detail::diag;

bool isKnownCode(std::string_view code) {
  return std::find(kStyleCodes.begin(), kStyleCodes.end(), code) != kStyleCodes.end() ||
         std::find(kBaseCodes.begin(), kBaseCodes.end(), code) != kBaseCodes.end();
}

bool isKnownCode(std::string_view code, const codes::StyleCodeList& codes) {
  return codes.contains(code) || codes::isBaseCode(code);
}

std::string_view baseCode(std::string_view code) { return code.size() < 2 ? std::string_view{} : code.substr(0, 2); }

double BrushParams::contactRadius(double pressFraction) const {
  // Seed 000 §4.1: the bundle is an inverted cone; a tip pressed down by
  // d = press * L touches the paper in a disc of radius R * d / L.
  const double p = std::clamp(std::isfinite(pressFraction) ? pressFraction : 0.0, 0.0, 1.0);
  return stemRadius * p;
}

bool StrokeProfile::adaptive() const {
  if (anchoredEnds > 0.0) return true;
  for (const ProfileRange& r : ranges)
    if (!r.byLength.zero() || !r.byStrokes.zero() || !r.joinedStart.zero() || !r.joinedEnd.zero()) return true;
  return usesContext();
}

bool StrokeProfile::usesContext() const {
  for (const ProfileRange& r : ranges)
    for (const ProfileRange::Slopes& c : r.byContext)
      if (!c.zero()) return true;
  return false;
}

std::array<double, kContextTerms> contextTerms(const KnotContext& c, const StrokeProfile& profile) {
  std::array<double, kContextTerms> t{};
  const auto room = [&](double v) {
    return std::clamp(std::log2((std::clamp(v, 0.0, kRoomCap) + 4.0) / (profile.roomReference + 4.0)), -3.0, 3.0);
  };
  const auto place = [](double v) { return std::isfinite(v) ? std::clamp(v / 400.0 - 0.5, -1.0, 1.0) : 0.0; };
  t[std::size_t(ContextTerm::RoomRight)] = room(c.roomRight);
  t[std::size_t(ContextTerm::RoomLeft)] = room(c.roomLeft);
  if (c.touched && std::isfinite(c.touchGap)) {
    t[std::size_t(ContextTerm::TouchGap)] = std::clamp(c.touchGap, 0.0, kRoomCap) - profile.touchGapReference;
    t[std::size_t(ContextTerm::Touched)] = 1.0;
  }
  t[std::size_t(ContextTerm::PlaceX)] = place(c.x);
  t[std::size_t(ContextTerm::PlaceY)] = place(c.y);
  const double n = std::hypot(c.dx, c.dy);
  if (n > 1e-12 && std::isfinite(n)) {
    const double ux = c.dx / n, uy = c.dy / n;
    t[std::size_t(ContextTerm::Cos2)] = ux * ux - uy * uy;  // cos 2θ
    t[std::size_t(ContextTerm::Sin2)] = 2.0 * ux * uy;      // sin 2θ
  }
  return t;
}

namespace {
// How far apart two range ends may be and still touch, in percent of the length.
constexpr double kRangeEps = 1e-9;
}  // namespace

double anchoredPercent(double percent, double anchoredEnds, double lengthReference, double length) {
  const double a = anchoredEnds;
  if (!(a > 0.0) || !(length > 0.0) || !(lengthReference > 0.0) || a >= 50.0) return percent;
  const double k = std::clamp(lengthReference / length, 0.125, 45.0 / a);
  if (percent <= a) return percent * k;
  if (percent >= 100.0 - a) return 100.0 - (100.0 - percent) * k;
  return a * k + (percent - a) * (100.0 - 2.0 * a * k) / (100.0 - 2.0 * a);
}

StrokeProfile adapted(const StrokeProfile& profile, double length, int strokes, EndJoin start, EndJoin end,
                      std::span<const KnotContext> knots) {
  StrokeProfile out = profile;
  if (!profile.adaptive()) return out;
  if (profile.anchoredEnds > 0.0) {
    for (std::size_t k = 0; k < out.ranges.size(); ++k) {
      ProfileRange& r = out.ranges[k];
      // Ranges that validate() took as touching (within its 1e-9 %) share
      // one warped boundary: warped apart, a gap of 1e-9 % can grow into a
      // hole the renderer would fall through (found by profiles_fuzz).
      if (k > 0 && std::fabs(profile.ranges[k].from - profile.ranges[k - 1].to) <= kRangeEps) r.from = out.ranges[k - 1].to;
      else r.from = anchoredPercent(r.from, profile.anchoredEnds, profile.lengthReference, length);
      r.to = anchoredPercent(r.to, profile.anchoredEnds, profile.lengthReference, length);
    }
    // Likewise the outer ends: within the tolerance of 0 % or 100 % they are
    // those ends, which the warp keeps exactly.
    if (std::fabs(profile.ranges.front().from) <= kRangeEps) out.ranges.front().from = 0.0;
    if (std::fabs(profile.ranges.back().to - 100.0) <= kRangeEps) out.ranges.back().to = 100.0;
    out.anchoredEnds = 0.0;
  }
  // Log-linear in both: a head's overhang grows about as much from 50 to 100
  // px as from 100 to 200 (measured on the Kai outlines, docs/rendering.md).
  const auto term = [](double value, double reference) {
    if (!(value > 0.0) || !(reference > 0.0)) return 0.0;
    return std::clamp(std::log2(value / reference), -3.0, 3.0);
  };
  const double tl = term(length, profile.lengthReference), ts = term(double(strokes), profile.strokesReference);
  // A join's sign: +1 right turn, -1 left, 0 free end or no turn. At a turn
  // inside one trajectory (seed 000 §3.2: phase 1 cuts compound strokes at
  // their corners) the Kai outline has its shoulder on the outside of the
  // turn, whichever way the stroke turns there, so the deltas are fitted
  // and stored for "outside" and mirrored here.
  const auto sideOf = [](const EndJoin& j) {
    if (!j.joined || !std::isfinite(j.turn)) return 0.0;
    return j.turn > 0.0 ? 1.0 : j.turn < 0.0 ? -1.0 : 0.0;
  };
  const double js = sideOf(start), je = sideOf(end);

  const bool context = knots.size() == out.ranges.size();
  const auto add = [](ProfileRange& r, const ProfileRange::Slopes& s, double t) {
    r.deviation += s.deviation * t, r.major += s.major * t, r.minor += s.minor * t, r.angle += s.angle * t;
  };
  for (std::size_t i = 0; i < out.ranges.size(); ++i) {
    ProfileRange& r = out.ranges[i];
    if (context) {
      // What the knot's neighbourhood says (brush/context.h): in a crowded
      // Kai glyph strokes are thinner, a stroke that ends on another stops
      // about the other's half-width short of its centre line, and width
      // follows where the knot is and which way it travels (measured in
      // docs/rendering.md).
      const std::array<double, kContextTerms> t = contextTerms(knots[i], profile);
      for (std::size_t j = 0; j < kContextTerms; ++j) add(r, r.byContext[j], t[j]);
    }
    r.deviation += r.byLength.deviation * tl + r.byStrokes.deviation * ts;
    r.major = r.major + r.byLength.major * tl + r.byStrokes.major * ts;
    r.minor = r.minor + r.byLength.minor * tl + r.byStrokes.minor * ts;
    r.angle += r.byLength.angle * tl + r.byStrokes.angle * ts;
    for (auto [side, d] : {std::pair{js, &r.joinedStart}, std::pair{je, &r.joinedEnd}}) {
      if (side == 0.0) continue;
      r.deviation -= side * d->deviation;
      r.major += d->major;
      r.minor += d->minor;
      r.angle += side * d->angle;
    }
    r.major = std::max(0.3, r.major);
    r.minor = std::max(0.3, r.minor);
    r.byLength = {};
    r.byStrokes = {};
    r.joinedStart = {};
    r.joinedEnd = {};
    r.byContext = {};
  }
  return out;
}

namespace {

double smoothstep(double t) { return t * t * (3.0 - 2.0 * t); }

ProfileSample valueOf(const ProfileRange& r) { return {r.deviation, r.major, r.minor, r.angle}; }

ProfileSample mix(const ProfileSample& a, const ProfileSample& b, double t) {
  return {a.deviation + (b.deviation - a.deviation) * t, a.major + (b.major - a.major) * t,
          a.minor + (b.minor - a.minor) * t, a.angle + (b.angle - a.angle) * t};
}

}  // namespace

ProfileSample StrokeProfile::sample(double u) const {
  if (ranges.empty()) return {};
  const double pct = std::clamp(u, 0.0, 1.0) * 100.0;
  if (interpolation == Interpolation::Step) {
    for (const ProfileRange& r : ranges)
      if (pct < r.to) return valueOf(r);
    return valueOf(ranges.back());
  }
  // Knots at range midpoints (docs/stroke-profile.md "Interpolation"); the
  // first and last values are held out to 0% and 100%.
  const auto mid = [](const ProfileRange& r) { return 0.5 * (r.from + r.to); };
  if (pct <= mid(ranges.front())) return valueOf(ranges.front());
  for (std::size_t k = 1; k < ranges.size(); ++k) {
    const double m1 = mid(ranges[k]);
    if (pct <= m1) {
      const double m0 = mid(ranges[k - 1]);
      double t = m1 > m0 ? (pct - m0) / (m1 - m0) : 1.0;
      if (interpolation == Interpolation::Smoothstep) t = smoothstep(t);
      return mix(valueOf(ranges[k - 1]), valueOf(ranges[k]), t);
    }
  }
  return valueOf(ranges.back());
}

Diagnostics validate(const StrokeProfile& profile, std::string_view path) {
  Diagnostics out;
  const std::string base = std::string(path) + "/ranges";
  if (profile.ranges.empty()) {
    out.push_back(diag(Severity::Error, "profile.no-ranges", "a profile needs at least one range", base));
    return out;
  }
  constexpr double kEps = kRangeEps;
  for (auto [name, v] : {std::pair{"lengthReference", profile.lengthReference},
                         std::pair{"strokesReference", profile.strokesReference}})
    if (!(std::isfinite(v) && v > 0.0))
      out.push_back(diag(Severity::Error, "profile.bad-slope", std::string(name) + " must be a finite number > 0",
                         std::string(path) + "/" + name));
  for (auto [name, v] : {std::pair{"roomReference", profile.roomReference},
                         std::pair{"touchGapReference", profile.touchGapReference}})
    if (!(std::isfinite(v) && v > 0.0))
      out.push_back(diag(Severity::Error, "profile.bad-slope", std::string(name) + " must be a finite number > 0",
                         std::string(path) + "/" + name));
  if (!(std::isfinite(profile.anchoredEnds) && profile.anchoredEnds >= 0.0 && profile.anchoredEnds < 45.0))
    out.push_back(diag(Severity::Error, "profile.bad-anchor", "anchoredEnds must be a number in [0, 45)",
                       std::string(path) + "/anchoredEnds"));
  for (std::size_t k = 0; k < profile.ranges.size(); ++k) {
    const ProfileRange& r = profile.ranges[k];
    // The range's path, built only for a diagnostic (sweepOutline validates
    // every stroke's adapted profile; nearly all pass).
    const auto p = [&] { return base + "/" + std::to_string(k); };
    for (auto [name, v] : {std::pair{"deviation", r.deviation}, std::pair{"angle", r.angle},
                           std::pair{"from", r.from}, std::pair{"to", r.to}})
      if (!std::isfinite(v))
        out.push_back(diag(Severity::Error, "profile.not-finite", std::string(name) + " is not a finite number", p() + "/" + name));
    for (auto [name, v] : {std::pair{"major", r.major}, std::pair{"minor", r.minor}})
      if (!(std::isfinite(v) && v > 0.0))
        out.push_back(diag(Severity::Error, "profile.bad-radius",
                           std::string(name) + " radius must be a finite number > 0", p() + "/" + name));
    if (std::isfinite(r.from) && std::isfinite(r.to)) {
      if (r.from < -kEps || r.to > 100.0 + kEps)
        out.push_back(diag(Severity::Error, "profile.range-out-of-bounds", "range must lie within [0, 100] percent", p()));
      if (!(r.to > r.from))
        out.push_back(diag(Severity::Error, "profile.empty-range", "range needs to > from", p()));
    }
    if (k == 0 && std::fabs(r.from) > kEps)
      out.push_back(diag(Severity::Error, "profile.range-hole", "the first range must start at 0%", p() + "/from"));
    if (k + 1 == profile.ranges.size() && std::fabs(r.to - 100.0) > kEps)
      out.push_back(diag(Severity::Error, "profile.range-hole", "the last range must end at 100%", p() + "/to"));
    std::array<std::pair<std::string_view, const ProfileRange::Slopes*>, 2 + kContextTerms> slopeSets;
    slopeSets[0] = {"byLength", &r.byLength};
    slopeSets[1] = {"byStrokes", &r.byStrokes};
    for (std::size_t j = 0; j < kContextTerms; ++j) slopeSets[2 + j] = {kContextKeys[j], &r.byContext[j]};
    for (const auto& [key, sl] : slopeSets)
      for (auto [name, v] : {std::pair{"deviation", sl->deviation}, std::pair{"major", sl->major},
                             std::pair{"minor", sl->minor}, std::pair{"angle", sl->angle}})
        if (!(std::isfinite(v) && std::fabs(v) <= 20.0))
          out.push_back(diag(Severity::Error, "profile.bad-slope",
                             std::string(key) + "." + name + " must be a finite number within [-20, 20] per doubling",
                             p() + "/" + std::string(key) + "/" + name));
    for (auto [key, sl] : {std::pair{"joinedStart", &r.joinedStart}, std::pair{"joinedEnd", &r.joinedEnd}})
      for (auto [name, v, limit] : {std::tuple{"deviation", sl->deviation, 60.0}, std::tuple{"major", sl->major, 60.0},
                                    std::tuple{"minor", sl->minor, 60.0}, std::tuple{"angle", sl->angle, 180.0}})
        if (!(std::isfinite(v) && std::fabs(v) <= limit))
          out.push_back(diag(Severity::Error, "profile.bad-join",
                             std::string(key) + "." + name + " must be a finite number within [-" +
                                 std::to_string(int(limit)) + ", " + std::to_string(int(limit)) + "]",
                             p() + "/" + std::string(key) + "/" + name));
    if (k > 0) {
      const double prevTo = profile.ranges[k - 1].to;
      if (r.from < prevTo - kEps)
        out.push_back(diag(Severity::Error, "profile.range-overlap",
                           "range starts at " + std::to_string(r.from) + "% before the previous one ends at " +
                               std::to_string(prevTo) + "%",
                           p() + "/from"));
      else if (r.from > prevTo + kEps)
        out.push_back(diag(Severity::Error, "profile.range-hole",
                           "hole between " + std::to_string(prevTo) + "% and " + std::to_string(r.from) + "%", p() + "/from"));
    }
  }
  return out;
}

const StrokeProfile* ProfileSet::find(std::string_view code) const {
  const auto it = profiles.find(code);
  return it == profiles.end() ? nullptr : &it->second;
}

const StrokeProfile* ProfileSet::resolve(std::string_view code, Diagnostics& diagnostics) const {
  if (const StrokeProfile* p = find(code)) return p;
  const std::string_view b = baseCode(code);
  if (!b.empty())
    if (const StrokeProfile* p = find(b)) {
      diagnostics.push_back(diag(Severity::Warning, "profile.style-fallback",
                                 "style '" + std::string(code) + "' not in pack '" + name + "', using base profile '" +
                                     std::string(b) + "'",
                                 "/profiles/" + std::string(code)));
      return p;
    }
  diagnostics.push_back(diag(Severity::Error, "profile.unknown-style",
                             "style '" + std::string(code) + "' is not in pack '" + name + "' and has no base profile",
                             "/profiles/" + std::string(code)));
  return nullptr;
}

}  // namespace bifa::brush
