#pragma once
// A pack's style codes as a file: codes.csv (issue 19, docs/style-pack.md
// "The style codes"). RFC 4180, UTF-8, read by the grid's CSV layer
// (csv.h), so quoting and locations behave as in grid.csv:
//
//   CODE,INPUT,NAME,DESCRIPTION,EXAMPLE
//   A1a,A1,standard horizontal,"standard horizontal: pressed head, even body, pressed end",永:2
//
//   CODE         required: the style code, its INPUT then 1-8 of [a-z0-9] ("A1x")
//   INPUT        required: the phase-1 code it refines, a base code A1 ... H1
//   NAME         required: a short name (what the workbench shows)
//   DESCRIPTION  optional column: free text
//   EXAMPLE      optional column: "" or a character, optionally ":stroke" or
//                ":stroke.segment" (1-based), where the style is seen
//
// The rows are the list in order. Columns may come in any order; each at
// most once. writeStyleCodes writes the canonical form above (all five
// columns, LF, quoted only when needed): readStyleCodes(writeStyleCodes(l))
// gives l back, and styles/yan/codes.csv is writeStyleCodes of Figure 4.5.
#include "bifa/codes/style_code_list.h"
#include "bifa/geometry/diagnostic.h"

#include <filesystem>
#include <string>
#include <string_view>

namespace bifa::grids {

// The file name a pack's list has when pack.json names none, and in a
// bifa-pack/2 tree.
inline constexpr std::string_view kStyleCodesFile = "codes.csv";
// Above this a codes file is refused (codes.too-large): a list is a few
// hundred lines at most.
inline constexpr std::size_t kMaxStyleCodesBytes = std::size_t(1) << 20;
inline constexpr std::size_t kMaxStyleCodes = 4096;

struct StyleCodesRead {
  codes::StyleCodeList codes;  // the good rows, in file order; source() = `source` given
  // Each names the file, line, byte column and offset, and a path
  // "<line>.<COLUMN>":
  //   csv.*                    the CSV layer (bad UTF-8, quotes, an empty file)
  //   codes.too-large          above kMaxStyleCodesBytes (fatal)
  //   codes.unknown-column     a header name that is none of the five (fatal)
  //   codes.missing-column     CODE, INPUT or NAME absent (fatal)
  //   codes.duplicate-column   a column named twice (fatal)
  //   codes.field-count        a row with another number of fields (row skipped)
  //   codes.bad-code           CODE is not its INPUT plus 1-8 of [a-z0-9] (row skipped)
  //   codes.bad-input          INPUT is not a base code (row skipped)
  //   codes.input-mismatch     CODE starts with another base code than INPUT (row skipped)
  //   codes.empty-name         NAME is empty (row skipped)
  //   codes.bad-name           NAME above 80 bytes or with control characters (row skipped)
  //   codes.bad-example        EXAMPLE is not a character[:stroke[.segment]] (row skipped)
  //   codes.duplicate-code     a CODE listed twice (the later row skipped; names the first)
  //   codes.too-many           above kMaxStyleCodes rows (fatal)
  //   codes.empty              no code at all (the list would forbid every row)
  Diagnostics diagnostics;
  [[nodiscard]] bool ok() const { return !hasErrors(diagnostics); }
};

// Reads a list from `text`; `fileName` locates the diagnostics, `source`
// names the list in later messages (e.g. "pack liu2 (codes.csv)"; when
// empty, fileName). Never throws, never prints.
[[nodiscard]] StyleCodesRead readStyleCodes(std::string_view text, std::string_view fileName = {},
                                            std::string source = {});
// The same from a file (codes.io when it cannot be read, codes.too-large).
[[nodiscard]] StyleCodesRead readStyleCodesFile(const std::filesystem::path& path, std::string source = {});

// The canonical codes.csv of `list`. Deterministic.
[[nodiscard]] std::string writeStyleCodes(const codes::StyleCodeList& list);

}  // namespace bifa::grids
