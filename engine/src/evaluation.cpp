#include "bifa/engine/evaluation.h"

#include <algorithm>
#include <chrono>

namespace bifa::engine {

std::vector<std::pair<std::pair<int, int>, std::vector<std::string>>> Phase1Evaluation::topConfusions() const {
  std::vector<std::pair<std::pair<int, int>, std::vector<std::string>>> top(confusions.begin(), confusions.end());
  std::stable_sort(top.begin(), top.end(), [](const auto& a, const auto& b) { return a.second.size() > b.second.size(); });
  return top;
}

Phase1Evaluation evaluatePhase1(const Analyzer& analyzer, const std::vector<LabelledCharacter>& characters) {
  Phase1Evaluation e;
  for (const LabelledCharacter& ch : characters) {
    if (ch.labels.size() != ch.traces.strokes.size()) continue;
    const auto t0 = std::chrono::steady_clock::now();
    const CharacterAnalysis a = analyzer.analyze(ch.traces);
    e.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::vector<int> wrong;
    for (std::size_t i = 0; i < ch.labels.size(); ++i) {
      if (!ch.counted.empty() && !ch.counted[i]) continue;
      const StrokeClass truth = ch.labels[i];
      const StrokeResult& r = a.strokes[i];
      ++e.total;
      ++e.perTotal[std::size_t(truth)];
      if (r.valid && r.ruleName == truth) ++e.rulesRight;
      if (r.valid && r.name == truth) {
        ++e.right;
        ++e.perRight[std::size_t(truth)];
      } else {
        wrong.push_back(int(i));
        e.confusions[{int(truth), r.valid ? int(r.name) : -1}].push_back(ch.text);
      }
    }
    for (std::size_t x = 0; x < wrong.size(); ++x)
      for (std::size_t y = x + 1; y < wrong.size(); ++y) {
        const auto i = std::size_t(wrong[x]), j = std::size_t(wrong[y]);
        if (a.strokes[i].name == ch.labels[j] && a.strokes[j].name == ch.labels[i]) {
          e.orderSuspects.push_back(ch.text);
          x = y = wrong.size();
        }
      }
  }
  return e;
}

}  // namespace bifa::engine
