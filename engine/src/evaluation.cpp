#include "bifa/engine/evaluation.h"

#include "random_p.h"

#include "bifa/engine/perturb.h"
#include "bifa/engine/stress.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace bifa::engine {

std::vector<TrainingSample> phase1TrainingEpoch(const Analyzer& features, const std::vector<LabelledCharacter>& train,
                                                int epoch, const Phase1Augmentation& aug) {
  std::vector<TrainingSample> out;
  for (const LabelledCharacter& ch : train) {
    if (ch.labels.size() != ch.traces.strokes.size()) continue;
    CharacterTraces t = ch.traces;
    if (epoch > 0 && aug.hookShare > 0) {
      Rng rng(ch.key * 0x2545F4914F6CDD1Dull + std::uint64_t(epoch) * 7919u + 5);
      for (std::size_t i = 0; i < t.strokes.size(); ++i) {
        geometry::Polyline& p = t.strokes[i].points;
        const auto corner = hookCorner(p, ch.labels[i]);
        if (!corner || rng.uniform() >= aug.hookShare) continue;
        const double f = std::exp(rng.uniform(std::log(aug.hookMin), std::log(aug.hookMax)));
        const geometry::Point c = p[*corner];
        for (std::size_t k = *corner + 1; k < p.size(); ++k) p[k] = c + (p[k] - c) * f;
      }
    }
    // Epoch 0 is clean (it also fixes the feature scaling); later epochs
    // perturb most characters the way hand traces differ from medians.
    if (epoch > 0 && (ch.key + std::uint64_t(epoch)) % 4 != 0)
      t = perturb(t, 7777u + perturbSeed(std::uint64_t(epoch), ch.key));
    const auto f = features.features(t);
    for (std::size_t i = 0; i < f.size(); ++i)
      if (f[i]) out.push_back({*f[i], ch.labels[i]});
  }
  return out;
}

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
      if (r.valid && std::any_of(r.alternatives.begin(), r.alternatives.end(),
                                 [&](const NameAlternative& n) { return n.probability > 0 && n.name == truth; }))
        ++e.top3Right;
      if (r.valid && r.namedBy != NamedBy::Stated && r.alternatives[0].probability > 0 &&
          r.alternatives[0].name != r.ruleName) {
        const double p = r.alternatives[0].probability;
        Phase1Evaluation::Disagreement& d = e.disagreements[p < 0.6 ? 0 : p < 0.9 ? 1 : 2];
        ++d.strokes;
        d.learnedRight += r.alternatives[0].name == truth;
        d.rulesRight += r.ruleName == truth;
      }
      if (r.valid && r.namedBy == NamedBy::RulesTieBreak) {
        ++e.tieBreaks;
        const bool before = r.alternatives[0].name == truth, after = r.name == truth;
        e.tieBreakFixed += !before && after;
        e.tieBreakBroken += before && !after;
      }
      if (r.valid && r.namedBy == NamedBy::Context) {
        ++e.contextRenamed;
        const bool before = r.alternatives[0].name == truth, after = r.name == truth;
        e.contextFixed += !before && after;
        e.contextBroken += before && !after;
        e.contextExamples.push_back(ch.text);
      }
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

std::optional<StressEvaluation> evaluateUnderStress(const Analyzer& analyzer, const std::vector<LabelledCharacter>& clean,
                                                    std::string_view transform) {
  if (std::none_of(std::begin(kStressTransforms), std::end(kStressTransforms),
                   [&](const StressTransform& t) { return t.name == transform; }))
    return std::nullopt;
  std::vector<LabelledCharacter> stressed, same;
  for (std::size_t c = 0; c < clean.size(); ++c) {
    const LabelledCharacter& ch = clean[c];
    const auto s = applyStress(transform, ch.traces, ch.labels, c);
    if (!s || std::none_of(s->changed.begin(), s->changed.end(), [](bool b) { return b; })) continue;
    stressed.push_back({ch.text, s->traces, ch.labels, s->changed, ch.key});
    same.push_back({ch.text, ch.traces, ch.labels, s->changed, ch.key});
  }
  return StressEvaluation{evaluatePhase1(analyzer, stressed), evaluatePhase1(analyzer, same)};
}

StrokeModel trainPhase1(const std::vector<LabelledCharacter>& train, const TrainingOptions& options,
                        const Phase1Augmentation& augmentation,
                        const std::function<void(int epoch, std::size_t samples)>& onEpoch) {
  const Analyzer features;  // feature extraction only: the features do not depend on the namer
  return StrokeModel::train(
      [&](int epoch, std::vector<TrainingSample>& out) {
        out = phase1TrainingEpoch(features, train, epoch, augmentation);
        if (onEpoch) onEpoch(epoch, out.size());
      },
      options);
}

}  // namespace bifa::engine
