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

// The shipped Yan pack with the shipped namer, and 永's medians: the real
// pipeline on a known character. Null / empty, with a test failure, when
// the pack or the corpus is missing.
inline std::optional<Inferencer> yanInferencer() {
  const StylePackLoad pack = loadStylePack("yan", stylesDir());
  EXPECT_TRUE(pack.ok());
  if (!pack.ok()) return std::nullopt;
  return makeInferencer(pack.pack, shippedAnalyzer());
}

inline engine::CharacterTraces yongTraces() {
  const corpus::CharacterLoad ch = corpus::loadCharacter(BIFA_DATA_DIR, "永");
  EXPECT_TRUE(ch.character.has_value());
  return ch.character ? tracesOf(*ch.character) : engine::CharacterTraces{};
}

}  // namespace bifa::inference::test
