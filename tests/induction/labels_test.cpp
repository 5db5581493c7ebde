// The bifa-labels reader: the bad-input folder (tests/data/induction/bad,
// MANIFEST.tsv: should-load / should-fail, the diagnostic, its line and
// byte column) and the writer's round trip.
#include "bifa/induction/labels.h"

#include "test_files.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <fstream>
#include <sstream>

namespace bifa::induction {
namespace {

const std::filesystem::path kBad = std::filesystem::path(BIFA_TEST_DATA) / "induction" / "bad";

struct ManifestEntry {
  std::string file, expect, code;
  int line = 0, column = 0;
};

std::vector<ManifestEntry> manifest() {
  std::vector<ManifestEntry> out;
  std::ifstream in(kBad / "MANIFEST.tsv");
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    ManifestEntry e;
    std::string l, c;
    std::getline(fields, e.file, '\t');
    std::getline(fields, e.expect, '\t');
    std::getline(fields, e.code, '\t');
    std::getline(fields, l, '\t');
    std::getline(fields, c, '\t');
    e.line = std::stoi(l), e.column = std::stoi(c);
    out.push_back(e);
  }
  return out;
}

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
