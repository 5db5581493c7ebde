// bifa grid import|export|show and bifa compile (issue 3, "CLI").
// Commands print; bifa::grids never does.
#include "commands.h"
#include "support.h"

#include "bifa/grids/compiler.h"
#include "bifa/grids/csv.h"
#include "bifa/geometry/file_io.h"
#include "bifa/project/grid_rows.h"
#include "bifa/project/project.h"

#include <fstream>
#include <iostream>
#include <sstream>

namespace bifa::cli {

namespace {

struct GridOptions {
  std::string input;
  std::string output;
  std::string name;
  std::string project;  // a .bifa project file (SQLite), see docs/project-file.md
  std::string codes;    // --codes: the pack's codes.csv (default: Figure 4.5)
  bool quiet = false;
};

int countOf(const Diagnostics& diagnostics, Severity s) {
  int n = 0;
  for (const Diagnostic& d : diagnostics) n += d.severity == s ? 1 : 0;
  return n;
}

// Loads and parses a grid CSV; prints diagnostics. Returns false (and sets
// the exit code) on a missing file or on errors.
bool loadGrid(const GridOptions& o, grids::CsvImport& imported, Context& ctx, codes::StyleCodeList* codesOut = nullptr) {
  const std::optional<codes::StyleCodeList> codes = readCodesOption(o.codes);
  if (!codes) {
    ctx.exitCode = 1;
    return false;
  }
  if (codesOut != nullptr) *codesOut = *codes;
  imported = grids::importCsvFile(o.input, o.name, *codes);
  printDiagnostics(imported.diagnostics, o.quiet);
  if (!imported.diagnostics.empty() && imported.diagnostics.front().code == "csv.io") {
    ctx.exitCode = 2;
    return false;
  }
  if (!imported.ok()) {
    std::cerr << o.input << ": " << countOf(imported.diagnostics, Severity::Error) << " error(s), "
              << countOf(imported.diagnostics, Severity::Warning) << " warning(s)\n";
    ctx.exitCode = 1;
    return false;
  }
  return true;
}

void emit(const GridOptions& o, const std::string& text, Context& ctx) {
  if (o.output.empty() || o.output == "-") {
    std::cout << text;
  } else {
    const Diagnostics ds = geometry::writeFileAtomic(o.output, text);
    printDiagnostics(ds);
    if (!ds.empty()) ctx.exitCode = 2;
  }
}

std::string cellText(const std::string& raw) {
  const auto b = raw.find_first_not_of(" \t");
  if (b == std::string::npos || raw.substr(b, raw.find_last_not_of(" \t") - b + 1) == "-") return "-";
  return raw.substr(b, raw.find_last_not_of(" \t") - b + 1);
}

// A plain text table: one line per row, columns padded to their widest cell.
// Columns where every row is don't care are left out (listed below the table).
std::string table(const grids::Grid& g) {
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> head = {"ID"};
  std::vector<int> columns;
  std::vector<std::string> empty;
  for (int c = 0; c < grids::kColumnCount; ++c) {
    bool used = c == 0 || c == grids::kStyleColumn;
    for (const grids::Row& r : g.rows)
      used = used || (c < grids::kStyleColumn && cellText(r.cells[std::size_t(c)].text) != "-");
    if (used) {
      columns.push_back(c);
      head.emplace_back(grids::columnName(c));
    } else {
      empty.emplace_back(grids::columnName(c));
    }
  }
  rows.push_back(head);
  for (const grids::Row& r : g.rows) {
    std::vector<std::string> line = {r.id};
    for (int c : columns)
      line.push_back(c == grids::kStyleColumn ? r.style : cellText(r.cells[std::size_t(c)].text));
    rows.push_back(line);
  }
  std::vector<std::size_t> width(head.size(), 0);
  for (const auto& line : rows)
    for (std::size_t i = 0; i < line.size(); ++i) width[i] = std::max(width[i], line[i].size());
  std::string out;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    std::string text;
    for (std::size_t i = 0; i < rows[k].size(); ++i) {
      text += rows[k][i];
      if (i + 1 < rows[k].size()) text += std::string(width[i] - rows[k][i].size() + 2, ' ');
    }
    out += text + '\n';
    if (k == 0) {
      std::string rule;
      for (std::size_t i = 0; i < width.size(); ++i) rule += std::string(width[i], '-') + (i + 1 < width.size() ? "  " : "");
      out += rule + '\n';
    }
  }
  out += std::to_string(g.rows.size()) + " rows";
  if (!empty.empty()) {
    out += "; always don't care:";
    for (const auto& e : empty) out += " " + e;
  }
  return out + '\n';
}

}  // namespace

void addGridCommands(CLI::App& app, Context& ctx) {
  auto* grid = app.add_subcommand("grid", "Repertory grids as CSV: import, export, show");
  grid->require_subcommand(1);

  auto opts = std::make_shared<GridOptions>();

  auto* imp = grid->add_subcommand("import", "Parse a grid CSV and report diagnostics (exit 1 on errors)");
  imp->add_option("csv", opts->input, "grid CSV (header INPUT ... NEXT2,STYLE)")->required();
  imp->add_option("--codes", opts->codes, "the style codes the rows may conclude (a pack's codes.csv; default: seed Figure 4.5)");
  imp->add_option("-o,--output", opts->output, "write the canonical CSV here (only if there are no errors)");
  imp->add_option("--name", opts->name, "grid name (default: the file's stem)");
  imp->add_flag("-q,--quiet", opts->quiet, "hide info diagnostics");
  imp->add_option("--project", opts->project, "also store the grid in this .bifa project (created if missing)");
  imp->callback([opts, &ctx] {
    grids::CsvImport r;
    if (!loadGrid(*opts, r, ctx)) return;
    std::cerr << opts->input << ": " << r.grid.rows.size() << " rows, 0 errors, "
              << countOf(r.diagnostics, Severity::Warning) << " warning(s)\n";
    if (!opts->output.empty()) emit(*opts, grids::exportCsv(r.grid), ctx);
    if (!opts->project.empty()) {
      Diagnostics d;
      auto p = project::Project::open(opts->project, d);
      if (!p || !p->saveGrid(project::fromGrid(r.grid), d)) {
        printDiagnostics(d);
        ctx.exitCode = 1;
        return;
      }
      std::cerr << opts->project << ": stored grid '" << r.grid.name << "'\n";
    }
  });

  auto* exp = grid->add_subcommand("export", "Write a grid as canonical CSV (LF, minimal quoting)");
  exp->add_option("csv", opts->input, "grid CSV (or use --project and --name)");
  exp->add_option("-o,--output", opts->output, "output file (default: standard output)");
  exp->add_option("--project", opts->project, "read the grid from this .bifa project");
  exp->add_option("--name", opts->name, "with --project: the grid's name");
  exp->add_flag("-q,--quiet", opts->quiet, "hide info diagnostics");
  exp->callback([opts, &ctx] {
    if (!opts->project.empty()) {
      Diagnostics d;
      auto p = project::Project::open(opts->project, d, project::OpenMode::ReadOnly);
      std::optional<project::Grid> g;
      if (p) g = p->grid(opts->name, d);
      if (!g) {
        printDiagnostics(d);
        if (d.empty()) std::cerr << "bifa: error: " << opts->project << " has no grid '" << opts->name << "'\n";
        ctx.exitCode = 1;
        return;
      }
      const grids::CsvImport r = project::toGrid(*g, opts->project + ":" + opts->name);
      printDiagnostics(r.diagnostics, opts->quiet);
      if (!r.ok()) { ctx.exitCode = 1; return; }
      emit(*opts, grids::exportCsv(r.grid), ctx);
      return;
    }
    if (opts->input.empty()) {
      std::cerr << "bifa: error: grid export needs a CSV file or --project\n";
      ctx.exitCode = 2;
      return;
    }
    grids::CsvImport r;
    if (!loadGrid(*opts, r, ctx)) return;
    emit(*opts, grids::exportCsv(r.grid), ctx);
  });

  auto* show = grid->add_subcommand("show", "Print a grid as a readable table");
  show->add_option("csv", opts->input, "grid CSV")->required();
  show->add_option("--codes", opts->codes, "the style codes the rows may conclude (a pack's codes.csv; default: seed Figure 4.5)");
  show->add_flag("-q,--quiet", opts->quiet, "hide info diagnostics");
  show->callback([opts, &ctx] {
    grids::CsvImport r;
    if (!loadGrid(*opts, r, ctx)) return;
    std::cout << table(r.grid);
  });

  auto copts = std::make_shared<GridOptions>();
  auto* compile = app.add_subcommand("compile", "Compile a grid to CLIPS rules");
  compile->add_option("grid", copts->input, "grid CSV")->required();
  compile->add_option("-o,--output", copts->output, "rules file (default: standard output)");
  compile->add_option("--name", copts->name, "grid name used in rule names (default: the file's stem)");
  compile->add_flag("-q,--quiet", copts->quiet, "hide info diagnostics");
  compile->add_option("--codes", copts->codes, "the style codes the rows may conclude (a pack's codes.csv; default: seed Figure 4.5)");
  compile->callback([copts, &ctx] {
    grids::CsvImport r;
    grids::CompileOptions co;
    if (!loadGrid(*copts, r, ctx, &co.codes)) return;
    const grids::CompileResult c = grids::compileToClips(r.grid, co);
    printDiagnostics(c.diagnostics, copts->quiet);
    if (!c.ok()) {
      ctx.exitCode = 1;
      return;
    }
    emit(*copts, c.clips, ctx);
    if (!copts->output.empty() && ctx.exitCode == 0)
      std::cerr << copts->output << ": " << r.grid.rows.size() << " rules\n";
  });
}

}  // namespace bifa::cli
