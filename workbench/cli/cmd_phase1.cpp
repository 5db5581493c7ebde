#include "commands.h"
namespace bifa::cli {
void addPhase1Commands(CLI::App&, Context&) {}
}
