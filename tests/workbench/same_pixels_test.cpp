// The workbench and `bifa render` draw through one pipeline call
// (pipeline::Pipeline::style, pipeline::renderStyled): for 永 in every
// shipped pack, the workbench's result pane and the CLI's PNG are the same
// pixels. Both files come from brush::writePng, so equal pixels are equal
// bytes; the test compares the decoded images to name the first difference.
#include "bifa/brush/image_io.h"
#include "bifa/corpus/corpus.h"
#include "bifa/engine/traces_io.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/wait.h>

namespace fs = std::filesystem;
namespace corpus = bifa::corpus;
namespace engine = bifa::engine;

namespace {

int run(const std::string& cmd) {
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::vector<std::string> shippedPacks() {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(fs::path(BIFA_SOURCE_DIR) / "styles"))
    if (e.is_directory() && fs::exists(e.path() / "pack.json") && fs::exists(e.path() / "profiles.json"))
      names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace

TEST(SamePixels, WorkbenchAndRenderAgreeInEveryShippedPack) {
  const std::vector<std::string> packs = shippedPacks();
  ASSERT_GE(packs.size(), 3u);  // yan, liu, kai-ref at least
  for (const std::string& pack : packs) {
    SCOPED_TRACE(pack);
    const std::string dir = ::testing::TempDir();
    const std::string gui = dir + "/same_pixels_gui_" + pack + ".png";
    const std::string cli = dir + "/same_pixels_cli_" + pack + ".png";
    fs::remove(gui);
    fs::remove(cli);
    ASSERT_EQ(run("QT_QPA_PLATFORM=offscreen " + std::string(BIFA_BIN_DIR) + "/bifa-workbench --pack " + pack +
                  " --char 永 --result-png " + gui + " >/dev/null 2>&1"),
              0);
    ASSERT_EQ(run(std::string(BIFA_BIN_DIR) + "/bifa render 永 --style " + pack + " -o " + cli + " >/dev/null 2>&1"), 0);
    bifa::geometry::GreyImage a, b;
    ASSERT_TRUE(bifa::brush::readPng(gui, a).empty());
    ASSERT_TRUE(bifa::brush::readPng(cli, b).empty());
    ASSERT_EQ(a.width, 400);
    ASSERT_EQ(a.width, b.width);
    ASSERT_EQ(a.height, b.height);
    long ink = 0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) {
      ASSERT_EQ(int(a.pixels[i]), int(b.pixels[i])) << "first difference at x " << i % 400 << ", y " << i / 400;
      ink += a.pixels[i] >= 128;
    }
    EXPECT_GT(ink, 4000) << "the character was drawn";
  }
}

// A name the expert states in the strokes table reaches phase 2 and the
// brush exactly as a traces file's "name" does in `bifa render`.
TEST(SamePixels, AStatedNameDrawsAsTheTracesFileStatesIt) {
  const corpus::CharacterLoad ch = corpus::loadCharacter(BIFA_DATA_DIR, "永");
  ASSERT_TRUE(ch.character);
  engine::CharacterTraces traces = corpus::tracesOf(*ch.character);
  traces.strokes[1].statedName = engine::StrokeClass::HengZhe;  // the 横折钩 stated as 横折
  const std::string dir = ::testing::TempDir();
  const std::string json = dir + "/same_pixels_stated.json";
  { std::ofstream(json, std::ios::binary) << engine::writeTraces({traces}); }
  const std::string gui = dir + "/same_pixels_stated_gui.png", cli = dir + "/same_pixels_stated_cli.png",
                    plain = dir + "/same_pixels_plain_cli.png";
  ASSERT_EQ(run("QT_QPA_PLATFORM=offscreen " + std::string(BIFA_BIN_DIR) +
                "/bifa-workbench --pack yan --char 永 --state-name 2=横折 --result-png " + gui + " >/dev/null 2>&1"),
            0);
  ASSERT_EQ(run(std::string(BIFA_BIN_DIR) + "/bifa render " + json + " --style yan -o " + cli + " >/dev/null 2>&1"), 0);
  ASSERT_EQ(run(std::string(BIFA_BIN_DIR) + "/bifa render 永 --style yan -o " + plain + " >/dev/null 2>&1"), 0);
  bifa::geometry::GreyImage a, b, c;
  ASSERT_TRUE(bifa::brush::readPng(gui, a).empty());
  ASSERT_TRUE(bifa::brush::readPng(cli, b).empty());
  ASSERT_TRUE(bifa::brush::readPng(plain, c).empty());
  EXPECT_EQ(a.pixels, b.pixels);
  EXPECT_NE(a.pixels, c.pixels) << "stating a different name changes the drawing";
  // A name that is not a standard name is a usage error.
  EXPECT_EQ(run("QT_QPA_PLATFORM=offscreen " + std::string(BIFA_BIN_DIR) +
                "/bifa-workbench --pack yan --char 永 --state-name 2=nonsense --result-png " + gui + " >/dev/null 2>&1"),
            2);
}
