// The rule session (engine/include/bifa/engine/rule_session.h): loading,
// sandbox, per-character classification, firing order, speed.
#include "bifa/engine/clips_contract.h"
#include "bifa/engine/rule_session.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <unistd.h>
#include <vector>

namespace bifa::engine {
namespace {

// A hand-written rule set in the compiler's format (clips_contract.h):
// horizontal A1 by length, verticals B1 by position, a deliberate overlap
// on long horizontals (rows 3 and 4) and nothing for C1.
std::string smallRules() {
  return clipsTemplates() + R"clp(
; row 1: short horizontal
(defrule row-1
  (segment (id ?id) (INPUT A1) (LENGX ?lx&:(< ?lx 100)))
  =>
  (assert (conclusion (segment ?id) (style A1a) (rule "row-1"))))

; row 2: long horizontal
(defrule row-2
  (segment (id ?id) (INPUT A1) (LENGX ?lx&:(>= ?lx 100)))
  =>
  (assert (conclusion (segment ?id) (style A1b) (rule "row-2"))))

; row 3: a vertical in the left half (salience puts it first)
(defrule row-3 (declare (salience 10))
  (segment (id ?id) (INPUT B1) (HEADX ?x&:(< ?x 200)))
  =>
  (assert (conclusion (segment ?id) (style B1a) (rule "row-3"))))

; row 4: any vertical touching something with its head; overlaps row 3
(defrule row-4
  (segment (id ?id) (INPUT B1) (HEAD ~NULL))
  =>
  (assert (conclusion (segment ?id) (style B1b) (rule "row-4"))))

; row 5: a vertical after a horizontal agrees with row 3
(defrule row-5
  (segment (id ?id) (INPUT B1) (BEFORE1 A1) (HEADX ?x&:(< ?x 200)))
  =>
  (assert (conclusion (segment ?id) (style B1a) (rule "row-5"))))
)clp";
}

SegmentAttributes horizontal(double length) {
  SegmentAttributes a;
  a.input = SegmentCode::A1;
  a.headX = 100;
  a.headY = 100;
  a.tailX = 100 + length;
  a.tailY = 100;
  a.lengX = length;
  a.strkn = 3;
  return a;
}

SegmentAttributes vertical(double x, bool touchesHead, bool afterHorizontal) {
  SegmentAttributes a;
  a.input = SegmentCode::B1;
  a.headX = x;
  a.tailX = x;
  a.headY = 50;
  a.tailY = 300;
  a.lengY = 250;
  a.strkn = 3;
  if (touchesHead) {
    a.head.touches = true;
    a.head.code = SegmentCode::A1;
    a.head.part = Part::Body;
    a.head.segment = 0;
  }
  if (afterHorizontal) a.before1 = SegmentCode::A1;
  return a;
}

bool hasCode(const Diagnostics& diags, std::string_view code) {
  for (const Diagnostic& d : diags)
    if (d.code == code) return true;
  return false;
}

std::string allMessages(const Diagnostics& diags) {
  std::string out;
  for (const Diagnostic& d : diags) out += format(d) + "\n";
  return out;
}

TEST(RuleSession, LoadsTheContractAndCountsRules) {
  RuleSession session;
  EXPECT_FALSE(session.isLoaded());
  const Diagnostics diags = session.load(smallRules(), "small.clp");
  EXPECT_FALSE(hasErrors(diags)) << allMessages(diags);
  EXPECT_TRUE(session.isLoaded());
  EXPECT_EQ(session.ruleCount(), 5);
}

TEST(RuleSession, ClassifiesInFiringOrderAndFlagsGapsAndConflicts) {
  RuleSession session;
  ASSERT_FALSE(hasErrors(session.load(smallRules())));
  std::vector<SegmentAttributes> segs = {
      horizontal(50),                 // 0: row-1
      horizontal(150),                // 1: row-2
      vertical(100, true, true),      // 2: row-3 (salience) then row-4, row-5
      vertical(300, false, false),    // 3: nothing
      vertical(100, false, false),    // 4: row-3 only
  };
  segs[3].input = SegmentCode::B1;
  const CharacterConclusions r = session.classify(segs);
  EXPECT_TRUE(r.complete) << allMessages(r.diagnostics);
  ASSERT_EQ(r.segments.size(), 5u);
  EXPECT_EQ(r.segments[0].conclusions, (std::vector<Conclusion>{{"A1a", "row-1"}}));
  EXPECT_EQ(r.segments[0].outcome, Outcome::Single);
  EXPECT_EQ(r.segments[1].conclusions, (std::vector<Conclusion>{{"A1b", "row-2"}}));
  ASSERT_EQ(r.segments[2].conclusions.size(), 3u);
  EXPECT_EQ(r.segments[2].conclusions[0], (Conclusion{"B1a", "row-3"}));  // salience 10 fires first
  EXPECT_EQ(r.segments[2].outcome, Outcome::Conflicting);
  EXPECT_TRUE(r.segments[3].conclusions.empty());
  EXPECT_EQ(r.segments[3].outcome, Outcome::NoStyle);
  EXPECT_EQ(r.segments[4].outcome, Outcome::Single);
  EXPECT_EQ(r.firings, 6);
  EXPECT_TRUE(hasCode(r.diagnostics, "rules.no-style"));
  EXPECT_TRUE(hasCode(r.diagnostics, "rules.several-styles"));
  for (const Diagnostic& d : r.diagnostics)
    if (d.code == "rules.no-style") {
      EXPECT_EQ(d.where.path, "segments[3]");
    }
}

TEST(RuleSession, AgreeingRulesAreReportedSeparately) {
  RuleSession session;
  ASSERT_FALSE(hasErrors(session.load(smallRules())));
  const std::vector<SegmentAttributes> segs = {vertical(100, false, true)};  // row-3 + row-5
  const CharacterConclusions r = session.classify(segs);
  ASSERT_EQ(r.segments[0].conclusions.size(), 2u);
  EXPECT_EQ(r.segments[0].outcome, Outcome::Agreeing);
  EXPECT_TRUE(hasCode(r.diagnostics, "rules.several-rules"));
}

TEST(RuleSession, EachCharacterStartsFromAClearFactList) {
  RuleSession session;
  ASSERT_FALSE(hasErrors(session.load(smallRules())));
  const std::vector<SegmentAttributes> a = {horizontal(50), horizontal(150)};
  const std::vector<SegmentAttributes> b = {horizontal(150)};
  const CharacterConclusions first = session.classify(a);
  const CharacterConclusions second = session.classify(b);
  ASSERT_EQ(second.segments.size(), 1u);
  EXPECT_EQ(second.segments[0].conclusions, (std::vector<Conclusion>{{"A1b", "row-2"}}));
  EXPECT_EQ(second.firings, 1);
  const CharacterConclusions again = session.classify(a);  // deterministic
  EXPECT_EQ(again.segments[0].conclusions, first.segments[0].conclusions);
  EXPECT_EQ(again.segments[1].conclusions, first.segments[1].conclusions);
}

TEST(RuleSession, SyntaxErrorsCarryClipsMessageAndLocation) {
  RuleSession session;
  const std::string text = clipsTemplates() +
                           "\n(defrule broken\n  (segment (id ?id) (NOPE 1))\n  =>\n"
                           "  (assert (conclusion (segment ?id) (style X) (rule \"r\"))))\n";
  const Diagnostics diags = session.load(text, "broken.clp");
  ASSERT_TRUE(hasErrors(diags));
  const Diagnostic& d = diags.front();
  EXPECT_EQ(d.code, "rules.syntax");
  EXPECT_EQ(d.where.file, "broken.clp");
  EXPECT_EQ(d.where.path, "defrule broken");
  const auto templateLines = std::count(text.begin(), text.end(), '\n') - 5;
  EXPECT_EQ(d.where.line, int(templateLines) + 2);  // after the templates and a blank line
  EXPECT_NE(d.message.find("NOPE"), std::string::npos) << d.message;
  // Transactional: nothing of the failed text stays.
  EXPECT_FALSE(session.isLoaded());
  EXPECT_EQ(session.ruleCount(), 0);
}

TEST(RuleSession, FailedLoadLeavesThePreviousRuleSetIntact) {
  RuleSession session;
  ASSERT_FALSE(hasErrors(session.load(smallRules())));
  const Diagnostics diags = session.load(
      "(defrule extra (segment (id ?id)) => (assert (conclusion (segment ?id) (style Z) (rule \"x\"))))\n"
      "(defrule bad (segment (id ?id)) => (undefined-function-xyz))\n");
  EXPECT_TRUE(hasErrors(diags));
  EXPECT_TRUE(session.isLoaded());
  EXPECT_EQ(session.ruleCount(), 5);  // neither `extra` nor `bad`
  const std::vector<SegmentAttributes> segs = {horizontal(50)};
  EXPECT_EQ(session.classify(segs).segments[0].conclusions.size(), 1u);
}

TEST(RuleSession, StructuralErrors) {
  RuleSession session;
  Diagnostics d = session.load(clipsTemplates() + "(defrule open (segment (id ?id)) =>");
  EXPECT_TRUE(hasCode(d, "rules.unbalanced"));
  d = session.load(clipsTemplates() + "stray words\n");
  EXPECT_TRUE(hasCode(d, "rules.stray-text"));
  d = session.load(clipsTemplates() + "(defclass C (is-a USER))\n");
  EXPECT_TRUE(hasCode(d, "rules.not-a-construct"));
  d = session.load("(defrule lonely (initial-fact) => )\n");
  EXPECT_TRUE(hasCode(d, "rules.missing-template"));
  EXPECT_FALSE(session.isLoaded());
  // Parentheses inside strings and comments do not count.
  d = session.load(clipsTemplates() +
                   "; a comment with ( unbalanced\n"
                   "(defrule paren (segment (id ?id)) => "
                   "(assert (conclusion (segment ?id) (style P) (rule \"a (b\"))))\n");
  EXPECT_FALSE(hasErrors(d)) << allMessages(d);
}

TEST(RuleSession, ClassifyBeforeLoadIsAnError) {
  RuleSession session;
  const std::vector<SegmentAttributes> segs = {horizontal(50)};
  const CharacterConclusions r = session.classify(segs);
  EXPECT_FALSE(r.complete);
  EXPECT_TRUE(hasCode(r.diagnostics, "rules.not-loaded"));
}

TEST(RuleSession, NothingIsPrintedAndPrintoutBecomesInfo) {
  RuleSession session;
  testing::internal::CaptureStdout();
  testing::internal::CaptureStderr();
  const Diagnostics load = session.load(
      clipsTemplates() +
      "(defrule talk (segment (id ?id)) => (printout t \"hello \" ?id crlf)"
      " (printout werror \"bad\" crlf) (printout nowhere \"x\"))\n"
      "(defrule broken (segment (id ?id) => )\n");
  const std::string out = testing::internal::GetCapturedStdout();
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_TRUE(out.empty()) << out;
  EXPECT_TRUE(err.empty()) << err;
  EXPECT_TRUE(hasErrors(load));

  ASSERT_FALSE(hasErrors(session.load(
      clipsTemplates() +
      "(defrule talk (segment (id ?id)) => (printout t \"hello \" ?id crlf))\n")));
  testing::internal::CaptureStdout();
  const std::vector<SegmentAttributes> segs = {horizontal(50)};
  const CharacterConclusions r = session.classify(segs);
  EXPECT_TRUE(testing::internal::GetCapturedStdout().empty());
  ASSERT_TRUE(hasCode(r.diagnostics, "rules.output"));
  for (const Diagnostic& d : r.diagnostics)
    if (d.code == "rules.output") {
      EXPECT_EQ(d.message, "hello 0");
    }
}

TEST(RuleSession, ReadingStdinDoesNotBlock) {
  RuleSession session;
  // read/readline are sandboxed; format and printout to t are not, and the
  // router claims stdin so nothing could block on it either way.
  const Diagnostics d = session.load(
      clipsTemplates() + "(defrule ask (segment (id ?id)) => (bind ?x (readline)))\n");
  EXPECT_TRUE(hasErrors(d));
}

// Every sandboxed function is really gone: a rule calling it does not load.
TEST(RuleSession, SandboxedFunctionsCannotBeCalledFromRules) {
  RuleSession session;
  ASSERT_FALSE(hasErrors(session.load(clipsTemplates())));
  for (std::string_view f : sandboxedFunctions()) {
    const std::string rule = "(defrule call-it (segment (id ?id)) => (" + std::string(f) + "))";
    const Diagnostics d = session.load(rule);
    EXPECT_TRUE(hasErrors(d)) << f;
    EXPECT_EQ(session.ruleCount(), 0) << f;
  }
}

TEST(RuleSession, RulesCannotTouchFilesOrEndTheHost) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("bifa-sandbox-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string victim = (dir / "victim.txt").string();
  const std::string created = (dir / "created.txt").string();
  { std::FILE* f = std::fopen(victim.c_str(), "w"); std::fputs("keep", f); std::fclose(f); }

  RuleSession session;
  const std::vector<std::string> attacks = {
      "(system \"touch " + created + "\")",
      "(exit)",
      "(open \"" + created + "\" out \"w\")",
      "(remove \"" + victim + "\")",
      "(rename \"" + victim + "\" \"" + created + "\")",
      "(save \"" + created + "\")",
      "(bsave \"" + created + "\")",
      "(save-facts \"" + created + "\")",
      "(dribble-on \"" + created + "\")",
      "(constructs-to-c \"" + created + "\" 1)",
      "(load \"" + victim + "\")",
      "(batch \"" + victim + "\")",
  };
  for (const std::string& call : attacks) {
    const Diagnostics d = session.load(clipsTemplates() +
                                       "(defrule attack (segment (id ?id)) => " + call + ")\n");
    EXPECT_TRUE(hasErrors(d)) << call;
  }
  // Indirect calls (issue 15): eval and funcall are undefined too, so a
  // rule that would reach system or exit through them does not load.
  for (const std::string& call : {"(eval \"(system \\\"touch " + created + "\\\")\")",
                                  "(funcall system \"touch " + created + "\")", std::string("(funcall exit)"),
                                  std::string("(eval \"(exit)\")")}) {
    const Diagnostics d = session.load(clipsTemplates() + "(defrule indirect (segment (id ?id)) => " + call + ")\n");
    EXPECT_TRUE(hasErrors(d)) << call;
  }
  EXPECT_FALSE(session.isLoaded());
  EXPECT_FALSE(fs::exists(created));
  EXPECT_TRUE(fs::exists(victim));
  fs::remove_all(dir);
  SUCCEED() << "the host survived";
}

TEST(RuleSession, LoopingRulesHitTheFiringLimit) {
  RuleSessionOptions options;
  options.maxFiringsPerCharacter = 500;
  RuleSession session(options);
  ASSERT_FALSE(hasErrors(session.load(
      clipsTemplates() +
      "(deftemplate tick (slot n))\n"
      "(defrule start (segment (id ?id)) => (assert (tick (n 0))))\n"
      "(defrule loop ?t <- (tick (n ?n)) => (retract ?t) (assert (tick (n (+ ?n 1)))))\n")));
  const std::vector<SegmentAttributes> segs = {horizontal(50)};
  const CharacterConclusions r = session.classify(segs);
  EXPECT_FALSE(r.complete);
  EXPECT_EQ(r.firings, 500);
  EXPECT_TRUE(hasCode(r.diagnostics, "rules.run-limit"));
}

TEST(RuleSession, ConclusionForAMissingSegmentIsReported) {
  RuleSession session;
  ASSERT_FALSE(hasErrors(session.load(
      clipsTemplates() +
      "(defrule off (segment (id ?id)) => (assert (conclusion (segment 99) (style A1a) (rule \"off\"))))\n")));
  const std::vector<SegmentAttributes> segs = {horizontal(50)};
  EXPECT_TRUE(hasCode(session.classify(segs).diagnostics, "rules.unknown-segment"));
}

TEST(RuleSession, SessionsAreIndependentAndMovable) {
  RuleSession a;
  RuleSession b;
  ASSERT_FALSE(hasErrors(a.load(smallRules())));
  ASSERT_FALSE(hasErrors(b.load(clipsTemplates() +
                                "(defrule only (segment (id ?id)) => "
                                "(assert (conclusion (segment ?id) (style Q) (rule \"only\"))))\n")));
  const std::vector<SegmentAttributes> segs = {horizontal(50)};
  EXPECT_EQ(a.classify(segs).segments[0].conclusions.front().style, "A1a");
  EXPECT_EQ(b.classify(segs).segments[0].conclusions.front().style, "Q");

  RuleSession moved = std::move(a);
  EXPECT_EQ(moved.classify(segs).segments[0].conclusions.front().style, "A1a");
  EXPECT_FALSE(a.isLoaded());  // NOLINT(bugprone-use-after-move): documented state
  EXPECT_TRUE(hasCode(a.classify(segs).diagnostics, "rules.no-environment"));
  a = std::move(b);
  EXPECT_EQ(a.classify(segs).segments[0].conclusions.front().style, "Q");
  // Printing still reaches the right session after the moves.
  testing::internal::CaptureStdout();
  EXPECT_TRUE(hasErrors(moved.load("(defrule x")));
  EXPECT_TRUE(testing::internal::GetCapturedStdout().empty());
}

// The direct fact path must build exactly what parsing clipsFact() builds:
// every slot's CLIPS type and value, reported back by one probe rule per slot.
TEST(RuleSession, DirectFactsMatchTextFacts) {
  std::string text = clipsTemplates();
  std::vector<std::string> slots = {"id"};
  for (const AttributeSpec& spec : kAttributeSchema) slots.emplace_back(spec.name);
  for (const std::string& slot : slots)
    text += "(defrule probe-" + slot + " ?f <- (segment (id ?id)) => (bind ?v (fact-slot-value ?f " +
            slot + ")) (assert (conclusion"
            " (segment ?id) (style (sym-cat " + slot + " \"=\" (type ?v) \":\" ?v)) (rule \"probe-" + slot +
            "\"))))\n";
  // Literal constants only match the same type: 100 is an INTEGER, 12.5 a FLOAT.
  text += "(defrule int-literal (segment (id ?id) (HEADX 100)) => (assert (conclusion (segment ?id)"
          " (style INT) (rule \"int-literal\"))))\n"
          "(defrule float-literal (segment (id ?id) (HEADY 12.5)) => (assert (conclusion (segment ?id)"
          " (style FLT) (rule \"float-literal\"))))\n";
  RuleSession direct;
  RuleSessionOptions reference;
  reference.assertFromText = true;
  RuleSession parsed(reference);
  const Diagnostics loaded = direct.load(text);
  ASSERT_FALSE(hasErrors(loaded)) << allMessages(loaded);
  ASSERT_FALSE(hasErrors(parsed.load(text)));

  std::vector<SegmentAttributes> segs;
  const double numbers[] = {0, 100, 12.5, 0.1, 399.99999999999994, 1e-7, 250, 1.0 / 3};
  for (int k = 0; k < 24; ++k) {
    SegmentAttributes a = vertical(numbers[k % 8], k % 3 == 0, k % 2 == 0);
    a.input = SegmentCode(k % kSegmentCodeCount);
    a.headY = numbers[(k + 2) % 8];
    a.tailY = numbers[(k + 5) % 8];
    a.lengX = numbers[(k + 1) % 8];
    a.nth = k + 1;
    a.strkn = 24;
    if (k % 4 == 1) a.tail = Touch{true, SegmentCode::D1, Part::Tail, 2};
    if (k % 5 == 2) a.next2 = SegmentCode::H1;
    segs.push_back(a);
  }
  const CharacterConclusions a = direct.classify(segs);
  const CharacterConclusions b = parsed.classify(segs);
  ASSERT_TRUE(a.complete && b.complete) << allMessages(a.diagnostics) << allMessages(b.diagnostics);
  ASSERT_EQ(a.segments.size(), b.segments.size());
  int compared = 0;
  for (std::size_t i = 0; i < a.segments.size(); ++i) {
    EXPECT_EQ(a.segments[i].conclusions, b.segments[i].conclusions) << "segment " << i;
    compared += int(a.segments[i].conclusions.size());
  }
  EXPECT_GE(compared, int(segs.size() * slots.size()));
  EXPECT_EQ(a.segments[1].conclusions.back().style, "INT");  // HEADX 100 came in as INTEGER
}

// A synthetic grid of the expected size: per INPUT code, rules on LENGX bands
// and HEADX halves, like a compiled repertory grid. Asserts the conclusions
// (one rule per segment); the time is only printed, since tests never assert
// on time (the measured figure lives in `bifa-bench infer`).
TEST(RuleSession, ManyRulesManyCharacters) {
  std::string text = clipsTemplates();
  int rules = 0;
  for (int c = 0; c < kSegmentCodeCount; ++c) {
    for (int band = 0; band < 6; ++band) {
      for (int half = 0; half < 2; ++half) {
        std::string id = "r";  // appended, not "r" + ...: GCC 12 warns falsely (-Wrestrict)
        id += std::to_string(++rules);
        text += "(defrule " + id + " (segment (id ?id) (INPUT " +
                std::string(name(SegmentCode(c))) + ") (LENGX ?l&:(>= ?l " +
                std::to_string(band * 50) + ")&:(< ?l " + std::to_string(band * 50 + 50) +
                ")) (HEADX ?x&:(" + (half == 0 ? "<" : ">=") + " ?x 200)) (HEAD ~NULL|NULL))"
                " => (assert (conclusion (segment ?id) (style S" + id + ") (rule \"" + id +
                "\"))))\n";
      }
    }
  }
  RuleSession session;
  ASSERT_FALSE(hasErrors(session.load(text)));
  ASSERT_EQ(session.ruleCount(), rules);

  // 15 segments per character, varied codes and positions.
  std::vector<std::vector<SegmentAttributes>> characters(64);
  for (std::size_t k = 0; k < characters.size(); ++k) {
    for (int s = 0; s < 15; ++s) {
      SegmentAttributes a = horizontal(double((k * 37 + std::size_t(s) * 53) % 300));
      a.input = SegmentCode((k + std::size_t(s)) % kSegmentCodeCount);
      a.headX = double((k * 11 + std::size_t(s) * 97) % 400);
      a.nth = s + 1;
      a.strkn = 15;
      characters[k].push_back(a);
    }
  }
  const int total = 3000;
  long conclusions = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < total; ++i) {
    const CharacterConclusions r = session.classify(characters[std::size_t(i) % characters.size()]);
    for (const SegmentConclusions& s : r.segments) conclusions += long(s.conclusions.size());
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double perSecond = total / seconds;
  EXPECT_EQ(conclusions, long(total) * 15);  // the bands tile the domain: one rule per segment
  std::cout << "[ speed    ] " << total << " characters x 15 segments, " << rules
            << " rules: " << perSecond << " characters/s\n";
  RecordProperty("characters_per_second", std::to_string(perSecond));
}

}  // namespace
}  // namespace bifa::engine
