#pragma once
// Shared by the inference tests: the shipped model, packs and corpus traces.
#include "bifa/corpus/corpus.h"
#include "bifa/engine/stroke_model.h"
#include "bifa/inference/inferencer.h"

#include "shipped_model.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

namespace bifa::inference::test {

inline std::filesystem::path stylesDir() { return std::filesystem::path(BIFA_SOURCE_DIR) / "styles"; }
inline std::filesystem::path dataDir() { return std::filesystem::path(BIFA_TEST_DATA) / "inference"; }

inline std::string readText(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

using bifa::test::shippedAnalyzer;  // tests/support/shipped_model.h

using corpus::tracesOf;  // the medians as traces; the id is an opaque label

inline std::optional<Inferencer> makeInferencer(const RulePack& pack, engine::Analyzer analyzer) {
  InferencerBuild build = Inferencer::create(pack, std::move(analyzer));
  EXPECT_TRUE(build.inferencer.has_value()) << (build.diagnostics.empty() ? "" : format(build.diagnostics[0]));
  return std::move(build.inferencer);
}

}  // namespace bifa::inference::test
