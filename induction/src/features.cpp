#include "features_p.h"

#include <charconv>
#include <cmath>
#include <vector>

namespace bifa::induction::detail {
namespace {

using engine::Attr;
using engine::AttrType;

int touchIndex(const engine::Touch& t) { return t.touches ? int(t.code) * 3 + int(t.part) : kTouchNull; }
int neighbourIndex(const std::optional<engine::SegmentCode>& c) { return c ? int(*c) : kNeighbourNull; }

bool setNumber(engine::SegmentAttributes& s, Attr a, double v) {
  switch (a) {
    case Attr::HEADX: s.headX = v; return true;
    case Attr::HEADY: s.headY = v; return true;
    case Attr::TAILX: s.tailX = v; return true;
    case Attr::TAILY: s.tailY = v; return true;
    case Attr::STRKN: s.strkn = int(v); return true;
    case Attr::MAXX: s.maxX = v; return true;
    case Attr::MAXY: s.maxY = v; return true;
    case Attr::NTH: s.nth = int(v); return true;
    case Attr::LENGX: s.lengX = v; return true;
    case Attr::LENGY: s.lengY = v; return true;
    default: return false;
  }
}

std::optional<engine::Touch> parseTouch(const std::string& text) {
  engine::Touch t;
  if (text == "NULL") return t;
  if (text.size() != 3) return std::nullopt;
  const auto code = engine::parseSegmentCode(text.substr(0, 2));
  const char p = text[2];
  if (!code || (p != 'H' && p != 'B' && p != 'T')) return std::nullopt;
  t.touches = true;
  t.code = *code;
  t.part = p == 'H' ? engine::Part::Head : p == 'B' ? engine::Part::Body : engine::Part::Tail;
  return t;
}

}  // namespace

int featureValues(int f) {
  if (f == kLastFeature) return 2;
  switch (engine::spec(featureAttr(f)).type) {
    case AttrType::Touch: return kTouchValues;
    case AttrType::Neighbour: return kNeighbourValues;
    default: return 0;
  }
}

FeatureVector featuresOf(const engine::SegmentAttributes& s) {
  FeatureVector v{};
  v[std::size_t(kLastFeature)] = s.nth == s.strkn ? 1 : 0;
  for (int f = 0; f < kSchemaFeatures; ++f) {
    const Attr a = featureAttr(f);
    switch (engine::spec(a).type) {
      case AttrType::Real:
      case AttrType::Integer: v[std::size_t(f)] = s.number(a); break;
      case AttrType::Touch: v[std::size_t(f)] = touchIndex(s.touch(a)); break;
      case AttrType::Neighbour: v[std::size_t(f)] = neighbourIndex(s.neighbour(a)); break;
      case AttrType::Code: break;
    }
  }
  return v;
}

bool setAttribute(engine::SegmentAttributes& s, Attr a, const std::string& text) {
  const engine::AttributeSpec& sp = engine::spec(a);
  switch (sp.type) {
    case AttrType::Code: {
      const auto code = engine::parseSegmentCode(text);
      if (!code) return false;
      s.input = *code;
      return true;
    }
    case AttrType::Real:
    case AttrType::Integer: {
      double v = 0;
      const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
      if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v)) return false;
      if (v < sp.min || v > sp.max) return false;
      if (sp.type == AttrType::Integer && v != std::floor(v)) return false;
      // "-0" is 0: one value, one text (labels_fuzz found "-00" reading
      // back from the project's JSON snapshot as 0).
      return setNumber(s, a, v + 0.0);
    }
    case AttrType::Touch: {
      const auto t = parseTouch(text);
      if (!t) return false;
      (a == Attr::HEAD ? s.head : s.tail) = *t;
      return true;
    }
    case AttrType::Neighbour: {
      std::optional<engine::SegmentCode> c;
      if (text != "NULL") {
        c = engine::parseSegmentCode(text);
        if (!c) return false;
      }
      if (a == Attr::BEFORE1) s.before1 = c;
      else if (a == Attr::NEXT1) s.next1 = c;
      else if (a == Attr::BEFORE2) s.before2 = c;
      else s.next2 = c;
      return true;
    }
  }
  return false;
}

namespace {

// The terms naming the values of `set`: for Touch columns a bare code when
// all three parts are in (the condition language's "B1" = any part).
std::vector<std::string> termsOf(int f, std::uint64_t set) {
  std::vector<std::string> terms;
  const bool touch = featureValues(f) == kTouchValues;
  const int codes = engine::kSegmentCodeCount;
  for (int c = 0; c < codes; ++c) {
    const std::string code(engine::kSegmentCodeNames[std::size_t(c)]);
    if (!touch) {
      if (set >> c & 1) terms.push_back(code);
      continue;
    }
    const std::uint64_t parts = set >> (3 * c) & 7;
    if (parts == 7) terms.push_back(code);
    else
      for (int p = 0; p < 3; ++p)
        if (parts >> p & 1) terms.push_back(code + engine::kPartLetters[std::size_t(p)]);
  }
  const int null = touch ? kTouchNull : kNeighbourNull;
  if (set >> null & 1) terms.push_back("NULL");
  return terms;
}

}  // namespace

std::string symbolSetText(int f, std::uint64_t set) {
  const std::uint64_t full = fullSet(f);
  set &= full;
  if (set == full) return "";
  if (f == kLastFeature) return set == 2 ? "=STRKN" : set == 1 ? "!=STRKN" : "=STRKN !=STRKN";
  // A leaf always holds an example, so its sets are never empty; should one
  // be, write an always-false cell rather than "" (which means don't care).
  if (set == 0) return "NULL !NULL";
  const std::vector<std::string> in = termsOf(f, set), out = termsOf(f, full & ~set);
  std::string text;
  if (in.size() <= out.size()) {
    for (const std::string& t : in) text += (text.empty() ? "" : " or ") + t;
  } else {
    for (const std::string& t : out) text += (text.empty() ? "!" : " !") + t;
  }
  return text;
}

}  // namespace bifa::induction::detail
