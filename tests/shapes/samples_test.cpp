#include "bifa/shapes/samples.h"

#include "test_files.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

using namespace bifa;
using namespace bifa::shapes;

namespace {

const std::string kData = std::string(BIFA_TEST_DATA) + "/shapes/transfer/samples";

const Diagnostic* findCode(const Diagnostics& ds, const std::string& code) {
  for (const auto& d : ds)
    if (d.code == code) return &d;
  return nullptr;
}

}  // namespace

TEST(Samples, ReadsADocumentAndScalesItsFrame) {
  const SamplesLoad r = readSamples(kData + "/good/bars.json");
  ASSERT_TRUE(r.ok()) << (r.diagnostics.empty() ? "" : format(r.diagnostics[0]));
  EXPECT_TRUE(r.diagnostics.empty());
  EXPECT_EQ(r.dropped, 0);
  EXPECT_EQ(r.document.source, "hand-made test bars");
  ASSERT_EQ(r.document.samples.size(), 2u);
  EXPECT_EQ(r.document.samples[0].code, "A1");
  EXPECT_EQ(r.document.samples[1].code, "");
  EXPECT_EQ(r.document.samples[1].id, "no code");
  // frame [200, 200] -> the 400 frame: every coordinate doubles.
  const SampleStroke& s = r.document.samples[0].stroke;
  ASSERT_EQ(s.outline.size(), 10u);
  EXPECT_DOUBLE_EQ(s.outline[4].x, 200);
  EXPECT_DOUBLE_EQ(s.outline[4].y, -10);
  EXPECT_DOUBLE_EQ(s.axis[1].x, 190);
}

TEST(Samples, WritesWhatItReads) {
  SamplesDocument doc;
  doc.source = "round trip \"quoted\"";
  doc.samples.push_back({"A1", "first", {{{0, -5}, {100.125, -5}, {100, 5}, {0, 5}}, {{5, 0}, {95, 0.004}}}});
  doc.samples.push_back({"", "", {{{10, 10}, {30, 10}, {30, 20}, {10, 20}}, {{12, 15}, {28, 15}}}});
  const std::string text = writeSamples(doc);
  const SamplesLoad back = parseSamples(text, "round-trip.json");
  ASSERT_TRUE(back.ok()) << text;
  EXPECT_EQ(back.document.source, doc.source);
  ASSERT_EQ(back.document.samples.size(), 2u);
  EXPECT_EQ(back.document.samples[0].code, "A1");
  EXPECT_EQ(back.document.samples[0].id, "first");
  EXPECT_NEAR(back.document.samples[0].stroke.outline[1].x, 100.13, 1e-9);  // rounded to 0.01
  EXPECT_EQ(back.document.samples[0].stroke.axis[1].y, 0.0);
  EXPECT_EQ(back.document.samples[1].stroke.outline, doc.samples[1].stroke.outline);
  EXPECT_EQ(writeSamples(back.document), text);
  // A label that is not UTF-8 is written replaced, not thrown.
  SamplesDocument odd;
  odd.samples.push_back({"A\xff", "", doc.samples[1].stroke});
  std::string oddText;
  EXPECT_NO_THROW(oddText = writeSamples(odd));
  const SamplesLoad oddBack = parseSamples(oddText);
  ASSERT_TRUE(oddBack.ok());
  EXPECT_EQ(oddBack.document.samples.at(0).code, "A\xEF\xBF\xBD");
}

TEST(Samples, ASampleWithAnErrorIsDroppedAndTheOthersKept) {
  const SamplesLoad r = readSamples(kData + "/bad/one-bad-one-good.json");
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.dropped, 1);
  ASSERT_EQ(r.document.samples.size(), 1u);
  const Diagnostic* d = findCode(r.diagnostics, "shapes.degenerate-axis");
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(d->where.path, "/samples/0/axis");
  EXPECT_EQ(d->where.line, 5);
}

// Every file of the bad-input folder with what it must give: whether it
// loads (warnings only) or fails, the diagnostic code, its JSON pointer and
// its line:column (libmypaint's tests/brushes/bad, HOUSE_STYLE).
TEST(Samples, BadInputFolder) {
  std::ifstream list(kData + "/bad/expected.txt");
  ASSERT_TRUE(list) << "missing expected.txt";
  std::string line;
  int n = 0;
  while (std::getline(list, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream row(line);
    std::string file, should, code, path, place;
    row >> file >> should >> code >> path >> place;
    SamplesLoad r;
    EXPECT_NO_THROW(r = readSamples(kData + "/bad/" + file)) << file;
    const Diagnostic* d = findCode(r.diagnostics, code);
    ASSERT_NE(d, nullptr) << file << ": expected " << code << (r.diagnostics.empty() ? "" : ", got " + format(r.diagnostics[0]));
    EXPECT_EQ(should == "fail", !r.ok()) << file;
    if (should == "load") {
      EXPECT_EQ(d->severity, Severity::Warning) << file;
    }
    // Two files hold a good sample beside the bad one (partial success).
    if (should == "fail" && file != "one-bad-one-good.json" && file != "sample-not-object.json") {
      EXPECT_TRUE(r.document.samples.empty()) << file;
    }
    if (path != "-") {
      EXPECT_EQ(d->where.path, path) << file;
    }
    EXPECT_EQ(std::to_string(d->where.line) + ":" + std::to_string(d->where.column), place) << file;
    EXPECT_GE(d->where.offset, 0) << file;
    EXPECT_NE(d->where.file.find(file), std::string::npos) << file;
    ++n;
  }
  EXPECT_GE(n, 18);
}

TEST(Samples, MissingFileAndLimits) {
  const SamplesLoad none = readSamples(kData + "/no-such-file.json");
  EXPECT_EQ(none.diagnostics.at(0).code, "json.io");
  SamplesLimits tight;
  tight.maxSamples = 1;
  EXPECT_EQ(readSamples(kData + "/good/bars.json", tight).diagnostics.at(0).code, "samples.too-many-samples");
  tight = {};
  tight.maxPoints = 5;
  const SamplesLoad fewPoints = readSamples(kData + "/good/bars.json", tight);
  EXPECT_EQ(fewPoints.diagnostics.at(0).code, "samples.too-many-points");
  EXPECT_EQ(fewPoints.dropped, 2);
  tight = {};
  tight.maxBytes = 10;
  EXPECT_EQ(readSamples(kData + "/good/bars.json", tight).diagnostics.at(0).code, "json.too-large");
  EXPECT_EQ(parseSamples("[]").diagnostics.at(0).code, "samples.not-object");
}
