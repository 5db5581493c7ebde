#pragma once
// Shared by the pipeline tests: the shipped model and packs, corpus traces.
#include "bifa/corpus/corpus.h"
#include "bifa/engine/stroke_model.h"
#include "bifa/pipeline/pipeline.h"

#include "shipped_model.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <memory>

namespace bifa::pipeline::test {

inline std::filesystem::path stylesDir() { return std::filesystem::path(BIFA_SOURCE_DIR) / "styles"; }
inline std::filesystem::path dataDir() { return std::filesystem::path(BIFA_TEST_DATA) / "pipeline"; }

using bifa::test::shippedAnalyzer;  // tests/support/shipped_model.h

using corpus::tracesOf;  // the medians as traces; the id is an opaque label

inline std::optional<Pipeline> makePipeline(const std::string& style) {
  StyleLoad load = loadStyle(style, stylesDir());
  EXPECT_TRUE(load.style.has_value()) << (load.diagnostics.empty() ? "" : format(load.diagnostics[0]));
  if (!load.style) return std::nullopt;
  PipelineBuild build = Pipeline::create(std::move(*load.style), shippedAnalyzer());
  return std::move(build.pipeline);
}

}  // namespace bifa::pipeline::test
