#pragma once
// Stroke profiles and style packs (seed 000 §4.1, "stroke profile": a
// sequence of percentage ranges along the stroke, each giving the deviation,
// the ellipse radii and the orientation of the brush in that range).
//
// Frame: the 400x400 copybook frame, y down (seed 000 §3.1). All lengths in
// this header are pixels of that frame; angles are degrees, positive turning
// clockwise on the page (from +x towards +y). The file format is described in
// docs/stroke-profile.md and docs/stroke-profile.schema.json.
#include "bifa/codes/style_code_list.h"
#include "bifa/geometry/diagnostic.h"

#include <array>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace bifa::brush {

// The brush bundle (seed 000 §4.1, Figure 4.2): an inverted cone of stem
// radius R and bundle length L. Pressing the tip down by depth d (0..L)
// gives a contact radius r = R * d / L; a profile range may give `press`
// (d / L) instead of explicit radii. Defaults (400 frame):
//
//   field            default  meaning
//   stemRadius       18 px    R, the largest contact radius (press 1.0)
//   bundleLength     54 px    L (the seed's 0.9 cm : 3 cm ratio)
//   minRadius        0.35 px  radii below this are raised to it when rendering

struct BrushParams {
  double stemRadius = 18.0;
  double bundleLength = 54.0;
  double minRadius = 0.35;
  // Contact radius for a press fraction p = d / L, clamped to [0, 1].
  [[nodiscard]] double contactRadius(double pressFraction) const;
};

enum class OrientationMode {
  Relative,  // angle is measured from the direction of travel (default)
  Absolute,  // angle is measured from the page's +x axis
};

enum class Interpolation {
  Linear,      // values sit at range midpoints; linear between midpoints
  Smoothstep,  // same knots, eased with 3t^2 - 2t^3
  Step,        // each range is constant over [from, to)
};

// Rays longer than this meet nothing (px); room is capped to it.
inline constexpr double kRoomCap = 80.0;

// The knot context terms, the index into ProfileRange::byContext, and their
// keys in the file format (docs/stroke-profile.md, "Knot context"):
//   RoomRight, RoomLeft  log2((room + 4) / (roomReference + 4)), room capped
//                        at kRoomCap, the log clamped to [-3, 3]
//   TouchGap             touchGap - touchGapReference where touched, else 0
//   Touched              1 where touched, else 0
//   PlaceX, PlaceY       the knot's position x / 400 - 0.5, y / 400 - 0.5,
//                        clamped to [-1, 1]
//   Cos2, Sin2           cos 2θ, sin 2θ of the travel direction θ there
//                        (the footprint's axis on the page, either way)
enum class ContextTerm { RoomRight, RoomLeft, TouchGap, Touched, PlaceX, PlaceY, Cos2, Sin2 };
inline constexpr std::size_t kContextTerms = 8;
inline constexpr std::array<std::string_view, kContextTerms> kContextKeys = {
    "byRoomRight", "byRoomLeft", "byTouchGap", "whenTouched", "byPlaceX", "byPlaceY", "byCos2", "bySin2"};

// One percentage range [from, to) of a stroke, in percent of arc length.
struct ProfileRange {
  double from = 0.0;       // percent, 0..100
  double to = 100.0;       // percent, 0..100, > from
  double deviation = 0.0;  // px; lateral offset of the brush centre from the
                           // trajectory, positive = writer's right of travel
                           // (on the y-down page: d=(1,0) -> +y)
  double major = 8.0;      // px; ellipse semi-axis along the orientation
  double minor = 6.0;      // px; semi-axis across it
  double angle = 0.0;      // degrees; orientation of the major axis
  // Context slopes (optional, zero by default; fitted packs): how the four
  // values above change per doubling of the segment's length and per
  // doubling of the character's stroke count, see adapted().
  struct Slopes {
    double deviation = 0.0, major = 0.0, minor = 0.0, angle = 0.0;
    [[nodiscard]] bool zero() const { return deviation == 0.0 && major == 0.0 && minor == 0.0 && angle == 0.0; }
  };
  Slopes byLength;   // px (degrees for angle) per doubling of length
  Slopes byStrokes;  // px (degrees) per doubling of the stroke count
  // Join deltas (optional, zero by default; fitted packs): added when the
  // segment's start (end) is a turn inside one trajectory, where it meets
  // the previous (next) segment of the same stroke, e.g. the shoulder of a
  // 横折. Deviation and angle follow the turn: positive deviation moves the
  // centre towards the outside of the turn, positive angle turns the
  // ellipse with the turn. See adapted().
  Slopes joinedStart;  // px (degrees for angle)
  Slopes joinedEnd;    // px (degrees for angle)
  // Knot context slopes (optional, zero by default; fitted packs): one per
  // ContextTerm below, indexed by it; the terms are measured at the range's
  // knot from the trajectories (KnotContext, brush/context.h).
  std::array<Slopes, kContextTerms> byContext{};
};

// The context of one knot (a range's midpoint) of a segment.
struct KnotContext {
  // Distance along the normal to the nearest segment of another trajectory,
  // on the writer's right (the +deviation side) and left of travel; at most
  // kRoomCap.
  double roomRight = kRoomCap;
  double roomLeft = kRoomCap;
  // Gap between this segment and the nearest free end of another trajectory
  // that touches its body (within kTouchGapTolerance, not at its own ends):
  // the touch nearest along the segment if within kTouchGapReach of the
  // knot, else the median over the segment's touches. touched = false: none.
  bool touched = false;
  double touchGap = 0.0;
  // Where the knot is (400 frame) and the travel direction there (unit).
  double x = 200.0, y = 200.0;
  double dx = 1.0, dy = 0.0;
};


// How one end of a segment meets the rest of its trajectory: free (a real
// stroke end) or joined to the neighbouring segment at a turn. turn: the
// signed angle from the travel direction before the join to the direction
// after it, radians, positive clockwise on the y-down page (a right turn).
struct EndJoin {
  bool joined = false;
  double turn = 0.0;
};

// Interpolated footprint parameters at one place along a stroke.
struct ProfileSample {
  double deviation = 0.0;
  double major = 0.0;
  double minor = 0.0;
  double angle = 0.0;  // degrees, in the profile's OrientationMode
};

struct StrokeProfile {
  std::string code;  // the style code it was loaded under, e.g. "A1b"
  std::string description;
  OrientationMode orientation = OrientationMode::Relative;
  Interpolation interpolation = Interpolation::Linear;
  std::vector<ProfileRange> ranges;  // contiguous, sorted, covering [0, 100]
  // Where the context slopes are zero: a segment this long in a character
  // with this many strokes is drawn with the plain range values.
  double lengthReference = 100.0;  // px, > 0
  double strokesReference = 10.0;  // strokes, > 0
  // End-anchored ranges (optional, 0 = off; fitted packs): the ranges in
  // the first and the last `anchoredEnds` percent keep their size in px, the
  // size they have on a segment of lengthReference, and the ranges between
  // stretch over the rest (a Kai head or tail is about as long on a short
  // stroke as on a long one). See anchoredPercent(). 0 <= anchoredEnds < 45.
  double anchoredEnds = 0.0;
  // Where the room and touch-gap slopes are zero (px, > 0).
  double roomReference = 24.0;
  double touchGapReference = 10.0;

  // True when some range has a non-zero slope or delta, or ends are anchored.
  [[nodiscard]] bool adaptive() const;
  // True when some range has a non-zero room or touch slope (its knots need
  // a KnotContext each).
  [[nodiscard]] bool usesContext() const;

  // Parameters at fraction u (0..1) of the stroke's arc length. Precondition:
  // the profile passes validate() (no diagnostics with Error severity).
  ProfileSample sample(double u) const;
};

// The plain profile for one segment in its context (seed 000 §4.1: the
// footprint follows how the brush is pressed; fitted packs measure how that
// depends on the stroke's length, the character's density and the knot's
// neighbourhood). For range i:
//   value = range value + byLength * log2(length / lengthReference)
//                       + byStrokes * log2(strokes / strokesReference)
//                       + sum over the terms t of byContext[t] * contextTerms(knots[i])[t]
//               (+ joinedStart if start.joined) (+ joinedEnd if end.joined)
// with each log2 clamped to [-3, 3] (no wild extrapolation), radii raised to
// at least 0.3 px, slopes and deltas of the result zero. The context terms
// are left out unless knots has one entry per range (brush/context.h
// measures them). A join delta's deviation is applied with the sign that
// points outside the turn (minus for a right turn, plus for a left one) and
// its angle with the turn's sign (a joined end with turn 0 takes neither).
// length <= 0 or strokes <= 0 leave that term out. An end-anchored profile
// has its bounds moved by anchoredPercent() for `length` (anchoredEnds of
// the result 0). A profile without slopes, deltas or anchoring comes back
// unchanged.
StrokeProfile adapted(const StrokeProfile& profile, double length, int strokes, EndJoin start = {},
                      EndJoin end = {}, std::span<const KnotContext> knots = {});

// The values of the context terms at a knot (see ContextTerm), with the
// profile's references.
std::array<double, kContextTerms> contextTerms(const KnotContext& knot, const StrokeProfile& profile);

// Where the bound `percent` of an end-anchored profile falls on a segment
// of `length` px: with A = anchoredEnds and k = lengthReference / length,
// clamped to [1/8, 45 / A], bounds b <= A go to b * k, bounds b >= 100 - A
// to 100 - (100 - b) * k, and those between map linearly onto
// [A k, 100 - A k]. Identity when anchoredEnds <= 0 or length <= 0.
[[nodiscard]] double anchoredPercent(double percent, double anchoredEnds, double lengthReference, double length);

// Checks the contract above: at least one range, from/to finite in [0, 100],
// first from 0, last to 100, no overlaps ("profile.range-overlap"), no holes
// ("profile.range-hole"), radii finite and > 0 ("profile.bad-radius"), all
// numbers finite ("profile.not-finite"), references > 0 and slopes within
// +-20 ("profile.bad-slope"), join deltas finite with radii and deviation
// within +-60 px and angle within +-180 degrees ("profile.bad-join").
// `path` prefixes the JSON paths.
[[nodiscard]] Diagnostics validate(const StrokeProfile& profile, std::string_view path = "");

// The brush side of a style pack (its profiles.json): one profile per style
// code, plus base-code defaults. Its rules are an inference::RulePack.
struct ProfileSet {
  std::string name;  // e.g. "yan"
  std::string description;
  BrushParams brush;
  std::map<std::string, StrokeProfile, std::less<>> profiles;

  // Exact lookup; nullptr if absent.
  const StrokeProfile* find(std::string_view code) const;
  // Exact code, else its base code ("A1x" -> "A1") with a Warning
  // "profile.style-fallback", else nullptr with an Error
  // "profile.unknown-style". Diagnostics are appended to `diagnostics`.
  const StrokeProfile* resolve(std::string_view code, Diagnostics& diagnostics) const;
};

struct StylePackParseResult {
  ProfileSet pack;           // profiles with errors are left out
  Diagnostics diagnostics;  // Location.path is a JSON pointer, e.g. "/profiles/A1a/ranges/2/major"
  [[nodiscard]] bool ok() const { return !hasErrors(diagnostics); }
};

// Parses a pack. Never throws (std::bad_alloc aside), never prints.
// Fatal: text that bifa/json/reader.h refuses (json.syntax, json.number-range,
// json.utf8, json.too-deep, ...: file, line, column, offset, JSON pointer),
// missing or unsupported "version" ("profile.missing-version",
// "profile.unsupported-version"). Tolerated with a Warning: unknown keys
// ("profile.unknown-key") and codes that are neither base codes nor in
// `codes`, the pack's list (Figure 4.5 by default; "profile.unknown-code",
// the message names the list).
// A profile with an Error is left out of the pack; the rest still load
// (partial success is marked by ok() == false with a non-empty pack).
[[nodiscard]] StylePackParseResult parseStylePack(std::string_view jsonText, std::string_view fileName = "",
                                                  const codes::StyleCodeList& codes = {});
// Reads and parses a file ("json.io" if it cannot be read, "json.too-large"
// above 256 MiB).
[[nodiscard]] StylePackParseResult loadStylePack(const std::string& path, const codes::StyleCodeList& codes = {});
// Serialises a pack back to the file format (radii explicit, version 1),
// sorted by code, so that files are stable for diffs.
[[nodiscard]] std::string toJson(const ProfileSet& pack);

}  // namespace bifa::brush
