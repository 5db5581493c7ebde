// bifa grid import|export|show and bifa compile (issue 3, "CLI").
// Commands print; bifa::grids never does.
#include "commands.h"

#include "bifa/grids/compiler.h"
#include "bifa/grids/csv.h"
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
  bool quiet = false;
};

// grids::Grid <-> the project file's plain rows of cell texts. The grid
// keeps every cell's text verbatim, so the round trip loses nothing.
project::Grid toProjectGrid(const grids::Grid& g) {
  project::Grid out;
  out.name = g.name;
  for (int c = 0; c < grids::kColumnCount; ++c) out.columns.emplace_back(grids::columnName(c));
  for (const grids::Row& r : g.rows) {
    project::GridRow row;
    row.id = r.id;
    for (int c = 0; c < engine::kAttributeCount; ++c)
      if (!r.cells[c].text.empty()) row.cells.push_back({std::string(grids::columnName(c)), r.cells[c].text});
    if (!r.style.empty()) row.cells.push_back({std::string(grids::kStyleColumnName), r.style});
    out.rows.push_back(std::move(row));
  }
  return out;
}

// Rebuilds the CSV text of a project grid, then imports it, so that a
// stored grid gets exactly the diagnostics a file would.
std::string projectGridCsv(const project::Grid& g) {
  std::string csv;
  for (int c = 0; c < grids::kColumnCount; ++c) csv += (c ? "," : "") + std::string(grids::columnName(c));
  csv += '\n';
  for (const project::GridRow& r : g.rows) {
    for (int c = 0; c < grids::kColumnCount; ++c) {
      std::string text;
      for (const project::Cell& cell : r.cells)
        if (cell.column == grids::columnName(c)) text = cell.condition;
      csv += (c ? "," : "") + grids::csvField(text);
    }
    csv += '\n';
  }
  return csv;
}

bool readFile(const std::string& path, std::string& text) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream s;
  s << in.rdbuf();
  text = s.str();
  return true;
}

// Writes via a temporary file and a rename, so a failed write never leaves
// half a file where a good one was.
bool writeFile(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) return false;
    out << text;
    if (!out.flush()) return false;
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  return !ec;
}

void printDiagnostics(const Diagnostics& diagnostics, bool quiet) {
  for (const Diagnostic& d : diagnostics)
    if (!quiet || d.severity != Severity::Info) std::cerr << format(d) << '\n';
}

int countOf(const Diagnostics& diagnostics, Severity s) {
  int n = 0;
  for (const Diagnostic& d : diagnostics) n += d.severity == s ? 1 : 0;
  return n;
}

// Loads and parses a grid CSV; prints diagnostics. Returns false (and sets
// the exit code) on a missing file or on errors.
bool loadGrid(const GridOptions& o, grids::CsvImport& imported, Context& ctx) {
  std::string text;
  if (!readFile(o.input, text)) {
    std::cerr << o.input << ": error: cannot read the file\n";
    ctx.exitCode = 2;
    return false;
  }
  imported = grids::importCsv(text, o.input, o.name);
  printDiagnostics(imported.diagnostics, o.quiet);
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
  } else if (!writeFile(o.output, text)) {
    std::cerr << o.output << ": error: cannot write the file\n";
    ctx.exitCode = 2;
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
      if (!p || !p->saveGrid(toProjectGrid(r.grid), d)) {
        printDiagnostics(d, false);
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
        printDiagnostics(d, false);
        if (d.empty()) std::cerr << "bifa: error: " << opts->project << " has no grid '" << opts->name << "'\n";
        ctx.exitCode = 1;
        return;
      }
      const grids::CsvImport r = grids::importCsv(projectGridCsv(*g), opts->project + ":" + opts->name, g->name);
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
  compile->callback([copts, &ctx] {
    grids::CsvImport r;
    if (!loadGrid(*copts, r, ctx)) return;
    const grids::CompileResult c = grids::compileToClips(r.grid);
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
