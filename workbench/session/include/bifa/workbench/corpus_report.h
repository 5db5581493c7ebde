#pragma once
// The grid checked against the whole corpus (issue 14, "Validation"): the
// validation findings ranked by the corpus strokes they touch, with their
// witnesses moved to typical values; coverage (one style, none, several) per
// phase-1 code and firings per rule; and the styles each code takes. All of
// it by the reference evaluator over the CorpusIndex, so one refresh costs
// no CLIPS run.
#include "bifa/inference/coverage.h"
#include "bifa/validation/validate.h"
#include "bifa/workbench/gallery.h"

#include <map>
#include <string>

namespace bifa::workbench {

struct CorpusReport {
  validation::ValidationReport report;  // ranked (rankByCorpus), witnesses placed at corpus medians
  inference::CorpusCoverage coverage;   // over every corpus character
  std::vector<std::string> rows;        // the grid's row ids, in order (rules that fire nowhere included)
  // Phase-1 code -> style concluded -> segments; "none" and "conflict" for
  // the segments without a single style.
  std::map<std::string, std::map<std::string, long>> stylesByCode;
  double milliseconds = 0;
};

// A finding drawn (issue 14, "draws its witness as a stroke beside a real
// example"): the witness as a stroke in each style the finding's rows
// conclude (a gap: its INPUT's base code), on a 九宮格, and the finding's
// first corpus example drawn as a gallery tile.
struct FindingPicture {
  std::vector<std::pair<std::string, geometry::GreyImage>> witnesses;  // style -> size x size ink
  std::optional<GalleryTile> example;
  std::string exampleLabel;  // "永#3", or "" when no corpus stroke lies in the region
};

// The labelled attribute vectors of every corpus segment ("永#3": the
// character and the 1-based segment), in corpus order.
[[nodiscard]] std::vector<validation::LabeledVector> corpusVectors(const CorpusIndex& index);

// The report for `grid`. `vectors` are corpusVectors(index).
[[nodiscard]] CorpusReport corpusReport(const CorpusIndex& index, const std::vector<validation::LabeledVector>& vectors,
                                        const grids::Grid& grid);

}  // namespace bifa::workbench
