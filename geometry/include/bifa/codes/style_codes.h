#pragma once
// The one table of seed 000 Figure 4.5: Yan's style codes (a segment code
// plus a variant letter, "A1a") in the figure's order, and the two-letter
// base codes of §4.3.1 that an unstyled segment falls back to.
//
// Every other list is tied to this one: bifa::grids (isStyleCode,
// allStyleCodes) and bifa::brush (style_codes.h) read it, and
// brush/tools/make_style_packs.py parses this file. Plain strings, so that
// brush, which sits on geometry alone, can use it without the engine.
#include <array>
#include <string_view>

namespace bifa::codes {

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

}  // namespace bifa::codes
