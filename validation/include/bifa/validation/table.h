#pragma once
// The generic tier of the validator: a decision table over a box-shaped
// domain, and its exact overlap / gap / subsumption analysis (issue 5).
// validate.h builds one Table per INPUT group of a repertory grid; the
// benchmark builds Tables directly (Calvanese et al., BPM 2016 shape).
//
// Columns are either Real (an interval [min, max] of the reals) or Discrete
// (values 0 .. size-1, optionally restricted to an admissible subset). A
// rule's cell is a set per column: a union of intervals with open or closed
// ends, or a bitset. A rule's region is the product of its cells, so a rule
// is a "generalised box"; the analysis is exact for such regions.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace bifa::validation {

enum class ColumnKind : std::uint8_t { Real, Discrete };

struct Column {
  std::string name;
  ColumnKind kind = ColumnKind::Real;
  double min = 0, max = 0;  // Real: the domain [min, max]
  int size = 0;             // Discrete: number of values
  // Discrete: admissible values (bitset, size words = (size+63)/64); empty =
  // all. Values outside it are not part of the domain (never a gap).
  std::vector<std::uint64_t> admissible;
};

// One interval of a Real column; lo <= hi. Open ends exclude the bound.
struct Interval {
  double lo = 0, hi = 0;
  bool loOpen = false, hiOpen = false;
  bool operator==(const Interval&) const = default;
};

// A set of values of one column. `any` (the default) is the whole domain;
// otherwise Real columns use `intervals` (union; may overlap, may be empty =
// empty set) and Discrete columns use `bits` (bit v = value v).
struct CellSet {
  bool any = true;
  std::vector<Interval> intervals;
  std::vector<std::uint64_t> bits;
  bool operator==(const CellSet&) const = default;
};

struct TableRule {
  std::string id;          // for reports only
  std::string conclusion;  // rules with different conclusions conflict
  std::vector<CellSet> cells;  // one per column
};

struct Table {
  std::vector<Column> columns;
  std::vector<TableRule> rules;
};

// A region in value terms: one normalised set per column (intervals sorted,
// disjoint, non-adjacent; bits restricted to admissible values; any = full).
struct Box {
  std::vector<CellSet> columns;
};

// A concrete point: per column, a Real value or a Discrete value index.
using Point = std::vector<double>;

// A maximal set of rules with a common non-empty intersection: no further
// rule meets their shared region. Rules sorted ascending (table order).
struct OverlapSet {
  std::vector<int> rules;
  bool conflict = false;  // members have more than one conclusion
  Box shared;             // the intersection of the members' regions
  Point witness;          // a point of `shared`
};

struct GapBox {
  Box box;        // a box where no rule applies
  Point witness;  // a point of it
};

struct Subsumption {
  int inner = 0, outer = 0;  // region(inner) is a subset of region(outer)
  bool equal = false;        // the regions are equal (reported once, inner < outer)
};

struct AnalysisOptions {
  bool overlaps = true;
  bool gaps = true;
  bool subsumption = true;
  bool mergeGaps = true;        // merge adjacent gap boxes (see analyzeTable)
  std::size_t maxGapBoxes = 100000;   // stop collecting beyond this (truncated = true)
  std::size_t maxOverlapSets = 100000;
};

struct TableAnalysis {
  std::vector<OverlapSet> overlaps;   // sorted by rules (lexicographic)
  std::vector<GapBox> gaps;           // sorted by witness
  std::vector<Subsumption> subsumptions;  // sorted by (inner, outer)
  std::vector<int> emptyRules;        // region empty: the rule can never apply
  std::vector<int> fullRules;         // region = whole domain
  bool truncated = false;             // a cap was hit: the lists are incomplete
  std::size_t cells = 0;              // kd-tree leaves visited (a cost measure)
};

// Exact analysis. Method: a kd-tree partition of the domain in "atom" space
// (per Real column, the points and open gaps between the constants used by
// the rules), cutting only at rule boundaries, until every cell is either
// covered by all rules that meet it or met by none. Every cell's rule set is
// then the exact set of rules applying at each of its points, so the
// maximal such sets are the maximal overlap sets and the empty cells the
// gaps. Never throws; malformed cells (wrong word count) are read as `any`.
[[nodiscard]] TableAnalysis analyzeTable(const Table& table, const AnalysisOptions& options = {});

// The domain cut into disjoint boxes, each with one exact set of rules that
// apply at every point of it: analyzeTable's kd-tree, cut on until each rule
// meeting a cell covers it whole (gaps are cells with no rule). `classOf`
// names the class of a leaf's rule set (ascending rule indices, empty for a
// gap); leaves of class -1 are dropped, and neighbouring leaves of one class
// are merged into larger boxes. So the regions of one class are disjoint
// boxes whose union is exactly the set of points whose rule set has that
// class. Used to compare two tables (old and new rules in one table, the
// class naming the pair of conclusions: validation/conclusion_diff.h).
struct Region {
  Box box;
  Point witness;           // a point of `box`
  int cls = 0;             // classOf of the rule sets inside
  std::vector<int> rules;  // the rules applying at `witness`, ascending
};
struct Partition {
  std::vector<Region> regions;  // sorted by class, then witness
  bool truncated = false;       // more than maxRegions regions (or 4x that many leaves): incomplete
  std::size_t cells = 0;        // kd-tree cells visited
};
[[nodiscard]] Partition partitionTable(const Table& table, const std::function<int(const std::vector<int>& rules)>& classOf,
                                       std::size_t maxRegions = 100000);

// Set algebra on one column; results normalised (as in Box).
CellSet intersectCells(const Column& column, const CellSet& a, const CellSet& b);
CellSet subtractCells(const Column& column, const CellSet& a, const CellSet& b);
[[nodiscard]] bool isEmpty(const Column& column, const CellSet& set);
bool isSubset(const Column& column, const CellSet& a, const CellSet& b);

// Does `point` lie in `set` (for column `column`)?
[[nodiscard]] bool contains(const Column& column, const CellSet& set, double value);
// Does `point` lie in the rule's / box's region?
[[nodiscard]] bool contains(const Table& table, const std::vector<CellSet>& region, const Point& point);

}  // namespace bifa::validation
