// Style packs: the shipped packs, the bad-input folder, exports.
#include "test_support.h"

#include "bifa/grids/compiler.h"
#include "bifa/inference/style_pack.h"

#include "bifa/json/reader.h"

#include <algorithm>

#include <unistd.h>

namespace bifa::inference {
namespace {

namespace fs = std::filesystem;
using test::readText;

bool hasCode(const Diagnostics& diags, const std::string& code) {
  return std::any_of(diags.begin(), diags.end(), [&](const Diagnostic& d) { return d.code == code; });
}

std::string dump(const Diagnostics& diags) {
  std::string out;
  for (const Diagnostic& d : diags) out += format(d) + "\n";
  return out;
}

TEST(RulePack, LoadsShippedYan) {
  const StylePackLoad load = loadStylePack("yan", test::stylesDir());
  ASSERT_TRUE(load.ok()) << dump(load.diagnostics);
  EXPECT_EQ(load.pack.name, "yan");
  EXPECT_FALSE(load.pack.master.empty());
  EXPECT_FALSE(load.pack.version.empty());
  EXPECT_EQ(load.pack.grid.name, "yan");
  // One rule per data record of the shipped CSV (header excluded).
  const std::string csv = readText(test::stylesDir() / "yan" / "grid.csv");
  const auto records = std::size_t(std::count(csv.begin(), csv.end(), '\n')) - 1;
  EXPECT_EQ(load.pack.grid.rows.size(), records);
  EXPECT_GE(records, 70u);
  EXPECT_EQ(load.pack.profilesPath, test::stylesDir() / "yan" / "profiles.json");
  EXPECT_EQ(load.pack.gridCsv, readText(test::stylesDir() / "yan" / "grid.csv"));
}

TEST(RulePack, LiuReusesYansGridByRelativePath) {
  const StylePackLoad liu = loadStylePack("liu", test::stylesDir());
  ASSERT_TRUE(liu.ok()) << dump(liu.diagnostics);
  const StylePackLoad yan = loadStylePack("yan", test::stylesDir());
  EXPECT_EQ(liu.pack.name, "liu");
  EXPECT_EQ(liu.pack.gridPath, test::stylesDir() / "liu" / "../yan/grid.csv");
  EXPECT_EQ(liu.pack.gridCsv, yan.pack.gridCsv);
  EXPECT_EQ(liu.pack.grid.rows, yan.pack.grid.rows);
  EXPECT_EQ(liu.pack.grid.name, "liu");  // rules are named after the pack
  EXPECT_EQ(liu.pack.profilesPath, test::stylesDir() / "liu" / "profiles.json");
}

TEST(RulePack, FolderPathOrName) {
  const StylePackLoad byPath = loadStylePack((test::stylesDir() / "yan").string(), "/nonexistent");
  ASSERT_TRUE(byPath.ok()) << dump(byPath.diagnostics);
  EXPECT_EQ(byPath.pack.name, "yan");
  const StylePackLoad missing = loadStylePack("no-such-style", test::stylesDir());
  EXPECT_FALSE(missing.ok());
  EXPECT_TRUE(hasCode(missing.diagnostics, "pack.not-found"));
}

// Every folder of tests/data/inference/bad/ says whether it should load.
TEST(RulePack, BadInputFolder) {
  int cases = 0;
  std::vector<fs::path> dirs;
  for (const auto& e : fs::directory_iterator(test::dataDir() / "bad"))
    if (e.is_directory()) dirs.push_back(e.path());
  std::sort(dirs.begin(), dirs.end());
  for (const fs::path& dir : dirs) {
    std::istringstream expect(readText(dir / "EXPECT"));
    std::string should, verdict, code;
    expect >> should >> verdict >> code;
    ASSERT_EQ(should, "should") << dir;
    StylePackLoad load;
    EXPECT_NO_THROW(load = loadStylePack(dir)) << dir;
    SCOPED_TRACE(dir.filename().string() + "\n" + dump(load.diagnostics));
    if (verdict == "load") EXPECT_TRUE(load.ok());
    else EXPECT_FALSE(load.ok());
    EXPECT_TRUE(hasCode(load.diagnostics, code)) << "expected " << code;
    ++cases;
  }
  EXPECT_GE(cases, 10);
}

TEST(RulePack, BadJsonHasLocation) {
  const StylePackLoad load = loadStylePack(test::dataDir() / "bad" / "bad-json");
  ASSERT_FALSE(load.diagnostics.empty());
  const auto it = std::find_if(load.diagnostics.begin(), load.diagnostics.end(),
                               [](const Diagnostic& d) { return d.code == "json.syntax"; });
  ASSERT_NE(it, load.diagnostics.end());
  EXPECT_GE(it->where.line, 2);
  EXPECT_NE(it->where.file.find("pack.json"), std::string::npos);
}

TEST(RulePack, BundleIsDeterministicAndSelfContained) {
  const StylePackLoad load = loadStylePack("yan", test::stylesDir());
  ASSERT_TRUE(load.ok());
  const PackExport a = exportBundle(load.pack);
  const PackExport b = exportBundle(load.pack);
  ASSERT_TRUE(a.ok()) << dump(a.diagnostics);
  EXPECT_EQ(a.text, b.text);
  const nlohmann::json j = bifa::json::parse(a.text).value;
  EXPECT_EQ(j["format"], "bifa-pack/1");
  EXPECT_EQ(j["name"], "yan");
  EXPECT_EQ(j["grid"]["csv"].get<std::string>(), load.pack.gridCsv);
  EXPECT_EQ(j["rules"]["clips"].get<std::string>(), grids::compileToClips(load.pack.grid).clips);
  EXPECT_EQ(j["rules"]["file"], "yan.clp");
  EXPECT_TRUE(j["profiles"].is_object());
  EXPECT_EQ(j["profiles"], bifa::json::parse(readText(load.pack.profilesPath)).value);

  // Another program can run the bundled rules as they are.
  engine::RuleSession session;
  const Diagnostics loaded = session.load(j["rules"]["clips"].get<std::string>(), "bundle");
  EXPECT_FALSE(hasErrors(loaded)) << dump(loaded);
  EXPECT_EQ(session.ruleCount(), int(load.pack.grid.rows.size()));
}

TEST(RulePack, BundleReadsBackWhatExportWrote) {
  const StylePackLoad load = loadStylePack("yan", test::stylesDir());
  ASSERT_TRUE(load.ok());
  const PackExport a = exportBundle(load.pack);
  ASSERT_TRUE(a.ok());
  const BundleLoad back = parseBundle(a.text, "yan.json");
  ASSERT_TRUE(back.ok()) << dump(back.diagnostics);
  EXPECT_EQ(back.pack.name, "yan");
  EXPECT_EQ(back.pack.master, load.pack.master);
  EXPECT_EQ(back.pack.gridCsv, load.pack.gridCsv);
  EXPECT_EQ(back.pack.grid.rows, load.pack.grid.rows);
  EXPECT_EQ(back.clips, grids::compileToClips(load.pack.grid).clips);
  EXPECT_EQ(bifa::json::parse(back.profilesJson).value, bifa::json::parse(readText(load.pack.profilesPath)).value);
  // ... and exporting what was read gives the same bundle again.
  RulePack again = back.pack;
  const fs::path profiles = fs::temp_directory_path() / ("bifa-bundle-profiles-" + std::to_string(::getpid()) + ".json");
  { std::ofstream(profiles, std::ios::binary) << back.profilesJson; }
  again.profilesPath = profiles;
  EXPECT_EQ(exportBundle(again).text, a.text);
  fs::remove(profiles);
}

// Bundles from elsewhere: each broken one names its problem by code and JSON pointer.
TEST(RulePack, BadBundles) {
  const std::string grid = "INPUT,HEADX,HEADY,TAILX,TAILY,STRKN,MAXX,MAXY,NTH,LENGX,LENGY,HEAD,TAIL,BEFORE1,NEXT1,"
                           "BEFORE2,NEXT2,STYLE\nA1,,,,,,,,,,,,,,,,,A1a\n";
  const std::string csv = bifa::json::Value(grid).dump();
  struct Case {
    const char* name;
    std::string text;
    bool ok;
    const char* code;
    const char* path;
  };
  const std::vector<Case> cases = {
      {"minimal", R"({"format":"bifa-pack/1","name":"x","grid":{"csv":)" + csv + "}}", true, "", ""},
      {"unknown key", R"({"format":"bifa-pack/1","name":"x","extra":1,"grid":{"csv":)" + csv + "}}", true,
       "pack.unknown-field", "/extra"},
      {"not an object", "[1]", false, "pack.bad-field", "/"},
      {"folder format", R"({"format":"bifa-style-pack/1","name":"x","grid":{"csv":)" + csv + "}}", false,
       "pack.bad-field", "/format"},
      {"no name", R"({"format":"bifa-pack/1","grid":{"csv":)" + csv + "}}", false, "pack.bad-field", "/name"},
      {"empty name", R"({"format":"bifa-pack/1","name":"","grid":{"csv":)" + csv + "}}", false, "pack.bad-field",
       "/name"},
      {"no grid", R"({"format":"bifa-pack/1","name":"x"})", false, "pack.bad-field", "/grid"},
      {"csv not text", R"({"format":"bifa-pack/1","name":"x","grid":{"csv":3}})", false, "pack.bad-field",
       "/grid/csv"},
      {"rules not object", R"j({"format":"bifa-pack/1","name":"x","rules":"(defrule)","grid":{"csv":)j" + csv + "}}",
       false, "pack.bad-field", "/rules"},
      {"profiles not object", R"({"format":"bifa-pack/1","name":"x","profiles":[],"grid":{"csv":)" + csv + "}}",
       false, "pack.bad-field", "/profiles"},
      {"bad grid", R"({"format":"bifa-pack/1","name":"x","grid":{"csv":"INPUT,STYLE\nA1,A1a\n"}})", false, "", ""},
      {"number overflow", R"({"format":"bifa-pack/1","name":"x","profiles":{"brush":{"minRadius":1e999}}})", false,
       "json.number-range", "/profiles/brush/minRadius"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    BundleLoad load;
    EXPECT_NO_THROW(load = parseBundle(c.text, "b.json"));
    EXPECT_EQ(load.ok(), c.ok) << dump(load.diagnostics);
    if (std::string(c.code).empty()) continue;
    const auto it = std::find_if(load.diagnostics.begin(), load.diagnostics.end(),
                                 [&](const Diagnostic& d) { return d.code == c.code; });
    ASSERT_NE(it, load.diagnostics.end()) << dump(load.diagnostics);
    EXPECT_EQ(it->where.path, c.path);
    EXPECT_EQ(it->where.file, "b.json");
  }
}

TEST(RulePack, PackMetadataFromText) {
  const PackMetadataParse ok = parsePackMetadata(R"({"format":"bifa-style-pack/1","name":"liu","grid":"../yan/grid.csv"})");
  ASSERT_TRUE(ok.ok()) << dump(ok.diagnostics);
  EXPECT_EQ(ok.pack.name, "liu");
  EXPECT_EQ(ok.gridFile, "../yan/grid.csv");
  EXPECT_EQ(ok.profilesFile, "profiles.json");
  const PackMetadataParse big = parsePackMetadata("\"" + std::string(std::size_t(1) << 20, 'x') + "\"");
  ASSERT_FALSE(big.ok());
  EXPECT_EQ(big.diagnostics[0].code, "json.too-large");
}

TEST(RulePack, FolderExportRoundTrips) {
  const StylePackLoad load = loadStylePack("liu", test::stylesDir());
  ASSERT_TRUE(load.ok());
  const fs::path out = fs::temp_directory_path() / ("bifa-pack-export-" + std::to_string(::getpid()));
  fs::remove_all(out);
  const Diagnostics diags = exportFolder(load.pack, out);
  ASSERT_FALSE(hasErrors(diags)) << dump(diags);
  EXPECT_TRUE(fs::exists(out / "liu.clp"));
  const StylePackLoad back = loadStylePack(out);
  ASSERT_TRUE(back.ok()) << dump(back.diagnostics);
  EXPECT_EQ(back.pack.name, "liu");
  EXPECT_EQ(back.pack.master, load.pack.master);
  EXPECT_EQ(back.pack.gridCsv, load.pack.gridCsv);
  EXPECT_EQ(back.pack.grid, load.pack.grid);
  EXPECT_EQ(readText(out / "liu.clp"), grids::compileToClips(load.pack.grid).clips);
  EXPECT_EQ(readText(out / "profiles.json"), readText(load.pack.profilesPath));
  fs::remove_all(out);
}

}  // namespace
}  // namespace bifa::inference

namespace bifa::inference {
namespace {

// packMetadataJson is the writer parsePackMetadata reads: a round trip keeps
// every field, and the key order is the documented one.
TEST(RulePack, MetadataWriterRoundTrips) {
  RulePack p;
  p.name = "liu-test";
  p.description = "a \"quoted\" description, with 中文";
  p.version = "2.1.0";
  p.master = "Liu Gongquan";
  const std::string text = packMetadataJson(p, "../yan/grid.csv", "profiles.json");
  EXPECT_EQ(text.rfind("{\n \"format\": \"bifa-style-pack/1\",\n \"name\": \"liu-test\",", 0), 0u) << text;
  const PackMetadataParse back = parsePackMetadata(text, "pack.json");
  ASSERT_TRUE(back.ok()) << dump(back.diagnostics);
  EXPECT_EQ(back.pack.name, p.name);
  EXPECT_EQ(back.pack.description, p.description);
  EXPECT_EQ(back.pack.version, p.version);
  EXPECT_EQ(back.pack.master, p.master);
  EXPECT_EQ(back.gridFile, "../yan/grid.csv");
  EXPECT_EQ(back.profilesFile, "profiles.json");
  EXPECT_EQ(packMetadataJson(p, "grid.csv", "").find("profiles"), std::string::npos);
}

}  // namespace
}  // namespace bifa::inference
