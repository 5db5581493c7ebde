// A pack's style codes (issue 19; seed 000 §4.2.1 and Figure 4.5).
#include "bifa/codes/style_code_list.h"

#include "bifa/codes/style_codes.h"

#include <algorithm>
#include <utility>

namespace bifa::codes {

namespace {

struct Problem {
  std::string_view kind;  // "" when the entry is good
  std::string message;
};

bool isDigits(std::string_view s) {
  return !s.empty() && s.size() <= 6 && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; }) &&
         s.front() != '0';
}

// Bytes of the UTF-8 sequence that starts with `lead` (1 for ASCII), 0 for
// a byte that cannot start one. The reader has already refused bad UTF-8.
std::size_t utf8Length(unsigned char lead) {
  if (lead < 0x80) return 1;
  if ((lead & 0xE0) == 0xC0) return 2;
  if ((lead & 0xF0) == 0xE0) return 3;
  if ((lead & 0xF8) == 0xF0) return 4;
  return 0;
}

Problem problemOf(const StyleCode& e) {
  if (!isBaseCode(e.input))
    return {"bad-input", "INPUT \"" + e.input + "\" is not a phase-1 code (A1, B1, B2, C1 ... H1, seed 000 §4.3.1)"};
  const std::string_view code = e.code;
  if (code.size() < 3 || code.substr(0, 2) != e.input) {
    if (code.size() >= 2 && isBaseCode(code.substr(0, 2)) && code.substr(0, 2) != e.input)
      return {"input-mismatch", "code " + e.code + " does not start with its INPUT " + e.input +
                                    " (a style code is its phase-1 code plus a variant, seed 000 §4.2.1)"};
    return {"bad-code", "\"" + e.code + "\" is not a style code: its INPUT " + e.input +
                            " followed by 1 to 8 of a-z, 0-9 (\"" + e.input + "a\")"};
  }
  const std::string_view variant = code.substr(2);
  if (variant.size() > 8 ||
      !std::all_of(variant.begin(), variant.end(), [](char c) { return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9'); }))
    return {"bad-code", "\"" + e.code + "\" is not a style code: its INPUT " + e.input +
                            " followed by 1 to 8 of a-z, 0-9 (\"" + e.input + "a\")"};
  if (e.name.empty()) return {"empty-name", "code " + e.code + " has no NAME"};
  if (e.name.size() > 80 ||
      std::any_of(e.name.begin(), e.name.end(), [](char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7F; }))
    return {"bad-name", "the NAME of " + e.code + " must be at most 80 bytes of text without control characters"};
  if (!e.example.empty()) {
    const std::string_view ex = e.example;
    const std::size_t n = utf8Length(static_cast<unsigned char>(ex.front()));
    bool ok = n != 0 && n <= ex.size() && static_cast<unsigned char>(ex.front()) > 0x20;
    if (ok && n < ex.size()) {
      std::string_view rest = ex.substr(n);
      ok = rest.front() == ':';
      rest.remove_prefix(1);
      const std::size_t dot = rest.find('.');
      ok = ok && isDigits(rest.substr(0, dot)) && (dot == std::string_view::npos || isDigits(rest.substr(dot + 1)));
    }
    if (!ok)
      return {"bad-example", "EXAMPLE \"" + e.example + "\" of " + e.code +
                                 " must be one character, optionally \":stroke\" or \":stroke.segment\" (\"永:2\")"};
  }
  return {};
}

}  // namespace

StyleCodeList::StyleCodeList() : m_source(kFigure45Source) {
  m_entries.reserve(kStyleCodeEntries.size());
  for (const StyleCodeEntry& e : kStyleCodeEntries)
    m_entries.push_back({std::string(e.code), std::string(e.code.substr(0, 2)), std::string(e.name),
                         std::string(e.description), {}});
}

StyleCodeList::StyleCodeList(std::vector<StyleCode> entries, std::string source)
    : m_entries(std::move(entries)), m_source(std::move(source)) {}

const StyleCode* StyleCodeList::find(std::string_view code) const {
  const auto it = std::find_if(m_entries.begin(), m_entries.end(), [&](const StyleCode& e) { return e.code == code; });
  return it == m_entries.end() ? nullptr : &*it;
}

std::optional<std::size_t> StyleCodeList::indexOf(std::string_view code) const {
  const auto it = std::find_if(m_entries.begin(), m_entries.end(), [&](const StyleCode& e) { return e.code == code; });
  if (it == m_entries.end()) return std::nullopt;
  return std::size_t(it - m_entries.begin());
}

std::vector<std::string> StyleCodeList::codes() const {
  std::vector<std::string> out;
  out.reserve(m_entries.size());
  for (const StyleCode& e : m_entries) out.push_back(e.code);
  return out;
}

bool StyleCodeList::isFigure45() const { return m_entries == StyleCodeList().m_entries; }

std::optional<std::string> StyleCodeList::add(StyleCode entry, std::size_t index) {
  if (auto why = checkStyleCode(entry)) return why;
  if (contains(entry.code)) return "code " + entry.code + " is already in the list";
  index = std::min(index, m_entries.size());
  m_entries.insert(m_entries.begin() + std::ptrdiff_t(index), std::move(entry));
  return std::nullopt;
}

std::optional<std::string> StyleCodeList::replace(std::string_view code, StyleCode entry) {
  const auto at = indexOf(code);
  if (!at) return "code " + std::string(code) + " is not in the list";
  if (auto why = checkStyleCode(entry)) return why;
  if (entry.code != code && contains(entry.code)) return "code " + entry.code + " is already in the list";
  m_entries[*at] = std::move(entry);
  return std::nullopt;
}

std::optional<std::string> StyleCodeList::rename(std::string_view from, std::string_view to) {
  const StyleCode* e = find(from);
  if (e == nullptr) return "code " + std::string(from) + " is not in the list";
  StyleCode renamed = *e;
  renamed.code = std::string(to);
  return replace(from, std::move(renamed));
}

std::optional<std::size_t> StyleCodeList::retire(std::string_view code) {
  const auto at = indexOf(code);
  if (at) m_entries.erase(m_entries.begin() + std::ptrdiff_t(*at));
  return at;
}

bool isBaseCode(std::string_view code) {
  return std::find(kBaseCodes.begin(), kBaseCodes.end(), code) != kBaseCodes.end();
}

std::optional<std::string> checkStyleCode(const StyleCode& entry) {
  Problem p = problemOf(entry);
  if (p.kind.empty()) return std::nullopt;
  return std::move(p.message);
}

std::string_view styleCodeProblem(const StyleCode& entry) { return problemOf(entry).kind; }

}  // namespace bifa::codes
