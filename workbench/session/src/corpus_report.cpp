#include "bifa/workbench/corpus_report.h"

#include "bifa/inference/inferencer.h"
#include "bifa/validation/report_json.h"

#include <chrono>

namespace bifa::workbench {

std::vector<validation::LabeledVector> corpusVectors(const CorpusIndex& index) {
  std::vector<validation::LabeledVector> vectors;
  vectors.reserve(std::size_t(index.segments()));
  for (std::size_t c = 0; c < index.size(); ++c) {
    std::vector<validation::LabeledVector> own = validation::labeledSegments(index.analysis(c), index.text(c));
    vectors.insert(vectors.end(), std::make_move_iterator(own.begin()), std::make_move_iterator(own.end()));
  }
  return vectors;
}

CorpusReport corpusReport(const CorpusIndex& index, const std::vector<validation::LabeledVector>& vectors,
                          const grids::Grid& grid) {
  const auto start = std::chrono::steady_clock::now();
  CorpusReport out;
  // Exact analysis first; then the witnesses move to the corpus's typical
  // values inside each region, and the findings rank by the strokes inside.
  for (const grids::Row& row : grid.rows) out.rows.push_back(row.id);
  out.report = validation::validateGrid(grid);
  validation::placeWitnesses(out.report, grid, &vectors);
  validation::rankByCorpus(out.report, vectors);
  for (std::size_t c = 0; c < index.size(); ++c) {
    const engine::CharacterAnalysis& analysis = index.analysis(c);
    const std::vector<engine::SegmentAttributes> attributes = inference::segmentAttributes(analysis);
    const std::vector<inference::SegmentStyle> styles = inference::referenceStyles(grid, attributes);
    std::vector<engine::SegmentCode> codes;
    for (const engine::Segment& s : analysis.segments) codes.push_back(s.code);
    out.coverage.add(index.text(c), codes, styles);
    for (std::size_t k = 0; k < styles.size() && k < codes.size(); ++k) {
      const inference::SegmentStyle& s = styles[k];
      const std::string key = s.style ? *s.style : s.outcome == engine::Outcome::NoStyle ? "none" : "conflict";
      ++out.stylesByCode[std::string(engine::name(codes[k]))][key];
    }
  }
  out.milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace bifa::workbench
