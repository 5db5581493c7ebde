#pragma once
// The feature space of induction: the 16 condition attributes of
// kAttributeSchema after INPUT, derived from the schema (never listed by
// hand). Numeric attributes (Real, Integer) are values; Touch attributes are
// value indices code*3 + part, kTouchNull = NULL (55 values), Neighbour
// attributes code, kNeighbourNull = NULL (19 values): the validator's
// encoding (validate.h, gridColumns), so a set here is a set there.
#include "bifa/engine/attributes.h"

#include <array>
#include <cstdint>
#include <string>

namespace bifa::induction::detail {

inline constexpr int kSchemaFeatures = engine::kAttributeCount - 1;  // all but INPUT
// One derived feature: "the segment is the character's last" (NTH = STRKN),
// written in the NTH column as `=STRKN` / `!=STRKN`. The Appendix's B1 rows
// turn on it (styles/yan/grid.csv), and no interval on NTH alone says it.
inline constexpr int kLastFeature = kSchemaFeatures;
inline constexpr int kFeatureCount = kSchemaFeatures + 1;
inline constexpr int kTouchValues = engine::kSegmentCodeCount * 3 + 1;
inline constexpr int kTouchNull = kTouchValues - 1;
inline constexpr int kNeighbourValues = engine::kSegmentCodeCount + 1;
inline constexpr int kNeighbourNull = kNeighbourValues - 1;

using FeatureVector = std::array<double, kFeatureCount>;

// The column a feature is written in (kLastFeature: NTH).
inline engine::Attr featureAttr(int f) { return f == kLastFeature ? engine::Attr::NTH : engine::Attr(f + 1); }
inline bool featureIsNumeric(int f) { return f != kLastFeature && engine::isNumeric(featureAttr(f)); }
// Number of values of a symbolic feature (55, 19, or 2 for kLastFeature); 0 for numeric ones.
int featureValues(int f);
// The domain of a numeric feature, from the schema.
inline double featureMin(int f) { return engine::spec(featureAttr(f)).min; }
inline double featureMax(int f) { return engine::spec(featureAttr(f)).max; }
inline double featureRange(int f) { return featureMax(f) - featureMin(f); }

FeatureVector featuresOf(const engine::SegmentAttributes& segment);
// Sets attribute `a` of `segment` from its text as `bifa classify` prints it
// ("12.5", "B1T", "NULL"). False when the text does not parse or lies outside
// the schema's domain; `segment` is then unchanged.
bool setAttribute(engine::SegmentAttributes& segment, engine::Attr a, const std::string& text);

// The condition text of a symbolic feature's value set (kLastFeature:
// "=STRKN", "!=STRKN" or "") (bit v = value v), in
// the grid's condition language: "" when every value is in, else the shorter
// of the positive form ("B1H or F5" , bare codes for all three parts) and the
// negative one ("!A1 !C1T"); ties take the positive form.
std::string symbolSetText(int f, std::uint64_t set);
// The full set of a symbolic feature's values.
inline std::uint64_t fullSet(int f) { return (std::uint64_t(1) << featureValues(f)) - 1; }

}  // namespace bifa::induction::detail
