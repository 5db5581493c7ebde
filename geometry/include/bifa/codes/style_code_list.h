#pragma once
// A pack's own style codes (issue 19): the conclusions its grid may draw.
// Seed 000 §4.2.1 names a style code by three parts: the family letter and
// the kind (the phase-1 code of §4.3.1, "A1") and the choice phase 2 makes
// ("a"): "A1a". Figure 4.5 lists Yan's; a pack for another master may name
// variants Yan lacks ("A1x"), each still refining one phase-1 code.
//
// A StyleCodeList is a plain value: the entries in the pack's order and the
// name of the list for messages ("seed Figure 4.5", "pack liu2
// (styles/liu2/codes.csv)"). Default-constructed it is Figure 4.5
// (bifa/codes/style_codes.h), the list of every pack that declares none,
// so code written before issue 19 keeps its meaning.
//
// The file format (codes.csv) is read by bifa::grids (style_codes_csv.h);
// the rules a list obeys are checkStyleCode() below, so the reader and the
// workbench's code editor refuse the same things.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace bifa::codes {

struct StyleCode {
  std::string code;         // "A1a": its input, then 1-8 of [a-z0-9]
  std::string input;        // the phase-1 code it refines: a base code, "A1" ... "H1"
  std::string name;         // short name, non-empty ("standard horizontal")
  std::string description;  // free text, may be empty
  std::string example;      // "" or a character, optionally a stroke: "永", "永:2", "永:2.1" (stroke.segment, 1-based)
  bool operator==(const StyleCode&) const = default;
};

// What StyleCodeList::figure45() calls its list in messages.
inline constexpr std::string_view kFigure45Source = "seed Figure 4.5";

class StyleCodeList {
public:
  // Figure 4.5 (58 codes, with names and descriptions, no examples).
  StyleCodeList();
  // A declared list, as given (check it with checkStyleCodes first).
  // `source` names it in messages, e.g. "pack liu2 (codes.csv)".
  StyleCodeList(std::vector<StyleCode> entries, std::string source);

  [[nodiscard]] static StyleCodeList figure45() { return {}; }

  [[nodiscard]] const std::vector<StyleCode>& entries() const { return m_entries; }
  [[nodiscard]] std::size_t size() const { return m_entries.size(); }
  [[nodiscard]] bool empty() const { return m_entries.empty(); }
  // The entry of `code` (exact, case-sensitive), or nullptr.
  [[nodiscard]] const StyleCode* find(std::string_view code) const;
  [[nodiscard]] bool contains(std::string_view code) const { return find(code) != nullptr; }
  // The codes in list order.
  [[nodiscard]] std::vector<std::string> codes() const;
  // "seed Figure 4.5", or what the declaring pack's reader named it.
  [[nodiscard]] const std::string& source() const { return m_source; }
  void setSource(std::string source) { m_source = std::move(source); }
  // True when the entries are Figure 4.5's, in its order (names and
  // descriptions included): a pack need not write such a list out.
  [[nodiscard]] bool isFigure45() const;

  // Edits, each leaving the list as it was when it fails (the reason is
  // returned: the same words as checkStyleCode). Used by the workbench's
  // code editor through its undo stack.
  // Appends `entry`, or inserts it at `index` (clamped to size()).
  [[nodiscard]] std::optional<std::string> add(StyleCode entry, std::size_t index = std::size_t(-1));
  // Gives `from` the new code `to` (same input, or an input `to` starts
  // with); keeps its place, name, description and example.
  [[nodiscard]] std::optional<std::string> rename(std::string_view from, std::string_view to);
  // Replaces the entry of `code` by `entry` (whose code may differ: a rename).
  [[nodiscard]] std::optional<std::string> replace(std::string_view code, StyleCode entry);
  // Removes `code`; its index before removal, or nullopt when absent.
  std::optional<std::size_t> retire(std::string_view code);
  // Index of `code`, or nullopt.
  [[nodiscard]] std::optional<std::size_t> indexOf(std::string_view code) const;

  bool operator==(const StyleCodeList&) const = default;

private:
  std::vector<StyleCode> m_entries;
  std::string m_source;
};

// True for a base code of §4.3.1 ("A1" ... "H1", kBaseCodes).
[[nodiscard]] bool isBaseCode(std::string_view code);

// The rules one entry obeys, alone: nullopt when it is good, else the
// reason, one sentence without the entry's location:
//   the code: its input followed by 1 to 8 characters of [a-z0-9]
//             (seed 000 §4.2.1: kind, then the choice of phase 2);
//   the input: a base code (kBaseCodes);
//   the name: not empty, at most 80 bytes, no control characters;
//   the example: empty or a character, then optionally ":<stroke>" or
//                ":<stroke>.<segment>" (positive integers).
// Uniqueness is the list's: StyleCodeList::add / rename refuse a code
// already listed, and the reader reports codes.duplicate-code.
[[nodiscard]] std::optional<std::string> checkStyleCode(const StyleCode& entry);
// Which rule checkStyleCode broke, as a diagnostic code suffix:
// "bad-code", "bad-input", "input-mismatch", "empty-name", "bad-name",
// "bad-example"; "" when none.
[[nodiscard]] std::string_view styleCodeProblem(const StyleCode& entry);

}  // namespace bifa::codes
