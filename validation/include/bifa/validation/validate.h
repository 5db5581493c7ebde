#pragma once
// Validation of a repertory grid (issue 5; seed 000 §2.3: the rules must be
// mutually exclusive and complete). Per INPUT group, over the domains of
// engine::kAttributeSchema:
//   coordinates and lengths  Real in [0, 400] (8 columns)
//   STRKN x NTH              one 2-D Integer column, 1..64 x 1..64, so that
//                            `=STRKN` / `!=STRKN` are exact; by default
//                            restricted to NTH <= STRKN (a segment's order
//                            never exceeds the character's segment count)
//   HEAD, TAIL               {code x H/B/T} u {NULL}  (55 values)
//   BEFORE1 ... NEXT2        {code} u {NULL}          (19 values)
// Cell semantics are those of grids::holds (the reference evaluator), so a
// witness evaluated with grids::evaluate meets exactly the reported rules.
// Approximated (reported as Info validation.approximated): relational atoms
// that involve a Real column (e.g. HEADX `<TAILX`) are read as true.
#include "bifa/engine/attributes.h"
#include "bifa/geometry/diagnostic.h"
#include "bifa/grids/grid.h"
#include "bifa/validation/table.h"

#include <optional>
#include <string>
#include <vector>

namespace bifa::validation {

struct ValidationOptions {
  bool nthAtMostStrkn = true;  // domain invariant NTH <= STRKN
  AnalysisOptions analysis;    // caps, and which analyses run
};

enum class FindingKind : std::uint8_t { Overlap, Gap, Subsumption, AlwaysFalse, AlwaysTrue, Approximation, InvalidRow };
std::string_view toString(FindingKind kind);

// Real data inside a finding's region (rankByCorpus).
struct CorpusHits {
  std::size_t count = 0;
  std::vector<std::string> examples;  // labels of the first few vectors, input order
};

struct Finding {
  FindingKind kind = FindingKind::Gap;
  Severity severity = Severity::Error;
  std::string code;                // validation.overlap.conflict, validation.gap, ...
  engine::SegmentCode group = engine::SegmentCode::A1;  // the INPUT group
  std::vector<int> rows;           // 0-based row indices (overlap: the set; subsumption: inner, outer)
  std::vector<std::string> ruleIds;  // their Row::id
  std::vector<std::string> styles;   // their distinct STYLEs, in row order
  Box region;                      // group-table space (see gridColumns); empty columns = n/a
  std::string regionText;          // Drools-style, e.g. "LENGX [0..100) HEAD {NULL}"
  std::optional<engine::SegmentAttributes> witness;  // a concrete vector in `region`
  std::string message;             // one sentence
  CorpusHits corpus;               // filled by rankByCorpus
};

struct ValidationReport {
  std::string gridName;
  std::vector<Finding> findings;  // stable order: severity (errors first), group, kind, rows
  int groups = 0;                 // INPUT groups with at least one row
  bool truncated = false;         // a cap was hit somewhere
  bool ranked = false;            // rankByCorpus ran: findings sorted by corpus count
  [[nodiscard]] std::size_t count(Severity s) const;
  std::size_t count(FindingKind k) const;
  [[nodiscard]] bool ok() const { return count(Severity::Error) == 0; }
};

// The 15 columns of a group table: HEADX HEADY TAILX TAILY MAXX MAXY LENGX
// LENGY, STRKN*NTH (value (STRKN-1)*64 + NTH-1), HEAD TAIL (value code*3+part,
// 54 = NULL), BEFORE1 NEXT1 BEFORE2 NEXT2 (value = code, 18 = NULL).
[[nodiscard]] std::vector<Column> gridColumns(const ValidationOptions& options = {});
// The group-table point of a segment (values clamped into the domains).
Point toPoint(const engine::SegmentAttributes& segment);
// The segment of a group-table point, with INPUT = group.
engine::SegmentAttributes toSegment(engine::SegmentCode group, const Point& point);
// The group table of one INPUT group: one TableRule per row whose INPUT cell
// admits `group` (TableRule::id = Row::id). `rowIndex` receives the 0-based
// row of each TableRule; `approximated` the rows with approximated cells.
[[nodiscard]] Table groupTable(const grids::Grid& grid, engine::SegmentCode group, const ValidationOptions& options,
                 std::vector<int>& rowIndex, std::vector<int>* approximated = nullptr);

// Box text of a group-table region, e.g. "LENGX [0..100) HEAD {NULL}";
// "(everything)" when every column is full.
[[nodiscard]] std::string regionText(const Box& box, const ValidationOptions& options = {});
std::string segmentText(const engine::SegmentAttributes& s);  // "HEADX=200 ... NEXT2=NULL"

[[nodiscard]] ValidationReport validateGrid(const grids::Grid& grid, const ValidationOptions& options = {});

// A real segment's attributes and a label (e.g. the character and segment index).
struct LabeledVector {
  engine::SegmentAttributes attributes;
  std::string label;
};

// Counts, per finding, the vectors inside its region (same INPUT group), keeps
// up to `maxExamples` labels, and re-sorts findings by severity, then count
// (descending; ties keep the stable order). Sets report.ranked.
void rankByCorpus(ValidationReport& report, const std::vector<LabeledVector>& vectors, std::size_t maxExamples = 5);

// Moves each overlap / gap witness to a typical point of its region, column by
// column (issue 5, "nicer witnesses"): with `vectors`, the median (Real) or the
// most frequent value (STRKN x NTH, touches, neighbours) of the vectors of the
// finding's group inside its region; without, or where no vector lies inside,
// the middle of the column's first interval (200 for a free coordinate), NULL
// for a free touch or neighbour, STRKN 12 / NTH 6 (or the nearest admissible
// pair) for a free STRKN x NTH. A move is kept only if the witness stays in the
// region and still meets exactly the finding's rows (none for a gap), so the
// witness contract above holds. validateGrid calls it without vectors.
void placeWitnesses(ValidationReport& report, const grids::Grid& grid, const std::vector<LabeledVector>* vectors = nullptr,
                    const ValidationOptions& options = {});

// A vector whose conclusion (the set of matching styles) changes when one
// Real attribute moves by +-epsilon (clamped to [0, 400]).
struct SensitiveVector {
  std::string label;
  engine::Attr attribute = engine::Attr::HEADX;
  double delta = 0;                 // +epsilon or -epsilon
  std::vector<std::string> before;  // styles at the vector
  std::vector<std::string> after;   // styles at the moved vector
};
// One entry per (vector, attribute) that flips (the first delta that flips),
// in input order then attribute order.
[[nodiscard]] std::vector<SensitiveVector> boundarySensitivity(const grids::Grid& grid, const std::vector<LabeledVector>& vectors,
                                                 double epsilon = 2.0);

// A fix: replace row `replaceRow` (0-based; -1 = none) by `rows`, or append
// `rows`. Row ids in `rows` are placeholders; applyFixes renumbers.
struct FixProposal {
  std::string finding;      // code of the finding it fixes
  std::string description;  // one sentence for the expert
  int replaceRow = -1;
  std::vector<grids::Row> rows;
};

// For each gap: rows covering it (STYLE = the style of the group's row that
// fails the fewest cells at the witness: a guess the expert must confirm).
// For each conflicting overlap: the least specific member (most don't-care
// cells; ties: later row) is replaced by itself minus the most specific one,
// which makes the pair exclusive. Deterministic order.
[[nodiscard]] std::vector<FixProposal> proposeFixes(const grids::Grid& grid, const ValidationReport& report,
                                      const ValidationOptions& options = {});
// Applies proposals in order (a row replaced twice: the first wins); new rows
// are appended; ids renumbered r1..rN. Cell texts are parsed again.
[[nodiscard]] grids::Grid applyFixes(const grids::Grid& grid, const std::vector<FixProposal>& proposals);
// Makes the rows exclusive in one pass (each row minus every more specific
// row of another style; specificity = non-don't-care cells, then row order),
// then validate -> propose -> apply (gap rows) for up to `rounds` rounds.
[[nodiscard]] grids::Grid fixUntilClean(const grids::Grid& grid, const ValidationOptions& options = {}, int rounds = 6);

// Human-readable report, stable order; one block per finding.
[[nodiscard]] std::string formatReport(const ValidationReport& report);

}  // namespace bifa::validation
