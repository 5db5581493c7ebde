// bifa: the command-line face of the workbench. See README.md, "CLI".
#include "commands.h"

#include <cstdlib>
#include <iostream>

int main(int argc, char** argv) {
  bifa::cli::Context ctx;
  const char* data = std::getenv("BIFA_DATA");
  ctx.dataDir = data ? data : BIFA_DEFAULT_DATA_DIR;
  const char* styles = std::getenv("BIFA_STYLES");
  ctx.stylesDir = styles ? styles : BIFA_DEFAULT_STYLES_DIR;

  CLI::App app{"bifa - calligraphic style as rules: classify, infer, render, validate"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "bifa 0.1.0");
  bifa::cli::addPhase1Commands(app, ctx);
  bifa::cli::addGridCommands(app, ctx);
  bifa::cli::addInferCommands(app, ctx);
  bifa::cli::addValidateCommands(app, ctx);
  bifa::cli::addRenderCommands(app, ctx);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  return ctx.exitCode;
}
