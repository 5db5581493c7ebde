#pragma once
// Helpers the CLI's commands share: loading the phase-1 model, turning
// corpus characters or traces files into CharacterTraces, JSON of analyses.
#include "commands.h"

#include "bifa/corpus/corpus.h"
#include "bifa/engine/analysis.h"

#include <nlohmann/json.hpp>

#include <memory>
#include <string>
#include <vector>

namespace bifa::cli {

// The shipped model: BIFA_MODEL or <source>/engine/models/phase1_mlp.txt.
std::filesystem::path defaultModelPath();
// An analyzer with the shipped model; prints a diagnostic and falls back to
// the hand rules when the model is missing.
engine::Analyzer makeAnalyzer(bool handRules = false);

// A corpus character's medians as traces. The id is a display label only.
using corpus::tracesOf;

// `spec` is a traces.json file, or one or more characters looked up in the
// corpus. Prints diagnostics to stderr; returns false on errors.
bool loadInput(const Context& ctx, const std::string& spec, std::vector<engine::CharacterTraces>& out);

nlohmann::json segmentJson(const engine::Segment& segment);
nlohmann::json analysisJson(const engine::CharacterAnalysis& analysis);
void printDiagnostics(const Diagnostics& diagnostics);

}  // namespace bifa::cli
