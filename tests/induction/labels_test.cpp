// The bifa-labels reader: the bad-input folder (tests/data/induction/bad,
// MANIFEST.tsv: should-load / should-fail, the diagnostic, its line and
// byte column) and the writer's round trip.
#include "bifa/induction/labels.h"

#include "bad_manifest.h"
#include "test_files.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <fstream>
#include <sstream>

namespace bifa::induction {
namespace {

const std::filesystem::path kBad = std::filesystem::path(BIFA_TEST_DATA) / "induction" / "bad";

using test::ManifestEntry;

std::vector<ManifestEntry> manifest() { return test::readManifest(kBad / "MANIFEST.tsv"); }

TEST(LabelsBad, EveryFileAsTheManifestSays) {
  const std::vector<ManifestEntry> entries = manifest();
  ASSERT_GE(entries.size(), 20u);
  for (const ManifestEntry& e : entries) {
    SCOPED_TRACE(e.file);
    const LabelSet set = readLabelsFile(kBad / e.file);
    EXPECT_EQ(set.ok(), e.expect == "should-load");
    if (e.code == "-") {
      EXPECT_TRUE(set.diagnostics.empty()) << format(set.diagnostics.front());
      continue;
    }
    const auto d = std::find_if(set.diagnostics.begin(), set.diagnostics.end(),
                                [&](const Diagnostic& x) { return x.code == e.code; });
    ASSERT_NE(d, set.diagnostics.end()) << (set.diagnostics.empty() ? "no diagnostics" : format(set.diagnostics.front()));
    EXPECT_EQ(d->where.file, (kBad / e.file).string());
    if (e.line > 0) {
      EXPECT_EQ(d->where.line, e.line);
    }
    if (e.column > 0) {
      EXPECT_EQ(d->where.column, e.column);
    }
  }
}

TEST(LabelsBad, ContradictionsAreListedNotResolved) {
  const LabelSet set = readLabelsFile(kBad / "contradiction.csv");
  ASSERT_EQ(set.contradictions.size(), 1u);
  EXPECT_EQ(set.contradictions[0].examples, (std::vector<std::size_t>{0, 2}));
  EXPECT_EQ(set.contradictions[0].styles, (std::vector<std::string>{"A1a", "A1b"}));
  EXPECT_EQ(set.examples.size(), 3u);  // both kept: nothing is dropped or chosen
  const auto d = std::find_if(set.diagnostics.begin(), set.diagnostics.end(),
                              [](const Diagnostic& x) { return x.code == "labels.contradiction"; });
  ASSERT_NE(d, set.diagnostics.end());
  EXPECT_NE(d->message.find("lines 2 (A1a), 4 (A1b)"), std::string::npos) << d->message;
}

TEST(LabelsBad, EveryContradictionGroupIsOneErrorListingEveryLine) {
  const LabelSet set = readLabelsFile(kBad / "contradictions-three-ways.csv");
  ASSERT_EQ(set.contradictions.size(), 2u);
  EXPECT_EQ(set.contradictions[0].styles, (std::vector<std::string>{"A1a", "A1b", "A1c"}));
  EXPECT_EQ(set.contradictions[1].styles, (std::vector<std::string>{"A1a", "A1g"}));
  EXPECT_EQ(set.examples.size(), 5u);
  std::vector<std::string> messages;
  for (const Diagnostic& d : set.diagnostics)
    if (d.code == "labels.contradiction") messages.push_back(d.message);
  ASSERT_EQ(messages.size(), 2u);
  EXPECT_NE(messages[0].find("lines 2 (A1a), 3 (A1b), 4 (A1c)"), std::string::npos) << messages[0];
  EXPECT_NE(messages[1].find("lines 5 (A1g), 6 (A1a)"), std::string::npos) << messages[1];
}

TEST(Labels, QuotedFieldsAndCrlfReadAsThePlainFile) {
  const LabelSet plain = readLabelsFile(kBad / "good.csv");
  const LabelSet crlf = readLabelsFile(kBad / "crlf.csv");
  const LabelSet quoted = readLabelsFile(kBad / "quoted.csv");
  ASSERT_TRUE(crlf.ok() && quoted.ok());
  EXPECT_EQ(writeLabels(crlf.examples), writeLabels(plain.examples));
  ASSERT_EQ(quoted.examples.size(), 2u);
  EXPECT_EQ(quoted.examples[1].label, "永,一#1");
  // The writer quotes the comma back, and the reader gives the same label.
  const LabelSet again = readLabels(writeLabels(quoted.examples), "again.csv");
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(again.examples[1].label, "永,一#1");
}

// The project's snapshot form (project::StoredLabel::attributes).
TEST(Labels, AttributesJsonRoundTripsExactly) {
  const LabelSet set = readLabelsFile(kBad / "good.csv");
  ASSERT_TRUE(set.ok());
  engine::SegmentAttributes a = set.examples[0].attributes;
  a.headX = 196.123456789;  // shortest round trip, not a fixed number of digits
  a.head.touches = true;
  a.head.code = engine::SegmentCode::B1;
  a.head.part = engine::Part::Tail;
  const std::string json = attributesJson(a);
  EXPECT_EQ(json.substr(0, 36), R"({"INPUT":"A1","HEADX":196.123456789,)");
  EXPECT_NE(json.find(R"("HEAD":"B1T")"), std::string::npos) << json;
  EXPECT_NE(json.find(R"("NEXT1":"B1")"), std::string::npos) << json;
  engine::SegmentAttributes back;
  std::string error;
  ASSERT_TRUE(attributesFromJson(json, back, error)) << error;
  EXPECT_EQ(attributesJson(back), json);
  EXPECT_EQ(back.headX, a.headX);
  EXPECT_EQ(back.head, a.head);
}

TEST(LabelsBad, AttributesJsonRefusesWhatIsNotASnapshot) {
  const std::string good = attributesJson(readLabelsFile(kBad / "good.csv").examples[0].attributes);
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"", "not JSON"},
      {"[1]", "not a JSON object"},
      {"{", "not JSON"},
      {replaced("\"LENGY\":0,", ""), "no LENGY"},
      {replaced("\"INPUT\":\"A1\"", "\"INPUT\":\"Z9\""), "not a valid INPUT"},
      {replaced("\"HEADX\":100", "\"HEADX\":500"), "not a valid HEADX"},
      {replaced("\"HEADX\":100", "\"HEADX\":\"100\""), "HEADX is not a number"},
      {replaced("\"STRKN\":5", "\"STRKN\":5.5"), "not a valid STRKN"},
      {replaced("\"HEAD\":\"NULL\"", "\"HEAD\":null"), "HEAD is not a string"},
      {replaced("{", "{\"FOO\":1,"), "\"FOO\" is not an attribute"},
  };
  for (const auto& [text, why] : bad) {
    engine::SegmentAttributes a;
    a.headX = 7;
    std::string error;
    EXPECT_FALSE(attributesFromJson(text, a, error)) << text;
    EXPECT_NE(error.find(why), std::string::npos) << text << ": " << error;
    EXPECT_EQ(a.headX, 7);  // untouched on failure
  }
}

TEST(LabelsBad, UnknownColumnNamesTheColumnAndReadsNoRow) {
  const LabelSet set = readLabelsFile(kBad / "unknown-column.csv");
  EXPECT_TRUE(set.examples.empty());
  ASSERT_FALSE(set.diagnostics.empty());
  EXPECT_NE(set.diagnostics.front().message.find("\"FOO\""), std::string::npos);
  EXPECT_EQ(set.diagnostics.front().where.path, "1.FOO");
}

TEST(LabelsBad, BadValueNamesRowAndColumn) {
  const LabelSet set = readLabelsFile(kBad / "bad-number.csv");
  ASSERT_FALSE(set.diagnostics.empty());
  EXPECT_EQ(set.diagnostics.front().where.path, "2.LENGX");
  EXPECT_NE(set.diagnostics.front().message.find("LENGX"), std::string::npos);
}

TEST(LabelsBad, MissingFileIsAnIoError) {
  const LabelSet set = readLabelsFile(kBad / "no-such-file.csv");
  ASSERT_EQ(set.diagnostics.size(), 1u);
  EXPECT_EQ(set.diagnostics[0].code, "labels.io");
}

TEST(Labels, ColumnsInAnyOrderAndNoIdentityReadTheSame) {
  auto withoutIdentity = [](std::vector<Example> v) {
    for (Example& e : v) e.label.clear(), e.stroke = 0;
    return writeLabels(v);
  };
  const LabelSet a = readLabelsFile(kBad / "good.csv");
  const LabelSet b = readLabelsFile(kBad / "any-order.csv");
  const LabelSet c = readLabelsFile(kBad / "no-identity.csv");
  ASSERT_EQ(a.examples.size(), 2u);
  EXPECT_EQ(withoutIdentity(a.examples), withoutIdentity(b.examples));
  EXPECT_EQ(withoutIdentity(a.examples), withoutIdentity(c.examples));
  EXPECT_EQ(c.examples[0].label, "");
}

TEST(Labels, WriteThenReadIsTheSame) {
  const LabelSet a = readLabelsFile(kBad / "good.csv");
  ASSERT_TRUE(a.ok());
  EXPECT_EQ(a.examples[0].label, "永#1");
  EXPECT_EQ(a.examples[0].stroke, 1);
  const std::string text = writeLabels(a.examples);
  const LabelSet b = readLabels(text, "again.csv");
  ASSERT_TRUE(b.ok());
  ASSERT_EQ(b.examples.size(), a.examples.size());
  EXPECT_EQ(writeLabels(b.examples), text);
  EXPECT_EQ(text, test::readBytes(kBad / "good.csv"));  // good.csv is in canonical form
}

// Seeded mutations of a good file (bytes replaced, deleted, or a comma,
// quote or newline inserted): the reader never throws, every example it
// returns has a valid style, and a failure always says where.
TEST(LabelsBad, MutatedFilesAreReadOrRefusedWithALocation) {
  const std::string good = test::readBytes(kBad / "good.csv");
  ASSERT_FALSE(good.empty());
  std::uint64_t state = 12345;
  auto next = [&state] {  // xorshift64: seeded, the same everywhere
    state ^= state << 13, state ^= state >> 7, state ^= state << 17;
    return state;
  };
  constexpr std::array<char, 6> kInserts = {',', '"', '\n', '\r', 'A', '9'};
  int refused = 0;
  for (int round = 0; round < 3000; ++round) {
    std::string text = good;
    for (int k = 0, edits = 1 + int(next() % 4); k < edits && !text.empty(); ++k) {
      const std::size_t at = next() % text.size();
      switch (next() % 3) {
        case 0: text[at] = char(next() % 256); break;
        case 1: text.erase(at, 1 + next() % 3); break;
        default: text.insert(at, 1, kInserts[next() % kInserts.size()]); break;
      }
    }
    LabelSet set;
    ASSERT_NO_THROW(set = readLabels(text, "mutated.csv"));
    for (const Example& e : set.examples) EXPECT_EQ(e.style.size(), 3u) << text;
    if (set.ok()) continue;
    ++refused;
    const auto error = std::find_if(set.diagnostics.begin(), set.diagnostics.end(),
                                    [](const Diagnostic& d) { return d.severity == Severity::Error; });
    ASSERT_NE(error, set.diagnostics.end());
    EXPECT_EQ(error->where.file, "mutated.csv");
  }
  EXPECT_GT(refused, 1000);
}

}  // namespace
}  // namespace bifa::induction
