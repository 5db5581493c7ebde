#pragma once
// The documented "bifa.validation/1" JSON report (docs/validation.md): the
// one writer of it, for `bifa validate --json`, the workbench and packs.
#include "bifa/engine/analysis.h"
#include "bifa/validation/validate.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace bifa::validation {

// The corpus side of a report (bifa validate --corpus): how many segments it
// was ranked against, and boundary sensitivity at +-epsilon px.
struct CorpusCheck {
  std::size_t segments = 0;
  double epsilon = 2.0;
  std::vector<SensitiveVector> sensitive;
};

// `corpus`, `fixes` and `import` are optional parts: null leaves their keys
// out. `import`: what reading the grid reported (bifa validate: a refused row
// or cell), written as "import" when non-empty; an Error there makes "ok"
// false, since the grid validated lost that row.
[[nodiscard]] nlohmann::json toJson(const ValidationReport& report, const CorpusCheck* corpus = nullptr,
                                    const std::vector<FixProposal>* fixes = nullptr,
                                    const Diagnostics* import = nullptr);

// The segments of one analysed character as labelled vectors for
// rankByCorpus and boundarySensitivity: "<label>#<k>", k from 1 in
// writing order.
[[nodiscard]] std::vector<LabeledVector> labeledSegments(const engine::CharacterAnalysis& analysis,
                                                         const std::string& label);

}  // namespace bifa::validation
