#pragma once
// `bifa facts` (issue 15): phase 1's segments and their attributes as CLIPS
// facts, so that another CLIPS runs a pack's rules.clp on them:
//   (load "rules.clp") (load "facts.clp") (reset) (run)
// and reads the `conclusion` facts back.
#include "bifa/engine/analysis.h"

#include <span>
#include <string>
#include <string_view>

namespace bifa::inference {

// One deffacts construct named `name` holding one `segment` fact
// (engine::clipsFact) per segment of every character. Segment ids count from
// 0 across all characters in the order `bifa infer --json` lists segments:
// characters in input order, then their valid strokes, then each stroke's
// segments; so id k is the k-th segment of that listing. Each fact is
// preceded by a comment naming the character, stroke and segment (1-based).
// Deterministic; the text is ASCII apart from the characters' ids in the
// comments. `name` must be a CLIPS symbol (the caller's; "bifa-segments" by default).
[[nodiscard]] std::string segmentDeffacts(std::span<const engine::CharacterAnalysis> characters,
                                          std::string_view name = "bifa-segments");

}  // namespace bifa::inference
