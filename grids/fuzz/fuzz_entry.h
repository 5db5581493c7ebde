#pragma once
// The one entry point shared by the libFuzzer target (grids_fuzz.cpp) and the
// corpus replay test (tests/grids/fuzz_corpus_test.cpp).
//
// Input layout: byte 0 selects the mode, the rest is the text.
//   even: byte 1 % 17 picks the column; the rest is one condition cell.
//   odd:  the rest is a whole CSV file.
// Beyond "does not crash", it checks invariants and returns false if one
// breaks (the fuzzer then aborts, so the input is saved as a crash):
//   - a condition that parses re-parses from its canonical text to the same text;
//   - a CSV that imports with no error and no csv.non-canonical note exports
//     to the same bytes, and export -> import gives the same grid;
//   - the compiler and evaluator accept whatever import produced.
#include "bifa/grids/compiler.h"
#include "bifa/grids/csv.h"
#include "bifa/grids/evaluator.h"

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace bifa::grids {

inline bool fuzzOne(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return true;
  const std::string_view all(reinterpret_cast<const char*>(data), size);
  if ((data[0] & 1) == 0) {
    if (size < 2) return true;
    const auto column = engine::Attr(data[1] % engine::kAttributeCount);
    const std::string_view text = all.substr(2);
    const ConditionParse p = parseCondition(text, column, {1, int(column) + 1, "r1"});
    for (const Diagnostic& d : p.diagnostics)
      if (d.where.offset < 0 || d.where.offset > std::int64_t(text.size())) return false;
    if (!p.ok()) return true;
    const std::string canonical = toText(p.condition);
    const ConditionParse again = parseCondition(canonical, column);
    if (!again.ok() || toText(again.condition) != canonical) return false;
    engine::SegmentAttributes s;
    s.strkn = 3;
    s.nth = 2;
    s.lengX = 120;
    static_cast<void>(holds(p.condition, column, s));
    static_cast<void>(numericDistance(p.condition, column, s));
    return true;
  }
  const std::string_view text = all.substr(1);
  const CsvImport r = importCsv(text, "fuzz.csv");
  for (const Diagnostic& d : r.diagnostics)
    if (d.where.offset < 0 || d.where.offset > std::int64_t(text.size())) return false;
  engine::SegmentAttributes s;
  static_cast<void>(evaluate(r.grid, {s}));
  static_cast<void>(whyNot(r.grid, s));
  const CompileResult compiled = compileToClips(r.grid);
  if (!r.ok()) return true;
  if (!compiled.ok()) return false;
  bool canonical = true;
  for (const Diagnostic& d : r.diagnostics) canonical = canonical && d.code != "csv.non-canonical";
  const std::string out = exportCsv(r.grid);
  if (canonical && out != text) return false;
  const CsvImport back = importCsv(out, "fuzz.csv");
  return back.ok() && back.grid.rows == r.grid.rows;
}

}  // namespace bifa::grids
