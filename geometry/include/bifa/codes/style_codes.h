#pragma once
// The one table of seed 000 Figure 4.5: Yan's style codes (a segment code
// plus a variant letter, "A1a") in the figure's order, and the two-letter
// base codes of §4.3.1 that an unstyled segment falls back to.
//
// Since issue 19 a pack may declare its own list (codes.csv,
// bifa/codes/style_code_list.h); this table is the list of a pack that
// declares none, and styles/yan/codes.csv is written from it
// (bifa codes export). bifa::grids (isStyleCode, allStyleCodes),
// bifa::brush (style_codes.h) and StyleCodeList's default read it, and
// brush/tools/make_style_packs.py parses this file. Plain strings, so that
// brush, which sits on geometry alone, can use it without the engine.
#include <array>
#include <cstddef>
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

// Figure 4.5's codes with a short name and a description, in kStyleCodes'
// order. The seed names the families (§4.2: A horizontal stroke 橫, B
// vertical 豎, C left-falling 撇, D right-falling 捺, E spot 點, F rise 挑,
// G arc 厥, H long arc 鈎) but not the variants: the variants' words are
// those of the designed Yan profiles (brush/tools/make_style_packs.py).
// Each code's phase-1 INPUT code is its first two characters.
struct StyleCodeEntry {
  std::string_view code;
  std::string_view name;
  std::string_view description;
};

inline constexpr std::array<StyleCodeEntry, kStyleCodes.size()> kStyleCodeEntries = {{
    {"A1a", "standard horizontal", "standard horizontal: pressed head, even body, pressed end; family A, horizontal stroke (橫)"},
    {"A1b", "long horizontal, the main stroke", "long horizontal, the main stroke: slim body, strong head and end (Figure 4.7a); family A, horizontal stroke (橫)"},
    {"A1c", "rising horizontal", "rising horizontal: pressed head, thinning towards the end; family A, horizontal stroke (橫)"},
    {"A1d", "left side free, right overlapped", "left side free, right overlapped: pronounced head, plain end (Figure 4.7d); family A, horizontal stroke (橫)"},
    {"A1e", "left side overlapped, right free", "left side overlapped, right free: plain head, pronounced end (Figure 4.7d); family A, horizontal stroke (橫)"},
    {"A1f", "short thick horizontal", "short thick horizontal; family A, horizontal stroke (橫)"},
    {"A1g", "short horizontal, a supporting role", "short horizontal, a supporting role: even, soft ends (Figure 4.7a); family A, horizontal stroke (橫)"},
    {"A1h", "horizontal with a pointed entry", "horizontal with a pointed entry; family A, horizontal stroke (橫)"},
    {"A1i", "horizontal tapering out at the end", "horizontal tapering out at the end; family A, horizontal stroke (橫)"},
    {"A1j", "thin horizontal", "thin horizontal; family A, horizontal stroke (橫)"},
    {"A1k", "bowed horizontal (body shifted up)", "bowed horizontal (body shifted up); family A, horizontal stroke (橫)"},
    {"B1a", "vertical with dew-drop end (chui lu)", "vertical with dew-drop end (chui lu): round bulb; family B, vertical stroke (豎)"},
    {"B1b", "vertical with hanging-needle end (xuan zhen)", "vertical with hanging-needle end (xuan zhen): tapers to a point; family B, vertical stroke (豎)"},
    {"B1c", "thick vertical", "thick vertical; family B, vertical stroke (豎)"},
    {"B1d", "slim vertical", "slim vertical; family B, vertical stroke (豎)"},
    {"B1e", "vertical with a waist", "vertical with a waist: thick ends, slim middle; family B, vertical stroke (豎)"},
    {"B1f", "vertical bowed to the writer's right", "vertical bowed to the writer's right; family B, vertical stroke (豎)"},
    {"B1g", "vertical bowed to the writer's left", "vertical bowed to the writer's left; family B, vertical stroke (豎)"},
    {"B1h", "short thick vertical", "short thick vertical; family B, vertical stroke (豎)"},
    {"B1i", "vertical with a short kick at the end", "vertical with a short kick at the end; family B, vertical stroke (豎)"},
    {"B1j", "vertical with a pointed entry", "vertical with a pointed entry; family B, vertical stroke (豎)"},
    {"B2a", "vertical bending into a right angle", "vertical bending into a right angle: even, pressed corner and end; family B, vertical stroke (豎)"},
    {"C1a", "standard left-falling", "standard left-falling: pressed head, tapering out; family C, left-falling stroke (撇)"},
    {"C1b", "long left-falling, slim taper", "long left-falling, slim taper; family C, left-falling stroke (撇)"},
    {"C1c", "thick left-falling", "thick left-falling; family C, left-falling stroke (撇)"},
    {"C1d", "short steep left-falling", "short steep left-falling; family C, left-falling stroke (撇)"},
    {"C1e", "vertical left-falling", "vertical left-falling: holds its width before the sweep; family C, left-falling stroke (撇)"},
    {"C1f", "flat left-falling", "flat left-falling; family C, left-falling stroke (撇)"},
    {"C1g", "thin left-falling", "thin left-falling; family C, left-falling stroke (撇)"},
    {"C2a", "left-falling with medium deviation", "left-falling with medium deviation; family C, left-falling stroke (撇)"},
    {"C2b", "left-falling with medium deviation, slimmer", "left-falling with medium deviation, slimmer; family C, left-falling stroke (撇)"},
    {"C3a", "strongly curved left-falling", "strongly curved left-falling; family C, left-falling stroke (撇)"},
    {"C3b", "strongly curved left-falling, slimmer", "strongly curved left-falling, slimmer; family C, left-falling stroke (撇)"},
    {"D1a", "standard right-falling", "standard right-falling: thin start, broad knife-like foot; family D, right-falling stroke (捺)"},
    {"D1b", "flatter right-falling", "flatter right-falling; family D, right-falling stroke (捺)"},
    {"D1c", "wide right-falling", "wide right-falling (Figure 4.8); family D, right-falling stroke (捺)"},
    {"D1d", "narrow right-falling", "narrow right-falling (Figure 4.8); family D, right-falling stroke (捺)"},
    {"D1e", "long right-falling, late foot", "long right-falling, late foot; family D, right-falling stroke (捺)"},
    {"D1f", "short right-falling", "short right-falling; family D, right-falling stroke (捺)"},
    {"D1g", "flat right-falling (ping na)", "flat right-falling (ping na): thick from the start; family D, right-falling stroke (捺)"},
    {"D1h", "right-falling with a pressed head", "right-falling with a pressed head; family D, right-falling stroke (捺)"},
    {"D1i", "curved right-falling", "curved right-falling; family D, right-falling stroke (捺)"},
    {"D1j", "reverse right-falling (long dot)", "reverse right-falling (long dot): rounded, no knife foot; family D, right-falling stroke (捺)"},
    {"E1a", "imposing first dot", "imposing first dot (Figure 4.7b); family E, spot (點)"},
    {"E1b", "modest later dot", "modest later dot (Figure 4.7b); family E, spot (點)"},
    {"E1c", "pointed dot", "pointed dot; family E, spot (點)"},
    {"E2a", "left-facing dot", "left-facing dot; family E, spot (點)"},
    {"E3a", "long dot", "long dot; family E, spot (點)"},
    {"E4a", "small dot", "small dot; family E, spot (點)"},
    {"F1a", "rise", "rise: pressed head, sharp tip; family F, rise (挑)"},
    {"F2a", "short rise", "short rise; family F, rise (挑)"},
    {"F3a", "slim rise", "slim rise; family F, rise (挑)"},
    {"F4a", "rising hook", "rising hook; family F, rise (挑)"},
    {"F5a", "heavy rise", "heavy rise; family F, rise (挑)"},
    {"F5b", "heavy rise, quick taper", "heavy rise, quick taper; family F, rise (挑)"},
    {"G1a", "vertical arc with hook", "vertical arc with hook: even body, hook tapers out; family G, arc (厥)"},
    {"H1a", "long arc with hook", "long arc with hook: swelling body, hook tapers out; family H, long arc (鈎)"},
    {"H1b", "long arc with hook, slimmer", "long arc with hook, slimmer; family H, long arc (鈎)"},
}};

// The two tables list the same codes in the same order.
consteval bool entriesMatchCodes() {
  for (std::size_t i = 0; i < kStyleCodes.size(); ++i)
    if (kStyleCodeEntries[i].code != kStyleCodes[i]) return false;
  return true;
}
static_assert(entriesMatchCodes(), "kStyleCodeEntries and kStyleCodes must list the same codes in order");

}  // namespace bifa::codes
