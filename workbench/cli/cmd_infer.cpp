// bifa infer | bifa pack export: phase-2 inference with a style pack
// (seed 000 §4.3.2) and style-pack export (docs/style-pack.md).
#include "commands.h"
#include "phase1_support.h"

#include "bifa/engine/stroke_model.h"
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
  for (const Diagnostic& d : pack.diagnostics)
    if (d.severity != Severity::Info) std::cerr << "bifa: " << format(d) << "\n";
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

nlohmann::json cellJson(const grids::CellExplanation& c) {
  nlohmann::json j = {{"attribute", std::string(engine::spec(c.attribute).name)},
                      {"condition", c.condition},
                      {"value", c.value},
                      {"holds", c.holds}};
  if (!c.related.empty()) j["related"] = c.related;
  return j;
}

nlohmann::json explainJson(const std::vector<grids::RowExplanation>& rows) {
  nlohmann::json out = nlohmann::json::array();
  for (const grids::RowExplanation& r : rows) {
    nlohmann::json cells = nlohmann::json::array();
    for (const grids::CellExplanation& c : r.cells) cells.push_back(cellJson(c));
    out.push_back({{"rule", r.ruleId}, {"style", r.style}, {"cells", cells}});
  }
  return out;
}

nlohmann::json whyNotJson(const std::vector<grids::NearMiss>& misses) {
  nlohmann::json out = nlohmann::json::array();
  for (const grids::NearMiss& m : misses) {
    nlohmann::json j = {{"rule", m.ruleId}, {"style", m.style}, {"first_failure", cellJson(m.firstFailure)},
                        {"failing_cells", m.failingCells}};
    j["distance"] = m.distance ? nlohmann::json(*m.distance) : nlohmann::json(nullptr);
    out.push_back(j);
  }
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
  for (const Diagnostic& d : r.diagnostics)
    if (d.severity != Severity::Info) std::cerr << "bifa: " << a.id << ": " << format(d) << "\n";
}

nlohmann::json characterJson(const inference::Inferencer& inf, const inference::CharacterInference& r,
                             const InferOptions& o) {
  nlohmann::json c = analysisJson(r.analysis);
  for (std::size_t i = 0; i < r.analysis.strokes.size(); ++i) {
    const engine::StrokeResult& sr = r.analysis.strokes[i];
    if (!sr.valid) continue;
    for (int k = 0; k < sr.segmentCount; ++k) {
      const std::size_t seg = std::size_t(sr.firstSegment + k);
      const inference::SegmentStyle& s = r.segments[seg];
      nlohmann::json& j = c["strokes"][i]["segments"][std::size_t(k)];
      j["style"] = s.style ? nlohmann::json(*s.style) : nlohmann::json(nullptr);
      j["rules"] = s.rules;
      j["outcome"] = engine::outcomeName(s.outcome);
      if (s.styles.size() > 1) j["styles"] = s.styles;
      const engine::SegmentAttributes& attrs = r.analysis.segments[seg].attributes;
      if (o.explain) j["explain"] = explainJson(inf.explain(attrs, s.rules));
      if (o.whyNot) j["why_not"] = whyNotJson(inf.whyNot(attrs));
    }
  }
  c["complete"] = r.complete;
  for (const Diagnostic& d : r.diagnostics)
    c["diagnostics"].push_back({{"severity", severityName(d.severity)}, {"code", d.code}, {"message", d.message},
                                {"path", d.where.path}});
  return c;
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
    if (o.json) out["characters"].push_back(characterJson(*inf, r, o));
    else printCharacter(*inf, r, o);
  }
  if (o.json) std::cout << out.dump(1) << "\n";
  return ok ? 0 : 1;
}

struct CharacterCount {
  std::string text;
  int count = 0;
  int segments = 0;
};

void printTop(const char* title, std::vector<CharacterCount> xs, int top) {
  // Corpus order is code-point order; stable_sort keeps it among ties.
  std::stable_sort(xs.begin(), xs.end(), [](const auto& a, const auto& b) { return a.count > b.count; });
  std::printf("\n%s:\n", title);
  int shown = 0;
  for (const CharacterCount& c : xs) {
    if (c.count == 0 || shown++ == top) break;
    std::printf("  %s  %d of %d segments\n", c.text.c_str(), c.count, c.segments);
  }
  if (shown == 0) std::printf("  (none)\n");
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
  engine::Analyzer analyzer;
  if (!o.handRules) {
    Diagnostics diags;
    auto model = engine::StrokeModel::load(defaultModelPath(), diags);
    printDiagnostics(diags);
    engine::AnalyzerOptions ao;
    ao.ruleNames = false;  // the hand-rule names are not used by inference
    if (model) analyzer = engine::Analyzer(std::make_shared<const engine::StrokeModel>(std::move(*model)), ao);
    else std::cerr << "bifa: falling back to the hand rules\n";
  }
  auto inf = makeInferencer(ctx, o.style, analyzer);
  if (!inf) return 1;

  long segments = 0, single = 0, agreeing = 0, none = 0, conflicting = 0, disagreements = 0, incomplete = 0;
  std::map<std::string, long> firings;
  std::vector<CharacterCount> gaps, conflicts;
  // Per INPUT code: segments, no style, several styles (where the grid has holes).
  std::array<std::array<long, 3>, engine::kSegmentCodeCount> byCode{};
  double seconds = 0, cpuSeconds = 0;
  for (const corpus::CorpusCharacter& ch : load.characters) {
    const engine::CharacterTraces traces = tracesOf(ch);
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    const inference::CharacterInference r = inf->infer(traces);
    cpuSeconds += double(std::clock() - c0) / CLOCKS_PER_SEC;
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!r.complete) ++incomplete;
    CharacterCount g{ch.text, 0, int(r.segments.size())}, c{ch.text, 0, int(r.segments.size())};
    for (std::size_t i = 0; i < r.segments.size(); ++i) {
      const inference::SegmentStyle& s = r.segments[i];
      auto& code = byCode[std::size_t(r.analysis.segments[i].code)];
      ++code[0];
      code[1] += s.outcome == engine::Outcome::NoStyle;
      code[2] += s.outcome == engine::Outcome::Conflicting;
      ++segments;
      switch (s.outcome) {
        case engine::Outcome::NoStyle: ++none; ++g.count; break;
        case engine::Outcome::Single: ++single; break;
        case engine::Outcome::Agreeing: ++agreeing; break;
        case engine::Outcome::Conflicting: ++conflicting; ++c.count; break;
      }
      for (const std::string& rule : s.rules) ++firings[rule];
    }
    gaps.push_back(g);
    conflicts.push_back(c);
    if (o.check) {
      const auto attrs = inference::segmentAttributes(r.analysis);
      disagreements += long(inference::compare(r.segments, inf->reference(attrs)).size());
    }
  }
  const auto pct = [&](long n) { return segments ? 100.0 * double(n) / double(segments) : 0.0; };
  std::printf("inference with style pack %s on %s: %zu characters, %ld segments (strokes)\n", inf->pack().name.c_str(),
              o.split.c_str(), load.characters.size(), segments);
  std::printf("exactly one style: %6.2f%% (%ld; of which %ld by several agreeing rules)\n", pct(single + agreeing),
              single + agreeing, agreeing);
  std::printf("no style:          %6.2f%% (%ld)\n", pct(none), none);
  std::printf("several styles:    %6.2f%% (%ld)\n", pct(conflicting), conflicting);
  if (incomplete) std::printf("incomplete CLIPS runs: %ld characters\n", incomplete);
  std::printf("speed: %.0f characters/s per CPU second, %.0f per wall second (phase 1 + attributes + CLIPS, one core)\n",
              double(load.characters.size()) / cpuSeconds, double(load.characters.size()) / seconds);
  if (o.check) std::printf("differential check (CLIPS vs reference evaluator): %ld disagreeing segments\n", disagreements);
  std::printf("\nby INPUT code (segments, no style, several styles):\n");
  for (int k = 0; k < engine::kSegmentCodeCount; ++k)
    if (byCode[std::size_t(k)][0])
      std::printf("  %-3s %7ld %7ld %7ld\n", std::string(engine::name(engine::SegmentCode(k))).c_str(),
                  byCode[std::size_t(k)][0], byCode[std::size_t(k)][1], byCode[std::size_t(k)][2]);
  std::printf("\nfirings per rule (row, INPUT, style, count):\n");
  for (const grids::Row& row : inf->pack().grid.rows) {
    const auto it = firings.find(row.id);
    std::printf("  %-4s %-4s %s %7ld\n", row.id.c_str(), row.cells[0].text.c_str(), row.style.c_str(),
                it == firings.end() ? 0L : it->second);
  }
  printTop("characters most affected by gaps (segments with no style)", gaps, o.top);
  printTop("characters most affected by conflicts (segments with several styles)", conflicts, o.top);
  return o.check && disagreements ? 1 : 0;
}

int runExport(const Context& ctx, const std::string& style, const std::string& output) {
  inference::StylePackLoad pack = inference::loadStylePack(style, ctx.stylesDir);
  for (const Diagnostic& d : pack.diagnostics)
    if (d.severity != Severity::Info) std::cerr << "bifa: " << format(d) << "\n";
  if (!pack.ok()) return 1;
  if (output.size() > 5 && output.substr(output.size() - 5) == ".json") {
    inference::PackExport bundle = inference::exportBundle(pack.pack);
    printDiagnostics(bundle.diagnostics);
    if (!bundle.ok()) return 1;
    std::ofstream out(output, std::ios::binary | std::ios::trunc);
    out << bundle.text;
    out.close();
    if (!out) {
      std::cerr << "bifa: error: cannot write " << output << "\n";
      return 1;
    }
    std::printf("wrote %s (bifa-pack/1 bundle of %s, %zu rules)\n", output.c_str(), pack.pack.name.c_str(),
                pack.pack.grid.rows.size());
    return 0;
  }
  const Diagnostics diags = inference::exportFolder(pack.pack, output);
  printDiagnostics(diags);
  if (hasErrors(diags)) return 1;
  std::printf("wrote %s/ (pack.json, grid.csv, %s.clp%s)\n", output.c_str(), pack.pack.name.c_str(),
              pack.pack.profilesPath.empty() ? "" : ", profiles.json");
  return 0;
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

  auto* pack = app.add_subcommand("pack", "style packs");
  pack->require_subcommand(1);
  auto* exportCmd = pack->add_subcommand("export", "export a pack: a folder, or a bifa-pack/1 bundle if -o ends in .json");
  auto style = std::make_shared<std::string>();
  auto output = std::make_shared<std::string>();
  exportCmd->add_option("style", *style, "style pack name or folder")->required();
  exportCmd->add_option("-o,--output", *output, "output folder, or a .json file for the bundle")->required();
  exportCmd->callback([&ctx, style, output] { ctx.exitCode = runExport(ctx, *style, *output); });
}

}  // namespace bifa::cli
