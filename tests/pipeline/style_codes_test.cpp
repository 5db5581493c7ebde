// A pack that declares its own style codes (issue 19): the Liu-like test
// pack tests/data/packs/liu-x (its generate.py) concludes A1x, a code seed
// Figure 4.5 lacks. It loads, validates, compiles, infers and renders; the
// shipped packs, which declare no code Yan lacks, load as before.
#include "test_support.h"
#include "test_files.h"

#include "bifa/brush/profile.h"
#include "bifa/grids/style_codes_csv.h"
#include "bifa/inference/pack.h"
#include "bifa/validation/validate.h"

#include <algorithm>

namespace bifa::pipeline::test {
namespace {

std::filesystem::path liuX() { return std::filesystem::path(BIFA_TEST_DATA) / "packs" / "liu-x"; }

bool hasCode(const Diagnostics& ds, const std::string& code) {
  return std::any_of(ds.begin(), ds.end(), [&](const Diagnostic& d) { return d.code == code; });
}

std::string dump(const Diagnostics& ds) {
  std::string out;
  for (const Diagnostic& d : ds) out += format(d) + "\n";
  return out;
}

// A long free horizontal in a character of 15 strokes: the row the test
// pack moved from A1a to A1x (STRKN >= 15, LENGX >= 150, HEAD and TAIL NULL).
engine::CharacterTraces longHorizontalAmongDots() {
  engine::CharacterTraces t;
  t.id = "fifteen";
  t.strokes.push_back({{{60, 100}, {200, 98}, {340, 96}}, {}, {}, {}});
  for (int k = 0; k < 14; ++k) {
    const double x = 70 + 40 * (k % 7), y = 220 + 80 * (k / 7);
    t.strokes.push_back({{{x, y}, {x + 8, y + 10}, {x + 14, y + 18}}, {}, {}, {}});
  }
  return t;
}

TEST(StyleCodes, LiuLikePackLoadsValidatesCompilesInfersAndRenders) {
  // Loads: its grid is read against its own list.
  const inference::StylePackLoad load = inference::loadStylePack(liuX());
  ASSERT_TRUE(load.ok()) << dump(load.diagnostics);
  EXPECT_TRUE(load.pack.declaresCodes());
  EXPECT_TRUE(load.pack.codes.contains("A1x"));
  EXPECT_EQ(load.pack.codes.size(), 59u);
  EXPECT_EQ(load.pack.codesPath, liuX() / "codes.csv");
  EXPECT_NE(load.pack.codes.source().find("pack liu-x"), std::string::npos);
  // Validates: Yan's grid with one conclusion renamed is as clean as Yan's.
  const validation::ValidationReport report = validation::validateGrid(load.pack.grid);
  EXPECT_EQ(report.count(Severity::Error), 0u);
  // Compiles against its list, and not against Figure 4.5's.
  EXPECT_TRUE(grids::compileToClips(load.pack.grid, inference::compileOptionsFor(load.pack)).ok());
  EXPECT_TRUE(hasCode(grids::compileToClips(load.pack.grid).diagnostics, "compile.unknown-style"));

  // Infers and renders: the long free horizontal is A1x, drawn with A1x's own profile.
  StyleLoad style = loadStyle(liuX().string(), stylesDir());
  ASSERT_TRUE(style.style) << dump(style.diagnostics);
  EXPECT_FALSE(hasCode(style.diagnostics, "profile.unknown-code")) << dump(style.diagnostics);
  PipelineBuild build = Pipeline::create(std::move(*style.style), shippedAnalyzer());
  ASSERT_TRUE(build.pipeline && build.pipeline->hasRules()) << dump(build.diagnostics);
  const StyledCharacter s = build.pipeline->style(longHorizontalAmongDots());
  ASSERT_FALSE(s.segments.empty());
  EXPECT_EQ(s.segments[0].type, "A1");
  EXPECT_EQ(s.segments[0].style, "A1x");
  EXPECT_EQ(s.segments[0].rule, "r4");
  const Rendered r = renderStyled(s, build.pipeline->styleInfo().profiles, 200);
  EXPECT_FALSE(hasErrors(r.diagnostics));
  EXPECT_FALSE(hasCode(r.diagnostics, "profile.style-fallback")) << dump(r.diagnostics);
  EXPECT_NE(r.svg.find("data-style=\"A1x\""), std::string::npos);
  long ink = 0;
  for (auto v : r.image.pixels) ink += v > 127;
  EXPECT_GT(ink, 500);
}

TEST(StyleCodes, LiuLikePackExportsAndVerifies) {
  const inference::StylePackLoad load = inference::loadStylePack(liuX());
  ASSERT_TRUE(load.ok()) << dump(load.diagnostics);
  const inference::PackBuild built = inference::buildPack(load.pack);
  ASSERT_TRUE(built.ok()) << dump(built.diagnostics);
  // codes.csv travels in the manifest with its checksum.
  const auto listed = std::find_if(built.manifest.files.begin(), built.manifest.files.end(),
                                   [](const inference::ManifestFile& f) { return f.path == "codes.csv"; });
  ASSERT_NE(listed, built.manifest.files.end());
  EXPECT_EQ(listed->size, load.pack.codesCsv.size());
  EXPECT_EQ(*built.tree.find("codes.csv"), load.pack.codesCsv);
  const inference::PackVerification v = inference::verifyPackTree(built.tree, "liu-x.bifapack");
  ASSERT_TRUE(v.ok()) << dump(v.diagnostics);
  EXPECT_TRUE(v.pack.codes.contains("A1x"));
  EXPECT_EQ(v.pack.codesCsv, load.pack.codesCsv);

  // Verify: a concluded code the list lacks is refused, naming the list ...
  inference::RulePack lacking = load.pack;
  lacking.codesCsv = bifa::test::readBytes(stylesDir() / "yan" / "codes.csv");
  lacking.codes = codes::StyleCodeList::figure45();
  inference::PackBuild noA1x = inference::buildPack(lacking);
  EXPECT_FALSE(noA1x.ok());
  EXPECT_TRUE(hasCode(noA1x.diagnostics, "compile.unknown-style")) << dump(noA1x.diagnostics);
  inference::PackTree tampered = built.tree;
  tampered.put("codes.csv", lacking.codesCsv);
  // (re-sealed, so the checksums pass and the grid is what refuses it)
  inference::Manifest m = built.manifest;
  for (inference::ManifestFile& f : m.files)
    if (f.path == "codes.csv") f = {f.path, inference::sha256Hex(lacking.codesCsv), lacking.codesCsv.size()};
  tampered.put("manifest.json", inference::manifestJson(m));
  const inference::PackVerification refused = inference::verifyPackTree(tampered, "tampered");
  EXPECT_FALSE(refused.ok());
  ASSERT_TRUE(hasCode(refused.diagnostics, "grid.unknown-style")) << dump(refused.diagnostics);
  for (const Diagnostic& d : refused.diagnostics)
    if (d.code == "grid.unknown-style") {
      EXPECT_NE(d.message.find("'A1x' is not a style code of pack liu-x"), std::string::npos) << d.message;
    }
  // ... and so is a declared, concluded code without a profile.
  inference::PackBuild noProfile = inference::buildPack(load.pack, bifa::test::readBytes(stylesDir() / "yan" / "profiles.json"), "");
  ASSERT_TRUE(noProfile.ok()) << dump(noProfile.diagnostics);
  const inference::PackVerification missing = inference::verifyPackTree(noProfile.tree, "no-profile");
  EXPECT_TRUE(hasCode(missing.diagnostics, "pack.missing-profile")) << dump(missing.diagnostics);
}

TEST(StyleCodes, ShippedPacksLoadUnchanged) {
  for (const char* name : {"yan", "liu", "kai-ref", "kai-samples"}) {
    const inference::StylePackLoad load = inference::loadStylePack(name, stylesDir());
    ASSERT_TRUE(load.ok()) << name << "\n" << dump(load.diagnostics);
    // Yan ships Figure 4.5 as its codes.csv; the others declare none and get the same list.
    EXPECT_EQ(load.pack.declaresCodes(), std::string(name) == "yan") << name;
    EXPECT_TRUE(load.pack.codes.isFigure45()) << name;
    EXPECT_EQ(load.pack.grid.rows.size(), 87u) << name;
    StyleLoad style = loadStyle(name, stylesDir());
    ASSERT_TRUE(style.style) << name << "\n" << dump(style.diagnostics);
    EXPECT_FALSE(hasCode(style.diagnostics, "profile.unknown-code")) << name;
  }
}

}  // namespace
}  // namespace bifa::pipeline::test
