// bifa-bench edit-loop (issue 14, "Responsiveness"): the workbench's work
// after a grid-cell edit, timed over 200 edits of real cells of the shipped
// Yan grid with 永 shown. Each edit parses the cell (grids::makeCell, as the
// grid table does), then EditSession::refresh compiles, validates, styles and
// renders: the calls the window's worker thread makes. Prints
//   edit-loop p50 X ms p95 Y ms
// with the stages' medians, and the same session refreshed with the grid
// unchanged (style and render only) as the baseline of the same run; then
//   gallery page p50 X ms p95 Y ms
// for the first gallery page of every 4th row (EditSession::gallery).
#include "bench_stats.h"
#include "bifa/corpus/corpus.h"
#include "bifa/engine/analysis.h"
#include "bifa/workbench/edit_session.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

namespace {

using namespace bifa;

using bench::percentile;

// A real edit of a cell's text: its first number moved by one (">=100 <150"
// becomes ">=101 <150"), so the condition changes and the grid recompiles.
// A cell without a number is typed again as it was, with a space after it.
// Both still parse (runEditLoop checks), so every edit recompiles.
std::string edited(const std::string& text) {
  const std::size_t at = text.find_first_of("0123456789");
  if (at == std::string::npos) return text + " ";
  std::size_t end = at;
  while (end < text.size() && text[end] >= '0' && text[end] <= '9') ++end;
  return text.substr(0, at) + std::to_string(std::stol(text.substr(at, end - at)) + 1) + text.substr(end);
}

}  // namespace

int runEditLoop() {
  inference::StylePackLoad load = inference::loadStylePack("yan", BIFA_SOURCE_DIR "/styles");
  Diagnostics diags;
  engine::Analyzer analyzer = engine::loadAnalyzer(BIFA_SOURCE_DIR "/engine/models/phase1_mlp.txt", diags);
  const corpus::CharacterLoad yong = corpus::loadCharacter(BIFA_DATA_DIR, "永");
  if (!load.ok() || !yong.character) {
    std::fputs("edit-loop: the Yan pack or the corpus (run scripts/setup) is missing\n", stderr);
    return 1;
  }
  const brush::StylePackParseResult profiles = brush::loadStylePack(load.pack.profilesPath.string());
  const engine::CharacterTraces traces = corpus::tracesOf(*yong.character);
  grids::Grid grid = load.pack.grid;
  workbench::EditSession session(load.pack, profiles.pack, analyzer, BIFA_DATA_DIR);
  (void)session.refresh(grid, traces);  // the window's first refresh, on opening the pack

  // The cells with a condition, in grid order; the 200 edits walk them.
  std::vector<std::pair<int, int>> cells;
  for (int r = 0; r < int(grid.rows.size()); ++r)
    for (int c = 1; c < engine::kAttributeCount; ++c)
      if (!grid.rows[std::size_t(r)].cells[std::size_t(c)].text.empty()) cells.emplace_back(r, c);
  if (cells.empty()) return 1;

  constexpr int kEdits = 200;
  std::vector<double> total, compile, validate, style, render, baseline;
  int compiled = 0, ruled = 0;  // edits whose grid compiled; whose 永 got a rule on every segment
  for (int i = 0; i < kEdits; ++i) {
    const auto [r, c] = cells[std::size_t(i) * cells.size() / kEdits];
    grids::Row& row = grid.rows[std::size_t(r)];
    const auto start = std::chrono::steady_clock::now();
    grids::Cell& cell = row.cells[std::size_t(c)];
    Diagnostics parse;
    grids::Cell next = grids::makeCell(edited(cell.text), engine::Attr(c), {r + 1, c + 1, row.id}, parse);
    // A number bumped out of its column's domain (or in a code, A1 -> A2)
    // is not an edit an expert makes: type the cell again instead.
    if (hasErrors(parse)) next = grids::makeCell(cell.text + " ", engine::Attr(c), {r + 1, c + 1, row.id}, parse);
    cell = std::move(next);
    const workbench::Refresh refresh = session.refresh(grid, traces, std::uint64_t(i + 1));
    total.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    compile.push_back(refresh.times.compile);
    compiled += refresh.compiled && refresh.gridChanged;
    if (refresh.styled)
      ruled += std::all_of(refresh.styled->segments.begin(), refresh.styled->segments.end(),
                           [](const pipeline::StyledSegment& s) { return !s.fallback; });
    validate.push_back(refresh.times.validate);
    style.push_back(refresh.times.style);
    render.push_back(refresh.times.render);
    const auto again = std::chrono::steady_clock::now();
    (void)session.refresh(grid, traces, std::uint64_t(i + 1));
    baseline.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - again).count());
  }
  std::printf("edit-loop p50 %.1f ms p95 %.1f ms (%d edits of the Yan grid's cells, 永 shown; budget 50 ms at p95)\n",
              percentile(total, 0.5), percentile(total, 0.95), kEdits);
  std::printf("  %d of %d edits recompiled the grid; %d styled every segment of 永 by a rule\n", compiled, kEdits, ruled);
  std::printf("  stage medians: compile %.1f ms, validate %.1f ms, style %.2f ms, render %.2f ms\n",
              percentile(compile, 0.5), percentile(validate, 0.5), percentile(style, 0.5), percentile(render, 0.5));
  std::printf("  baseline, grid unchanged (style + render): p50 %.2f ms p95 %.2f ms; an edit costs %.1fx that\n",
              percentile(baseline, 0.5), percentile(baseline, 0.95),
              percentile(total, 0.5) / std::max(1e-9, percentile(baseline, 0.5)));

  // The gallery: the corpus analysed once, then the first page (12 tiles of
  // 160 px) of every 4th row, as the window asks for a selected row.
  const auto indexing = std::chrono::steady_clock::now();
  const workbench::CorpusIndex& index = session.corpus();
  const double indexMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - indexing).count();
  std::vector<double> pages;
  long tiles = 0;
  for (std::size_t r = 0; r < grid.rows.size(); r += 4) {
    const auto start = std::chrono::steady_clock::now();
    const workbench::GalleryPage page = session.gallery(grid, grid.rows[r].id, 0);
    pages.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
    tiles += long(page.tiles.size());
  }
  std::printf("gallery page p50 %.1f ms p95 %.1f ms (%zu rows' first pages, %ld tiles; budget 200 ms)\n",
              percentile(pages, 0.5), percentile(pages, 0.95), pages.size(), tiles);
  std::vector<double> reports;
  for (int i = 0; i < 5; ++i) {
    const workbench::CorpusReport report = session.corpusReport(grid);
    reports.push_back(report.milliseconds);
  }
  std::printf("corpus report p50 %.0f ms (validation ranked by %ld corpus segments, coverage, styles per code; 5 runs)\n",
              percentile(reports, 0.5), index.segments());
  std::printf("  corpus index, once per session: %.0f ms for %zu characters, %ld segments\n", indexMs, index.size(),
              index.segments());
  return 0;
}
