// Labelling (issue 19): the project's labels as induction's examples and
// back, the codes a segment may take, the same label checks as a CSV, and
// the ask queue over the corpus for a known label set.
#include "session_fixture.h"

#include "bifa/grids/evaluator.h"
#include "bifa/workbench/labelling.h"

#include <gtest/gtest.h>

#include <set>

using namespace bifa;

namespace {

bool hasCode(const Diagnostics& d, std::string_view code) {
  for (const Diagnostic& x : d)
    if (x.code == code) return true;
  return false;
}

engine::SegmentAttributes a1(double lengX) {
  engine::SegmentAttributes a;
  a.input = engine::SegmentCode::A1;
  a.headX = 100;
  a.tailX = 100 + lengX;
  a.lengX = lengX;
  return a;
}

project::StoredLabel stored(const std::string& character, int segment, const engine::SegmentAttributes& a,
                            const std::string& style) {
  induction::Example e{a, style, character + "#" + std::to_string(segment), 1, -1};
  project::StoredLabel l;
  EXPECT_TRUE(workbench::toStoredLabel(e, l));
  return l;
}

}  // namespace

TEST(Labelling, CodesForASegmentAreTheVariantsOfItsInput) {
  const std::vector<std::string> a1codes = workbench::labelCodesFor(engine::SegmentCode::A1);
  ASSERT_FALSE(a1codes.empty());
  for (const std::string& c : a1codes) {
    EXPECT_EQ(c.substr(0, 2), "A1");
    EXPECT_GT(c.size(), 2u);
    EXPECT_TRUE(grids::isStyleCode(c)) << c;
  }
  // Every style code is offered for exactly one INPUT.
  std::size_t total = 0;
  for (int k = 0; k < engine::kSegmentCodeCount; ++k) total += workbench::labelCodesFor(engine::SegmentCode(k)).size();
  std::size_t variants = 0;
  for (const std::string& c : grids::allStyleCodes()) variants += c.size() > 2 ? 1 : 0;
  EXPECT_EQ(total, variants);
}

// A pack's declared codes: A1x (a Liu variant Yan lacks) is offered for A1,
// by its declared INPUT; the list's order is kept.
TEST(Labelling, CodesComeFromThePacksList) {
  const codes::StyleCodeList list({{"A1x", "A1", "wedge head", "", ""}, {"A1a", "A1", "standard", "", ""},
                                   {"B1z", "B1", "thin vertical", "", ""}},
                                  "pack liu-x (codes.csv)");
  EXPECT_EQ(workbench::labelCodesFor(engine::SegmentCode::A1, list), (std::vector<std::string>{"A1x", "A1a"}));
  EXPECT_EQ(workbench::labelCodesFor(engine::SegmentCode::B1, list), (std::vector<std::string>{"B1z"}));
  EXPECT_TRUE(workbench::labelCodesFor(engine::SegmentCode::C1, list).empty());
}

TEST(Labelling, StoredLabelsAndExamplesRoundTrip) {
  std::string character;
  int segment = 0;
  EXPECT_TRUE(workbench::splitSegmentLabel("永#12", character, segment));
  EXPECT_EQ(character, "永");
  EXPECT_EQ(segment, 12);
  for (const char* bad : {"永", "#3", "永#0", "永#x", "永#", "永#3a"}) EXPECT_FALSE(workbench::splitSegmentLabel(bad, character, segment)) << bad;

  engine::SegmentAttributes a = a1(149.25);
  a.head.touches = true;
  a.head.code = engine::SegmentCode::B1;
  a.head.part = engine::Part::Tail;
  a.next1 = engine::SegmentCode::C1;
  const induction::Example e{a, "A1a", "永#3", 2, 7};
  project::StoredLabel l;
  ASSERT_TRUE(workbench::toStoredLabel(e, l, "expert", "2026-12-18T05:30:00Z"));
  EXPECT_EQ(l.character, "永");
  EXPECT_EQ(l.segment, 3);
  EXPECT_EQ(l.stroke, 2);
  EXPECT_EQ(l.labeller, "expert");
  Diagnostics d;
  const std::vector<induction::Example> back = workbench::examplesOf({l}, "p.bifa", d);
  ASSERT_EQ(back.size(), 1u);
  EXPECT_TRUE(d.empty());
  EXPECT_EQ(back[0].label, "永#3");
  EXPECT_EQ(back[0].style, "A1a");
  EXPECT_EQ(back[0].stroke, 2);
  EXPECT_EQ(induction::attributesJson(back[0].attributes), induction::attributesJson(a));
  // An example without a segment cannot be stored.
  EXPECT_FALSE(workbench::toStoredLabel({a, "A1a", "", 0, -1}, l));
  // A snapshot that does not read is left out and named.
  project::StoredLabel broken = l;
  broken.attributes = R"({"INPUT":"A1"})";
  d.clear();
  EXPECT_TRUE(workbench::examplesOf({broken}, "p.bifa", d).empty());
  ASSERT_TRUE(hasCode(d, "labels.bad-snapshot"));
  EXPECT_EQ(d[0].where.path, "永#3");
  EXPECT_EQ(d[0].where.file, "p.bifa");
}

// A project's labels are checked as a bifa-labels file is, under the same
// codes, and each diagnostic names the segment rather than a line.
TEST(Labelling, ProjectLabelsGetTheCsvChecksNamedBySegment) {
  const induction::LabelSet none = workbench::labelSetOf({}, "p.bifa");
  EXPECT_TRUE(hasCode(none.diagnostics, "labels.empty"));
  const induction::LabelSet one = workbench::labelSetOf({stored("永", 1, a1(40), "A1g")}, "p.bifa");
  EXPECT_TRUE(one.ok());
  EXPECT_TRUE(hasCode(one.diagnostics, "labels.one-example"));

  const induction::LabelSet set = workbench::labelSetOf(
      {stored("一", 1, a1(120), "A1a"), stored("二", 1, a1(120), "A1b"), stored("三", 1, a1(40), "B1a"),
       stored("四", 1, a1(60), "Q9z")},
      "p.bifa");
  EXPECT_FALSE(set.ok());
  // Contradictions are listed with their segments, never resolved.
  ASSERT_EQ(set.contradictions.size(), 1u);
  bool contradiction = false, mismatch = false, unknown = false;
  for (const Diagnostic& d : set.diagnostics) {
    EXPECT_EQ(d.where.file, "p.bifa");
    EXPECT_EQ(d.where.line, -1) << format(d);
    if (d.code == "labels.contradiction") {
      contradiction = true;
      EXPECT_NE(d.message.find("一#1 (A1a), 二#1 (A1b)"), std::string::npos) << d.message;
    }
    if (d.code == "labels.style-input-mismatch") {
      mismatch = true;
      EXPECT_EQ(d.where.path, "三#1.STYLE");
    }
    if (d.code == "labels.unknown-style") {
      unknown = true;
      EXPECT_EQ(d.where.path, "四#1.STYLE");
    }
  }
  EXPECT_TRUE(contradiction);
  EXPECT_TRUE(mismatch);
  EXPECT_TRUE(unknown);
  EXPECT_EQ(set.examples.size(), 3u);  // the unknown style is skipped, both contradicting labels kept
}

// The ask queue for a known label set: every TRAIN segment of INPUT A1
// labelled with the Yan grid's style, nothing else. No labelled segment is
// asked, nothing is asked from TEST, no A1 segment is a gap, and the other
// codes' segments are (none of them has a row).
TEST(Labelling, AskQueueForAKnownLabelSet) {
  const workbench::CorpusIndex& index = test::corpusSession().corpus();
  ASSERT_GT(index.size(), 6000u);
  const grids::Grid& yan = test::YanSession::get().pack.grid;
  std::vector<induction::Example> labels;
  for (std::size_t c = 0; c < index.size() && labels.size() < 400; ++c) {
    if (index.character(c).split() != corpus::Split::Train) continue;
    const std::vector<induction::Example> ex = induction::examplesOf(index.analysis(c), index.text(c));
    std::vector<engine::SegmentAttributes> segs;
    for (const auto& e : ex) segs.push_back(e.attributes);
    const std::vector<grids::SegmentMatch> m = grids::evaluate(yan, segs);
    for (std::size_t k = 0; k < ex.size() && labels.size() < 400; ++k)
      if (ex[k].attributes.input == engine::SegmentCode::A1 && m[k].style()) {
        labels.push_back(ex[k]);
        labels.back().style = *m[k].style();
      }
  }
  ASSERT_EQ(labels.size(), 400u);
  std::set<std::string> named;
  for (const auto& e : labels) named.insert(e.label);

  const workbench::AskQueue q = test::corpusSession().askQueue(labels, 20);
  EXPECT_EQ(q.items.size(), 20u);
  EXPECT_EQ(q.labelled, 400u);
  EXPECT_GT(q.rows, 0u);
  EXPECT_GT(q.pool, 60000u);  // about 72,000 TRAIN segments, less the 400
  std::set<std::string> inputs;
  for (const workbench::AskItem& item : q.items) {
    EXPECT_FALSE(named.count(item.label)) << item.label;
    EXPECT_EQ(index.character(item.character).split(), corpus::Split::Train) << item.label;
    EXPECT_EQ(item.label, index.text(item.character) + "#" + std::to_string(item.segment + 1));
    const bool gap = item.reason.find("(a gap)") != std::string::npos;
    EXPECT_EQ(gap, item.attributes.input != engine::SegmentCode::A1) << item.label << ": " << item.reason;
    EXPECT_EQ(item.guess.empty(), gap) << item.label;
    if (!gap) {
      EXPECT_EQ(item.guess.substr(0, 2), "A1");
    }
    inputs.insert(std::string(engine::name(item.attributes.input)));
  }
  // One pick per gap a round: the queue spreads over the unlabelled codes.
  EXPECT_GE(inputs.size(), 10u);
  // The same labels give the same queue.
  const workbench::AskQueue again = test::corpusSession().askQueue(labels, 20);
  ASSERT_EQ(again.items.size(), q.items.size());
  for (std::size_t i = 0; i < q.items.size(); ++i) EXPECT_EQ(again.items[i].label, q.items[i].label);

  // With no labels at all, everything is a gap.
  const workbench::AskQueue empty = test::corpusSession().askQueue({}, 5);
  EXPECT_EQ(empty.items.size(), 5u);
  EXPECT_EQ(empty.rows, 0u);
  for (const workbench::AskItem& item : empty.items) EXPECT_NE(item.reason.find("(a gap)"), std::string::npos) << item.reason;
}
