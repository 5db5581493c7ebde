#pragma once
// The bifa CLI is a set of sub-commands; each file cmd_*.cpp adds its own.
// Commands print; the libraries they call never do.
#include <CLI/CLI.hpp>

#include <filesystem>
#include <string>

namespace bifa::cli {

// Shared by all sub-commands: where data and shipped packs live.
struct Context {
  std::filesystem::path dataDir;    // npm corpus cache (BIFA_DATA or the build default)
  std::filesystem::path stylesDir;  // shipped style packs (BIFA_STYLES, else <prefix>/share/bifa/styles when installed, else <source>/styles)
  int exitCode = 0;                 // set by a command's callback
};

// Each returns nothing; sub-commands set ctx.exitCode in their callbacks.
void addPhase1Commands(CLI::App& app, Context& ctx);  // classify, eval phase1, train phase1
void addGridCommands(CLI::App& app, Context& ctx);    // grid import|export|show, compile
void addInferCommands(CLI::App& app, Context& ctx);   // infer
void addPackCommands(CLI::App& app, Context& ctx);    // pack export|import|verify, facts
void addValidateCommands(CLI::App& app, Context& ctx);  // validate
void addRenderCommands(CLI::App& app, Context& ctx);    // render, page, fit-profiles, eval fidelity
void addShapesCommands(CLI::App& app, Context& ctx);    // interpolate
void addStylizeCommands(CLI::App& app, Context& ctx);   // stylize, eval stylize (after addRenderCommands)
void addTraceCommands(CLI::App& app, Context& ctx);     // trace
void addCodesCommands(CLI::App& app, Context& ctx);     // codes export|check
void addInduceCommands(CLI::App& app, Context& ctx);    // grid label, grid induce, eval induce (after addGridCommands)

}  // namespace bifa::cli
