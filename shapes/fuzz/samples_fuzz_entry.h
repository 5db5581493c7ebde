#pragma once
// Fuzz entry of samples_fuzz (docs/fuzzing.md): a pack's sample strokes,
// `bifa-samples/1` (shapes::parseSamples), then stroke transfer of what was
// read. Shared by the libFuzzer target (samples_fuzz.cpp) and the replay
// test (tests/shapes/fuzz_replay_test.cpp). The input is the whole file.
//
// Invariants (false = broken, the fuzzer saves the input):
//   - diagnostics follow fuzz_checks.h and json_checks.h, and name the file;
//   - every sample kept passes checkSample with no error, within the limits;
//   - ok() is "no Error", and dropped counts the samples left out;
//   - writeSamples of what was read parses with no fatal error, keeps no
//     more samples, and is a fixed point once read back (write -> read ->
//     write gives the same text);
//   - transferring the first few samples onto a fixed trajectory gives a
//     finite outline or an Error, never a crash.
#include "fuzz_checks.h"
#include "json_checks.h"

#include "bifa/shapes/samples.h"
#include "bifa/shapes/transfer.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace bifa::fuzz::samples_fuzz {

inline constexpr const char* kFile = "fuzz.samples.json";

inline bool fuzzOne(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  shapes::SamplesLimits limits;
  limits.maxPoints = 2'000;  // checkSample is quadratic in the outline: keep each run short
  const shapes::SamplesLoad load = shapes::parseSamples(text, kFile, limits);
  if (!checkDiagnostics(load.diagnostics, size, kFile)) return false;
  if (!checkJsonDiagnostics(load.diagnostics, text)) return false;
  if (load.ok() == hasErrors(load.diagnostics)) return broken("ok() is not 'no Error'");
  if (load.dropped < 0) return broken("a negative dropped count");
  for (const shapes::SampleEntry& e : load.document.samples) {
    if (e.stroke.outline.size() > limits.maxPoints || e.stroke.axis.size() > limits.maxPoints)
      return broken("a sample kept beyond the point limit");
    const Diagnostics check = shapes::checkSample(e.stroke);
    if (hasErrors(check)) return broken("a sample kept fails checkSample", &check.front());
  }
  const std::string written = shapes::writeSamples(load.document);
  const shapes::SamplesLoad back = shapes::parseSamples(written, kFile, limits);
  if (back.document.samples.size() > load.document.samples.size())
    return broken("writeSamples -> parseSamples gives more samples than were read");
  for (const Diagnostic& d : back.diagnostics)
    if (d.code.rfind("json.", 0) == 0 || d.code == "samples.format" || d.code == "samples.not-object")
      return broken("writeSamples output does not read back", &d);
  const std::string again = shapes::writeSamples(back.document);
  const shapes::SamplesLoad third = shapes::parseSamples(again, kFile, limits);
  if (third.document.samples.size() == back.document.samples.size() && shapes::writeSamples(third.document) != again)
    return broken("writeSamples is not a fixed point once read back");

  const geometry::Polyline trajectory{{60, 200}, {200, 190}, {340, 210}};
  for (std::size_t i = 0; i < load.document.samples.size() && i < 3; ++i) {
    const shapes::Transfer t = shapes::transferStroke(load.document.samples[i].stroke, trajectory);
    if (!checkDiagnostics(t.diagnostics, size)) return false;
    for (const geometry::Point& p : t.outline)
      if (!std::isfinite(p.x) || !std::isfinite(p.y)) return broken("a transferred outline is not finite");
  }
  return true;
}

}  // namespace bifa::fuzz::samples_fuzz
