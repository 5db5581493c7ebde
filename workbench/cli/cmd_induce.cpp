// bifa grid label <chars | traces.json> [--with grid.csv | pack] [--codes codes.csv] [-o labels.csv]
// bifa labels import <labels.csv> --project p.bifa [--replace]
// bifa labels export --project p.bifa [-o labels.csv]
// bifa grid induce <labels.csv | --project p.bifa> [--input A1] [-o proposed.csv] [--with grid.csv]
//                  [--explain] [--ask N [--ask-out queue.csv]] [--leaf-cost C] [--no-snap]
// bifa eval induce [--split test] [--expert grid.csv | pack] [--codes codes.csv] [--flip 0.02] [--seed 1]
//                  [--chart out/induce-curve.png] [--no-curve] [-o induced.csv]
// Issue 19: knowledge acquisition from examples. The work is in
// bifa::induction (docs/induction.md); this file parses, calls and prints.
#include "commands.h"
#include "support.h"

#include "bifa/brush/copybook.h"
#include "bifa/brush/image_io.h"
#include "bifa/geometry/raster.h"
#include "bifa/grids/csv.h"
#include "bifa/grids/evaluator.h"
#include "bifa/induction/evaluation.h"
#include "bifa/induction/induce.h"
#include "bifa/induction/labels.h"
#include "bifa/project/project.h"
#include "bifa/validation/report_json.h"
#include "bifa/workbench/labelling.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <set>

namespace bifa::cli {
namespace {

struct InduceOptions {
  std::string labels;
  std::string project;
  std::string codes;  // --codes: the pack's codes.csv (default: Figure 4.5)
  std::string input;
  std::string output;
  std::string with;
  bool explain = false;
  std::size_t ask = 0;
  std::string askOut;
  double leafCost = 3.0;
  bool noSnap = false;
  std::size_t showSuspicious = 20;
};

struct EvalInduceOptions {
  std::string split = "test";
  std::string expert;
  std::string codes;
  double flip = 0.02;
  std::uint64_t seed = 1;
  std::string chart = "out/induce-curve.png";
  bool noCurve = false;
  std::string output;
  std::string labelsOut;
  double leafCost = 3.0;
};

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

bool parseInput(const std::string& text, induction::InductionOptions& io) {
  if (text.empty()) return true;
  io.input = engine::parseSegmentCode(text);
  if (!io.input) std::cerr << "bifa: error: --input " << text << " is not a segment code (A1 ... H1)\n";
  return io.input.has_value();
}

// Every corpus segment of a split, labelled "<char>#<k>" (validation::labeledSegments).
// `holdout`: TRAIN characters with code point mod 5 == 1 go to `test`
// instead (a split inside TRAIN, for choosing options without TEST).
bool corpusSegments(const Context& ctx, std::optional<corpus::Split> split, std::vector<validation::LabeledVector>& train,
                    std::vector<validation::LabeledVector>& test, bool holdout = false) {
  corpus::CorpusOptions co;
  co.split = split;
  const corpus::CorpusLoad load = corpus::loadCorpus(ctx.dataDir, co);
  printDiagnostics(load.diagnostics);
  if (!load.ok()) return false;
  const engine::Analyzer analyzer = makeAnalyzer();
  for (const corpus::CorpusCharacter& ch : load.characters) {
    const auto v = validation::labeledSegments(analyzer.analyze(tracesOf(ch)), ch.text);
    const bool fit = ch.split() == corpus::Split::Train && !(holdout && ch.codePoint % 5 == 1);
    if (holdout && ch.split() == corpus::Split::Test) continue;
    auto& to = fit ? train : test;
    to.insert(to.end(), v.begin(), v.end());
  }
  return true;
}

void printSuspicious(const induction::Induction& in, const std::vector<induction::Example>& ex, std::size_t show) {
  if (in.suspicious.empty()) return;
  std::cout << in.suspicious.size() << " suspicious labels (the proposed rows say otherwise):\n";
  for (std::size_t k = 0; k < in.suspicious.size() && k < show; ++k) {
    const induction::Example& e = ex[in.suspicious[k]];
    std::cout << "  " << (e.label.empty() ? "#" + std::to_string(in.suspicious[k] + 1) : e.label)
              << (e.line > 0 ? " line " + std::to_string(e.line) : "") << ": labelled " << e.style << ", rows say "
              << in.predict(e.attributes).value_or("(none)") << "\n";
  }
}

// The TRAIN corpus segments no example names (by label, or by equal attributes).
int askQueue(const Context& ctx, const InduceOptions& o, const induction::Induction& in,
             const std::vector<induction::Example>& ex) {
  std::vector<validation::LabeledVector> train, test;
  if (!corpusSegments(ctx, corpus::Split::Train, train, test)) return 2;
  std::set<std::string> named;
  for (const auto& e : ex) named.insert(e.label);
  std::vector<engine::SegmentAttributes> pool;
  std::vector<std::size_t> from;
  for (std::size_t i = 0; i < train.size(); ++i)
    if (!named.count(train[i].label)) pool.push_back(train[i].attributes), from.push_back(i);
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<induction::AskPick> picks = induction::ask(in, pool, o.ask);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "ask: " << picks.size() << " of " << pool.size() << " unlabelled TRAIN segments (" << fixed(ms, 1)
            << " ms):\n";
  std::vector<induction::Example> queue;
  for (const auto& p : picks) {
    const validation::LabeledVector& v = train[from[p.index]];
    const std::string proposed = in.predict(v.attributes).value_or("");
    std::cout << "  " << v.label << " " << engine::name(v.attributes.input) << " (rows say " << (proposed.empty() ? "nothing" : proposed)
              << "): " << p.reason << "\n";
    queue.push_back({v.attributes, proposed, v.label, 0, -1});
  }
  if (!o.askOut.empty() && !writeOutput(o.askOut, induction::writeLabels(queue))) return 2;
  return 0;
}

int runMerge(const InduceOptions& o, const induction::LabelSet& set, const induction::InductionOptions& io,
             const codes::StyleCodeList& codes) {
  // A pack folder: its grid with the pack's own style codes; a CSV: --codes.
  const grids::CsvImport expert = importGridArgument(o.with, codes);
  printDiagnostics(expert.diagnostics, true);
  if (!expert.ok()) return 1;
  const induction::MergeResult m = induction::mergeWithGrid(expert.grid, set.examples, io);
  std::cout << o.with << ": " << expert.grid.rows.size() << " expert rows; of " << set.examples.size() << " examples "
            << m.wrong.size() << " styled otherwise, " << m.uncovered.size() << " not styled exactly once\n";
  std::cout << m.proposed.size() << " proposed rows:\n";
  for (int r : m.proposed) {
    const grids::Row& row = m.grid.rows[std::size_t(r)];
    std::string cells;
    for (int a = 0; a < engine::kAttributeCount; ++a)
      if (!row.cells[std::size_t(a)].text.empty())
        cells += (cells.empty() ? "" : ", ") + std::string(engine::kAttributeSchema[std::size_t(a)].name) + " " +
                 row.cells[std::size_t(a)].text;
    std::cout << "  " << row.id << " -> " << row.style << ": " << cells << "\n";
  }
  std::cout << m.findings.size() << " validation findings involve a proposal:\n";
  for (const validation::Finding& f : m.findings) {
    std::string ids;
    for (const std::string& id : f.ruleIds) ids += (ids.empty() ? "" : ",") + id;
    std::cout << "  " << severityName(f.severity) << " " << f.code << " [" << ids << "] " << f.regionText << "\n";
  }
  const std::string csv = grids::exportCsv(m.grid);
  if (o.output.empty()) std::cout << csv;
  else if (!writeOutput(o.output, csv)) return 2;
  return 0;
}

int runInduce(const Context& ctx, const InduceOptions& o) {
  induction::InductionOptions io;
  io.leafCost = o.leafCost;
  io.snapThresholds = !o.noSnap;
  if (!parseInput(o.input, io)) return 2;
  if (o.labels.empty() == o.project.empty()) {
    std::cerr << "bifa: error: give either a labels CSV or --project p.bifa\n";
    return 2;
  }
  const std::optional<codes::StyleCodeList> codes = readCodesOption(o.codes);
  if (!codes) return 1;
  induction::LabelSet set;
  if (!o.project.empty()) {
    Diagnostics d;
    const std::optional<project::Project> p = project::Project::open(o.project, d, project::OpenMode::ReadOnly);
    printDiagnostics(d, true);
    if (!p) return 1;
    set = workbench::labelSetOf(p->labels(), o.project, *codes);
  } else {
    set = induction::readLabelsFile(o.labels, *codes);
  }
  printDiagnostics(set.diagnostics, true);
  if (!set.ok()) return 1;
  if (!o.with.empty()) return runMerge(o, set, io, *codes);
  io.gridName = std::filesystem::path(o.output.empty() ? "proposed" : o.output).stem().string();
  const auto t0 = std::chrono::steady_clock::now();
  const induction::Induction in = induction::induce(set.examples, io);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  printDiagnostics(in.diagnostics, true);
  if (!in.ok()) return 1;
  std::cout << (o.project.empty() ? o.labels : o.project) << ": " << set.examples.size() << " examples -> " << in.grid.rows.size() << " rows, "
            << induction::cellCount(in.grid) << " cells (" << fixed(ms, 1) << " ms); validation: "
            << in.validation.count(validation::FindingKind::Overlap) << " overlaps, "
            << in.validation.count(validation::FindingKind::Gap) << " gaps\n";
  printSuspicious(in, set.examples, o.showSuspicious);
  if (o.explain) std::cout << induction::formatExplanation(in, set.examples);
  const std::string csv = grids::exportCsv(in.grid);
  if (o.output.empty()) std::cout << csv;
  else if (!writeOutput(o.output, csv)) return 2;
  return o.ask > 0 ? askQueue(ctx, o, in, set.examples) : 0;
}

struct LabelsIoOptions {
  std::string labels;
  std::string project;
  std::string output;
  std::string codes;
  bool replace = false;
};

// bifa labels import: a bifa-labels CSV into the project's labels table, in
// one transaction. Refused whole (exit 1, the project unchanged) when the
// file has errors (contradictions included: they are the expert's to
// resolve) or an example without CHAR and SEGMENT (the project keys labels
// by segment).
int runLabelsImport(const LabelsIoOptions& o) {
  const std::optional<codes::StyleCodeList> codes = readCodesOption(o.codes);
  if (!codes) return 1;
  const induction::LabelSet set = induction::readLabelsFile(o.labels, *codes);
  printDiagnostics(set.diagnostics, true);
  if (!set.ok()) return 1;
  std::vector<project::StoredLabel> stored;
  for (const induction::Example& e : set.examples) {
    project::StoredLabel l;
    if (!workbench::toStoredLabel(e, l)) {
      std::cerr << "bifa: " << o.labels << ":" << e.line << ": error: [labels.no-identity] the example has no CHAR and "
                << "SEGMENT; a project keys labels by segment\n";
      return 1;
    }
    stored.push_back(std::move(l));
  }
  Diagnostics d;
  std::optional<project::Project> p = project::Project::open(o.project, d, project::OpenMode::OpenOrCreate);
  if (!p) {
    printDiagnostics(d);
    return 1;
  }
  bool ok = true;
  if (o.replace) {
    ok = p->replaceLabels(stored, d);
  } else {
    project::Transaction t(*p);
    for (const project::StoredLabel& l : stored) ok = ok && p->saveLabel(l, d);
    ok = ok && t.commit(d);
  }
  printDiagnostics(d);
  if (!ok) return 1;
  std::cerr << "bifa: " << o.project << ": " << stored.size() << " labels imported, " << p->labelCount()
            << " in the project\n";
  return 0;
}

// bifa labels export: the project's labels as a canonical bifa-labels CSV.
int runLabelsExport(const LabelsIoOptions& o) {
  Diagnostics d;
  const std::optional<project::Project> p = project::Project::open(o.project, d, project::OpenMode::ReadOnly);
  printDiagnostics(d, true);
  if (!p) return 1;
  Diagnostics snapshot;
  const std::vector<induction::Example> examples = workbench::examplesOf(p->labels(), o.project, snapshot);
  printDiagnostics(snapshot);
  const std::string csv = induction::writeLabels(examples);
  if (o.output.empty()) std::cout << csv;
  else if (!writeOutput(o.output, csv)) return 2;
  return hasErrors(snapshot) ? 1 : 0;
}

struct LabelOptions {
  std::string input;
  std::string with;
  std::string codes;  // --codes: the codes.csv a bare --with grid is read against (default: Figure 4.5)
  std::string output;
};

// bifa grid label: a bifa-labels file of the input's segments, for the
// expert to fill in (STYLE empty, or the --with grid's style to confirm).
int runLabel(const Context& ctx, const LabelOptions& o) {
  std::vector<engine::CharacterTraces> input;
  if (!loadInput(ctx, o.input, input)) return 1;
  std::optional<grids::Grid> grid;
  if (!o.with.empty()) {
    const std::optional<grids::CsvImport> imp = importGridArgument(o.with, o.codes);
    if (!imp) return 1;
    printDiagnostics(imp->diagnostics, true);
    if (!imp->ok()) return 1;
    grid = imp->grid;
  }
  const engine::Analyzer analyzer = makeAnalyzer();
  std::vector<induction::Example> examples;
  std::size_t prefilled = 0;
  for (const engine::CharacterTraces& t : input) {
    const engine::CharacterAnalysis a = analyzer.analyze(t);
    printDiagnostics(a.diagnostics, true, t.id);
    std::vector<induction::Example> ex = induction::examplesOf(a, t.id);
    if (grid) {
      std::vector<engine::SegmentAttributes> segs;
      for (const auto& e : ex) segs.push_back(e.attributes);
      const std::vector<grids::SegmentMatch> m = grids::evaluate(*grid, segs);
      for (std::size_t i = 0; i < ex.size(); ++i)
        if (const auto s = m[i].style()) ex[i].style = *s, ++prefilled;
    }
    examples.insert(examples.end(), ex.begin(), ex.end());
  }
  std::cerr << "bifa: " << examples.size() << " segments, " << prefilled << " with a style from " << (grid ? o.with : "no grid")
            << "; fill in or correct STYLE, then run bifa grid induce\n";
  const std::string csv = induction::writeLabels(examples);
  if (o.output.empty()) std::cout << csv;
  else if (!writeOutput(o.output, csv)) return 2;
  return 0;
}

// A learning-curve chart: agreement (percent) against labels, log x axis,
// random picks solid, ask picks dashed. Grey PNG through brush::writePng.
void line(geometry::GreyImage& img, double x0, double y0, double x1, double y1, double w) {
  const double dx = x1 - x0, dy = y1 - y0, len = std::hypot(dx, dy);
  if (len <= 0) return;
  const double nx = -dy / len * w / 2, ny = dx / len * w / 2;
  geometry::Polyline quad{{x0 + nx, y0 + ny}, {x1 + nx, y1 + ny}, {x1 - nx, y1 - ny}, {x0 - nx, y0 - ny}};
  geometry::fillPolygons(img, {quad});
}

bool drawCurve(const std::vector<induction::CurvePoint>& curve, double full, const std::string& path) {
  if (curve.empty()) return true;
  constexpr int kW = 720, kH = 440, kL = 70, kR = 30, kT = 40, kB = 60;
  geometry::GreyImage img(kW, kH, 0);
  const double x0 = std::log10(double(curve.front().labels)), x1 = std::log10(double(curve.back().labels));
  double lo = 100;
  for (const auto& p : curve) lo = std::min({lo, p.randomAgreement, p.askAgreement});
  lo = std::floor(lo / 5) * 5;
  auto X = [&](double n) { return kL + (std::log10(n) - x0) / std::max(1e-9, x1 - x0) * (kW - kL - kR); };
  auto Y = [&](double a) { return kT + (100 - a) / (100 - lo) * (kH - kT - kB); };
  const std::optional<brush::Font> font = brush::openDefaultKaiFont();
  line(img, kL, kT, kL, kH - kB, 1.5);
  line(img, kL, kH - kB, kW - kR, kH - kB, 1.5);
  for (double a = lo; a <= 100.001; a += 5) {
    line(img, kL - 5, Y(a), kW - kR, Y(a), a == lo ? 1.5 : 0.5);
    if (font) font->drawText(img, fixed(a, 0) + "%", 12, int(Y(a)) + 5, 14);
  }
  for (const auto& p : curve) {
    line(img, X(double(p.labels)), kH - kB, X(double(p.labels)), kH - kB + 6, 1.5);
    if (font) font->drawText(img, std::to_string(p.labels), int(X(double(p.labels))) - 12, kH - kB + 24, 14);
  }
  for (std::size_t i = 1; i < curve.size(); ++i) {
    const double xa = X(double(curve[i - 1].labels)), xb = X(double(curve[i].labels));
    line(img, xa, Y(curve[i - 1].randomAgreement), xb, Y(curve[i].randomAgreement), 3);
    for (int k = 0; k < 20; k += 2) {  // dashed
      const double t0 = k / 20.0, t1 = (k + 1) / 20.0;
      const double ya = Y(curve[i - 1].askAgreement), yb = Y(curve[i].askAgreement);
      line(img, xa + (xb - xa) * t0, ya + (yb - ya) * t0, xa + (xb - xa) * t1, ya + (yb - ya) * t1, 3);
    }
  }
  if (font) {
    font->drawText(img, "agreement with the Yan grid on TEST vs labelled TRAIN segments", kL, 24, 15);
    font->drawText(img, "solid: random picks   dashed: --ask picks   (all TRAIN: " + fixed(full, 2) + "%)", kL, kH - 12, 14);
  }
  const Diagnostics d = brush::writePng(path, img);
  printDiagnostics(d);
  if (!hasErrors(d)) std::cerr << "bifa: wrote " << path << "\n";
  return !hasErrors(d);
}

void printRecovery(const induction::RecoveryReport& r, const std::string& split) {
  std::cout << "labels: " << r.trainSegments << " TRAIN segments styled by the expert grid; compared on "
            << r.testSegments << " " << split << " segments\n";
  std::cout << "agreement: " << fixed(r.agreement, 2) << "% (" << r.agreeing << " of " << r.testSegments
            << "; goal >= 99.5%)\n";
  std::cout << "size: " << r.rows << " rows vs the expert's " << r.expertRows << " (" << fixed(double(r.rows) / double(r.expertRows), 2)
            << "x), " << r.cells << " cells vs " << r.expertCells << " ("
            << fixed(double(r.cells) / double(r.expertCells), 2) << "x); goal <= 1.2x each\n";
  std::cout << "validation of the induced grid: " << r.overlaps << " overlaps, " << r.gaps << " gaps; corpus: "
            << r.corpusNone << " segments with no style, " << r.corpusSeveral << " with several\n";
  std::cout << "differential: the tree and the grid's reference evaluator differ on " << r.differential << " "
            << split << " segments\n";
  std::cout << "with " << r.flipped << " TRAIN labels flipped (" << fixed(100.0 * double(r.flipped) / double(r.trainSegments), 1)
            << "%): agreement " << fixed(r.noisyAgreement, 2) << "% (goal >= 98.5%); " << r.suspicious
            << " labels reported suspicious, " << r.flippedSuspicious << " of them flipped (" << r.flippedSuspicious
            << " of " << r.flipped << " flips found)\n";
  if (r.curve.empty()) return;
  std::cout << "learning curve (agreement on " << split << "):\n  labels   random   --ask\n";
  std::size_t random99 = 0, ask99 = 0;
  for (const auto& p : r.curve) {
    std::cout << "  " << std::string(6 - std::min<std::size_t>(6, std::to_string(p.labels).size()), ' ') << p.labels
              << "   " << fixed(p.randomAgreement, 2) << "%   " << fixed(p.askAgreement, 2) << "%\n";
    if (!random99 && p.randomAgreement >= 99) random99 = p.labels;
    if (!ask99 && p.askAgreement >= 99) ask99 = p.labels;
  }
  auto reached = [&](std::size_t n) {
    return n ? "at " + std::to_string(n) + " labels" : "not within " + std::to_string(r.curve.back().labels);
  };
  std::cout << "99% reached: random " << reached(random99) << ", --ask " << reached(ask99) << "\n";
}

int runEvalInduce(const Context& ctx, const EvalInduceOptions& o) {
  if (o.split != "test" && o.split != "train" && o.split != "holdout") {
    std::cerr << "bifa: error: --split must be test, train or holdout\n";
    return 2;
  }
  // A pack folder's grid is read against the pack's own style codes.
  const std::string expertPath = o.expert.empty() ? (ctx.stylesDir / "yan").string() : o.expert;
  const std::optional<grids::CsvImport> read = importGridArgument(expertPath, o.codes);
  if (!read) return 1;
  const grids::CsvImport& expert = *read;
  printDiagnostics(expert.diagnostics, true);
  if (!expert.ok()) return 1;
  std::vector<validation::LabeledVector> train, test;
  const bool holdout = o.split == "holdout";
  if (!corpusSegments(ctx, std::nullopt, train, test, holdout)) return 2;
  induction::RecoveryOptions ro;
  ro.induction.leafCost = o.leafCost;
  ro.flipShare = o.flip;
  ro.seed = o.seed;
  ro.curve = !o.noCurve;
  const auto t0 = std::chrono::steady_clock::now();
  const induction::RecoveryReport r = induction::evaluateRecovery(expert.grid, train, o.split == "train" ? train : test, ro);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  printRecovery(r, o.split == "test" ? "TEST" : o.split == "train" ? "TRAIN" : "HOLDOUT (TRAIN, code point mod 5 = 1)");
  std::cerr << "bifa: the experiment took " << fixed(s, 1) << " s\n";
  if (!o.output.empty() && !writeOutput(o.output, grids::exportCsv(r.induced))) return 2;
  if (!o.labelsOut.empty() && !writeOutput(o.labelsOut, induction::writeLabels(r.trainExamples))) return 2;
  if (!r.curve.empty() && !o.chart.empty()) {
    std::filesystem::create_directories(std::filesystem::path(o.chart).parent_path());
    if (!drawCurve(r.curve, r.agreement, o.chart)) return 2;
  }
  return 0;
}

}  // namespace

void addInduceCommands(CLI::App& app, Context& ctx) {
  CLI::App* grid = app.get_subcommand("grid");
  auto o = std::make_shared<InduceOptions>();
  CLI::App* cmd = grid->add_subcommand("induce", "propose grid rows from labelled examples (a bifa-labels CSV)");
  cmd->add_option("labels", o->labels, "bifa-labels CSV: CHAR,STROKE,SEGMENT,INPUT ... NEXT2,STYLE");
  cmd->add_option("--project", o->project, "read the labels stored in this project instead of a CSV");
  cmd->add_option("--codes", o->codes, "the style codes the labels may name (a pack's codes.csv; default: seed Figure 4.5)");
  cmd->add_option("--input", o->input, "only the examples of this phase-1 code (e.g. A1)");
  cmd->add_option("-o,--output", o->output, "write the proposed grid here (default: standard output)");
  cmd->add_option("--with", o->with,
                  "keep this grid's rows (a grid CSV or a style pack folder); propose rows only where it styles "
                  "examples wrongly or not at all");
  cmd->add_flag("--explain", o->explain, "per row: examples covered, nearest counter-example, threshold slack");
  cmd->add_option("--ask", o->ask, "list the N unlabelled TRAIN corpus segments whose label would most change the proposal");
  cmd->add_option("--ask-out", o->askOut, "write the --ask queue as a bifa-labels CSV to confirm or correct: STYLE = the proposal's guess, empty for a gap");
  cmd->add_option("--leaf-cost", o->leafCost, "errors a row must save to be kept (pruning)")->capture_default_str();
  cmd->add_flag("--no-snap", o->noSnap, "thresholds at midpoints, not snapped to round numbers");
  cmd->callback([o, &ctx] { ctx.exitCode = runInduce(ctx, *o); });

  auto l = std::make_shared<LabelOptions>();
  CLI::App* lab = grid->add_subcommand("label", "write the segments of characters or a traces file as bifa-labels to fill in");
  lab->add_option("input", l->input, "characters (looked up in the corpus) or a traces .json file")->required();
  lab->add_option("--with", l->with,
                  "prefill STYLE with this grid's style (empty where it gives none or several): a grid CSV or a "
                  "style pack folder (read with the pack's own style codes)");
  lab->add_option("--codes", l->codes, "the style codes a --with grid CSV may conclude (a pack's codes.csv; default: "
                                       "seed Figure 4.5)");
  lab->add_option("-o,--output", l->output, "the labels CSV (default: standard output)");
  lab->callback([l, &ctx] { ctx.exitCode = runLabel(ctx, *l); });

  auto io = std::make_shared<LabelsIoOptions>();
  CLI::App* labels = app.add_subcommand("labels", "the labelled examples stored in a project");
  labels->require_subcommand(1);
  CLI::App* imp = labels->add_subcommand("import", "store a bifa-labels CSV's examples in a project (one transaction)");
  imp->add_option("labels", io->labels, "bifa-labels CSV with CHAR and SEGMENT")->required();
  imp->add_option("--project", io->project, "the project (created if missing)")->required();
  imp->add_option("--codes", io->codes, "the style codes the labels may name (a pack's codes.csv; default: seed Figure 4.5)");
  imp->add_flag("--replace", io->replace, "replace every label in the project (default: add, replacing labels of the same segment)");
  imp->callback([io, &ctx] { ctx.exitCode = runLabelsImport(*io); });
  CLI::App* exp = labels->add_subcommand("export", "write a project's labels as a bifa-labels CSV");
  exp->add_option("--project", io->project, "the project")->required();
  exp->add_option("-o,--output", io->output, "the labels CSV (default: standard output)");
  exp->callback([io, &ctx] { ctx.exitCode = runLabelsExport(*io); });

  auto e = std::make_shared<EvalInduceOptions>();
  CLI::App* ev = evalCommand(app)->add_subcommand("induce", "recover the Yan grid from its own labels of TRAIN, compared on TEST");
  ev->add_option("--split", e->split, "compare on test, train, or holdout (fit on 4/5 of TRAIN, compare on the rest)")->capture_default_str();
  ev->add_option("--expert", e->expert, "the expert grid: a grid CSV or a style pack folder (default: styles/yan)");
  ev->add_option("--codes", e->codes, "the style codes an --expert grid CSV may conclude (default: seed Figure 4.5)");
  ev->add_option("--flip", e->flip, "share of TRAIN labels flipped for the noise run")->capture_default_str();
  ev->add_option("--seed", e->seed, "seed of the flips and picks")->capture_default_str();
  ev->add_option("--chart", e->chart, "learning-curve PNG")->capture_default_str();
  ev->add_flag("--no-curve", e->noCurve, "skip the learning curve");
  ev->add_option("-o,--output", e->output, "write the grid induced from the clean TRAIN labels");
  ev->add_option("--labels-out", e->labelsOut, "write the expert's TRAIN labels as a bifa-labels CSV");
  ev->add_option("--leaf-cost", e->leafCost, "errors a row must save to be kept (pruning)")->capture_default_str();
  ev->callback([e, &ctx] { ctx.exitCode = runEvalInduce(ctx, *e); });
}

}  // namespace bifa::cli
