#include "bifa/brush/profile.h"

#include "bifa/brush/style_codes.h"

#include "bifa/json/reader.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <tuple>
#include <utility>

namespace bifa::brush {

using nlohmann::json;

bool isKnownCode(std::string_view code) {
  return std::find(kStyleCodes.begin(), kStyleCodes.end(), code) != kStyleCodes.end() ||
         std::find(kBaseCodes.begin(), kBaseCodes.end(), code) != kBaseCodes.end();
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

Diagnostic diag(Severity s, std::string code, std::string message, std::string path, std::string_view file = "") {
  Diagnostic d;
  d.severity = s;
  d.code = std::move(code);
  d.message = std::move(message);
  d.where.path = std::move(path);
  d.where.file = std::string(file);
  return d;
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
    const std::string p = base + "/" + std::to_string(k);
    for (auto [name, v] : {std::pair{"deviation", r.deviation}, std::pair{"angle", r.angle},
                           std::pair{"from", r.from}, std::pair{"to", r.to}})
      if (!std::isfinite(v))
        out.push_back(diag(Severity::Error, "profile.not-finite", std::string(name) + " is not a finite number", p + "/" + name));
    for (auto [name, v] : {std::pair{"major", r.major}, std::pair{"minor", r.minor}})
      if (!(std::isfinite(v) && v > 0.0))
        out.push_back(diag(Severity::Error, "profile.bad-radius",
                           std::string(name) + " radius must be a finite number > 0", p + "/" + name));
    if (std::isfinite(r.from) && std::isfinite(r.to)) {
      if (r.from < -kEps || r.to > 100.0 + kEps)
        out.push_back(diag(Severity::Error, "profile.range-out-of-bounds", "range must lie within [0, 100] percent", p));
      if (!(r.to > r.from))
        out.push_back(diag(Severity::Error, "profile.empty-range", "range needs to > from", p));
    }
    if (k == 0 && std::fabs(r.from) > kEps)
      out.push_back(diag(Severity::Error, "profile.range-hole", "the first range must start at 0%", p + "/from"));
    if (k + 1 == profile.ranges.size() && std::fabs(r.to - 100.0) > kEps)
      out.push_back(diag(Severity::Error, "profile.range-hole", "the last range must end at 100%", p + "/to"));
    std::vector<std::pair<std::string, const ProfileRange::Slopes*>> slopeSets = {{"byLength", &r.byLength},
                                                                                   {"byStrokes", &r.byStrokes}};
    for (std::size_t j = 0; j < kContextTerms; ++j) slopeSets.push_back({std::string(kContextKeys[j]), &r.byContext[j]});
    for (const auto& [key, sl] : slopeSets)
      for (auto [name, v] : {std::pair{"deviation", sl->deviation}, std::pair{"major", sl->major},
                             std::pair{"minor", sl->minor}, std::pair{"angle", sl->angle}})
        if (!(std::isfinite(v) && std::fabs(v) <= 20.0))
          out.push_back(diag(Severity::Error, "profile.bad-slope",
                             std::string(key) + "." + name + " must be a finite number within [-20, 20] per doubling",
                             p + "/" + key + "/" + name));
    for (auto [key, sl] : {std::pair{"joinedStart", &r.joinedStart}, std::pair{"joinedEnd", &r.joinedEnd}})
      for (auto [name, v, limit] : {std::tuple{"deviation", sl->deviation, 60.0}, std::tuple{"major", sl->major, 60.0},
                                    std::tuple{"minor", sl->minor, 60.0}, std::tuple{"angle", sl->angle, 180.0}})
        if (!(std::isfinite(v) && std::fabs(v) <= limit))
          out.push_back(diag(Severity::Error, "profile.bad-join",
                             std::string(key) + "." + name + " must be a finite number within [-" +
                                 std::to_string(int(limit)) + ", " + std::to_string(int(limit)) + "]",
                             p + "/" + key + "/" + name));
    if (k > 0) {
      const double prevTo = profile.ranges[k - 1].to;
      if (r.from < prevTo - kEps)
        out.push_back(diag(Severity::Error, "profile.range-overlap",
                           "range starts at " + std::to_string(r.from) + "% before the previous one ends at " +
                               std::to_string(prevTo) + "%",
                           p + "/from"));
      else if (r.from > prevTo + kEps)
        out.push_back(diag(Severity::Error, "profile.range-hole",
                           "hole between " + std::to_string(prevTo) + "% and " + std::to_string(r.from) + "%", p + "/from"));
    }
  }
  return out;
}

const StrokeProfile* StylePack::find(std::string_view code) const {
  const auto it = profiles.find(code);
  return it == profiles.end() ? nullptr : &it->second;
}

const StrokeProfile* StylePack::resolve(std::string_view code, Diagnostics& diagnostics) const {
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

namespace {

// One parsing pass; collects diagnostics with JSON pointers (seed 000 §4.1
// gives the format's content; HOUSE_STYLE "Errors and bad input" its rules).
class PackParser {
public:
  PackParser(std::string_view file, Diagnostics& out) : m_file(file), m_out(out) {}

  void add(Severity s, std::string code, std::string message, std::string path) {
    m_out.push_back(diag(s, std::move(code), std::move(message), std::move(path), m_file));
  }

  void checkKeys(const json& obj, std::initializer_list<std::string_view> allowed, const std::string& path) {
    for (auto it = obj.begin(); it != obj.end(); ++it)
      if (std::find(allowed.begin(), allowed.end(), it.key()) == allowed.end())
        add(Severity::Warning, "profile.unknown-key", "unknown key '" + it.key() + "' ignored", path + "/" + bifa::json::pointerToken(it.key()));
  }

  // Reads an optional number; a wrong type is an Error.
  bool number(const json& obj, const char* key, double& out, const std::string& path, bool required) {
    const auto it = obj.find(key);
    if (it == obj.end()) {
      if (required) add(Severity::Error, "profile.missing-key", std::string("missing '") + key + "'", path + "/" + key);
      return !required;
    }
    const auto value = bifa::json::number(*it);
    if (!value) {
      add(Severity::Error, "profile.bad-type", std::string("'") + key + "' must be a number", path + "/" + key);
      return false;
    }
    out = *value;
    return true;
  }

  bool parseRange(const json& j, const std::string& path, const BrushParams& brush, ProfileRange& r) {
    if (!j.is_object()) {
      add(Severity::Error, "profile.bad-type", "a range must be an object", path);
      return false;
    }
    checkKeys(j, {"from", "to", "deviation", "major", "minor", "angle", "press", "aspect", "note", "byLength", "byStrokes",
                  "joinedStart", "joinedEnd", "byRoomRight", "byRoomLeft", "byTouchGap",
                  "whenTouched", "byPlaceX", "byPlaceY", "byCos2", "bySin2"},
              path);
    bool ok = number(j, "from", r.from, path, true);
    std::vector<std::pair<std::string, ProfileRange::Slopes*>> sets = {
        {"byLength", &r.byLength}, {"byStrokes", &r.byStrokes}, {"joinedStart", &r.joinedStart},
        {"joinedEnd", &r.joinedEnd}};
    for (std::size_t k = 0; k < kContextTerms; ++k) sets.push_back({std::string(kContextKeys[k]), &r.byContext[k]});
    for (const auto& [key, slopes] : sets) {
      const auto it = j.find(key);
      if (it == j.end()) continue;
      const std::string sp = path + "/" + key;
      if (!it->is_object()) {
        add(Severity::Error, "profile.bad-type", std::string("'") + key + "' must be an object", sp);
        ok = false;
        continue;
      }
      checkKeys(*it, {"deviation", "major", "minor", "angle"}, sp);
      ok = number(*it, "deviation", slopes->deviation, sp, false) && ok;
      ok = number(*it, "major", slopes->major, sp, false) && ok;
      ok = number(*it, "minor", slopes->minor, sp, false) && ok;
      ok = number(*it, "angle", slopes->angle, sp, false) && ok;
    }
    ok = number(j, "to", r.to, path, true) && ok;
    ok = number(j, "deviation", r.deviation, path, false) && ok;
    ok = number(j, "angle", r.angle, path, false) && ok;
    const bool hasPress = j.contains("press"), hasMajor = j.contains("major");
    if (hasPress && hasMajor) {
      add(Severity::Error, "profile.ambiguous-radius", "give either 'press' or 'major'/'minor', not both", path);
      return false;
    }
    if (hasPress) {
      double press = 0.0, aspect = 1.0;
      ok = number(j, "press", press, path, true) && ok;
      ok = number(j, "aspect", aspect, path, false) && ok;
      if (ok && !(press > 0.0 && press <= 1.0)) {
        add(Severity::Error, "profile.bad-radius", "press must be in (0, 1]", path + "/press");
        return false;
      }
      if (ok && !(aspect > 0.0)) {
        add(Severity::Error, "profile.bad-radius", "aspect must be > 0", path + "/aspect");
        return false;
      }
      r.major = brush.contactRadius(press);
      r.minor = r.major * aspect;
    } else {
      if (j.contains("aspect")) add(Severity::Warning, "profile.unknown-key", "'aspect' is only used with 'press'", path + "/aspect");
      ok = number(j, "major", r.major, path, true) && ok;
      r.minor = r.major;
      ok = number(j, "minor", r.minor, path, false) && ok;
    }
    return ok;
  }

  bool parseProfile(const json& j, const std::string& path, const BrushParams& brush, StrokeProfile& p) {
    if (!j.is_object()) {
      add(Severity::Error, "profile.bad-type", "a profile must be an object", path);
      return false;
    }
    checkKeys(j, {"description", "orientation", "interpolation", "ranges", "lengthReference", "strokesReference",
                  "anchoredEnds", "roomReference", "touchGapReference"}, path);
    bool ok = number(j, "lengthReference", p.lengthReference, path, false);
    ok = number(j, "anchoredEnds", p.anchoredEnds, path, false) && ok;
    ok = number(j, "roomReference", p.roomReference, path, false) && ok;
    ok = number(j, "touchGapReference", p.touchGapReference, path, false) && ok;
    ok = number(j, "strokesReference", p.strokesReference, path, false) && ok;
    if (const auto it = j.find("description"); it != j.end() && it->is_string()) p.description = it->get<std::string>();
    if (const auto it = j.find("orientation"); it != j.end()) {
      if (*it == "relative") p.orientation = OrientationMode::Relative;
      else if (*it == "absolute") p.orientation = OrientationMode::Absolute;
      else {
        add(Severity::Error, "profile.bad-enum", "orientation must be \"relative\" or \"absolute\"", path + "/orientation");
        ok = false;
      }
    }
    if (const auto it = j.find("interpolation"); it != j.end()) {
      if (*it == "linear") p.interpolation = Interpolation::Linear;
      else if (*it == "smoothstep") p.interpolation = Interpolation::Smoothstep;
      else if (*it == "step") p.interpolation = Interpolation::Step;
      else {
        add(Severity::Error, "profile.bad-enum", "interpolation must be \"linear\", \"smoothstep\" or \"step\"",
            path + "/interpolation");
        ok = false;
      }
    }
    const auto it = j.find("ranges");
    if (it == j.end() || !it->is_array()) {
      add(Severity::Error, "profile.no-ranges", "'ranges' must be an array of ranges", path + "/ranges");
      return false;
    }
    for (std::size_t k = 0; k < it->size(); ++k) {
      ProfileRange r;
      ok = parseRange((*it)[k], path + "/ranges/" + std::to_string(k), brush, r) && ok;
      p.ranges.push_back(r);
    }
    if (!ok) return false;
    Diagnostics v = validate(p, path);
    for (Diagnostic& d : v) d.where.file = m_file;
    const bool valid = !hasErrors(v);
    m_out.insert(m_out.end(), v.begin(), v.end());
    return valid;
  }

  void parse(const json& root, StylePack& pack) {
    if (!root.is_object()) {
      add(Severity::Error, "profile.bad-type", "a style pack must be a JSON object", "");
      return;
    }
    checkKeys(root, {"$schema", "version", "pack", "description", "brush", "profiles"}, "");
    const auto v = root.find("version");
    if (v == root.end()) {
      add(Severity::Error, "profile.missing-version", "missing 'version' (expected 1)", "/version");
      return;
    }
    if (!v->is_number_integer() || v->get<long long>() != 1) {
      add(Severity::Error, "profile.unsupported-version", "unsupported version " + v->dump() + " (expected 1)", "/version");
      return;
    }
    if (const auto it = root.find("pack"); it != root.end() && it->is_string()) pack.name = it->get<std::string>();
    if (const auto it = root.find("description"); it != root.end() && it->is_string())
      pack.description = it->get<std::string>();
    if (const auto it = root.find("brush"); it != root.end()) {
      if (!it->is_object()) {
        add(Severity::Error, "profile.bad-type", "'brush' must be an object", "/brush");
      } else {
        checkKeys(*it, {"stemRadius", "bundleLength", "minRadius"}, "/brush");
        BrushParams b;
        bool ok = number(*it, "stemRadius", b.stemRadius, "/brush", false);
        ok = number(*it, "bundleLength", b.bundleLength, "/brush", false) && ok;
        ok = number(*it, "minRadius", b.minRadius, "/brush", false) && ok;
        if (ok && (!(b.stemRadius > 0) || !(b.bundleLength > 0) || !(b.minRadius > 0))) {
          add(Severity::Error, "profile.bad-radius", "brush stemRadius, bundleLength and minRadius must be > 0", "/brush");
          ok = false;
        }
        if (ok) pack.brush = b;
      }
    }
    const auto ps = root.find("profiles");
    if (ps == root.end() || !ps->is_object()) {
      add(Severity::Error, "profile.no-profiles", "'profiles' must be an object mapping style codes to profiles", "/profiles");
      return;
    }
    for (auto it = ps->begin(); it != ps->end(); ++it) {
      const std::string path = "/profiles/" + bifa::json::pointerToken(it.key());
      if (!isKnownCode(it.key()))
        add(Severity::Warning, "profile.unknown-code", "'" + it.key() + "' is not a style code of seed Figure 4.5", path);
      StrokeProfile p;
      p.code = it.key();
      if (parseProfile(it.value(), path, pack.brush, p)) pack.profiles.emplace(it.key(), std::move(p));
    }
  }

private:
  std::string m_file;
  Diagnostics& m_out;
};

}  // namespace

StylePackParseResult parseStylePack(std::string_view jsonText, std::string_view fileName) {
  StylePackParseResult result;
  bifa::json::Parsed parsed = bifa::json::parse(jsonText, std::string(fileName));
  if (!parsed.ok()) {
    result.diagnostics = std::move(parsed.diagnostics);
    return result;
  }
  PackParser(fileName, result.diagnostics).parse(parsed.value, result.pack);
  return result;
}

StylePackParseResult loadStylePack(const std::string& path) {
  StylePackParseResult result;
  bifa::json::Parsed parsed = bifa::json::readFile(path);
  if (!parsed.ok()) {
    result.diagnostics = std::move(parsed.diagnostics);
    return result;
  }
  PackParser(path, result.diagnostics).parse(parsed.value, result.pack);
  return result;
}

std::string toJson(const StylePack& pack) {
  json root;
  root["version"] = 1;
  root["pack"] = pack.name;
  if (!pack.description.empty()) root["description"] = pack.description;
  root["brush"] = {{"stemRadius", pack.brush.stemRadius},
                   {"bundleLength", pack.brush.bundleLength},
                   {"minRadius", pack.brush.minRadius}};
  json profiles = json::object();
  for (const auto& [code, p] : pack.profiles) {
    json jp;
    if (!p.description.empty()) jp["description"] = p.description;
    jp["orientation"] = p.orientation == OrientationMode::Absolute ? "absolute" : "relative";
    jp["interpolation"] = p.interpolation == Interpolation::Step         ? "step"
                          : p.interpolation == Interpolation::Smoothstep ? "smoothstep"
                                                                         : "linear";
    if (p.adaptive()) {
      jp["lengthReference"] = p.lengthReference;
      jp["strokesReference"] = p.strokesReference;
    }
    if (p.anchoredEnds > 0.0) jp["anchoredEnds"] = p.anchoredEnds;
    if (p.usesContext()) {
      jp["roomReference"] = p.roomReference;
      jp["touchGapReference"] = p.touchGapReference;
    }
    json rs = json::array();
    const auto slopes = [](const ProfileRange::Slopes& s) {
      json o = json::object();
      if (s.deviation != 0.0) o["deviation"] = s.deviation;
      if (s.major != 0.0) o["major"] = s.major;
      if (s.minor != 0.0) o["minor"] = s.minor;
      if (s.angle != 0.0) o["angle"] = s.angle;
      return o;
    };
    for (const ProfileRange& r : p.ranges) {
      json jr = {{"from", r.from}, {"to", r.to}, {"deviation", r.deviation},
                 {"major", r.major}, {"minor", r.minor}, {"angle", r.angle}};
      if (!r.byLength.zero()) jr["byLength"] = slopes(r.byLength);
      if (!r.byStrokes.zero()) jr["byStrokes"] = slopes(r.byStrokes);
      if (!r.joinedStart.zero()) jr["joinedStart"] = slopes(r.joinedStart);
      if (!r.joinedEnd.zero()) jr["joinedEnd"] = slopes(r.joinedEnd);
      for (std::size_t k = 0; k < kContextTerms; ++k)
        if (!r.byContext[k].zero()) jr[std::string(kContextKeys[k])] = slopes(r.byContext[k]);
      rs.push_back(jr);
    }
    jp["ranges"] = rs;
    profiles[code] = jp;
  }
  root["profiles"] = profiles;
  return root.dump(2) + "\n";
}

}  // namespace bifa::brush
