#pragma once
// The style codes of seed 000 Figure 4.5 (Yan's stroke set) and the
// two-letter base codes of §4.3.1. Style codes are plain strings in brush:
// brush never links the engine (layering, HOUSE_STYLE "Layers").
#include <array>
#include <string_view>

namespace bifa::brush {

inline constexpr std::array<std::string_view, 18> kBaseCodes = {
    "A1", "B1", "B2", "C1", "C2", "C3", "D1", "E1", "E2",
    "E3", "E4", "F1", "F2", "F3", "F4", "F5", "G1", "H1"};

inline constexpr std::array<std::string_view, 58> kStyleCodes = {
    "A1a", "A1b", "A1c", "A1d", "A1e", "A1f", "A1g", "A1h", "A1i", "A1j", "A1k",
    "B1a", "B1b", "B1c", "B1d", "B1e", "B1f", "B1g", "B1h", "B1i", "B1j", "B2a",
    "C1a", "C1b", "C1c", "C1d", "C1e", "C1f", "C1g", "C2a", "C2b", "C3a", "C3b",
    "D1a", "D1b", "D1c", "D1d", "D1e", "D1f", "D1g", "D1h", "D1i", "D1j",
    "E1a", "E1b", "E1c", "E2a", "E3a", "E4a",
    "F1a", "F2a", "F3a", "F4a", "F5a", "F5b",
    "G1a", "H1a", "H1b"};

// True for a Figure 4.5 style code ("A1a") or a base code ("A1").
bool isKnownCode(std::string_view code);
// "A1b" -> "A1"; a base code maps to itself; "" for anything too short.
std::string_view baseCode(std::string_view code);

}  // namespace bifa::brush
