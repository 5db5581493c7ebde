#pragma once
// Grids as CSV (RFC 4180, UTF-8). The header row is the column names of
// grid.h (INPUT ... NEXT2, STYLE) in that order; each further record is a row.
//
// Canonical form (what exportCsv writes, and what round-trips byte-exact,
// exportCsv(importCsv(t).grid) == t):
//   - UTF-8 without BOM; records end with LF ("\n"), including the last one;
//   - a field is quoted only if it contains ',', '"', CR or LF; inside quotes
//     '"' is doubled;
//   - cell text is kept verbatim (no trimming), so "-" and "" both stay as written.
// Other valid input (CRLF line ends, needless quotes, no final newline, BOM)
// is read loss-free in content but its layout is not kept; importCsv reports
// that with one Info diagnostic "csv.non-canonical" per kind.
#include "bifa/grids/grid.h"

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace bifa::grids {

// The largest grid accepted: 16 MiB of CSV (csv.too-large, from readCsv) and
// 100,000 rows (csv.too-many-rows, from importCsv, located at the first row
// over the limit); above either nothing is read. The validator handles
// 10,000 rows in under a second (bifa-bench validate).
inline constexpr std::size_t kMaxCsvBytes = std::size_t(16) << 20;
inline constexpr std::size_t kMaxGridRows = 100'000;

// One raw field: decoded text plus where it began in the input.
struct CsvField {
  std::string text;
  int line = 1;             // 1-based line of the field's first byte
  int column = 1;           // 1-based byte column of the field's first byte
  std::int64_t offset = 0;  // 0-based byte offset of the field's first byte
  bool quoted = false;
};

struct CsvRecord {
  std::vector<CsvField> fields;
  int line = 1;  // line where the record starts
};

struct CsvTable {
  std::vector<CsvRecord> records;
  Diagnostics diagnostics;
};

// Splits RFC 4180 text into records. Errors (record parsing stops at the first
// fatal one; records read so far are kept):
//   csv.bad-utf8            invalid UTF-8 (fatal; no records)
//   csv.unterminated-quote  a quoted field runs to end of input (location = opening quote)
//   csv.text-after-quote    `"ab"c`
//   csv.quote-in-field      a '"' inside an unquoted field
//   csv.bare-cr             CR not followed by LF outside quotes
//   csv.empty               no records at all
//   csv.too-large           above kMaxCsvBytes (fatal; no records)
// Infos: csv.non-canonical (see above).
[[nodiscard]] CsvTable readCsv(std::string_view text, std::string_view fileName = {});

struct CsvImport {
  Grid grid;                // rows that could be read; cells that failed to parse have valid == false
  Diagnostics diagnostics;  // csv.* from readCsv, plus:
  //   csv.unknown-column / csv.missing-column / csv.column-order  (header; fatal, no rows)
//   csv.too-many-rows      above kMaxGridRows (fatal, no rows)
  //   csv.field-count        a record with a different number of fields (row skipped)
  //   grid.unknown-style     STYLE is not a code of the list given (Figure 4.5 by
  //                          default; the message names the list) (row kept)
  //   grid.style-input-mismatch  STYLE's declared INPUT code differs from a
  //                          single-code INPUT cell (warning)
  //   condition.*            from parseCondition; where = file, line, byte column and
  //                          absolute offset of the offending byte; path = "<rowId>.<COLUMN>[<offset in cell>]"
  [[nodiscard]] bool ok() const { return !hasErrors(diagnostics); }
};

// Parses a grid. `gridName` names the grid; if empty, the stem of `fileName`,
// or "grid". `codes` is the pack's list of style codes the rows may
// conclude (Figure 4.5 when the pack declares none). Never throws.
[[nodiscard]] CsvImport importCsv(std::string_view text, std::string_view fileName = {}, std::string_view gridName = {},
                                  const codes::StyleCodeList& codes = {});

// importCsv of a file: the file's size is checked before it is read (Error
// csv.too-large above kMaxCsvBytes), and a file that cannot be read is Error
// "csv.io". `gridName` defaults to the file's stem.
[[nodiscard]] CsvImport importCsvFile(const std::filesystem::path& path, std::string_view gridName = {},
                                      const codes::StyleCodeList& codes = {});

// Canonical CSV of a grid (see above). Deterministic.
[[nodiscard]] std::string exportCsv(const Grid& grid);

// One field in canonical form (quoted only when needed).
[[nodiscard]] std::string csvField(std::string_view text);

// Index of the first invalid UTF-8 byte, or -1 if `text` is valid UTF-8
// (no overlongs, no surrogates, max U+10FFFF).
std::int64_t firstInvalidUtf8(std::string_view text);

}  // namespace bifa::grids
