#pragma once
// Fuzz entry of grids_fuzz (docs/fuzzing.md): the condition parser and the
// grid CSV reader (issue 3, "fuzz it"). Shared by the libFuzzer target
// (grids_fuzz.cpp) and the replay test (tests/grids/fuzz_corpus_test.cpp).
//
// Input layout: byte 0 selects the mode, the rest is the text.
//   even: byte 1 % 17 picks the column; the rest is one condition cell.
//   odd:  the rest is a whole CSV file.
// Beyond "does not crash", it checks invariants and returns false if one
// breaks (the fuzzer then aborts, so the input is saved as a crash):
//   - diagnostics follow fuzz_checks.h (codes, offsets inside the text, the file);
//   - a condition that parses re-parses from its canonical text to the same text;
//   - a CSV that imports with no error and no csv.non-canonical note exports
//     to the same bytes, and export -> import gives the same grid;
//   - the compiler and evaluator accept whatever import produced.
#include "fuzz_checks.h"

#include "bifa/grids/compiler.h"
#include "bifa/grids/csv.h"
#include "bifa/grids/evaluator.h"

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace bifa::fuzz::grids_fuzz {

inline constexpr const char* kFile = "fuzz.csv";

inline bool fuzzOne(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return true;
  const std::string_view all = asText(data, size);
  if ((data[0] & 1) == 0) {
    if (size < 2) return true;
    const auto column = engine::Attr(data[1] % engine::kAttributeCount);
    const std::string_view text = all.substr(2);
    const grids::ConditionParse p = grids::parseCondition(text, column, {1, int(column) + 1, "r1"});
    if (!checkDiagnostics(p.diagnostics, text.size())) return false;
    if (!p.ok()) return true;
    const std::string canonical = grids::toText(p.condition);
    const grids::ConditionParse again = grids::parseCondition(canonical, column);
    if (!again.ok() || grids::toText(again.condition) != canonical)
      return broken("a condition's canonical text does not re-parse to itself");
    engine::SegmentAttributes s;
    s.strkn = 3;
    s.nth = 2;
    s.lengX = 120;
    static_cast<void>(grids::holds(p.condition, column, s));
    static_cast<void>(grids::numericDistance(p.condition, column, s));
    return true;
  }
  const std::string_view text = all.substr(1);
  const grids::CsvImport r = grids::importCsv(text, kFile);
  if (!checkDiagnostics(r.diagnostics, text.size(), kFile)) return false;
  engine::SegmentAttributes s;
  static_cast<void>(grids::evaluate(r.grid, {s}));
  static_cast<void>(grids::whyNot(r.grid, s));
  const grids::CompileResult compiled = grids::compileToClips(r.grid);
  if (!checkDiagnostics(compiled.diagnostics, text.size())) return false;
  if (!r.ok()) return true;
  if (!compiled.ok()) return broken("a grid that imports with no error does not compile");
  bool canonical = true;
  for (const Diagnostic& d : r.diagnostics) canonical = canonical && d.code != "csv.non-canonical";
  const std::string out = grids::exportCsv(r.grid);
  if (canonical && out != text) return broken("a canonical CSV does not export to the same bytes");
  const grids::CsvImport back = grids::importCsv(out, kFile);
  if (!back.ok() || !(back.grid.rows == r.grid.rows)) return broken("export -> import changed the grid");
  return true;
}

}  // namespace bifa::fuzz::grids_fuzz
