#pragma once
// The shipped phase-1 model, for the tests that run the real pipeline.
#include "bifa/engine/analysis.h"
#include "bifa/engine/stroke_model.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <memory>

namespace bifa::test {

inline std::filesystem::path shippedModelPath() {
  return std::filesystem::path(BIFA_SOURCE_DIR) / "engine/models/phase1_mlp.txt";
}

// Null, with a test failure, when the model cannot be read.
inline std::shared_ptr<const engine::StrokeModel> shippedModel() {
  Diagnostics diags;
  auto model = engine::StrokeModel::load(shippedModelPath(), diags);
  EXPECT_TRUE(model.has_value()) << (diags.empty() ? "" : format(diags[0]));
  return model ? std::make_shared<const engine::StrokeModel>(std::move(*model)) : nullptr;
}

// The shipped model with the default options, as the CLI, the workbench,
// the pipeline and the embed API run phase 1 (the hand rules break the
// learned namer's unsure ties, AnalyzerOptions::ruleTieBreak).
inline engine::Analyzer shippedAnalyzer() { return engine::Analyzer(shippedModel()); }

}  // namespace bifa::test
