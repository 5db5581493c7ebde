#include "bifa/workbench/gallery.h"

#include "bifa/grids/evaluator.h"

#include <algorithm>
#include <cmath>

namespace bifa::workbench {
namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  const auto mid = v.begin() + std::ptrdiff_t(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

bool isReal(engine::Attr a) { return engine::spec(a).type == engine::AttrType::Real; }

}  // namespace

CorpusIndex CorpusIndex::build(const std::filesystem::path& dataDir, const engine::Analyzer& analyzer,
                               Diagnostics& diagnostics) {
  CorpusIndex index;
  corpus::CorpusLoad load = corpus::loadCorpus(dataDir);
  diagnostics.insert(diagnostics.end(), load.diagnostics.begin(), load.diagnostics.end());
  for (const corpus::CorpusCharacter& c : load.characters) {
    index.m_texts.push_back(c.text);
    index.m_traces.push_back(corpus::tracesOf(c));
    index.m_analyses.push_back(analyzer.analyze(index.m_traces.back()));
    index.m_segments += long(index.m_analyses.back().segments.size());
  }
  index.m_characters = std::move(load.characters);
  return index;
}

std::vector<RowFiring> rowFirings(const CorpusIndex& index, const grids::Grid& grid, int row) {
  std::vector<RowFiring> firings;
  if (row < 0 || row >= int(grid.rows.size())) return firings;
  const grids::Row& target = grid.rows[std::size_t(row)];
  for (std::size_t c = 0; c < index.size(); ++c) {
    const std::vector<engine::Segment>& segments = index.analysis(c).segments;
    for (int s = 0; s < int(segments.size()); ++s) {
      const engine::SegmentAttributes& a = segments[std::size_t(s)].attributes;
      if (!grids::rowMatches(target, a)) continue;
      RowFiring f;
      f.character = c;
      f.segment = s;
      // Every row of the same INPUT that fires too: the gallery shows a
      // conflict where one of them concludes another style.
      for (const grids::Row& other : grid.rows)
        if (grids::rowMatches(other, a)) {
          f.rules.push_back(other.id);
          if (std::find(f.styles.begin(), f.styles.end(), other.style) == f.styles.end()) f.styles.push_back(other.style);
        }
      firings.push_back(std::move(f));
    }
  }
  // Typicality: a robust z-distance to the firings' median on the Real
  // attributes (positions and extents), so the first page shows the strokes
  // the row was written for and the last its borderline cases.
  std::vector<double> centre(engine::kAttributeCount, 0), spread(engine::kAttributeCount, 1);
  for (int k = 0; k < engine::kAttributeCount; ++k) {
    if (!isReal(engine::Attr(k))) continue;
    std::vector<double> values;
    for (const RowFiring& f : firings)
      values.push_back(index.analysis(f.character).segments[std::size_t(f.segment)].attributes.number(engine::Attr(k)));
    centre[std::size_t(k)] = median(values);
    for (double& v : values) v = std::abs(v - centre[std::size_t(k)]);
    spread[std::size_t(k)] = std::max(1.0, median(values));
  }
  for (RowFiring& f : firings) {
    const engine::SegmentAttributes& a = index.analysis(f.character).segments[std::size_t(f.segment)].attributes;
    for (int k = 0; k < engine::kAttributeCount; ++k)
      if (isReal(engine::Attr(k)))
        f.typicality += std::abs(a.number(engine::Attr(k)) - centre[std::size_t(k)]) / spread[std::size_t(k)];
  }
  std::stable_sort(firings.begin(), firings.end(),
                   [](const RowFiring& x, const RowFiring& y) { return x.typicality < y.typicality; });
  return firings;
}

}  // namespace bifa::workbench
