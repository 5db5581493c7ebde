// The C embedding API (bifa/bifa.h): packs refused with a message and no
// handle, bad trajectories refused without a crash, the answers equal to
// `bifa infer --json` on TEST characters, the rendering, and who owns what.
#include "bifa/bifa.h"
#include "bifa/bifa.hpp"

#include "bifa/corpus/corpus.h"
#include "bifa/engine/traces_io.h"
#include "bifa/geometry/file_io.h"
#include "bifa/json/reader.h"

#include "run_command.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace fs = std::filesystem;

namespace {

const std::string kStyles = std::string(BIFA_SOURCE_DIR) + "/styles";
const std::string kHostile = std::string(BIFA_TEST_DATA) + "/packs/hostile";

using RunResult = bifa::test::CommandResult;

RunResult run(const std::string& command) { return bifa::test::runCommand(command + " 2>/dev/null"); }

fs::path tempDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("bifa-embed-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

bifa::Pack openYan() {
  bifa::Pack pack;
  const bifa::Error e = bifa::Pack::open((kStyles + "/yan").c_str(), pack);
  EXPECT_FALSE(e) << e.message();
  return pack;
}

// True when `s` ends on a whole UTF-8 character (its lead bytes announce
// exactly the continuation bytes that follow).
bool wholeUtf8(const std::string& s) {
  for (std::size_t i = 0; i < s.size();) {
    const auto b = static_cast<unsigned char>(s[i]);
    const std::size_t n = b < 0x80 ? 1 : (b >> 5) == 6 ? 2 : (b >> 4) == 14 ? 3 : (b >> 3) == 30 ? 4 : 0;
    if (n == 0 || i + n > s.size()) return false;
    for (std::size_t k = 1; k < n; ++k)
      if ((static_cast<unsigned char>(s[i + k]) & 0xC0) != 0x80) return false;
    i += n;
  }
  return true;
}

// A horizontal stroke as the header's input (400 frame).
std::vector<bifa_point> heng() { return {{100, 200}, {200, 198}, {300, 196}}; }

TEST(EmbedApi, VersionMatchesTheHeader) {
  EXPECT_EQ(bifa_version(), BIFA_API_VERSION);
  EXPECT_STRNE(bifa_version_string(), "");
}

TEST(EmbedApi, MissingPackGivesAMessageAndNoHandle) {
  bifa_pack* pack = reinterpret_cast<bifa_pack*>(0x1);  // must be reset to NULL
  const bifa_error e = bifa_open("/nonexistent/pack", &pack);
  EXPECT_EQ(e.status, BIFA_ERROR_PACK);
  EXPECT_NE(std::string(e.message).find("/nonexistent/pack"), std::string::npos) << e.message;
  EXPECT_EQ(pack, nullptr);
}

TEST(EmbedApi, NullArgumentsAreErrors) {
  bifa_pack* pack = nullptr;
  EXPECT_EQ(bifa_open(nullptr, &pack).status, BIFA_ERROR_ARGUMENT);
  EXPECT_EQ(bifa_open("x", nullptr).status, BIFA_ERROR_ARGUMENT);
  bifa_character* c = nullptr;
  EXPECT_EQ(bifa_style(nullptr, nullptr, 0, &c).status, BIFA_ERROR_ARGUMENT);
  bifa_rendering* r = nullptr;
  EXPECT_EQ(bifa_render(nullptr, 64, &r).status, BIFA_ERROR_ARGUMENT);
  bifa_traces* t = nullptr;
  EXPECT_EQ(bifa_traces_read(nullptr, &t).status, BIFA_ERROR_ARGUMENT);
  // Every *_free accepts NULL.
  bifa_close(nullptr);
  bifa_character_free(nullptr);
  bifa_rendering_free(nullptr);
  bifa_traces_free(nullptr);
}

// Every hostile pack of tests/data/packs/hostile/ is refused through the C
// API with its expected code (EXPECT: "should fail <code>"), no handle.
TEST(EmbedApi, HostilePacksAreRefused) {
  int seen = 0;
  for (const fs::directory_entry& d : fs::directory_iterator(kHostile)) {
    std::ifstream expect(d.path() / "EXPECT");
    std::string should, fail, code;
    expect >> should >> fail >> code;
    ASSERT_EQ(should + " " + fail, "should fail") << d.path();
    const fs::path pack = fs::exists(fs::symlink_status(d.path() / "pack.zip")) ? d.path() / "pack.zip" : d.path() / "pack";
    bifa_pack* handle = nullptr;
    const bifa_error e = bifa_open(pack.c_str(), &handle);
    EXPECT_EQ(e.status, BIFA_ERROR_PACK) << d.path();
    EXPECT_NE(std::string(e.message).find("[" + code + "]"), std::string::npos) << d.path() << ": " << e.message;
    EXPECT_EQ(handle, nullptr);
    bifa_close(handle);
    ++seen;
  }
  EXPECT_GE(seen, 25);
}

TEST(EmbedApi, LongMessagesAreCutAtACharacterBoundary) {
  bifa_pack* handle = nullptr;
  // A deep missing path full of multi-byte characters overflows the buffer.
  std::string path = "/nonexistent/";
  while (path.size() < 2 * BIFA_MESSAGE_SIZE) path += "永";
  const bifa_error e = bifa_open(path.c_str(), &handle);
  EXPECT_EQ(e.status, BIFA_ERROR_PACK);
  const std::string m = e.message;
  EXPECT_LT(m.size(), std::size_t(BIFA_MESSAGE_SIZE));
  EXPECT_TRUE(wholeUtf8(m)) << m;
}

struct BadTrajectory {
  const char* what;
  std::vector<bifa_point> points;
  std::vector<double> pressure;
  const char* name;
};

TEST(EmbedApi, BadTrajectoriesGiveErrorsNotCrashes) {
  bifa::Pack pack = openYan();
  ASSERT_TRUE(pack);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<BadTrajectory> cases = {
      {"one point", {{100, 100}}, {}, nullptr},
      {"no points", {}, {}, nullptr},
      {"NaN x", {{100, 100}, {nan, 120}, {200, 200}}, {}, nullptr},
      {"infinite y", {{100, 100}, {150, inf}}, {}, nullptr},
      {"NaN pressure", heng(), {0.5, nan, 0.5}, nullptr},
      {"unknown stated name", heng(), {}, "not-a-stroke"},
      {"far outside the frame", {{1e7, 1e7}, {1e7 + 50, 1e7}}, {}, nullptr},
  };
  for (const BadTrajectory& c : cases) {
    const std::vector<bifa_point> good = heng();
    const bifa_trajectory strokes[2] = {
        {good.data(), good.size(), nullptr, nullptr},
        {c.points.data(), c.points.size(), c.pressure.empty() ? nullptr : c.pressure.data(), c.name}};
    bifa_character* out = nullptr;
    const bifa_error e = bifa_style(pack.get(), strokes, 2, &out);
    EXPECT_EQ(e.status, BIFA_ERROR_TRAJECTORY) << c.what;
    EXPECT_NE(std::string(e.message), "") << c.what;
    EXPECT_EQ(out, nullptr) << c.what;
  }
  // The pack still works after every refusal.
  const std::vector<bifa_point> good = heng();
  const bifa_trajectory one = {good.data(), good.size(), nullptr, nullptr};
  bifa::Character c;
  const bifa::Error e = pack.style(&one, 1, c);
  ASSERT_FALSE(e) << e.message();
  ASSERT_EQ(c->stroke_count, 1u);
  EXPECT_STREQ(c->strokes[0].name, "横");
}

TEST(EmbedApi, StatedNamesAndPressureAreTaken) {
  bifa::Pack pack = openYan();
  ASSERT_TRUE(pack);
  const std::vector<bifa_point> good = heng();
  const std::vector<double> pressure = {0.2, 0.8, 0.4};
  const bifa_trajectory one = {good.data(), good.size(), pressure.data(), "竖"};
  bifa::Character c;
  ASSERT_FALSE(pack.style(&one, 1, c));
  EXPECT_STREQ(c->strokes[0].name, "竖");
  EXPECT_STREQ(c->strokes[0].named_by, "stated");
}

// The characters' traces as bifa-traces/1, written by Bifa's own writer.
fs::path writeTestTraces(const fs::path& dir, const std::vector<std::string>& texts) {
  std::vector<bifa::engine::CharacterTraces> traces;
  for (const bifa::corpus::CharacterLoad& l : bifa::corpus::loadCharacters(BIFA_DATA_DIR, texts)) {
    EXPECT_TRUE(l.character) << (l.diagnostics.empty() ? "" : bifa::format(l.diagnostics[0]));
    if (l.character) traces.push_back(bifa::corpus::tracesOf(*l.character));
  }
  const fs::path file = dir / "traces.json";
  EXPECT_TRUE(bifa::geometry::writeFileAtomic(file, bifa::engine::writeTraces(traces)).empty());
  return file;
}

// Phase 1 and 2 through the C API equal `bifa infer --json` on the same
// traces file, segment by segment: TEST characters (code point mod 5 == 0).
TEST(EmbedApi, AnswersEqualBifaInferOnTestCharacters) {
  const std::vector<std::string> texts = {"南", "天", "地", "日", "山", "水", "书", "纸", "心", "口"};
  const fs::path dir = tempDir("infer");
  const fs::path file = writeTestTraces(dir, texts);
  const RunResult infer = run(std::string(BIFA_BIN_DIR) + "/bifa infer " + file.string() + " --style yan --json");
  ASSERT_EQ(infer.exitCode, 0);
  const bifa::json::Parsed doc = bifa::json::parse(infer.out);
  ASSERT_TRUE(doc.ok()) << infer.out.substr(0, 200);
  const nlohmann::json& characters = doc.value["characters"];

  bifa::Pack pack = openYan();
  ASSERT_TRUE(pack);
  EXPECT_STREQ(pack.name(), "yan");
  bifa::Traces traces;
  ASSERT_FALSE(bifa::readTraces(file.c_str(), traces));
  ASSERT_EQ(traces->character_count, texts.size());
  ASSERT_EQ(characters.size(), texts.size());
  std::size_t segments = 0;
  for (std::size_t i = 0; i < texts.size(); ++i) {
    const bifa_traced_character& t = traces->characters[i];
    EXPECT_EQ(std::string(t.id), texts[i]);
    bifa::Character c;
    const bifa::Error e = pack.style(t.strokes, t.stroke_count, c);
    ASSERT_FALSE(e) << texts[i] << ": " << e.message();
    const nlohmann::json& strokes = characters[i]["strokes"];
    ASSERT_EQ(strokes.size(), c->stroke_count) << texts[i];
    std::size_t k = 0;
    for (std::size_t s = 0; s < c->stroke_count; ++s) {
      const bifa_stroke& stroke = c->strokes[s];
      EXPECT_EQ(strokes[s]["name"].get<std::string>(), stroke.name) << texts[i] << " stroke " << s;
      EXPECT_EQ(strokes[s]["named_by"].get<std::string>(), stroke.named_by) << texts[i] << " stroke " << s;
      ASSERT_EQ(strokes[s]["segments"].size(), stroke.segment_count);
      EXPECT_EQ(stroke.first_segment, k);
      for (const nlohmann::json& seg : strokes[s]["segments"]) {
        const bifa_segment& g = c->segments[k++];
        EXPECT_EQ(g.stroke, s);
        EXPECT_EQ(seg["code"].get<std::string>(), g.code);
        // bifa infer: "style" null when none or several concluded.
        const std::string expected = seg["style"].is_null() ? "-" : seg["style"].get<std::string>();
        EXPECT_EQ(expected, g.fallback ? "-" : std::string(g.style)) << texts[i] << " segment " << k - 1;
        std::string rules;
        for (const nlohmann::json& r : seg["rules"]) rules += (rules.empty() ? "" : "+") + r.get<std::string>();
        if (!g.fallback) {
          EXPECT_EQ(rules, g.rule) << texts[i] << " segment " << k - 1;
        }
      }
    }
    EXPECT_EQ(k, c->segment_count);
    segments += k;
  }
  EXPECT_GE(segments, 40u);
  fs::remove_all(dir);
}

// A pack exported as a .zip opens as the folder does and answers alike.
TEST(EmbedApi, ZipPackAnswersAsTheFolder) {
  const fs::path dir = tempDir("zip");
  const fs::path zip = dir / "yan.bifapack.zip";
  ASSERT_EQ(run(std::string(BIFA_BIN_DIR) + "/bifa pack export yan -o " + zip.string()).exitCode, 0);
  bifa::Pack fromZip;
  const bifa::Error e = bifa::Pack::open(zip.c_str(), fromZip);
  ASSERT_FALSE(e) << e.message();
  bifa::Pack folder = openYan();
  ASSERT_TRUE(folder);
  EXPECT_NE(std::string(bifa_pack_diagnostics(folder.get())).find("pack.migrated"), std::string::npos);
  const fs::path file = writeTestTraces(dir, {"永"});
  bifa::Traces traces;
  ASSERT_FALSE(bifa::readTraces(file.c_str(), traces));
  bifa::Character a, b;
  const bifa_traced_character& t = traces->characters[0];
  ASSERT_FALSE(fromZip.style(t.strokes, t.stroke_count, a));
  ASSERT_FALSE(folder.style(t.strokes, t.stroke_count, b));
  ASSERT_EQ(a->segment_count, b->segment_count);
  for (std::size_t k = 0; k < a->segment_count; ++k) {
    EXPECT_STREQ(a->segments[k].style, b->segments[k].style);
    EXPECT_STREQ(a->segments[k].rule, b->segments[k].rule);
  }
  fs::remove_all(dir);
}

TEST(EmbedApi, RenderingGivesABitmapAndAPathPerSegment) {
  bifa::Character c;
  {
    bifa::Pack pack = openYan();
    ASSERT_TRUE(pack);
    const std::vector<bifa_point> a = heng();
    const std::vector<bifa_point> b = {{200, 80}, {202, 200}, {204, 330}};
    const bifa_trajectory strokes[2] = {{a.data(), a.size(), nullptr, nullptr}, {b.data(), b.size(), nullptr, nullptr}};
    ASSERT_FALSE(pack.style(strokes, 2, c));
  }  // the pack is closed: the character keeps its brush (ownership)
  bifa::Rendering bad;
  EXPECT_EQ(bifa::render(c, 0, bad).status(), BIFA_ERROR_RENDER);
  EXPECT_FALSE(bad);
  bifa::Rendering r;
  const bifa::Error e = bifa::render(c, 128, r);
  ASSERT_FALSE(e) << e.message();
  EXPECT_EQ(r->size, 128);
  std::size_t inked = 0;
  for (int i = 0; i < 128 * 128; ++i) inked += r->pixels[i] > 127;
  EXPECT_GT(inked, 200u);
  // Ink where the horizontal stroke runs (y = 198 of 400 -> 63 of 128).
  EXPECT_GT(r->pixels[63 * 128 + 64], 127);
  EXPECT_EQ(r->pixels[5 * 128 + 5], 0);
  ASSERT_EQ(r->path_count, c->segment_count);
  for (std::size_t k = 0; k < r->path_count; ++k) {
    EXPECT_EQ(std::string(r->paths[k]).substr(0, 1), "M") << k;
    EXPECT_NE(std::string(r->paths[k]).find(" Z"), std::string::npos) << k;
  }
  EXPECT_NE(std::string(r->svg).find("data-style=\"" + std::string(c->segments[0].style) + "\""), std::string::npos);
  // Deterministic: the same character renders to the same bytes.
  bifa::Rendering again;
  ASSERT_FALSE(bifa::render(c, 128, again));
  EXPECT_TRUE(std::equal(r->pixels, r->pixels + 128 * 128, again->pixels));
  EXPECT_STREQ(r->svg, again->svg);
}

TEST(EmbedApi, BadTracesFileIsAnError) {
  const fs::path dir = tempDir("traces");
  std::ofstream(dir / "bad.json") << "{\"format\": \"bifa-traces/1\", \"characters\": [";
  bifa_traces* t = nullptr;
  const bifa_error e = bifa_traces_read((dir / "bad.json").c_str(), &t);
  EXPECT_EQ(e.status, BIFA_ERROR_TRACES);
  EXPECT_NE(std::string(e.message).find("json."), std::string::npos) << e.message;
  EXPECT_EQ(t, nullptr);
  fs::remove_all(dir);
}

}  // namespace
