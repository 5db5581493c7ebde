#pragma once
// Fuzz entry of profiles_fuzz (docs/fuzzing.md): profiles.json, read by
// brush::parseStylePack, and written back by brush::toJson. Shared by the
// libFuzzer target (profiles_fuzz.cpp) and the replay test
// (tests/brush/fuzz_replay_test.cpp). The input is the whole file.
//
// Invariants (false = broken, the fuzzer saves the input):
//   - diagnostics follow fuzz_checks.h and json_checks.h;
//   - every profile kept in the pack passes validate() (profiles with an
//     error are left out, brush/profile.h);
//   - toJson of whatever was kept (a partial pack too) reads back with no
//     error, with the same codes, and toJson of that is the same text;
//   - on a kept profile, sample() and adapted() (with joins and knot
//     contexts) give finite values, and adapted() gives a valid profile.
#include "fuzz_checks.h"
#include "json_checks.h"

#include "bifa/brush/profile.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace bifa::fuzz::profiles_fuzz {

inline constexpr const char* kFile = "fuzz.profiles.json";

inline bool finiteSample(const brush::StrokeProfile& p) {
  for (double u : {0.0, 0.013, 0.37, 0.5, 0.999, 1.0}) {
    const brush::ProfileSample s = p.sample(u);
    if (!std::isfinite(s.deviation) || !std::isfinite(s.major) || !std::isfinite(s.minor) || !std::isfinite(s.angle))
      return false;
  }
  return true;
}

inline bool checkProfile(const std::string& code, const brush::StrokeProfile& p) {
  const Diagnostics v = brush::validate(p);
  if (hasErrors(v)) return broken("profile " + code + " kept in the pack does not validate", &v.front());
  if (!finiteSample(p)) return broken("profile " + code + ": sample() is not finite");
  std::vector<brush::KnotContext> knots(p.ranges.size());
  for (std::size_t i = 0; i < knots.size(); ++i) {
    knots[i].roomRight = double(i % 5) * 7.5;
    knots[i].roomLeft = 80.0 - double(i % 3) * 20.0;
    knots[i].touched = i % 2 == 1;
    knots[i].touchGap = double(i % 4) * 3.0;
    knots[i].x = 400.0 * double(i % 7) / 6.0;
    knots[i].y = 10.0 + double(i % 11) * 35.0;
    knots[i].dx = i % 3 == 0 ? 1.0 : 0.6;
    knots[i].dy = i % 3 == 0 ? 0.0 : 0.8;
  }
  struct Case {
    double length;
    int strokes;
    brush::EndJoin start, end;
    bool withKnots;
  };
  const Case cases[] = {{100.0, 10, {}, {}, false},
                        {12.5, 1, {true, 0.7}, {true, -2.0}, true},
                        {400.0, 30, {true, -3.1}, {false, 0.0}, true},
                        {0.0, 0, {true, 0.0}, {true, 1.0}, false}};
  for (const Case& c : cases) {
    const brush::StrokeProfile a =
        brush::adapted(p, c.length, c.strokes, c.start, c.end,
                       c.withKnots ? std::span<const brush::KnotContext>(knots) : std::span<const brush::KnotContext>());
    const Diagnostics av = brush::validate(a);
    if (hasErrors(av))
      return broken("profile " + code + ": adapted(length " + std::to_string(c.length) + ") does not validate",
                    &av.front());
    if (!finiteSample(a)) return broken("profile " + code + ": sample() of adapted() is not finite");
  }
  return true;
}

inline bool fuzzOne(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = asText(data, size);
  const brush::StylePackParseResult r = brush::parseStylePack(text, kFile);
  if (!checkDiagnostics(r.diagnostics, size, kFile) || !checkJsonDiagnostics(r.diagnostics, text)) return false;
  for (const auto& [code, p] : r.pack.profiles)
    if (!checkProfile(code, p)) return false;

  const std::string written = brush::toJson(r.pack);
  const brush::StylePackParseResult back = brush::parseStylePack(written, kFile);
  if (!back.ok()) {
    for (const Diagnostic& d : back.diagnostics)
      if (d.severity == Severity::Error) return broken("toJson output does not read back", &d);
  }
  if (back.pack.profiles.size() != r.pack.profiles.size()) return broken("toJson -> parse changed the profiles");
  for (const auto& [code, p] : r.pack.profiles)
    if (back.pack.find(code) == nullptr) return broken("toJson -> parse lost profile " + code);
  if (brush::toJson(back.pack) != written) return broken("toJson -> parse -> toJson is not the same text");
  return true;
}

}  // namespace bifa::fuzz::profiles_fuzz
