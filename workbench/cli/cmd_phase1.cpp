// bifa classify | eval phase1 | train phase1
#include "commands.h"
#include "support.h"

#include "bifa/corpus/kanjivg.h"
#include "bifa/engine/analysis_json.h"

#include "bifa/engine/evaluation.h"
#include "bifa/engine/perturb.h"
#include "bifa/engine/stress.h"
#include "bifa/engine/segmentation.h"
#include "bifa/engine/stroke_model.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <map>

namespace bifa::cli {
namespace {

void printTable(const engine::CharacterAnalysis& a) {
  std::cout << "character " << a.id << ": " << a.strokes.size() << " strokes, " << a.segments.size()
            << " segments\n";
  for (std::size_t i = 0; i < a.strokes.size(); ++i) {
    const engine::StrokeResult& r = a.strokes[i];
    if (!r.valid) {
      std::printf("  %2zu  (rejected)\n", i + 1);
      continue;
    }
    std::string codes;
    for (int k = 0; k < r.segmentCount; ++k) codes += std::string(k ? " " : "") + std::string(engine::name(a.segments[r.firstSegment + k].code));
    std::printf("  %2zu  %-22s p=%.3f  rules: %-22s segments: %s%s\n", i + 1, std::string(engine::name(r.name)).c_str(),
                r.confidence, std::string(engine::name(r.ruleName)).c_str(), codes.c_str(),
                r.namedBy == engine::NamedBy::Stated    ? "  (name stated in the traces)"
                : r.namedBy == engine::NamedBy::Context ? "  (renamed by a context check)"
                : r.namedBy == engine::NamedBy::RulesTieBreak
                    ? "  (the learned namer was unsure; the hand rules chose its second name)"
                    : "");
  }
  std::printf("  %-3s %-3s", "seg", "str");
  for (const engine::AttributeSpec& s : engine::kAttributeSchema) std::printf(" %7s", std::string(s.name).c_str());
  std::printf("\n");
  for (std::size_t k = 0; k < a.segments.size(); ++k) {
    const engine::Segment& s = a.segments[k];
    std::printf("  %-3zu %-3d", k + 1, s.stroke + 1);
    for (const engine::AttributeSpec& spec : engine::kAttributeSchema) {
      if (spec.type == engine::AttrType::Real) std::printf(" %7.1f", s.attributes.number(spec.id));
      else if (spec.type == engine::AttrType::Integer) std::printf(" %7d", int(s.attributes.number(spec.id)));
      else std::printf(" %7s", s.attributes.symbol(spec.id).c_str());
    }
    std::printf("\n");
  }
  printDiagnostics(a.diagnostics);
}

struct EvalOptions {
  std::string split = "test";
  long perturbSeed = -1;
  bool handRules = false;
  int showSuspects = 1000;
  std::string stress;  // a transform of engine/stress.h, or "all"
  std::string source = "corpus";  // or "kanjivg", the outside source
};

const auto pct = [](long a, long b) { return b ? 100.0 * double(a) / double(b) : 0.0; };

void printPerClass(const engine::Phase1Evaluation& e) {
  for (int k = 0; k < engine::kStrokeClassCount; ++k)
    if (e.perTotal[std::size_t(k)])
      std::printf("  %c %-24s %6ld  %6.2f%%\n", engine::letter(engine::StrokeClass(k)),
                  std::string(engine::name(engine::StrokeClass(k))).c_str(), e.perTotal[std::size_t(k)],
                  pct(e.perRight[std::size_t(k)], e.perTotal[std::size_t(k)]));
}

// Where the learned namer and the hand rules disagree, who is right, by the
// learned namer's probability.
void printDisagreements(const engine::Phase1Evaluation& e) {
  static constexpr const char* kBands[] = {"p < 0.6", "0.6 <= p < 0.9", "p >= 0.9"};
  std::printf("learned namer and hand rules disagree (by the learned namer's p): strokes, learned right, rules right\n");
  for (std::size_t b = 0; b < 3; ++b) {
    const auto& d = e.disagreements[b];
    std::printf("  %-15s %6ld  %6ld (%.1f%%)  %6ld (%.1f%%)\n", kBands[b], d.strokes, d.learnedRight,
                pct(d.learnedRight, d.strokes), d.rulesRight, pct(d.rulesRight, d.strokes));
  }
}

void printConfusions(const engine::Phase1Evaluation& e, std::size_t count) {
  const auto top = e.topConfusions();
  for (std::size_t i = 0; i < std::min(count, top.size()); ++i) {
    const auto& [key, examples] = top[i];
    std::string ex;
    for (std::size_t k = 0; k < std::min<std::size_t>(8, examples.size()); ++k) ex += examples[k];
    std::printf("  %s -> %s  %zu  %s\n", std::string(engine::name(engine::StrokeClass(key.first))).c_str(),
                key.second < 0 ? "(rejected)" : std::string(engine::name(engine::StrokeClass(key.second))).c_str(),
                examples.size(), ex.c_str());
  }
}

// --stress: each transform's accuracy on the strokes it changed, beside the
// clean accuracy on the same strokes (the baseline, measured in the same run).
int runStress(const engine::Analyzer& analyzer, const std::vector<engine::LabelledCharacter>& clean,
              const EvalOptions& o) {
  std::vector<engine::StressTransform> chosen;
  for (const engine::StressTransform& t : engine::kStressTransforms)
    if (o.stress == "all" || o.stress == t.name) chosen.push_back(t);
  if (chosen.empty()) {
    std::cerr << "bifa: error: unknown --stress '" << o.stress << "'; one of: all";
    for (const engine::StressTransform& t : engine::kStressTransforms) std::cerr << ", " << t.name;
    std::cerr << "\n";
    return 2;
  }
  std::vector<engine::Phase1Evaluation> results;
  std::printf("phase 1 under stress on %s (%zu characters), namer: %s\n", o.split.c_str(), clean.size(),
              o.handRules || !analyzer.hasModel() ? "hand rules" : "learned (MLP)");
  std::printf("  %-10s %8s %9s %9s  %s\n", "transform", "strokes", "stressed", "clean", "what it does");
  for (const engine::StressTransform& t : chosen) {
    const engine::StressEvaluation e = *engine::evaluateUnderStress(analyzer, clean, t.name);
    std::printf("  %-10s %8ld %8.2f%% %8.2f%%  %s (context checks renamed %ld: %ld fixed, %ld broken; "
                "tie-break renamed %ld: %ld fixed, %ld broken)\n",
                std::string(t.name).c_str(), e.stressed.total, 100 * e.stressed.accuracy(), 100 * e.clean.accuracy(),
                std::string(t.note).c_str(), e.stressed.contextRenamed, e.stressed.contextFixed,
                e.stressed.contextBroken, e.stressed.tieBreaks, e.stressed.tieBreakFixed, e.stressed.tieBreakBroken);
    results.push_back(e.stressed);
  }
  for (std::size_t r = 0; r < results.size(); ++r) {
    std::printf("\n%s, per class (strokes changed, accuracy):\n", std::string(chosen[r].name).c_str());
    printPerClass(results[r]);
    std::printf("  top confusions:\n");
    printConfusions(results[r], 6);
  }
  return 0;
}

// --source kanjivg: the namer on centre lines that other people drew by hand
// (corpus/kanjivg.h), labelled by cnchar's names; the figure that decides
// whether phase 1 holds for how people write. Scored on every stroke, and on
// the strokes where KanjiVG's own stroke type agrees with cnchar's name.
int runExternal(const Context& ctx, const EvalOptions& o) {
  std::optional<corpus::Split> split;
  if (o.split == "test") split = corpus::Split::Test;
  if (o.split == "train") split = corpus::Split::Train;
  corpus::KanjiVGSet set = corpus::loadKanjiVGSet(ctx.dataDir, split);
  printDiagnostics(set.diagnostics);
  if (set.characters.empty()) return 1;
  const engine::Analyzer analyzer = makeAnalyzer(o.handRules);
  const engine::Phase1Evaluation all = engine::evaluatePhase1(analyzer, set.characters);
  std::vector<engine::LabelledCharacter> agreedOnly = std::move(set.characters);
  for (std::size_t i = 0; i < agreedOnly.size(); ++i) agreedOnly[i].counted = set.agreed[i];
  const engine::Phase1Evaluation agreed = engine::evaluatePhase1(analyzer, agreedOnly);
  std::printf("phase 1 on KanjiVG, hand-drawn centre lines (split: %s): %ld files, %ld named by cnchar-order, "
              "%ld left out (stroke counts differ), %zu characters\n",
              o.split.c_str(), set.files, set.inCnchar, set.countsDiffer, agreedOnly.size());
  std::printf("namer: %s\n", o.handRules || !analyzer.hasModel() ? "hand rules" : "learned (MLP)");
  std::printf("top-1 standard name, every stroke:              %.2f%% (%ld/%ld)\n", pct(all.right, all.total),
              all.right, all.total);
  std::printf("top-1 standard name, where the sources agree:   %.2f%% (%ld/%ld)\n", pct(agreed.right, agreed.total),
              agreed.right, agreed.total);
  std::printf("hand rules alone, where the sources agree:      %.2f%% (%ld/%ld)\n",
              pct(agreed.rulesRight, agreed.total), agreed.rulesRight, agreed.total);
  std::printf("learned namer's top 3 holds the name, where the sources agree: %.2f%%\n",
              pct(agreed.top3Right, agreed.total));
  std::printf("context checks (every stroke): %ld renamed, %ld fixed, %ld broken\n", all.contextRenamed,
              all.contextFixed, all.contextBroken);
  std::printf("hand rules' tie-break, where the sources agree: %ld strokes renamed, %ld fixed, %ld broken\n",
              agreed.tieBreaks, agreed.tieBreakFixed, agreed.tieBreakBroken);
  printDisagreements(agreed);
  std::printf("\nper class, where the sources agree:\n");
  printPerClass(agreed);
  std::printf("\ntop confusions where the sources agree (truth -> predicted, count, examples):\n");
  printConfusions(agreed, 16);
  return 0;
}

int runEval(const Context& ctx, const EvalOptions& o) {
  if (o.source != "corpus" && o.source != "kanjivg") {
    std::cerr << "bifa: error: --source must be corpus or kanjivg\n";
    return 2;
  }
  if (o.source == "kanjivg" && (o.split == "test" || o.split == "train" || o.split == "all") && o.stress.empty() &&
      o.perturbSeed < 0)
    return runExternal(ctx, o);
  if (o.source == "kanjivg") {
    std::cerr << "bifa: error: --source kanjivg takes --split train|test|all and --hand-rules only\n";
    return 2;
  }
  if (o.split != "test" && o.split != "train") {
    std::cerr << "bifa: error: --split must be train or test\n";
    return 2;
  }
  corpus::CorpusOptions co;
  co.split = o.split == "test" ? corpus::Split::Test : corpus::Split::Train;
  corpus::CorpusLoad load = corpus::loadCorpus(ctx.dataDir, co);
  printDiagnostics(load.diagnostics);
  if (!load.ok()) return 1;
  const engine::Analyzer analyzer = makeAnalyzer(o.handRules);
  std::vector<engine::LabelledCharacter> inputs;
  for (const corpus::CorpusCharacter& ch : load.characters) {
    std::optional<engine::LabelledCharacter> l = corpus::labelledCharacter(ch);
    if (!l) continue;
    if (o.perturbSeed >= 0) l->traces = engine::perturb(l->traces, engine::perturbSeed(std::uint64_t(o.perturbSeed), l->key));
    inputs.push_back(std::move(*l));
  }
  if (!o.stress.empty()) return runStress(analyzer, inputs, o);
  const engine::Phase1Evaluation e = engine::evaluatePhase1(analyzer, inputs);
  std::printf("phase 1 on %s: %zu characters, %ld strokes%s\n", o.split.c_str(), inputs.size(), e.total,
              o.perturbSeed >= 0 ? (", perturbed with seed " + std::to_string(o.perturbSeed)).c_str() : "");
  std::printf("namer: %s\n", o.handRules || !analyzer.hasModel() ? "hand rules" : "learned (MLP)");
  std::printf("top-1 standard name: %.2f%% (%ld/%ld)\n", pct(e.right, e.total), e.right, e.total);
  std::printf("hand rules alone:    %.2f%% (%ld/%ld)\n", pct(e.rulesRight, e.total), e.rulesRight, e.total);
  std::string renamed;
  for (const std::string& c : e.contextExamples) renamed += c;
  std::printf("context checks:      %ld strokes renamed, %ld of them fixed, %ld broken%s%s\n", e.contextRenamed,
              e.contextFixed, e.contextBroken, renamed.empty() ? "" : ": ", renamed.c_str());
  std::printf("hand rules' tie-break: %ld strokes renamed, %ld of them fixed, %ld broken\n", e.tieBreaks,
              e.tieBreakFixed, e.tieBreakBroken);
  std::printf("learned namer's top 3 holds the name: %.2f%%\n", pct(e.top3Right, e.total));
  printDisagreements(e);
  std::printf("speed: %.0f strokes/s (phase 1 + attributes, one core)\n", double(e.total) / e.seconds);
  std::printf("\nper class:\n");
  printPerClass(e);
  std::printf("\ntop confusions (truth -> predicted, count, examples):\n");
  printConfusions(e, 12);
  std::printf("\nlikely stroke-order disagreements between the sources: %zu characters\n  ", e.orderSuspects.size());
  for (std::size_t i = 0; i < std::min<std::size_t>(std::size_t(o.showSuspects), e.orderSuspects.size()); ++i)
    std::printf("%s", e.orderSuspects[i].c_str());
  std::printf("\n");
  return 0;
}

int runTrain(const Context& ctx, const std::string& output, int epochs, int hidden,
             const engine::Phase1Augmentation& augmentation) {
  corpus::CorpusOptions co;
  co.split = corpus::Split::Train;  // never TEST
  corpus::CorpusLoad load = corpus::loadCorpus(ctx.dataDir, co);
  printDiagnostics(load.diagnostics);
  if (!load.ok()) return 1;
  engine::TrainingOptions options;
  options.epochs = epochs;
  options.hidden = hidden;
  std::vector<engine::LabelledCharacter> train;
  for (const corpus::CorpusCharacter& ch : load.characters)
    if (std::optional<engine::LabelledCharacter> l = corpus::labelledCharacter(ch)) train.push_back(std::move(*l));
  const engine::StrokeModel model = engine::trainPhase1(train, options, augmentation, [&](int epoch, std::size_t n) {
    std::fprintf(stderr, "bifa: epoch %d/%d: %zu samples\n", epoch + 1, epochs, n);
  });
  Diagnostics diags;
  if (!model.save(output, diags)) {
    printDiagnostics(diags);
    return 1;
  }
  std::printf("wrote %s (%d hidden units, %d epochs, %zu TRAIN characters)\n", output.c_str(), model.hidden(), epochs,
              load.characters.size());
  return 0;
}

}  // namespace

void addPhase1Commands(CLI::App& app, Context& ctx) {
  auto* classify = app.add_subcommand("classify", "phase 1 and the attribute set for characters or a traces file");
  auto input = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  auto rules = std::make_shared<bool>(false);
  classify->add_option("input", *input, "characters (looked up in the corpus) or a bifa-traces/1 .json file")->required();
  classify->add_flag("--json", *json, "JSON output (see docs/formats.md)");
  classify->add_flag("--hand-rules", *rules, "name strokes with the hand rules instead of the learned model");
  classify->callback([&ctx, input, json, rules] {
    std::vector<engine::CharacterTraces> traces;
    const bool ok = loadInput(ctx, *input, traces);
    const engine::Analyzer analyzer = makeAnalyzer(*rules);
    nlohmann::json out = {{"format", "bifa-classify/1"}, {"characters", nlohmann::json::array()}};
    bool errors = !ok;
    for (const engine::CharacterTraces& t : traces) {
      const engine::CharacterAnalysis a = analyzer.analyze(t);
      errors = errors || hasErrors(a.diagnostics);
      if (*json) out["characters"].push_back(engine::analysisJson(a));
      else printTable(a);
    }
    if (*json) std::cout << out.dump(1) << "\n";
    ctx.exitCode = errors ? 1 : 0;
  });

  CLI::App* eval = evalCommand(app);
  auto* phase1 = eval->add_subcommand("phase1", "standard-name accuracy of phase 1 on a split");
  auto eo = std::make_shared<EvalOptions>();
  phase1->add_option("--split", eo->split, "train or test")->capture_default_str();
  phase1->add_option("--perturb", eo->perturbSeed, "perturb the medians like hand traces, with this seed");
  phase1->add_flag("--hand-rules", eo->handRules, "evaluate the hand rules as the namer");
  phase1->add_option("--source", eo->source,
                     "corpus (hanzi-writer-data's medians) or kanjivg (hand-drawn centre lines from outside; "
                     "--split all for every character)")
      ->capture_default_str();
  phase1->add_option("--stress", eo->stress,
                     "label-preserving transform of the traces: hook-0.35, hook-0.5, hook-1.5, length, angle, "
                     "curvature, small, component, tablet, or all");
  phase1->callback([&ctx, eo] { ctx.exitCode = runEval(ctx, *eo); });

  auto* train = app.add_subcommand("train", "build a learned model from TRAIN");
  train->require_subcommand(1);
  auto* tp1 = train->add_subcommand("phase1", "train the phase-1 namer (deterministic)");
  auto outPath = std::make_shared<std::string>(defaultModelPath().string());
  auto epochs = std::make_shared<int>(engine::TrainingOptions{}.epochs);
  tp1->add_option("-o,--output", *outPath, "model file")->capture_default_str();
  tp1->add_option("--epochs", *epochs, "training epochs")->capture_default_str();
  auto hidden = std::make_shared<int>(engine::TrainingOptions{}.hidden);
  tp1->add_option("--hidden", *hidden, "hidden units")->capture_default_str();
  auto aug = std::make_shared<engine::Phase1Augmentation>();
  tp1->add_option("--hook-share", aug->hookShare, "share of hooked strokes whose hook is rescaled per epoch (0: off)")
      ->capture_default_str();
  tp1->callback([&ctx, outPath, epochs, hidden, aug] { ctx.exitCode = runTrain(ctx, *outPath, *epochs, *hidden, *aug); });
}

}  // namespace bifa::cli
