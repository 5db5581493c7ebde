#pragma once
// Runs a shell command for the end-to-end tests: stdout captured, stderr
// wherever the command redirects it. One home for the CLI, induction and
// embedding tests.
#include <array>
#include <cstdio>
#include <string>
#include <sys/wait.h>

namespace bifa::test {

struct CommandResult {
  int exitCode = -1;  // -1: could not start, or killed by a signal
  std::string out;
};

inline CommandResult runCommand(const std::string& command) {
  CommandResult r;
  FILE* p = popen(command.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf{};
  std::size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int status = pclose(p);
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

// `bifa <args>` from the build's bin folder, stderr to errFile.
inline CommandResult runBifa(const std::string& args, const std::string& errFile = "/dev/null") {
  return runCommand(std::string(BIFA_BIN_DIR) + "/bifa " + args + " 2>" + errFile);
}

}  // namespace bifa::test
