#include "bifa/engine/attributes.h"
#include "bifa/engine/codes.h"
#include "bifa/engine/stroke_names.h"

#include <cassert>

namespace bifa::engine {

std::optional<SegmentCode> parseSegmentCode(std::string_view text) {
  for (int i = 0; i < kSegmentCodeCount; ++i)
    if (kSegmentCodeNames[std::size_t(i)] == text) return SegmentCode(i);
  return std::nullopt;
}

std::string toString(const Touch& touch) {
  if (!touch.touches) return "NULL";
  std::string out(name(touch.code));
  out += kPartLetters[std::size_t(touch.part)];
  return out;
}

std::optional<StrokeClass> strokeClassFromLetter(char c) {
  if (c < 'a' || c > 'z') return std::nullopt;
  return StrokeClass(c - 'a');
}

std::optional<StrokeClass> strokeClassFromName(std::string_view text) {
  for (int i = 0; i < kStrokeClassCount; ++i)
    if (kStrokeClassNames[std::size_t(i)] == text) return StrokeClass(i);
  return std::nullopt;
}

std::optional<Attr> parseAttr(std::string_view text) {
  for (const AttributeSpec& s : kAttributeSchema)
    if (s.name == text) return s.id;
  return std::nullopt;
}

double SegmentAttributes::number(Attr a) const {
  switch (a) {
    case Attr::HEADX: return headX;
    case Attr::HEADY: return headY;
    case Attr::TAILX: return tailX;
    case Attr::TAILY: return tailY;
    case Attr::STRKN: return strkn;
    case Attr::MAXX: return maxX;
    case Attr::MAXY: return maxY;
    case Attr::NTH: return nth;
    case Attr::LENGX: return lengX;
    case Attr::LENGY: return lengY;
    default: assert(false && "not a numeric attribute"); return 0;
  }
}

const Touch& SegmentAttributes::touch(Attr a) const {
  assert(a == Attr::HEAD || a == Attr::TAIL);
  return a == Attr::HEAD ? head : tail;
}

std::optional<SegmentCode> SegmentAttributes::neighbour(Attr a) const {
  switch (a) {
    case Attr::BEFORE1: return before1;
    case Attr::NEXT1: return next1;
    case Attr::BEFORE2: return before2;
    case Attr::NEXT2: return next2;
    default: assert(false && "not a neighbour attribute"); return std::nullopt;
  }
}

std::string SegmentAttributes::symbol(Attr a) const {
  switch (spec(a).type) {
    case AttrType::Code: return std::string(name(input));
    case AttrType::Touch: return toString(touch(a));
    case AttrType::Neighbour: {
      const auto n = neighbour(a);
      return n ? std::string(name(*n)) : std::string("NULL");
    }
    default: assert(false && "not a symbolic attribute"); return {};
  }
}

}  // namespace bifa::engine
