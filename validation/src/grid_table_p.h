#pragma once
// Internals shared by grid_table.cpp, validate.cpp and fixes.cpp.
#include "bifa/validation/validate.h"

#include <array>

namespace bifa::validation::detail {

inline constexpr int kPairSide = int(engine::kMaxSegments);  // 64
inline constexpr int kPairColumn = 8;
inline constexpr int kTouchValues = engine::kSegmentCodeCount * 3 + 1;  // 55, last = NULL
inline constexpr int kNeighbourValues = engine::kSegmentCodeCount + 1;  // 19, last = NULL

// Group-table column -> schema attribute (the pair column maps to STRKN; NTH
// rides along).
inline constexpr std::array<engine::Attr, 15> kColumnAttr = {
    engine::Attr::HEADX, engine::Attr::HEADY, engine::Attr::TAILX, engine::Attr::TAILY, engine::Attr::MAXX,
    engine::Attr::MAXY,  engine::Attr::LENGX, engine::Attr::LENGY, engine::Attr::STRKN, engine::Attr::HEAD,
    engine::Attr::TAIL,  engine::Attr::BEFORE1, engine::Attr::NEXT1, engine::Attr::BEFORE2, engine::Attr::NEXT2};

// A piece of a STRKN x NTH set: STRKN in [sLo, sHi], NTH in [nLo, nHi], and
// optionally NTH = STRKN or NTH != STRKN.
struct PairPiece {
  int sLo = 1, sHi = kPairSide, nLo = 1, nHi = kPairSide;
  enum class Relation : std::uint8_t { None, Equal, NotEqual } relation = Relation::None;
};
// Few pieces whose union, inside the admissible domain, is exactly `set`.
std::vector<PairPiece> pairPieces(const CellSet& set, const ValidationOptions& options);
std::string pieceText(const PairPiece& piece);
// Grid cell texts of a piece.
std::string strknCellText(const PairPiece& piece);
std::string nthCellText(const PairPiece& piece);

// Grid cell text of a non-pair column set ("" for any).
std::string cellText(int column, const CellSet& set, const ValidationOptions& options);

void setNumber(engine::SegmentAttributes& s, engine::Attr a, double v);
std::string number(double v);

}  // namespace bifa::validation::detail
