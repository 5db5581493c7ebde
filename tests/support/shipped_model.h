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

// The learned namer alone, as inference and rendering use it.
inline engine::Analyzer shippedAnalyzer() {
  engine::AnalyzerOptions o;
  o.ruleNames = false;
  return engine::Analyzer(shippedModel(), o);
}

}  // namespace bifa::test
