#pragma once
// Sample strokes on disk: `bifa-samples/1` (docs/formats.md, schema
// docs/sample-strokes.schema.json). Each sample is one closed outline plus
// its central axis, optionally tagged with the style code it serves, the
// input of stroke transfer (transfer.h, seed 001 §3.7).
//
//   {"format": "bifa-samples/1",
//    "frame": [400, 400],
//    "source": "where the samples come from, and their licence",
//    "samples": [{"code": "A1", "id": "any label",
//                 "outline": [[x, y], ...], "axis": [[x, y], ...]}]}
//
// Reading never throws (std::bad_alloc aside) and never prints. Every
// diagnostic names the file, the 1-based line and column and the 0-based
// byte offset of the value at fault, and its JSON pointer.
//   fatal (nothing is loaded): the json.* codes of bifa/json/reader.h,
//     samples.not-object, samples.format, samples.frame, samples.samples,
//     samples.too-many-samples
//   one sample dropped, the others kept (partial success): samples.sample
//     (not an object), samples.points (outline or axis not [[x, y], ...] of
//     finite numbers, or too few), samples.too-many-points, samples.code,
//     and checkSample's errors (shapes.self-intersecting-outline,
//     shapes.degenerate-axis, shapes.axis-outside-outline, ...)
//   tolerated (a warning): samples.unknown-key, checkSample's warnings
#include "bifa/geometry/diagnostic.h"
#include "bifa/shapes/transfer.h"

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace bifa::shapes {

struct SampleEntry {
  std::string code;     // the style code it serves ("" when not given)
  std::string id;       // an opaque label ("" when not given); nothing reads meaning into it
  SampleStroke stroke;  // in the 400x400 copybook frame (scaled from `frame`)
};

struct SamplesDocument {
  std::string source;               // free text, "" when not given
  std::vector<SampleEntry> samples; // in file order, the dropped ones left out
};

// Defaults, and why: a pack keeps a few samples per code (issue 17: <= 8);
// a corpus sample has 35 outline points on average and a traced one a few
// hundred, while checking a sample and building its skeleton cost O(T²) in
// its T outline points (measured: 20,800 points 2.3 s, so 10,000 about 0.5 s).
struct SamplesLimits {
  std::size_t maxBytes = std::size_t(64) << 20;  // 64 MiB
  std::size_t maxSamples = 10'000;
  std::size_t maxPoints = 10'000;  // per outline and per axis
};

struct SamplesLoad {
  SamplesDocument document;
  Diagnostics diagnostics;
  int dropped = 0;  // samples left out for an error (partial success when > 0)
  [[nodiscard]] bool ok() const { return !hasErrors(diagnostics); }
};

[[nodiscard]] SamplesLoad parseSamples(std::string_view text, const std::string& file = {},
                                       const SamplesLimits& limits = {});
[[nodiscard]] SamplesLoad readSamples(const std::filesystem::path& file, const SamplesLimits& limits = {});

// The document as `bifa-samples/1` text (frame 400x400, points rounded to
// 0.01), which parseSamples reads back. Never throws (std::bad_alloc
// aside): invalid UTF-8 in a code, id or source is written as U+FFFD.
[[nodiscard]] std::string writeSamples(const SamplesDocument& document);

}  // namespace bifa::shapes
