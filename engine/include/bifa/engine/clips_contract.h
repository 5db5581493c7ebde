#pragma once
// The contract between compiled rule sets and the rule session: the CLIPS
// templates, derived from kAttributeSchema, and how a segment becomes a fact.
//
//   (deftemplate segment (slot id (type INTEGER)) (slot INPUT (type SYMBOL)) ...)
//     Real attributes -> (type NUMBER), Integer -> (type INTEGER),
//     Code / Touch / Neighbour -> (type SYMBOL); NULL is the symbol NULL.
//   (deftemplate conclusion (slot segment (type INTEGER)) (slot style (type SYMBOL))
//                           (slot rule (type STRING)))
//     A rule concludes by asserting one conclusion fact; the session reads the
//     conclusions in fact-index order, which is firing order.
#include "bifa/engine/attributes.h"

#include <string>

namespace bifa::engine {

inline constexpr const char* kSegmentTemplate = "segment";
inline constexpr const char* kConclusionTemplate = "conclusion";

// Both deftemplates, one per line, deterministic.
[[nodiscard]] std::string clipsTemplates();
// "(segment (id 3) (INPUT A1) (HEADX 12.5) ... (NEXT2 NULL))". Numbers are
// written in their shortest round-trip form, so CLIPS sees the exact doubles.
[[nodiscard]] std::string clipsFact(int id, const SegmentAttributes& attributes);
// Shortest round-trip decimal text of a double ("12", "12.5", "0.1").
[[nodiscard]] std::string shortestNumber(double value);

}  // namespace bifa::engine
