// bifa infer: phase-2 inference with a style pack (seed 000 §4.3.2).
// The pack verbs are in cmd_pack.cpp.
#include "commands.h"
#include "support.h"

#include "bifa/inference/coverage.h"
#include "bifa/inference/inference_json.h"
#include "bifa/inference/inferencer.h"
#include "bifa/inference/style_pack.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iostream>
#include <map>

namespace bifa::cli {
namespace {

struct InferOptions {
  std::string input;
  std::string style = "yan";
  bool explain = false;
  bool whyNot = false;
  bool json = false;
  bool corpus = false;
  bool check = false;
  bool handRules = false;
  std::string split = "all";
  int top = 10;
};

std::optional<inference::Inferencer> makeInferencer(const Context& ctx, const std::string& style,
                                                    engine::Analyzer analyzer) {
  inference::StylePackLoad pack = inference::loadStylePack(style, ctx.stylesDir);
  printDiagnostics(pack.diagnostics, true);
  if (!pack.ok()) return std::nullopt;
  inference::InferencerBuild build = inference::Inferencer::create(std::move(pack.pack), std::move(analyzer));
  printDiagnostics(build.diagnostics);
  return std::move(build.inferencer);
}

std::string joined(const std::vector<std::string>& xs, const char* sep = " ") {
  std::string out;
  for (const std::string& x : xs) out += (out.empty() ? "" : sep) + x;
  return out;
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::string cellText(const grids::CellExplanation& c) {
  std::string out = std::string(engine::spec(c.attribute).name) + " " + c.condition + " <- " + c.value;
  if (!c.related.empty()) out += " (" + c.related + ")";
  return out;
}

void printCharacter(const inference::Inferencer& inf, const inference::CharacterInference& r, const InferOptions& o) {
  const auto& a = r.analysis;
  std::printf("character %s: %zu strokes, %zu segments, style pack %s\n", a.id.c_str(), a.strokes.size(),
              a.segments.size(), inf.pack().name.c_str());
  std::printf("  %-3s %-3s %-4s %-6s %-14s %s\n", "seg", "str", "code", "style", "rules", "flag");
  for (std::size_t k = 0; k < a.segments.size(); ++k) {
    const inference::SegmentStyle& s = r.segments[k];
    const char* flag = s.outcome == engine::Outcome::NoStyle       ? "no style"
                       : s.outcome == engine::Outcome::Conflicting ? "several styles"
                       : s.outcome == engine::Outcome::Agreeing    ? "several rules agree"
                                                                   : "";
    std::printf("  %-3zu %-3d %-4s %-6s %-14s %s\n", k + 1, a.segments[k].stroke + 1,
                std::string(engine::name(a.segments[k].code)).c_str(),
                s.style ? s.style->c_str() : (s.styles.empty() ? "-" : joined(s.styles, "|").c_str()),
                s.rules.empty() ? "-" : joined(s.rules).c_str(), flag);
    const engine::SegmentAttributes& attrs = a.segments[k].attributes;
    if (o.explain)
      for (const grids::RowExplanation& e : inf.explain(attrs, s.rules)) {
        std::printf("        %s -> %s:", e.ruleId.c_str(), e.style.c_str());
        for (std::size_t c = 0; c < e.cells.size(); ++c) std::printf("%s %s", c ? ";" : "", cellText(e.cells[c]).c_str());
        std::printf("\n");
      }
    if (o.whyNot)
      for (const grids::NearMiss& m : inf.whyNot(attrs))
        std::printf("        not %s -> %s: %s fails%s, %d failing cell%s\n", m.ruleId.c_str(), m.style.c_str(),
                    cellText(m.firstFailure).c_str(), m.distance ? (" by " + number(*m.distance)).c_str() : "",
                    m.failingCells, m.failingCells == 1 ? "" : "s");
  }
  printDiagnostics(a.diagnostics);
  printDiagnostics(r.diagnostics, true, a.id);
}

int runCharacters(const Context& ctx, const InferOptions& o) {
  std::vector<engine::CharacterTraces> traces;
  bool ok = loadInput(ctx, o.input, traces);
  auto inf = makeInferencer(ctx, o.style, makeAnalyzer(o.handRules));
  if (!inf) return 1;
  nlohmann::json out = {{"format", "bifa-infer/1"}, {"style", inf->pack().name}, {"characters", nlohmann::json::array()}};
  for (const engine::CharacterTraces& t : traces) {
    const inference::CharacterInference r = inf->infer(t);
    ok = ok && !hasErrors(r.analysis.diagnostics) && !hasErrors(r.diagnostics);
    if (o.json) out["characters"].push_back(inference::characterJson(*inf, r, {o.explain, o.whyNot}));
    else printCharacter(*inf, r, o);
  }
  if (o.json) std::cout << out.dump(1) << "\n";
  return ok ? 0 : 1;
}

void printTop(const char* title, const std::vector<inference::CharacterTally>& tallies, int top) {
  std::printf("\n%s:\n", title);
  const std::vector<inference::CharacterTally> shown = inference::mostAffected(tallies, top);
  for (const inference::CharacterTally& c : shown) std::printf("  %s  %d of %d segments\n", c.label.c_str(), c.count, c.segments);
  if (shown.empty()) std::printf("  (none)\n");
}

int runCorpus(const Context& ctx, const InferOptions& o) {
  corpus::CorpusOptions co;
  if (o.split == "train") co.split = corpus::Split::Train;
  else if (o.split == "test") co.split = corpus::Split::Test;
  else if (o.split != "all") {
    std::cerr << "bifa: error: --split must be train, test or all\n";
    return 2;
  }
  corpus::CorpusLoad load = corpus::loadCorpus(ctx.dataDir, co);
  printDiagnostics(load.diagnostics);
  if (!load.ok()) return 1;
  // Phase 1 as `bifa infer 永`, render, the workbench and the embed API run
  // it (the default options, the hand rules breaking the namer's unsure
  // ties), so the corpus figures are those of the pipeline users run.
  auto inf = makeInferencer(ctx, o.style, makeAnalyzer(o.handRules));
  if (!inf) return 1;

  inference::CorpusCoverage cov;
  double seconds = 0, cpuSeconds = 0;
  for (const corpus::CorpusCharacter& ch : load.characters) {
    const engine::CharacterTraces traces = tracesOf(ch);
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    const inference::CharacterInference r = inf->infer(traces);
    cpuSeconds += double(std::clock() - c0) / CLOCKS_PER_SEC;
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    cov.add(ch.text, r, o.check ? &*inf : nullptr);
  }
  std::printf("inference with style pack %s on %s: %zu characters, %ld segments (strokes)\n", inf->pack().name.c_str(),
              o.split.c_str(), load.characters.size(), cov.segments);
  std::printf("exactly one style: %6.2f%% (%ld; of which %ld by several agreeing rules)\n",
              cov.percent(cov.single + cov.agreeing), cov.single + cov.agreeing, cov.agreeing);
  std::printf("no style:          %6.2f%% (%ld)\n", cov.percent(cov.none), cov.none);
  std::printf("several styles:    %6.2f%% (%ld)\n", cov.percent(cov.conflicting), cov.conflicting);
  if (cov.incomplete) std::printf("incomplete CLIPS runs: %ld characters\n", cov.incomplete);
  std::printf("speed: %.0f characters/s per CPU second, %.0f per wall second (phase 1 + attributes + CLIPS, one core)\n",
              double(load.characters.size()) / cpuSeconds, double(load.characters.size()) / seconds);
  if (o.check)
    std::printf("differential check (CLIPS vs reference evaluator): %ld disagreeing segments\n", cov.disagreements);
  std::printf("\nby INPUT code (segments, no style, several styles):\n");
  for (int k = 0; k < engine::kSegmentCodeCount; ++k) {
    const inference::CodeTally& t = cov.byCode[std::size_t(k)];
    if (t.segments)
      std::printf("  %-3s %7ld %7ld %7ld\n", std::string(engine::name(engine::SegmentCode(k))).c_str(), t.segments,
                  t.noStyle, t.conflicting);
  }
  std::printf("\nfirings per rule (row, INPUT, style, count):\n");
  for (const grids::Row& row : inf->pack().grid.rows) {
    const auto it = cov.firings.find(row.id);
    std::printf("  %-4s %-4s %s %7ld\n", row.id.c_str(), row.cells[0].text.c_str(), row.style.c_str(),
                it == cov.firings.end() ? 0L : it->second);
  }
  printTop("characters most affected by gaps (segments with no style)", cov.gaps, o.top);
  printTop("characters most affected by conflicts (segments with several styles)", cov.conflicts, o.top);
  return o.check && cov.disagreements ? 1 : 0;
}

}  // namespace

void addInferCommands(CLI::App& app, Context& ctx) {
  auto o = std::make_shared<InferOptions>();
  auto* infer = app.add_subcommand("infer", "phase 2: each segment's style from a style pack's rules (CLIPS)");
  infer->add_option("input", o->input, "characters (looked up in the corpus) or a bifa-traces/1 .json file");
  infer->add_option("--style", o->style, "style pack: a name under the styles folder, or a folder")->capture_default_str();
  infer->add_flag("--explain", o->explain, "for each fired rule, each cell's condition and the value that met it");
  infer->add_flag("--why-not", o->whyNot, "for the other rules of the same INPUT, the first failing cell and by how much");
  infer->add_flag("--json", o->json, "JSON output: bifa classify --json's structure plus style and rules per segment");
  infer->add_flag("--corpus", o->corpus, "run over the corpus and report coverage, firings, gaps and conflicts");
  infer->add_option("--split", o->split, "with --corpus: train, test or all")->capture_default_str();
  infer->add_flag("--check", o->check, "with --corpus: also compare every segment with the reference evaluator");
  infer->add_option("--top", o->top, "with --corpus: how many gap / conflict characters to list")->capture_default_str();
  infer->add_flag("--hand-rules", o->handRules, "name strokes with the hand rules instead of the learned model");
  infer->callback([&ctx, o] {
    if (o->corpus == !o->input.empty()) {
      std::cerr << "bifa: error: give either characters / a traces file, or --corpus\n";
      ctx.exitCode = 2;
      return;
    }
    ctx.exitCode = o->corpus ? runCorpus(ctx, *o) : runCharacters(ctx, *o);
  });
}

}  // namespace bifa::cli
