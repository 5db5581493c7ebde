#include "bifa/inference/coverage.h"

#include <algorithm>

namespace bifa::inference {

void CorpusCoverage::add(const std::string& label, const CharacterInference& r, const Inferencer* checker) {
  std::vector<engine::SegmentCode> codes;
  codes.reserve(r.analysis.segments.size());
  for (const engine::Segment& s : r.analysis.segments) codes.push_back(s.code);
  add(label, codes, r.segments, r.complete);
  if (checker) disagreements += long(compare(r.segments, checker->reference(segmentAttributes(r.analysis))).size());
}

void CorpusCoverage::add(const std::string& label, const std::vector<engine::SegmentCode>& codes,
                         const std::vector<SegmentStyle>& styles, bool complete) {
  ++characters;
  if (!complete) ++incomplete;
  CharacterTally gap{label, 0, int(styles.size())}, conflict{label, 0, int(styles.size())};
  for (std::size_t i = 0; i < styles.size() && i < codes.size(); ++i) {
    const SegmentStyle& s = styles[i];
    CodeTally& code = byCode[std::size_t(codes[i])];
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
