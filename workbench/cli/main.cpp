// bifa: the command-line face of the workbench. See README.md, "CLI".
#include "commands.h"
#include "support.h"

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <iostream>

namespace {

// sysexits.h's EX_SOFTWARE: the input was fine, Bifa was not. Bad input
// always exits 1 with a diagnostic; this is only for a bug that escaped.
constexpr int kInternalError = 70;

int run(int argc, char** argv) {
  bifa::cli::Context ctx;
  const char* data = std::getenv("BIFA_DATA");
  ctx.dataDir = data ? data : BIFA_DEFAULT_DATA_DIR;
  // Installed (`cmake --install`), the tools read the prefix's packs; in the
  // build tree, the source's.
  const char* styles = std::getenv("BIFA_STYLES");
  const std::filesystem::path share = bifa::cli::installedShareDir();
  ctx.stylesDir = styles ? std::filesystem::path(styles) : share.empty() ? BIFA_DEFAULT_STYLES_DIR : share / "styles";

  CLI::App app{"bifa - calligraphic style as rules: classify, infer, render, validate"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "bifa 0.1.0");
  bifa::cli::addPhase1Commands(app, ctx);
  bifa::cli::addGridCommands(app, ctx);
  bifa::cli::addInferCommands(app, ctx);
  bifa::cli::addPackCommands(app, ctx);
  bifa::cli::addValidateCommands(app, ctx);
  bifa::cli::addRenderCommands(app, ctx);
  bifa::cli::addShapesCommands(app, ctx);
  bifa::cli::addStylizeCommands(app, ctx);
  bifa::cli::addTraceCommands(app, ctx);
  bifa::cli::addInduceCommands(app, ctx);
  bifa::cli::addCodesCommands(app, ctx);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  return ctx.exitCode;
}

}  // namespace

// Nothing escapes main: a bug reports itself and exits 70, never with a signal.
int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::bad_alloc&) {
    std::fputs("bifa: internal error: out of memory\n", stderr);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bifa: internal error: %s\n", e.what());
  } catch (...) {
    std::fputs("bifa: internal error: an unknown exception\n", stderr);
  }
  std::fputs("bifa: please report this with the command and its input files\n", stderr);
  return kInternalError;
}
