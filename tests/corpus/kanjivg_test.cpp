// The KanjiVG reader (corpus/kanjivg.h): the bad-input folder, the stroke
// type table, and the real files that scripts/setup installs.
#include "bifa/corpus/kanjivg.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

using namespace bifa;
namespace fs = std::filesystem;

namespace {

std::string readAll(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

TEST(KanjiVG, BadFilesGiveTheirErrorAtTheirOffset) {
  const fs::path dir = fs::path(BIFA_TEST_DATA) / "corpus" / "kanjivg" / "bad";
  std::ifstream table(dir / "expected.tsv");
  ASSERT_TRUE(table);
  std::string line;
  int cases = 0;
  while (std::getline(table, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream cells(line);
    std::string file, code;
    long offset = -1;
    ASSERT_TRUE(std::getline(cells, file, '\t') && std::getline(cells, code, '\t') && (cells >> offset)) << line;
    const corpus::KanjiVGParse r = corpus::parseKanjiVG(readAll(dir / file), U'\u4e00', file);
    ASSERT_FALSE(r.ok()) << file;
    EXPECT_EQ(r.diagnostics.front().code, code) << file;
    EXPECT_EQ(r.diagnostics.front().where.offset, offset) << file << ": " << format(r.diagnostics.front());
    EXPECT_EQ(r.diagnostics.front().where.file, file);
    ++cases;
  }
  EXPECT_GE(cases, 10);
}

TEST(KanjiVG, ReadsPathsInOrderInTheCopybookFrame) {
  const std::string svg =
      "<!-- <path d=\"M0,0L9,9\"/> is a comment --><!DOCTYPE svg [ <!ATTLIST path d CDATA #IMPLIED> ]>"
      "<svg><g><path id='s1' kvg:type='㇐' d='M10.9,54.5L98.1,54.5'/>"
      "<path kvg:type=\"㇑a\" d=\"M54.5,10.9c0,20,0,60,0,87.2\"/></g><text>1</text><pathology/></svg>";
  const corpus::KanjiVGParse r = corpus::parseKanjiVG(svg, U'\u5341', "shi.svg");
  ASSERT_TRUE(r.ok()) << format(r.diagnostics.front());
  EXPECT_EQ(r.character.text, "十");
  ASSERT_EQ(r.character.strokes.size(), 2u);
  const corpus::KanjiVGStroke& heng = r.character.strokes[0];
  EXPECT_EQ(heng.type, "㇐");
  ASSERT_EQ(heng.line.size(), 2u);
  EXPECT_NEAR(heng.line.front().x, 40.0, 1e-9);  // 10.9 * 400 / 109
  EXPECT_NEAR(heng.line.back().x, 360.0, 1e-9);
  EXPECT_NEAR(heng.line.back().y, 200.0, 1e-9);
  const corpus::KanjiVGStroke& shu = r.character.strokes[1];
  EXPECT_EQ(shu.type, "㇑a");
  EXPECT_NEAR(shu.line.back().y, 360.0, 1e-9);
  EXPECT_GE(shu.line.size(), 2u);
}

TEST(KanjiVG, TypesReadAsStandardNames) {
  using engine::StrokeClass;
  const struct {
    const char* type;
    std::vector<StrokeClass> classes;
  } cases[] = {
      {"㇐", {StrokeClass::Heng}},
      {"㇐b", {StrokeClass::Heng}},
      {"㇑a", {StrokeClass::Shu}},
      {"㇔", {StrokeClass::Dian, StrokeClass::Dian2}},
      {"㇔/㇏", {StrokeClass::Dian, StrokeClass::Dian2, StrokeClass::Na}},
      {"㇆", {StrokeClass::HengZheGou}},
      {"㇖", {StrokeClass::HengPieHengGou}},
      {"㇇", {StrokeClass::HengPieHengGou}},
      {"㇈", {StrokeClass::HengXieGou, StrokeClass::HengZheZheWan}},
      {"㇗", {StrokeClass::ShuWan}},
      {"㇋", {StrokeClass::HengZheZhePie}},
      {"㇃", {StrokeClass::XieGouWoGou}},
      {"", {}},
      {"x", {}},
      {"６", {}},
  };
  for (const auto& c : cases) EXPECT_EQ(corpus::kanjiVGClasses(c.type), c.classes) << c.type;
}

// The real data: KanjiVG joined with cnchar-order's names.
TEST(KanjiVG, TheInstalledSetJoinsCncharNames) {
  const corpus::KanjiVGSet set = corpus::loadKanjiVGSet(BIFA_DATA_DIR);
  ASSERT_TRUE(set.ok()) << (set.diagnostics.empty() ? "" : format(set.diagnostics.front()));
  EXPECT_EQ(set.files, 6702);
  EXPECT_EQ(set.inCnchar, 3391);
  EXPECT_EQ(set.countsDiffer, 314);
  ASSERT_EQ(set.characters.size(), 3077u);
  ASSERT_EQ(set.agreed.size(), set.characters.size());
  long strokes = 0, agreed = 0;
  for (std::size_t i = 0; i < set.characters.size(); ++i) {
    ASSERT_EQ(set.agreed[i].size(), set.characters[i].labels.size());
    strokes += long(set.agreed[i].size());
    for (bool a : set.agreed[i]) agreed += a;
  }
  EXPECT_EQ(strokes, 31723);
  EXPECT_EQ(agreed, 28798);
  // 心 (U+5FC3): four strokes, 点 卧钩 点 点; KanjiVG agrees on every one.
  const auto xin = std::find_if(set.characters.begin(), set.characters.end(),
                                [](const engine::LabelledCharacter& c) { return c.text == "心"; });
  ASSERT_NE(xin, set.characters.end());
  EXPECT_EQ(xin->traces.id, "心");
  ASSERT_EQ(xin->labels.size(), 4u);
  EXPECT_EQ(xin->labels[1], engine::StrokeClass::XieGouWoGou);
  const std::vector<bool>& a = set.agreed[std::size_t(xin - set.characters.begin())];
  EXPECT_EQ(std::count(a.begin(), a.end(), true), 4);
  // A split keeps its code points only.
  const corpus::KanjiVGSet test = corpus::loadKanjiVGSet(BIFA_DATA_DIR, corpus::Split::Test);
  for (const engine::LabelledCharacter& c : test.characters) EXPECT_EQ(c.key % 5, 0u) << c.text;
  EXPECT_LT(test.characters.size(), set.characters.size());
}

TEST(KanjiVG, MissingDataIsAClearError) {
  const fs::path empty = fs::temp_directory_path() / "bifa-kanjivg-missing";
  fs::create_directories(empty);
  const corpus::KanjiVGSet set = corpus::loadKanjiVGSet(empty);
  ASSERT_FALSE(set.ok());
  EXPECT_EQ(set.diagnostics.front().code, "corpus.missing-data");
  fs::remove_all(empty);
}
