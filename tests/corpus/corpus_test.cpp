#include "bifa/corpus/corpus.h"

#include <gtest/gtest.h>

using namespace bifa;

// These tests read the real data that scripts/setup installs.
class CorpusTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { s_load = new corpus::CorpusLoad(corpus::loadCorpus(BIFA_DATA_DIR)); }
  static void TearDownTestSuite() { delete s_load; }
  static corpus::CorpusLoad* s_load;
};
corpus::CorpusLoad* CorpusTest::s_load = nullptr;

TEST_F(CorpusTest, KeepsCharactersWhoseStrokeCountsAgree) {
  ASSERT_TRUE(s_load->ok());
  EXPECT_EQ(s_load->characters.size(), 6807u);
  std::size_t test = 0;
  for (const auto& ch : s_load->characters) {
    EXPECT_TRUE(ch.labelled());
    test += ch.split() == corpus::Split::Test;
  }
  EXPECT_EQ(test, 1365u);
}

TEST_F(CorpusTest, MediansAreInTheCopybookFrame) {
  for (const auto& ch : s_load->characters)
    for (const auto& s : ch.strokes) {
      ASSERT_GE(s.median.size(), 2u) << ch.text;
      for (const auto& p : s.median) {
        EXPECT_GE(p.x, -20) << ch.text;
        EXPECT_LE(p.x, 420) << ch.text;
        EXPECT_GE(p.y, -20) << ch.text;
        EXPECT_LE(p.y, 420) << ch.text;
      }
    }
}

TEST(Corpus, LoadsOneCharacterWithTypesAndOutlines) {
  const corpus::CharacterLoad yong = corpus::loadCharacter(BIFA_DATA_DIR, "永");
  ASSERT_TRUE(yong.character);
  ASSERT_EQ(yong.character->strokes.size(), 5u);
  EXPECT_EQ(yong.character->codePoint, U'永');
  EXPECT_EQ(yong.character->split(), corpus::Split::Train);  // 0x6C38 % 5 == 4
  EXPECT_EQ(*yong.character->strokes[0].type, engine::StrokeClass::Dian);
  EXPECT_EQ(*yong.character->strokes[4].type, engine::StrokeClass::Na);
  // The first stroke (a dot) sits in the upper half; y grows downwards.
  EXPECT_LT(yong.character->strokes[0].median.front().y, 120);
  Diagnostics diags;
  const auto polys = corpus::outlinePolygons(yong.character->strokes[0], 400, &diags);
  EXPECT_TRUE(diags.empty());
  ASSERT_FALSE(polys.empty());
  EXPECT_GE(polys[0].size(), 8u);
}

TEST(Corpus, UnknownOrMalformedCharactersGiveClearErrors) {
  const corpus::CharacterLoad none = corpus::loadCharacter(BIFA_DATA_DIR, "A");
  EXPECT_FALSE(none.character);
  ASSERT_FALSE(none.diagnostics.empty());
  EXPECT_EQ(none.diagnostics[0].code, "corpus.unknown-character");
  const corpus::CharacterLoad two = corpus::loadCharacter(BIFA_DATA_DIR, "永口");
  ASSERT_FALSE(two.diagnostics.empty());
  EXPECT_EQ(two.diagnostics[0].code, "corpus.bad-character");
  const corpus::CharacterLoad bad = corpus::loadCharacter(BIFA_DATA_DIR, "\xff");
  EXPECT_EQ(bad.diagnostics.at(0).code, "corpus.bad-character");
  const corpus::CorpusLoad missing = corpus::loadCorpus("/nonexistent/bifa-data");
  EXPECT_FALSE(missing.ok());
  EXPECT_EQ(missing.diagnostics.at(0).code, "corpus.missing-data");
}

TEST(Corpus, SplitIsByCodePoint) {
  EXPECT_EQ(corpus::splitOf(0x4E00), corpus::Split::Train);  // 0x4E00 % 5 == 3
  EXPECT_EQ(corpus::splitOf(0x4E02), corpus::Split::Test);   // 0x4E02 % 5 == 0
  EXPECT_EQ(corpus::toUtf8(U'永'), "永");
  EXPECT_EQ(*corpus::firstCodePoint("永"), U'永');
}
