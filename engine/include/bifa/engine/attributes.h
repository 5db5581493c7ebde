#pragma once
// The attribute set of seed 000 §4.3.2.1 and its Appendix, declared once.
// Grid columns, the CLIPS deftemplate and JSON keys derive from
// kAttributeSchema; the validator keeps its own table of the 15 condition
// columns (validation/src/grid_table_p.h), which a new attribute must join
// (docs/architecture.md, "How to add an attribute").
//
// Units: pixels of the 400x400 copybook frame (y down, origin top-left).
// Counting: the seed traced compound strokes as separate simple strokes
// (口 is B1 A1 B1 A1, §4.3.2.2), so STRKN, NTH, BEFORE*/NEXT* and MAXX/MAXY
// count simple segments of the character in writing order.
#include "bifa/engine/codes.h"

#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace bifa::engine {

enum class Attr : std::uint8_t {
  INPUT, HEADX, HEADY, TAILX, TAILY, STRKN, MAXX, MAXY, NTH, LENGX, LENGY,
  HEAD, TAIL, BEFORE1, NEXT1, BEFORE2, NEXT2
};
inline constexpr int kAttributeCount = 17;

enum class AttrType : std::uint8_t {
  Code,       // a SegmentCode symbol, never NULL (INPUT)
  Real,       // a real number in [min, max] (coordinates, lengths), pixels
  Integer,    // an integer in [min, max] (STRKN, NTH); max = the stroke budget
  Touch,      // {code x part} or NULL (HEAD, TAIL)
  Neighbour,  // a SegmentCode or NULL (BEFORE1 ... NEXT2)
};

struct AttributeSpec {
  Attr id;
  std::string_view name;  // upper case, as in the seed's Appendix
  AttrType type;
  std::string_view unit;  // "px", "count", "" for symbols
  double min;             // domain for Real and Integer; unused otherwise
  double max;
  std::string_view description;
};

// Integer domain upper bound: the largest number of segments a character may have.
inline constexpr double kMaxSegments = 64;

inline constexpr std::array<AttributeSpec, kAttributeCount> kAttributeSchema = {{
    {Attr::INPUT, "INPUT", AttrType::Code, "", 0, 0, "phase-1 code of the segment (first two symbols of the style name)"},
    {Attr::HEADX, "HEADX", AttrType::Real, "px", 0, 400, "x of the segment's start point"},
    {Attr::HEADY, "HEADY", AttrType::Real, "px", 0, 400, "y of the segment's start point (y down)"},
    {Attr::TAILX, "TAILX", AttrType::Real, "px", 0, 400, "x of the segment's end point"},
    {Attr::TAILY, "TAILY", AttrType::Real, "px", 0, 400, "y of the segment's end point (y down)"},
    {Attr::STRKN, "STRKN", AttrType::Integer, "count", 1, kMaxSegments, "number of simple segments in the character"},
    {Attr::MAXX, "MAXX", AttrType::Real, "px", 0, 400, "largest x-extent among the character's segments"},
    {Attr::MAXY, "MAXY", AttrType::Real, "px", 0, 400, "largest y-extent among the character's segments"},
    {Attr::NTH, "NTH", AttrType::Integer, "count", 1, kMaxSegments, "writing order of the segment, 1-based"},
    {Attr::LENGX, "LENGX", AttrType::Real, "px", 0, 400, "x-extent of the segment's bounding box"},
    {Attr::LENGY, "LENGY", AttrType::Real, "px", 0, 400, "y-extent of the segment's bounding box"},
    {Attr::HEAD, "HEAD", AttrType::Touch, "", 0, 0, "code and part (H/B/T) of the segment the head touches, or NULL"},
    {Attr::TAIL, "TAIL", AttrType::Touch, "", 0, 0, "code and part (H/B/T) of the segment the tail touches, or NULL"},
    {Attr::BEFORE1, "BEFORE1", AttrType::Neighbour, "", 0, 0, "code of the previous segment, or NULL"},
    {Attr::NEXT1, "NEXT1", AttrType::Neighbour, "", 0, 0, "code of the next segment, or NULL"},
    {Attr::BEFORE2, "BEFORE2", AttrType::Neighbour, "", 0, 0, "code of the segment before the previous one, or NULL"},
    {Attr::NEXT2, "NEXT2", AttrType::Neighbour, "", 0, 0, "code of the segment after the next one, or NULL"},
}};

inline const AttributeSpec& spec(Attr a) { return kAttributeSchema[std::size_t(a)]; }
// Real and Integer attributes are numeric; the others are symbols.
[[nodiscard]] inline bool isNumeric(AttrType t) { return t == AttrType::Real || t == AttrType::Integer; }
inline bool isNumeric(Attr a) { return isNumeric(spec(a).type); }
[[nodiscard]] std::optional<Attr> parseAttr(std::string_view name);  // exact upper-case name

// One segment's attribute values.
struct SegmentAttributes {
  SegmentCode input = SegmentCode::A1;
  double headX = 0, headY = 0, tailX = 0, tailY = 0;
  int strkn = 1;
  double maxX = 0, maxY = 0;
  int nth = 1;
  double lengX = 0, lengY = 0;
  Touch head, tail;
  std::optional<SegmentCode> before1, next1, before2, next2;

  // Numeric value of a Real or Integer attribute (precondition: that type).
  [[nodiscard]] double number(Attr a) const;
  // Code, Touch or Neighbour attributes as text: "A1", "B1T", "NULL".
  [[nodiscard]] std::string symbol(Attr a) const;
  const Touch& touch(Attr a) const;  // HEAD or TAIL
  [[nodiscard]] std::optional<SegmentCode> neighbour(Attr a) const;  // BEFORE1..NEXT2
};

}  // namespace bifa::engine
