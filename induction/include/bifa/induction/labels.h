#pragma once
// Labelled examples (issue 19, "Labelled examples"): segments an expert has
// given a style code, the raw material of induction. The CSV form is
// `bifa-labels`: RFC 4180, UTF-8, one header row, then one example a row.
//
//   CHAR,STROKE,SEGMENT,INPUT,HEADX,...,NEXT2,STYLE
//   永,1,1,E1,196.5,31.25,...,NULL,E1a
//
// Columns, in any order, each at most once:
//   CHAR, STROKE, SEGMENT  optional identity: the character (UTF-8 text), the
//                          1-based stroke and the 1-based segment in writing
//                          order. Display only (the honesty rule: induction
//                          sees the attributes, never the character).
//   INPUT ... NEXT2        required: every attribute of
//                          engine::kAttributeSchema, written as `bifa
//                          classify` prints them (numbers; "B1T" / "NULL"
//                          for HEAD and TAIL; a code or "NULL" for the
//                          neighbours).
//   STYLE                  required: a style code of the pack's list (Figure 4.5 by default).
// docs/induction.md is the reference.
#include "bifa/codes/style_code_list.h"
#include "bifa/engine/analysis.h"
#include "bifa/engine/attributes.h"
#include "bifa/geometry/diagnostic.h"

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace bifa::induction {

// One labelled segment. Default: an A1 at the origin labelled "" (invalid
// until a style is set).
struct Example {
  engine::SegmentAttributes attributes;
  std::string style;  // the expert's style code, e.g. "A1a"
  std::string label;  // "<CHAR>#<SEGMENT>" (as validation::labeledSegments names corpus segments); "" if unknown
  int stroke = 0;     // 1-based stroke, 0 if unknown
  int line = -1;      // the CSV line it was read from; -1 when built in memory
};

// Examples whose attributes are identical but whose styles differ: the
// expert said two things about one segment. Listed, never resolved.
struct Contradiction {
  std::vector<std::size_t> examples;  // indices into the example list, ascending
  std::vector<std::string> styles;    // their distinct styles, sorted
};

struct LabelSet {
  std::vector<Example> examples;  // the rows that read cleanly, in file order
  std::vector<Contradiction> contradictions;
  Diagnostics diagnostics;        // see readLabels
  [[nodiscard]] bool ok() const { return !hasErrors(diagnostics); }
};

// Largest label file accepted (csv.too-large): the CSV reader's 16 MiB,
// about 130,000 examples (the whole corpus is 89,729 segments).
inline constexpr std::size_t kMaxLabelBytes = std::size_t(16) << 20;

// Parses a bifa-labels CSV. Never throws. Diagnostics (where = file, line,
// byte column; path = "<line>.<COLUMN>"):
//   csv.*                     from grids::readCsv (quoting, UTF-8); fatal ones stop
//   labels.unknown-column     a header name that is none of the above (fatal: no rows)
//   labels.missing-column     a required column is absent (fatal)
//   labels.duplicate-column   a column named twice (fatal)
//   labels.field-count        a row with another number of fields (row skipped)
//   labels.bad-value          a value that does not parse or lies outside the
//                             schema's domain (row skipped; names the column)
//   labels.unknown-style      STYLE is not a code of `codes`, the pack's list
//                             (Figure 4.5 by default; the message names it) (row skipped)
//   labels.style-input-mismatch  STYLE's declared INPUT is not INPUT (Warning; row kept)
//   labels.contradiction      identical attributes, different styles: one Error
//                             per group, at its first row, listing every line
//   labels.empty              no example at all (Error)
//   labels.one-example        exactly one example (Warning: a single don't-care row)
// Errors make ok() false; the examples that did read are still returned.
[[nodiscard]] LabelSet readLabels(std::string_view text, std::string_view fileName = {},
                                  const codes::StyleCodeList& codes = {});
// readLabels of a file; Error labels.io when it cannot be read, csv.too-large
// above kMaxLabelBytes (checked before reading).
[[nodiscard]] LabelSet readLabelsFile(const std::filesystem::path& path, const codes::StyleCodeList& codes = {});

// The contradictions among `examples` (identical attributes, several styles),
// sorted by first index. Exact comparison: attribute values are exact.
[[nodiscard]] std::vector<Contradiction> findContradictions(const std::vector<Example>& examples);

// One example per segment of an analysed character, style "" (for the
// expert to fill in), label "<label>#<k>" (k from 1 in writing order, as
// validation::labeledSegments names corpus segments), stroke from 1.
[[nodiscard]] std::vector<Example> examplesOf(const engine::CharacterAnalysis& analysis, const std::string& label);

// Canonical bifa-labels CSV of `examples`: header CHAR,STROKE,SEGMENT,INPUT..NEXT2,STYLE,
// LF line ends, numbers in shortest round-trip form. readLabels reads it back
// to equal attributes and styles. Deterministic.
[[nodiscard]] std::string writeLabels(const std::vector<Example>& examples);

// One segment's attributes as a JSON object, the form a project stores as a
// label's snapshot (project::StoredLabel::attributes, docs/project-file.md):
// every attribute of engine::kAttributeSchema by name, in schema order;
// numbers as JSON numbers in shortest round-trip form, symbols as strings
// written as bifa-labels writes them ("A1", "B1T", "NULL").
//   {"INPUT":"E1","HEADX":196.5,...,"NEXT2":"NULL"}
[[nodiscard]] std::string attributesJson(const engine::SegmentAttributes& attributes);
// Reads attributesJson's form back. False, with `error` saying which key
// and why, when the text is not such an object: not JSON, a key missing or
// not an attribute, a value of the wrong type, not parsed as bifa-labels
// reads it, or outside the schema's domain. `attributes` is set only on
// success. attributesFromJson(attributesJson(a)) gives a back exactly.
[[nodiscard]] bool attributesFromJson(std::string_view json, engine::SegmentAttributes& attributes, std::string& error);

}  // namespace bifa::induction
