#pragma once
// JSON of phase 2's results (`bifa infer --json`, format "bifa-infer/1",
// docs/inference.md): phase 1's analysis JSON (engine/analysis_json.h) with
// each segment's style, rules and outcome, and optionally why each rule
// fired and why the others did not.
#include "bifa/inference/inferencer.h"

#include <nlohmann/json.hpp>

namespace bifa::inference {

// [{"rule", "style", "cells": [{"attribute", "condition", "value", "holds", "related"?}]}]
[[nodiscard]] nlohmann::json explainJson(const std::vector<grids::RowExplanation>& rows);
// [{"rule", "style", "first_failure": cell, "failing_cells", "distance": number|null}]
[[nodiscard]] nlohmann::json whyNotJson(const std::vector<grids::NearMiss>& misses);

struct InferenceJsonOptions {
  bool explain = false;  // "explain" per segment (inferencer.explain)
  bool whyNot = false;   // "why_not" per segment (inferencer.whyNot)
};
// One character: engine::analysisJson plus, per segment, "style" (null when
// none or several), "rules", "outcome", "styles" (when several), and the
// options' parts; "complete" and the rule session's diagnostics.
[[nodiscard]] nlohmann::json characterJson(const Inferencer& inferencer, const CharacterInference& result,
                                           const InferenceJsonOptions& options = {});

}  // namespace bifa::inference
