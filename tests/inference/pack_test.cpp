// bifa-pack/2 (issue 15): the manifest, folders and zips, the golden
// export, the migration of legacy packs, and the hostile-packs folder.
#include "test_support.h"

#include "bifa/grids/compiler.h"
#include "bifa/inference/pack.h"

#include <algorithm>
#include <fstream>

#include <sys/stat.h>
#include <unistd.h>

namespace bifa::inference {
namespace {

namespace fs = std::filesystem;

fs::path packsDir() { return fs::path(BIFA_TEST_DATA) / "packs"; }

std::string dump(const Diagnostics& diags) {
  std::string out;
  for (const Diagnostic& d : diags) out += format(d) + "\n";
  return out;
}

bool hasCode(const Diagnostics& diags, const std::string& code) {
  return std::any_of(diags.begin(), diags.end(), [&](const Diagnostic& d) { return d.code == code; });
}

// A fresh, empty temporary folder, removed at the end of the test.
struct TempDir {
  fs::path path;
  explicit TempDir(const std::string& tag) {
    path = fs::temp_directory_path() / ("bifa-pack-test-" + tag + "-" + std::to_string(::getpid()));
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
  std::vector<std::string> listing() const {
    std::vector<std::string> out;
    for (const auto& e : fs::recursive_directory_iterator(path)) out.push_back(e.path().lexically_relative(path).string());
    std::sort(out.begin(), out.end());
    return out;
  }
};

PackBuild miniBuild(std::string validationSummary = {}) {
  const StylePackLoad mini = loadStylePack(packsDir() / "mini-style");
  EXPECT_TRUE(mini.ok()) << dump(mini.diagnostics);
  PackExportOptions o;
  o.validationSummary = std::move(validationSummary);
  return buildPack(mini.pack, o);
}

TEST(PackManifest, RoundTripsAndIsStrict) {
  const PackBuild b = miniBuild();
  ASSERT_TRUE(b.ok()) << dump(b.diagnostics);
  const ManifestParse back = parseManifest(manifestJson(b.manifest), "m.json");
  ASSERT_TRUE(back.ok()) << dump(back.diagnostics);
  EXPECT_EQ(back.manifest, b.manifest);
  EXPECT_EQ(back.manifest.attributes, currentAttributeSchema());
  EXPECT_EQ(back.manifest.attributes.size(), std::size_t(engine::kAttributeCount));
}

// Each row: a change to a valid manifest -> the code it must report.
TEST(PackManifest, BadManifestTable) {
  const std::string good = manifestJson(miniBuild().manifest);
  const auto with = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    const std::size_t at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return at == std::string::npos ? s : s.replace(at, from.size(), to);
  };
  const std::vector<std::pair<std::string, std::string>> table = {
      {with("\"bifa-pack/2\"", "\"bifa-pack/3\""), "manifest.newer-format"},
      {with("\"bifa-pack/2\"", "\"bifa-pack/10\""), "manifest.newer-format"},
      {with("\"bifa-pack/2\"", "\"bifa-pack/1\""), "manifest.bad-format"},
      {with("\"bifa-pack/2\"", "2"), "manifest.bad-format"},
      {with("\"name\": \"mini\"", "\"name\": \"../x\""), "manifest.bad-name"},
      {with("\"name\": \"mini\"", "\"name\": \".hidden\""), "manifest.bad-name"},
      {with("\"name\": \"mini\"", "\"nom\": \"mini\""), "manifest.missing-field"},
      {with("\"script\": \"Kai\"", "\"script\": 3"), "manifest.bad-field"},
      {with("\"license\": \"GPL-3.0-or-later\"", "\"license\": \"\""), "manifest.bad-field"},
      {with("\"clips_version\": \"6.30\"", "\"clips_version\": \"6.40\""), "manifest.clips-version"},
      {with("\"width\": 400.0", "\"width\": 500.0"), "manifest.frame-mismatch"},
      {with("\"y_axis\": \"down\"", "\"y_axis\": \"up\""), "manifest.frame-mismatch"},
      {with("\"y_axis\": \"down\"", "\"y_axis\": \"down\", \"z\": 1"), "manifest.unknown-key"},
      {with("\"format\"", "\"signed_by\": \"me\", \"format\""), "manifest.unknown-key"},
      {with("\"name\": \"HEADX\"", "\"name\": \"HEADZ\""), "manifest.schema-mismatch"},
      {with("\"sha256\": \"", "\"sha256\": \"XYZ"), "manifest.bad-checksum"},
      {with("\"README.md\": {", "\"../README.md\": {"), "pack.parent-path"},
      {with("\"README.md\": {", "\"/README.md\": {"), "pack.absolute-path"},
      {with("\"README.md\": {", "\"manifest.json\": {"), "manifest.bad-field"},
      {"[1, 2]", "manifest.bad-field"},
      {"{\"format\": \"bifa-pack/2\"", "json.syntax"},
  };
  for (const auto& [text, code] : table) {
    const ManifestParse r = parseManifest(text, "m.json");
    EXPECT_FALSE(r.ok()) << code;
    EXPECT_TRUE(hasCode(r.diagnostics, code)) << code << "\n" << dump(r.diagnostics);
  }
  std::string big = good;
  const std::size_t at = big.find("\"size\": ");
  big.replace(at, 8, "\"size\": 2147483648");
  big.erase(big.find_first_of(",\n", at + 18), big.find_first_of("\n}", big.find_first_of(",\n", at + 18)) - big.find_first_of(",\n", at + 18));
  EXPECT_TRUE(hasCode(parseManifest(big).diagnostics, "pack.too-large")) << big.substr(at, 60);
}

TEST(PackArchive, CheckPackPathTable) {
  const std::vector<std::pair<std::string, std::string>> table = {
      {"rules.clp", ""}, {"samples/samples.json", ""}, {"a/b/c.txt", ""}, {"永.txt", ""},
      {"/etc/passwd", "pack.absolute-path"}, {"C:/x", "pack.absolute-path"},
      {"../x", "pack.parent-path"}, {"a/../../x", "pack.parent-path"}, {"a/..", "pack.parent-path"},
      {"", "pack.bad-name"}, {"a//b", "pack.bad-name"}, {"./a", "pack.bad-name"}, {"a/", "pack.bad-name"},
      {"a\\b", "pack.bad-name"}, {std::string("a\0b", 3), "pack.bad-name"}, {"a\nb", "pack.bad-name"},
      {"\xff\xfe.txt", "pack.bad-name"}, {std::string(300, 'a'), "pack.bad-name"},
  };
  for (const auto& [path, code] : table) EXPECT_EQ(checkPackPath(path), code) << path;
}

TEST(PackArchive, ZipAndFolderRoundTripTheTree) {
  const PackBuild b = miniBuild();
  ASSERT_TRUE(b.ok());
  TempDir tmp("archive");
  ASSERT_TRUE(writePackZip(b.tree, tmp.path / "a.zip").empty());
  ASSERT_TRUE(writePackZip(b.tree, tmp.path / "b.zip").empty());
  EXPECT_EQ(test::readText(tmp.path / "a.zip"), test::readText(tmp.path / "b.zip"));  // deterministic bytes
  const PackTreeRead zip = readPackZip(tmp.path / "a.zip");
  ASSERT_TRUE(zip.ok()) << dump(zip.diagnostics);
  EXPECT_EQ(zip.tree, b.tree);
  ASSERT_TRUE(writePackFolder(b.tree, tmp.path / "f").empty());
  const PackTreeRead folder = readPackFolder(tmp.path / "f");
  ASSERT_TRUE(folder.ok()) << dump(folder.diagnostics);
  EXPECT_EQ(folder.tree, b.tree);
  // A folder is never written over, and a refused write leaves nothing behind.
  EXPECT_TRUE(hasCode(writePackFolder(b.tree, tmp.path / "f"), "pack.exists"));
  PackTree evil = b.tree;
  evil.files.push_back({"../escape.txt", "x"});
  EXPECT_TRUE(hasCode(writePackFolder(evil, tmp.path / "g"), "pack.parent-path"));
  EXPECT_TRUE(hasCode(writePackZip(evil, tmp.path / "g.zip"), "pack.parent-path"));
  EXPECT_EQ(tmp.listing(), (std::vector<std::string>{"a.zip", "b.zip", "f", "f/README.md", "f/grid.csv",
                                                     "f/manifest.json", "f/profiles.json", "f/rules.clp"}));
}

// tests/data/packs/golden/mini.bifapack is what exporting mini-style gives.
TEST(Pack, GoldenMiniExport) {
  // The validation summary comes from the CLI (inference does not link
  // validation): take the golden README's, so every other byte is compared.
  const std::string readme = test::readText(packsDir() / "golden" / "mini.bifapack" / "README.md");
  const std::size_t from = readme.find("```\n") + 4;
  const PackBuild b = miniBuild(readme.substr(from, readme.rfind("```") - from));
  ASSERT_TRUE(b.ok()) << dump(b.diagnostics);
  const PackTreeRead golden = readPackFolder(packsDir() / "golden" / "mini.bifapack");
  ASSERT_TRUE(golden.ok()) << dump(golden.diagnostics);
  ASSERT_EQ(golden.tree.files.size(), b.tree.files.size());
  for (std::size_t k = 0; k < b.tree.files.size(); ++k) {
    EXPECT_EQ(golden.tree.files[k].path, b.tree.files[k].path);
    EXPECT_EQ(golden.tree.files[k].bytes, b.tree.files[k].bytes) << b.tree.files[k].path;
  }
  const PackVerification v = verifyPack(packsDir() / "golden" / "mini.bifapack");
  ASSERT_TRUE(v.ok()) << dump(v.diagnostics);
  EXPECT_EQ(v.sourceFormat, "bifa-pack/2");
  EXPECT_EQ(v.pack.name, "mini");
  EXPECT_EQ(v.pack.grid.rows.size(), 3u);
  EXPECT_EQ(*v.tree.find("rules.clp"), grids::compileToClips(v.pack.grid).clips);
}

// Migration (docs/style-pack.md): every shipped bifa-style-pack/1 folder,
// and a bifa-pack/1 bundle, verify as bifa-pack/2 with the same grid.
TEST(Pack, LegacyPacksMigrate) {
  for (const char* name : {"yan", "liu", "kai-ref", "kai-samples"}) {
    const PackVerification v = verifyPack(test::stylesDir() / name);
    EXPECT_TRUE(v.ok()) << name << "\n" << dump(v.diagnostics);
    EXPECT_EQ(v.sourceFormat, "bifa-style-pack/1");
    EXPECT_TRUE(hasCode(v.diagnostics, "pack.migrated"));
    const StylePackLoad legacy = loadStylePack(name, test::stylesDir());
    EXPECT_EQ(v.pack.grid.rows, legacy.pack.grid.rows) << name;
    EXPECT_EQ(v.manifest.calligrapher, legacy.pack.master);
    EXPECT_EQ(v.tree.find("samples/samples.json") != nullptr, !legacy.pack.samplesPath.empty()) << name;
  }
  // A folder's licence texts travel with it; other files (BUILD.txt) do not.
  const PackVerification kai = verifyPack(test::stylesDir() / "kai-samples");
  ASSERT_NE(kai.tree.find("ARPHICPL.TXT"), nullptr);
  EXPECT_EQ(*kai.tree.find("LICENSE.md"), test::readText(test::stylesDir() / "kai-samples" / "LICENSE.md"));
  EXPECT_EQ(kai.tree.find("BUILD.txt"), nullptr);
  EXPECT_NE(kai.tree.find("README.md")->find("`ARPHICPL.TXT`: a licence text"), std::string::npos);
  EXPECT_TRUE(isLicenceFile("COPYING") && !isLicenceFile("BUILD.txt") && !isLicenceFile("a/LICENSE"));
  const StylePackLoad yan = loadStylePack("yan", test::stylesDir());
  const PackExport bundle = exportBundle(yan.pack);
  ASSERT_TRUE(bundle.ok());
  TempDir tmp("bundle");
  { std::ofstream(tmp.path / "yan.json", std::ios::binary) << bundle.text; }
  const PackVerification v = verifyPack(tmp.path / "yan.json");
  ASSERT_TRUE(v.ok()) << dump(v.diagnostics);
  EXPECT_EQ(v.sourceFormat, "bifa-pack/1");
  EXPECT_EQ(v.pack.grid.rows, yan.pack.grid.rows);
  // The migrated bundle and the migrated folder are the same pack.
  EXPECT_EQ(*v.tree.find("rules.clp"), *verifyPack(test::stylesDir() / "yan").tree.find("rules.clp"));
  EXPECT_EQ(*v.tree.find("grid.csv"), yan.pack.gridCsv);
}

// A bifa-pack/2 folder loads through loadStylePack (so --style takes it),
// verified first; a zip must be imported.
TEST(Pack, LoadStylePackVerifiesFirst) {
  const StylePackLoad good = loadStylePack(packsDir() / "golden" / "mini.bifapack");
  ASSERT_TRUE(good.ok()) << dump(good.diagnostics);
  EXPECT_EQ(good.pack.name, "mini");
  EXPECT_EQ(good.pack.profilesPath, packsDir() / "golden" / "mini.bifapack" / "profiles.json");
  const StylePackLoad bad = loadStylePack(packsDir() / "hostile" / "calls-system" / "pack");
  EXPECT_FALSE(bad.ok());
  EXPECT_TRUE(hasCode(bad.diagnostics, "rules.forbidden-function"));
  EXPECT_TRUE(hasCode(loadStylePack(packsDir() / "hostile" / "zip-slip" / "pack.zip").diagnostics, "pack.zip-needs-import"));
}

struct HostileCase {
  std::string name;
  fs::path pack;
  std::string code;
};

std::vector<HostileCase> hostileCases() {
  std::vector<HostileCase> out;
  for (const auto& e : fs::directory_iterator(packsDir() / "hostile")) {
    if (!e.is_directory()) continue;
    std::istringstream expect(test::readText(e.path() / "EXPECT"));
    std::string should, verdict, code;
    expect >> should >> verdict >> code;
    EXPECT_EQ(should + " " + verdict, "should fail") << e.path();
    const fs::path zip = e.path() / "pack.zip";
    out.push_back({e.path().filename().string(), fs::exists(zip) ? zip : e.path() / "pack", code});
  }
  std::sort(out.begin(), out.end(), [](const HostileCase& a, const HostileCase& b) { return a.name < b.name; });
  return out;
}

// Every hostile or broken pack is refused with its code, by verify and by
// import, and importing it writes nothing anywhere.
TEST(Pack, HostileFolder) {
  const std::vector<HostileCase> cases = hostileCases();
  EXPECT_GE(cases.size(), 29u);
  TempDir tmp("hostile");
  for (const HostileCase& c : cases) {
    SCOPED_TRACE(c.name);
    const PackVerification v = verifyPack(c.pack);
    EXPECT_FALSE(v.ok());
    EXPECT_TRUE(hasCode(v.diagnostics, c.code)) << dump(v.diagnostics);
    for (const Diagnostic& d : v.diagnostics) EXPECT_FALSE(d.message.empty());
    const PackImport r = importPack(c.pack, tmp.path / "target");
    EXPECT_FALSE(r.ok());
    EXPECT_TRUE(r.directory.empty());
    EXPECT_TRUE(tmp.listing().empty()) << "import wrote something";
  }
  EXPECT_FALSE(fs::exists("/tmp/bifa-pwned"));
  EXPECT_FALSE(fs::exists("/tmp/bifa-evil.txt"));
}

// Cases a checkout cannot hold portably are made here: a symbolic link in a
// pack folder, a non-UTF-8 file name, a FIFO.
TEST(Pack, HostileFolderMadeAtRunTime) {
  TempDir tmp("runtime");
  const fs::path golden = packsDir() / "golden" / "mini.bifapack";
  const auto copy = [&](const std::string& name) {
    fs::copy(golden, tmp.path / name, fs::copy_options::recursive);
    return tmp.path / name;
  };
  const fs::path link = copy("link");
  fs::remove(link / "profiles.json");
  fs::create_symlink("/etc/passwd", link / "profiles.json");
  EXPECT_TRUE(hasCode(verifyPack(link).diagnostics, "pack.symlink"));
  const fs::path dirLink = tmp.path / "dir-link";
  fs::create_directory_symlink(golden, dirLink);
  EXPECT_TRUE(hasCode(verifyPack(dirLink).diagnostics, "pack.symlink"));
  const fs::path name = copy("name");
  { std::ofstream(name / "\xff\xfe.txt") << "x"; }
  EXPECT_TRUE(hasCode(verifyPack(name).diagnostics, "pack.bad-name"));
  const fs::path fifo = copy("fifo");
  ASSERT_EQ(::mkfifo((fifo / "pipe").c_str(), 0600), 0);
  EXPECT_TRUE(hasCode(verifyPack(fifo).diagnostics, "pack.special-file"));
  EXPECT_FALSE(importPack(link, tmp.path / "target").ok());
  EXPECT_FALSE(fs::exists(tmp.path / "target"));
}

TEST(Pack, ImportWritesTheTargetOnly) {
  TempDir tmp("import");
  const PackBuild b = miniBuild();
  ASSERT_TRUE(writePackZip(b.tree, tmp.path / "mini.zip").empty());
  const PackImport r = importPack(tmp.path / "mini.zip", tmp.path / "styles" / "mini");
  EXPECT_FALSE(r.ok()) << "the parent folder does not exist";
  fs::create_directories(tmp.path / "styles");
  const PackImport ok = importPack(tmp.path / "mini.zip", tmp.path / "styles" / "mini");
  ASSERT_TRUE(ok.ok()) << dump(ok.diagnostics);
  EXPECT_EQ(readPackFolder(tmp.path / "styles" / "mini").tree, b.tree);
  EXPECT_EQ(tmp.listing(), (std::vector<std::string>{"mini.zip", "styles", "styles/mini", "styles/mini/README.md",
                                                     "styles/mini/grid.csv", "styles/mini/manifest.json",
                                                     "styles/mini/profiles.json", "styles/mini/rules.clp"}));
  // A legacy pack is imported migrated.
  const PackImport legacy = importPack(packsDir() / "mini-style", tmp.path / "styles" / "mini2");
  ASSERT_TRUE(legacy.ok()) << dump(legacy.diagnostics);
  EXPECT_TRUE(fs::exists(tmp.path / "styles" / "mini2" / "manifest.json"));
}

}  // namespace
}  // namespace bifa::inference
