#pragma once
// The style codes of seed 000 Figure 4.5 (Yan's stroke set) and the
// two-letter base codes of §4.3.1, as brush sees them: plain strings from
// the one table (bifa/codes/style_codes.h); brush never links the engine.
#include "bifa/codes/style_code_list.h"
#include "bifa/codes/style_codes.h"

#include <string_view>

namespace bifa::brush {

using codes::kBaseCodes;
using codes::kStyleCodes;

// True for a Figure 4.5 style code ("A1a") or a base code ("A1").
[[nodiscard]] bool isKnownCode(std::string_view code);
// True for a code of the pack's list `codes` or a base code.
[[nodiscard]] bool isKnownCode(std::string_view code, const codes::StyleCodeList& codes);
// "A1b" -> "A1"; a base code maps to itself; "" for anything too short.
std::string_view baseCode(std::string_view code);

}  // namespace bifa::brush
