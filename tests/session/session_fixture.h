#pragma once
// The shipped Yan pack, its profiles and the shipped phase-1 model, loaded
// once for the session tests.
#include "bifa/workbench/edit_session.h"

#include <gtest/gtest.h>

namespace bifa::test {

struct YanSession {
  inference::RulePack pack;
  brush::ProfileSet profiles;
  engine::Analyzer analyzer;

  static const YanSession& get() {
    static const YanSession s = [] {
      YanSession y;
      inference::StylePackLoad load = inference::loadStylePack("yan", std::string(BIFA_SOURCE_DIR) + "/styles");
      EXPECT_TRUE(load.ok());
      y.pack = load.pack;
      y.profiles = brush::loadStylePack(load.pack.profilesPath.string()).pack;
      Diagnostics d;
      y.analyzer = engine::loadAnalyzer(std::string(BIFA_SOURCE_DIR) + "/engine/models/phase1_mlp.txt", d);
      return y;
    }();
    return s;
  }
  [[nodiscard]] workbench::EditSession session(bool withCorpus = false) const {
    return workbench::EditSession(pack, profiles, analyzer, withCorpus ? std::filesystem::path(BIFA_DATA_DIR) : std::filesystem::path());
  }
};

// One session with the corpus analysed, shared by every test of the
// executable (seconds to build).
inline workbench::EditSession& corpusSession() {
  static workbench::EditSession s = YanSession::get().session(true);
  return s;
}

}  // namespace bifa::test
