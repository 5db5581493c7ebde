// Condition language: table-driven parse cases (every Appendix form), error
// cases with code and offset, and holds() semantics.
#include "bifa/grids/condition.h"

#include <gtest/gtest.h>

using bifa::engine::Attr;
using bifa::grids::parseCondition;
using bifa::grids::toText;

namespace {

struct GoodCase {
  Attr column;
  const char* text;
  const char* canonical;  // toText of the parse
  int alternatives;
};

// Every form that occurs in the Appendix grid (see styles/yan/GRID_NOTES.md).
const GoodCase kGood[] = {
    {Attr::LENGX, "", "", 0},
    {Attr::LENGX, "-", "", 0},
    {Attr::LENGX, "  -  ", "", 0},
    {Attr::LENGX, ">=100 <150", ">=100 <150", 1},
    {Attr::STRKN, ">15", ">15", 1},
    {Attr::LENGY, "<=80", "<=80", 1},
    {Attr::NTH, "=1", "=1", 1},
    {Attr::NTH, "=STRKN", "=STRKN", 1},
    {Attr::NTH, "!=STRKN", "!=STRKN", 1},
    {Attr::NTH, "!=1 !=STRKN", "!=1 !=STRKN", 1},
    {Attr::HEADX, ">=250 or <150", ">=250 or <150", 2},
    {Attr::HEADX, ">= 250", ">=250", 1},
    {Attr::HEADX, ">=100<150", ">=100 <150", 1},
    {Attr::LENGX, "<12.5", "<12.5", 1},
    {Attr::TAIL, "B1B or B1T or C1H", "B1B or B1T or C1H", 3},
    {Attr::BEFORE1, "C1 or C2", "C1 or C2", 2},
    {Attr::HEAD, "!A1T", "!A1T", 1},
    {Attr::HEAD, "!NULL", "!NULL", 1},
    {Attr::BEFORE1, "!C1", "!C1", 1},
    {Attr::BEFORE1, "!C1 !C2", "!C1 !C2", 1},
    {Attr::HEAD, "!NULL !A1T", "!NULL !A1T", 1},
    {Attr::HEAD, "NULL", "NULL", 1},
    {Attr::TAIL, "NULL or E1B", "NULL or E1B", 2},
    {Attr::HEAD, "B1", "B1", 1},
    {Attr::NEXT2, "NULL", "NULL", 1},
    {Attr::INPUT, "A1", "A1", 1},
    {Attr::INPUT, "\tB1 ", "B1", 1},
    {Attr::STRKN, "<=64", "<=64", 1},
    {Attr::LENGX, "=0", "=0", 1},
};

TEST(ConditionParse, AppendixForms) {
  for (const GoodCase& c : kGood) {
    SCOPED_TRACE(c.text);
    const auto p = parseCondition(c.text, c.column);
    ASSERT_TRUE(p.ok()) << (p.diagnostics.empty() ? "" : p.diagnostics[0].message);
    EXPECT_TRUE(p.diagnostics.empty());
    EXPECT_EQ(toText(p.condition), c.canonical);
    EXPECT_EQ(int(p.condition.alternatives.size()), c.alternatives);
    // The canonical text parses to the same condition (up to offsets).
    const auto again = parseCondition(toText(p.condition), c.column);
    ASSERT_TRUE(again.ok());
    EXPECT_EQ(toText(again.condition), c.canonical);
  }
}

TEST(ConditionParse, StructureOfRelationalAndTouch) {
  auto p = parseCondition("!=1 !=STRKN", Attr::NTH);
  ASSERT_TRUE(p.ok());
  ASSERT_EQ(p.condition.alternatives[0].atoms.size(), 2u);
  const auto& a0 = std::get<bifa::grids::Comparison>(p.condition.alternatives[0].atoms[0].term);
  const auto& a1 = std::get<bifa::grids::Comparison>(p.condition.alternatives[0].atoms[1].term);
  EXPECT_EQ(a0.op, bifa::grids::CompareOp::NotEqual);
  EXPECT_FALSE(a0.attribute.has_value());
  EXPECT_EQ(a0.number, 1);
  ASSERT_TRUE(a1.attribute.has_value());
  EXPECT_EQ(*a1.attribute, Attr::STRKN);
  EXPECT_EQ(p.condition.alternatives[0].atoms[1].offset, 4);
  EXPECT_EQ(p.condition.alternatives[0].atoms[1].length, 7);

  p = parseCondition("B1T", Attr::HEAD);
  ASSERT_TRUE(p.ok());
  const auto& t = std::get<bifa::grids::SymbolTerm>(p.condition.alternatives[0].atoms[0].term);
  EXPECT_EQ(t.code, bifa::engine::SegmentCode::B1);
  ASSERT_TRUE(t.part.has_value());
  EXPECT_EQ(*t.part, bifa::engine::Part::Tail);
  EXPECT_FALSE(t.negated);
}

struct BadCase {
  Attr column;
  const char* text;
  const char* code;
  int offset;
  const char* messagePart;  // must appear in the message ("expected ..." token)
};

const BadCase kBad[] = {
    {Attr::NTH, "=FOO", "condition.unknown-attribute", 1, "FOO"},
    {Attr::NTH, "=HEAD", "condition.attribute-type", 1, "HEAD"},
    {Attr::LENGX, ">500", "condition.out-of-domain", 1, "[0, 400]"},
    {Attr::STRKN, ">=0", "condition.out-of-domain", 2, "STRKN"},
    {Attr::STRKN, "<65", "condition.out-of-domain", 1, "64"},
    {Attr::LENGX, "-5", "condition.syntax", 0, "expected a comparison operator"},
    {Attr::LENGX, "100", "condition.syntax", 0, "expected a comparison operator"},
    {Attr::LENGX, ">=", "condition.syntax", 2, "expected a number"},
    {Attr::LENGX, ">=abc", "condition.unknown-attribute", 2, "abc"},
    {Attr::LENGX, ">=1e", "condition.syntax", 2, "expected a number"},
    {Attr::LENGX, ">=100 or", "condition.syntax", 8, "after 'or'"},
    {Attr::LENGX, "or >=100", "condition.syntax", 0, "expected a comparison operator"},
    {Attr::LENGX, ">=100 or or <5", "condition.syntax", 9, "after 'or'"},
    {Attr::NTH, "!STRKN", "condition.syntax", 0, "expected '!='"},
    {Attr::LENGX, "S==5", "condition.syntax", 0, "expected a comparison operator"},
    {Attr::STRKN, "==5", "condition.syntax", 1, "expected a number"},
    {Attr::HEAD, "B1X", "condition.unknown-code", 0, "part H, B or T"},
    {Attr::HEAD, "Z9", "condition.unknown-code", 0, "Z9"},
    {Attr::HEAD, "B1B or", "condition.syntax", 6, "after 'or'"},
    {Attr::HEAD, "B1B or B1T or C1H or C2H or C1B or", "condition.syntax", 34, "after 'or'"},
    {Attr::BEFORE1, "C1T", "condition.part-not-allowed", 0, "C1T"},
    {Attr::INPUT, "NULL", "condition.null-not-allowed", 0, "INPUT"},
    {Attr::HEAD, "!", "condition.syntax", 1, "expected a code, NULL or '!'"},
    {Attr::HEAD, ">=5", "condition.syntax", 0, "expected a code"},
    {Attr::HEAD, "TINN", "condition.unknown-code", 0, "TINN"},
    {Attr::HEAD, "iNULL", "condition.unknown-code", 0, "iNULL"},
    {Attr::LENGX, "\xC3\x97=50", "condition.bad-character", 0, "byte 0xc3"},
    {Attr::LENGX, ">=50 \x01", "condition.bad-character", 5, "byte 0x01"},
    {Attr::LENGX, ">=nan", "condition.unknown-attribute", 2, "nan"},
    {Attr::LENGX, ">=.", "condition.syntax", 2, "expected a number"},
    {Attr::LENGX, "- -", "condition.syntax", 2, "end of cell"},
};

TEST(ConditionParse, ErrorsCarryCodeOffsetAndExpectedToken) {
  for (const BadCase& c : kBad) {
    SCOPED_TRACE(c.text);
    const auto p = parseCondition(c.text, c.column, {12, 10, "r12"});
    ASSERT_FALSE(p.ok());
    ASSERT_FALSE(p.diagnostics.empty());
    const auto& d = p.diagnostics.front();
    EXPECT_EQ(d.code, c.code);
    EXPECT_EQ(d.where.offset, c.offset);
    EXPECT_EQ(d.where.line, 12);
    EXPECT_EQ(d.where.column, 10);
    EXPECT_NE(d.message.find(c.messagePart), std::string::npos) << d.message;
    EXPECT_EQ(d.where.path, "r12." + std::string(bifa::engine::spec(c.column).name) + "[" +
                                std::to_string(c.offset) + "]");
  }
}

TEST(ConditionParse, NonIntegerInIntegerColumnWarns) {
  const auto p = parseCondition(">=2.5", Attr::STRKN);
  EXPECT_TRUE(p.ok());
  ASSERT_EQ(p.diagnostics.size(), 1u);
  EXPECT_EQ(p.diagnostics[0].code, "condition.not-integer");
  EXPECT_EQ(p.diagnostics[0].severity, bifa::Severity::Warning);
}

bifa::engine::SegmentAttributes segment() {
  bifa::engine::SegmentAttributes s;
  s.input = bifa::engine::SegmentCode::B1;
  s.headX = 200;
  s.lengX = 120;
  s.strkn = 5;
  s.nth = 5;
  s.head.touches = true;
  s.head.code = bifa::engine::SegmentCode::A1;
  s.head.part = bifa::engine::Part::Tail;
  s.before1 = bifa::engine::SegmentCode::C2;
  return s;
}

struct HoldsCase {
  Attr column;
  const char* text;
  bool expected;
};

const HoldsCase kHolds[] = {
    {Attr::LENGX, "", true},
    {Attr::LENGX, ">=100 <150", true},
    {Attr::LENGX, ">=100 <120", false},  // strict upper bound
    {Attr::LENGX, "<=120", true},
    {Attr::HEADX, ">=250 or <150", false},
    {Attr::HEADX, ">=250 or <=200", true},
    {Attr::NTH, "=STRKN", true},
    {Attr::NTH, "!=STRKN", false},
    {Attr::NTH, "!=1 !=STRKN", false},
    {Attr::NTH, "!=1", true},
    {Attr::HEAD, "A1T", true},
    {Attr::HEAD, "A1", true},   // bare code: any part
    {Attr::HEAD, "A1H", false},
    {Attr::HEAD, "!A1T", false},
    {Attr::HEAD, "!NULL", true},
    {Attr::HEAD, "NULL", false},
    {Attr::TAIL, "NULL", true},
    {Attr::TAIL, "!NULL", false},
    {Attr::TAIL, "NULL or E1B", true},
    {Attr::BEFORE1, "C1 or C2", true},
    {Attr::BEFORE1, "!C1 !C2", false},
    {Attr::BEFORE1, "!C1", true},
    {Attr::NEXT1, "NULL", true},
    {Attr::NEXT1, "!F3", true},
    {Attr::INPUT, "B1", true},
    {Attr::INPUT, "A1", false},
    {Attr::INPUT, "!A1", true},
};

TEST(ConditionHolds, Semantics) {
  const auto s = segment();
  for (const HoldsCase& c : kHolds) {
    SCOPED_TRACE(c.text);
    const auto p = parseCondition(c.text, c.column);
    ASSERT_TRUE(p.ok());
    EXPECT_EQ(bifa::grids::holds(p.condition, c.column, s), c.expected);
  }
}

}  // namespace
