// bifa classify | eval phase1 | train phase1
#include "commands.h"
#include "phase1_support.h"

#include "bifa/engine/perturb.h"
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
    std::printf("  %2zu  %-22s p=%.3f  rules: %-22s segments: %s\n", i + 1, std::string(engine::name(r.name)).c_str(),
                r.confidence, std::string(engine::name(r.ruleName)).c_str(), codes.c_str());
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
};

int runEval(const Context& ctx, const EvalOptions& o) {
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
  std::vector<engine::CharacterTraces> inputs;
  for (const corpus::CorpusCharacter& ch : load.characters) {
    engine::CharacterTraces t = tracesOf(ch);
    if (o.perturbSeed >= 0) t = engine::perturb(t, std::uint64_t(o.perturbSeed) * 1000003u + ch.codePoint);
    inputs.push_back(std::move(t));
  }
  long total = 0, right = 0, rulesRight = 0;
  std::array<long, engine::kStrokeClassCount> perTotal{}, perRight{};
  std::map<std::pair<int, int>, std::vector<std::string>> confusions;
  std::vector<std::string> suspects;  // stroke-order disagreements between the sources
  double seconds = 0;
  for (std::size_t c = 0; c < inputs.size(); ++c) {
    const auto t0 = std::chrono::steady_clock::now();
    const engine::CharacterAnalysis a = analyzer.analyze(inputs[c]);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const corpus::CorpusCharacter& ch = load.characters[c];
    std::vector<int> wrong;
    for (std::size_t i = 0; i < ch.strokes.size(); ++i) {
      const engine::StrokeClass truth = *ch.strokes[i].type;
      const engine::StrokeResult& r = a.strokes[i];
      ++total;
      ++perTotal[int(truth)];
      if (r.valid && r.ruleName == truth) ++rulesRight;
      if (r.valid && r.name == truth) {
        ++right;
        ++perRight[int(truth)];
      } else {
        wrong.push_back(int(i));
        confusions[{int(truth), r.valid ? int(r.name) : -1}].push_back(ch.text);
      }
    }
    // Two wrong strokes whose predictions are each other's labels: the two
    // sources disagree on stroke order, not the classifier on shape.
    for (std::size_t x = 0; x < wrong.size(); ++x)
      for (std::size_t y = x + 1; y < wrong.size(); ++y) {
        const int i = wrong[x], j = wrong[y];
        if (a.strokes[i].name == *ch.strokes[j].type && a.strokes[j].name == *ch.strokes[i].type) {
          suspects.push_back(ch.text);
          x = y = wrong.size();
        }
      }
  }
  const auto pct = [](long a, long b) { return b ? 100.0 * double(a) / double(b) : 0.0; };
  std::printf("phase 1 on %s: %zu characters, %ld strokes%s\n", o.split.c_str(), inputs.size(), total,
              o.perturbSeed >= 0 ? (", perturbed with seed " + std::to_string(o.perturbSeed)).c_str() : "");
  std::printf("namer: %s\n", o.handRules || !analyzer.hasModel() ? "hand rules" : "learned (MLP)");
  std::printf("top-1 standard name: %.2f%% (%ld/%ld)\n", pct(right, total), right, total);
  std::printf("hand rules alone:    %.2f%% (%ld/%ld)\n", pct(rulesRight, total), rulesRight, total);
  std::printf("speed: %.0f strokes/s (phase 1 + attributes, one core)\n", double(total) / seconds);
  std::printf("\nper class:\n");
  for (int k = 0; k < engine::kStrokeClassCount; ++k)
    if (perTotal[k])
      std::printf("  %c %-24s %6ld  %6.2f%%\n", engine::letter(engine::StrokeClass(k)),
                  std::string(engine::name(engine::StrokeClass(k))).c_str(), perTotal[k], pct(perRight[k], perTotal[k]));
  std::vector<std::pair<std::pair<int, int>, std::vector<std::string>>> top(confusions.begin(), confusions.end());
  std::stable_sort(top.begin(), top.end(), [](const auto& a, const auto& b) { return a.second.size() > b.second.size(); });
  std::printf("\ntop confusions (truth -> predicted, count, examples):\n");
  for (std::size_t i = 0; i < std::min<std::size_t>(12, top.size()); ++i) {
    const auto& [key, examples] = top[i];
    std::string ex;
    for (std::size_t e = 0; e < std::min<std::size_t>(8, examples.size()); ++e) ex += examples[e];
    std::printf("  %s -> %s  %zu  %s\n", std::string(engine::name(engine::StrokeClass(key.first))).c_str(),
                key.second < 0 ? "(rejected)" : std::string(engine::name(engine::StrokeClass(key.second))).c_str(),
                examples.size(), ex.c_str());
  }
  std::printf("\nlikely stroke-order disagreements between the sources: %zu characters\n  ", suspects.size());
  for (std::size_t i = 0; i < std::min<std::size_t>(std::size_t(o.showSuspects), suspects.size()); ++i)
    std::printf("%s", suspects[i].c_str());
  std::printf("\n");
  return 0;
}

int runTrain(const Context& ctx, const std::string& output, int epochs, int hidden) {
  corpus::CorpusOptions co;
  co.split = corpus::Split::Train;  // never TEST
  corpus::CorpusLoad load = corpus::loadCorpus(ctx.dataDir, co);
  printDiagnostics(load.diagnostics);
  if (!load.ok()) return 1;
  const engine::Analyzer features;  // feature extraction only
  engine::TrainingOptions options;
  options.epochs = epochs;
  options.hidden = hidden;
  const auto sampler = [&](int epoch, std::vector<engine::TrainingSample>& out) {
    for (const corpus::CorpusCharacter& ch : load.characters) {
      engine::CharacterTraces t = tracesOf(ch);
      // Epoch 0 is clean (it also fixes the feature scaling); later epochs
      // perturb most characters the way hand traces differ from medians.
      if (epoch > 0 && (ch.codePoint + std::uint32_t(epoch)) % 4 != 0)
        t = engine::perturb(t, 7777u + std::uint64_t(epoch) * 1000003u + ch.codePoint);
      const auto f = features.features(t);
      for (std::size_t i = 0; i < f.size(); ++i)
        if (f[i]) out.push_back({*f[i], *ch.strokes[i].type});
    }
    std::fprintf(stderr, "bifa: epoch %d/%d: %zu samples\n", epoch + 1, epochs, out.size());
  };
  const engine::StrokeModel model = engine::StrokeModel::train(sampler, options);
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
      if (*json) out["characters"].push_back(analysisJson(a));
      else printTable(a);
    }
    if (*json) std::cout << out.dump(1) << "\n";
    ctx.exitCode = errors ? 1 : 0;
  });

  auto* eval = app.add_subcommand("eval", "measure a module on the corpus");
  eval->require_subcommand(1);
  auto* phase1 = eval->add_subcommand("phase1", "standard-name accuracy of phase 1 on a split");
  auto eo = std::make_shared<EvalOptions>();
  phase1->add_option("--split", eo->split, "train or test")->capture_default_str();
  phase1->add_option("--perturb", eo->perturbSeed, "perturb the medians like hand traces, with this seed");
  phase1->add_flag("--hand-rules", eo->handRules, "evaluate the hand rules as the namer");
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
  tp1->callback([&ctx, outPath, epochs, hidden] { ctx.exitCode = runTrain(ctx, *outPath, *epochs, *hidden); });
}

}  // namespace bifa::cli
