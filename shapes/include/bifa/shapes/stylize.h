#pragma once
// The data-driven stylizer (seed 001 §2.3 stage B, §3.6, §3.7, §4.4): the
// seed's rule-free baseline. A library of sample characters (each stroke an
// outline and its axis) is analysed once into component profiles (stage A
// steps 6-7); an input character's curves are analysed the same way, each
// curve is searched linearly for the 5 most similar library strokes, the
// candidates that are neighbours in both the input's graph and the
// library's are promoted, and the best one's stroke is transferred onto the
// curve (transfer.h).
//
// Honesty rule: stylizeCharacter sees the input trajectories and the
// library's strokes (outline + axis) only, never which character the input
// is. The library's labels are for display.
//
// Frame: the caller's, the same for the library and the input (Bifa's 400 x
// 400 copybook frame, y down); ComponentOptions::frameSize says its side.
#include "bifa/geometry/diagnostic.h"
#include "bifa/shapes/components.h"
#include "bifa/shapes/transfer.h"

#include <limits>
#include <string>
#include <vector>

namespace bifa::shapes {

// A sample character: its strokes in writing order. The label is shown in
// reports only.
struct LibraryCharacter {
  std::string label;
  std::vector<SampleStroke> strokes;
};

// One library stroke, profiled in the context of its character.
struct LibraryEntry {
  int character = 0;          // index into StylizeLibrary::labels
  int stroke = 0;             // its index in that character
  ComponentProfile profile;   // of its axis, among its character's axes
  SampleStroke sample;
  bool usable = false;        // checkSample accepted it and its profile is valid: a candidate
};

struct StylizeLibrary {
  std::vector<std::string> labels;          // per character
  std::vector<std::vector<int>> entriesOf;  // per character, the entry of each stroke
  std::vector<LibraryEntry> entries;
  // The prefilter's keys of the usable entries only (kKeySize floats each),
  // and the entry of each key, ascending.
  std::vector<float> keys;
  std::vector<int> keyEntry;
  ComponentOptions options;                 // the profiles were made with these
  std::size_t usable = 0;                   // entries that are candidates (== keyEntry.size())
  static constexpr std::size_t kKeySize = 16;
};

struct LibraryBuild {
  StylizeLibrary library;
  // Info "shapes.library-unusable" (how many strokes checkSample refused:
  // they stay in their characters' graphs but are never transferred).
  Diagnostics diagnostics;
};

// Stage A steps 6-7: profiles every stroke's axis among its character's.
// Deterministic; the order of characters and strokes is kept.
[[nodiscard]] LibraryBuild buildLibrary(const std::vector<LibraryCharacter>& characters,
                                        const ComponentOptions& options = {});

// Defaults:
//   weights        components.h's SimilarityWeights
//   candidates     5      the linear search keeps this many per curve (§3.6: "the 5 candidates")
//   shortlist      64     the seed's similarity is computed for this many library strokes per
//                          curve, those nearest by a cheap key (bounds, length, end directions,
//                          point and intersection counts, the flags); 0 = every usable entry
//   promotionGain  0.5    a candidate's distance is divided by 1 + gain · (the input neighbours
//                          it is a library neighbour of a candidate of)
//   maxDistance    +inf   candidates farther than this are no match
//   transfer       transfer.h's defaults
//   fallbackWidth  0.055  of the frame: the round pen drawing a curve that nothing matched
struct StylizeOptions {
  SimilarityWeights weights;
  int candidates = 5;
  int shortlist = 64;
  double promotionGain = 0.5;
  double maxDistance = std::numeric_limits<double>::infinity();
  TransferOptions transfer;
  double fallbackWidth = 0.055;
};

struct StrokeCandidate {
  int entry = -1;         // into StylizeLibrary::entries
  double distance = 0.0;  // componentDistance(query, entry)
  int support = 0;        // promotion: input neighbours whose candidates are this one's library neighbours
  friend bool operator==(const StrokeCandidate&, const StrokeCandidate&) = default;
};

struct StylizedStroke {
  // Closed polygons in the caller's frame, each wound with positive signed
  // area (from +x towards +y), so that one non-zero fill of all strokes is
  // their union. Empty for a degenerate curve.
  std::vector<Polyline> outline;
  std::vector<StrokeCandidate> candidates;  // the top ones, nearest first
  int entry = -1;         // the library entry transferred; -1: the round pen (fallback)
  bool promoted = false;  // the entry is not the nearest candidate: promotion chose it
  bool fallback = false;
};

struct Stylized {
  std::vector<StylizedStroke> strokes;  // one per input curve, same order
  // Per curve ("strokes[i]"): Error shapes.non-finite / shapes.degenerate-curve
  // (no outline; the other strokes are still drawn), Warning
  // shapes.stylize-fallback (no library stroke matched or transferred: drawn
  // with the round pen of fallbackWidth).
  Diagnostics diagnostics;
  [[nodiscard]] bool ok() const { return !hasErrors(diagnostics); }
};

// Stage B for one character. Cost: the prefilter is linear in the library
// (kKeySize floats per entry), the similarity is computed shortlist times
// per curve, and one transfer per curve (more when a transfer fails). Any
// number of points per curve is accepted (a 10,000-point curve costs a few
// linear passes more).
[[nodiscard]] Stylized stylizeCharacter(const StylizeLibrary& library, const std::vector<Polyline>& curves,
                                        const StylizeOptions& options = {});

// The round pen of the fallback: a disk of `width` at every point and a
// rectangle along every segment (at most 512 points, resampled above),
// each wound positive. Empty for fewer than one point.
[[nodiscard]] std::vector<Polyline> roundPenOutline(const Polyline& curve, double width);

}  // namespace bifa::shapes
