#include "bifa/inference/coverage.h"

#include <algorithm>

namespace bifa::inference {

void CorpusCoverage::add(const std::string& label, const CharacterInference& r, const Inferencer* checker) {
  ++characters;
  if (!r.complete) ++incomplete;
  CharacterTally gap{label, 0, int(r.segments.size())}, conflict{label, 0, int(r.segments.size())};
  for (std::size_t i = 0; i < r.segments.size(); ++i) {
    const SegmentStyle& s = r.segments[i];
    CodeTally& code = byCode[std::size_t(r.analysis.segments[i].code)];
    ++code.segments;
    ++segments;
    switch (s.outcome) {
      case engine::Outcome::NoStyle:
        ++none, ++gap.count, ++code.noStyle;
        break;
      case engine::Outcome::Single: ++single; break;
      case engine::Outcome::Agreeing: ++agreeing; break;
      case engine::Outcome::Conflicting:
        ++conflicting, ++conflict.count, ++code.conflicting;
        break;
    }
    for (const std::string& rule : s.rules) ++firings[rule];
  }
  gaps.push_back(std::move(gap));
  conflicts.push_back(std::move(conflict));
  if (checker) disagreements += long(compare(r.segments, checker->reference(segmentAttributes(r.analysis))).size());
}

std::vector<CharacterTally> mostAffected(std::vector<CharacterTally> tallies, int n) {
  std::stable_sort(tallies.begin(), tallies.end(), [](const auto& a, const auto& b) { return a.count > b.count; });
  std::vector<CharacterTally> out;
  for (CharacterTally& t : tallies) {
    if (t.count == 0 || int(out.size()) >= n) break;
    out.push_back(std::move(t));
  }
  return out;
}

}  // namespace bifa::inference
