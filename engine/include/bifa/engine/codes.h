#pragma once
// The seed's simple-segment codes (seed 000 §4.2, Figure 4.5; §4.3.1,
// Figure 4.6) and the touch parts used by the HEAD/TAIL attributes.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace bifa::engine {

// A1 horizontal, B1 vertical, B2 vertical bending into a right angle,
// C1-C3 left-falling by rising deviation, D1 right-falling, E1-E4 spots,
// F1-F5 medium rises and hooks, G1 vertical arc, H1 long arc.
// See docs/phase1.md for the direction graph that assigns them.
enum class SegmentCode : std::uint8_t {
  A1, B1, B2, C1, C2, C3, D1, E1, E2, E3, E4, F1, F2, F3, F4, F5, G1, H1
};
inline constexpr int kSegmentCodeCount = 18;

inline constexpr std::array<std::string_view, kSegmentCodeCount> kSegmentCodeNames = {
    "A1", "B1", "B2", "C1", "C2", "C3", "D1", "E1", "E2",
    "E3", "E4", "F1", "F2", "F3", "F4", "F5", "G1", "H1"};

inline std::string_view name(SegmentCode c) { return kSegmentCodeNames[std::size_t(c)]; }
// Parses "A1" etc.; nullopt for anything else (case-sensitive).
[[nodiscard]] std::optional<SegmentCode> parseSegmentCode(std::string_view text);

// Which part of a segment a touch lands on: head (first part), body, tail.
enum class Part : std::uint8_t { Head, Body, Tail };
inline constexpr std::array<char, 3> kPartLetters = {'H', 'B', 'T'};

// A HEAD or TAIL value: the code and part touched, or NULL (touches == false).
struct Touch {
  bool touches = false;
  SegmentCode code = SegmentCode::A1;
  Part part = Part::Head;
  int segment = -1;  // index of the touched segment in the character, -1 if NULL
  bool operator==(const Touch& o) const {
    return touches == o.touches && (!touches || (code == o.code && part == o.part));
  }
};
// "B1T", or "NULL".
[[nodiscard]] std::string toString(const Touch& touch);

}  // namespace bifa::engine
