// bifa codes export | check (issue 19): a pack's style codes as a file.
// `export` writes the list a pack concludes (its codes.csv, or seed Figure
// 4.5 for a pack that declares none), which is how styles/yan/codes.csv is
// made and how a new pack starts from Yan's list; `check` reads a codes.csv
// and reports what is wrong with it. docs/style-pack.md, "The style codes".
#include "commands.h"
#include "support.h"

#include "bifa/grids/style_codes_csv.h"
#include "bifa/inference/style_pack.h"

#include <iostream>
#include <memory>

namespace bifa::cli {

namespace {

struct CodesOptions {
  std::string input;
  std::string output;
};

int runExport(const Context& ctx, const CodesOptions& o) {
  std::string text;
  if (o.input.empty() || o.input == "figure-4.5") {
    text = grids::writeStyleCodes(codes::StyleCodeList::figure45());
  } else {
    inference::StylePackLoad load = inference::loadStylePack(o.input, ctx.stylesDir);
    printDiagnostics(load.diagnostics, true);
    if (!load.ok()) return load.diagnostics.front().code == "pack.not-found" ? 2 : 1;
    text = grids::writeStyleCodes(load.pack.codes);
  }
  if (o.output.empty() || o.output == "-") {
    std::cout << text;
    return 0;
  }
  return writeOutput(o.output, text) ? 0 : 1;
}

int runCheck(const CodesOptions& o) {
  const grids::StyleCodesRead read = grids::readStyleCodesFile(o.input);
  printDiagnostics(read.diagnostics);
  if (!read.ok()) {
    std::cerr << o.input << ": refused\n";
    return read.diagnostics.front().code == "codes.io" ? 2 : 1;
  }
  std::cout << o.input << ": ok, " << read.codes.size() << " style codes\n";
  return 0;
}

}  // namespace

void addCodesCommands(CLI::App& app, Context& ctx) {
  auto* codes = app.add_subcommand("codes", "A pack's style codes (codes.csv)");
  codes->require_subcommand(1);

  auto e = std::make_shared<CodesOptions>();
  auto* exp = codes->add_subcommand("export", "Write the style codes a pack concludes as codes.csv (Figure 4.5 for a pack that declares none)");
  exp->add_option("style", e->input, "a pack name or folder, or figure-4.5")->required();
  exp->add_option("-o,--output", e->output, "codes file (default: standard output)");
  exp->callback([e, &ctx] { ctx.exitCode = runExport(ctx, *e); });

  auto c = std::make_shared<CodesOptions>();
  auto* check = codes->add_subcommand("check", "Read a codes.csv and report its problems");
  check->add_option("codes", c->input, "codes.csv")->required();
  check->callback([c, &ctx] { ctx.exitCode = runCheck(*c); });
}

}  // namespace bifa::cli
