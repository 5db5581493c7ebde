#pragma once
// Fuzz entry of labels_fuzz (docs/fuzzing.md): the bifa-labels CSV reader
// (induction::readLabels, issue 19 "Bad input"), then what a reader's result
// feeds: the canonical writer, the project's attribute snapshot and, for a
// small clean set, induction itself. Shared by the libFuzzer target
// (labels_fuzz.cpp) and the replay test (tests/induction/fuzz_replay_test.cpp).
// The input is the whole file.
//
// Invariants (false = broken, the fuzzer saves the input):
//   - diagnostics follow fuzz_checks.h and name the file;
//   - ok() is "no Error"; no example read means an Error labels.empty;
//   - every example read has a Figure 4.5 style and attributes inside the
//     schema's domain (finite, integers where the schema says so);
//   - each contradiction lists ascending indices of examples with identical
//     attributes and two or more distinct styles, and has its own Error;
//   - writeLabels -> readLabels gives the same examples (labels, strokes,
//     attributes, styles) and writeLabels of those is the same text;
//   - attributesJson -> attributesFromJson gives every example's attributes back;
//   - a clean set of at most kMaxInduced examples induces rows with no
//     induction.validation error, and every example's INPUT has a tree.
#include "fuzz_checks.h"

#include "bifa/grids/grid.h"
#include "bifa/induction/induce.h"
#include "bifa/induction/labels.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

namespace bifa::fuzz::labels_fuzz {

inline constexpr const char* kFile = "fuzz-labels.csv";
// Induction on larger sets is measured elsewhere (bifa-bench induce); here
// it only has to stay exclusive and complete on whatever the reader lets by.
inline constexpr std::size_t kMaxInduced = 64;

inline bool inDomain(const engine::SegmentAttributes& a) {
  for (const engine::AttributeSpec& s : engine::kAttributeSchema) {
    if (!engine::isNumeric(s.type)) continue;
    const double v = a.number(s.id);
    if (!std::isfinite(v) || v < s.min || v > s.max) return false;
    if (s.type == engine::AttrType::Integer && v != std::floor(v)) return false;
  }
  return true;
}

inline bool sameExample(const induction::Example& a, const induction::Example& b) {
  return a.label == b.label && a.stroke == b.stroke && a.style == b.style &&
         induction::attributesJson(a.attributes) == induction::attributesJson(b.attributes);
}

inline bool fuzzOne(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = asText(data, size);
  const induction::LabelSet set = induction::readLabels(text, kFile);
  if (!checkDiagnostics(set.diagnostics, size, kFile)) return false;
  if (set.ok() == hasErrors(set.diagnostics)) return broken("ok() is not \"no Error\"");
  std::size_t contradictionErrors = 0;
  bool emptyError = false;
  for (const Diagnostic& d : set.diagnostics) {
    if (d.code == "labels.contradiction" && d.severity == Severity::Error) ++contradictionErrors;
    if (d.code == "labels.empty" && d.severity == Severity::Error) emptyError = true;
  }
  if (set.examples.empty() && !emptyError) return broken("no example and no labels.empty");
  for (const induction::Example& e : set.examples) {
    if (!grids::isStyleCode(e.style)) return broken("an example kept a style that is not a style code: " + e.style);
    if (!inDomain(e.attributes)) return broken("an example has an attribute outside the schema's domain");
    engine::SegmentAttributes back;
    std::string why;
    if (!induction::attributesFromJson(induction::attributesJson(e.attributes), back, why))
      return broken("attributesJson does not read back: " + why);
    if (induction::attributesJson(back) != induction::attributesJson(e.attributes))
      return broken("attributesJson -> attributesFromJson changed the attributes");
  }
  if (contradictionErrors != set.contradictions.size()) return broken("not one labels.contradiction Error per group");
  for (const induction::Contradiction& c : set.contradictions) {
    if (c.examples.size() < 2 || c.styles.size() < 2) return broken("a contradiction of fewer than two examples or styles");
    for (std::size_t i = 0; i < c.examples.size(); ++i) {
      if (c.examples[i] >= set.examples.size()) return broken("a contradiction names an example that is not there");
      if (i > 0 && c.examples[i] <= c.examples[i - 1]) return broken("a contradiction's examples are not ascending");
      if (induction::attributesJson(set.examples[c.examples[i]].attributes) !=
          induction::attributesJson(set.examples[c.examples[0]].attributes))
        return broken("a contradiction groups examples whose attributes differ");
    }
  }
  if (set.examples.empty()) return true;
  const std::string canonical = induction::writeLabels(set.examples);
  const induction::LabelSet again = induction::readLabels(canonical, "canonical.csv");
  if (again.examples.size() != set.examples.size()) return broken("writeLabels -> readLabels lost or added examples");
  for (std::size_t i = 0; i < set.examples.size(); ++i)
    if (!sameExample(again.examples[i], set.examples[i])) return broken("writeLabels -> readLabels changed an example");
  if (induction::writeLabels(again.examples) != canonical) return broken("the canonical labels are not a fixed point");
  if (!set.ok() || set.examples.size() > kMaxInduced) return true;
  induction::InductionOptions options;
  options.explain = false;
  const induction::Induction in = induction::induce(set.examples, options);
  for (const Diagnostic& d : in.diagnostics)
    if (d.code == "induction.validation") return broken("the induced rows overlap or leave a gap", &d);
  for (const induction::Example& e : set.examples)
    if (!in.predict(e.attributes)) return broken("an example's INPUT got no tree");
  return true;
}

}  // namespace bifa::fuzz::labels_fuzz
