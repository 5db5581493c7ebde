#pragma once
// Where a JSON pointer's value starts in a JSON text (internal). The text
// must be one that bifa::json::parse accepted; returns npos when the pointer
// names nothing in it.
#include <cstddef>
#include <string>
#include <string_view>

namespace bifa::shapes::detail {

[[nodiscard]] std::size_t offsetOfPointer(std::string_view text, std::string_view pointer);

}  // namespace bifa::shapes::detail
