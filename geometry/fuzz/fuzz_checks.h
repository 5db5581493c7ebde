#pragma once
// Invariant checks shared by the fuzz entry points (<module>/fuzz/*_entry.h),
// which both the libFuzzer targets and the replay tests call. Header-only;
// needs bifa::geometry only (json_checks.h adds the JSON reader's rules).
//
// A check returns false when an invariant is broken, after printing what
// broke on stderr (the fuzzer then aborts, the replay test fails; either way
// the reason is in the log next to the input's name).
#include "bifa/geometry/diagnostic.h"

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <string_view>
#include <system_error>

namespace bifa::fuzz {

// Prints "fuzz invariant broken: <what> [<diagnostic>]" and returns false.
inline bool broken(std::string_view what, const Diagnostic* d = nullptr) {
  std::fprintf(stderr, "fuzz invariant broken: %.*s", int(what.size()), what.data());
  if (d != nullptr) std::fprintf(stderr, " [%s]", format(*d).c_str());
  std::fputc('\n', stderr);
  return false;
}

// The rules every reader's diagnostics follow (geometry/diagnostic.h):
//   - a non-empty code and message;
//   - offset unknown (-1) or a byte offset into the text read, 0 <= offset <= textSize;
//   - line and column unknown (-1) or 1-based (>= 1);
//   - when `file` is given, the diagnostic names it (where.file starts with
//     it: a reader may append "#/grid/csv" for a part of the file).
inline bool checkDiagnostics(const Diagnostics& diagnostics, std::size_t textSize, std::string_view file = {}) {
  for (const Diagnostic& d : diagnostics) {
    if (d.code.empty()) return broken("diagnostic without a code", &d);
    if (d.message.empty()) return broken("diagnostic without a message", &d);
    if (d.where.offset != -1 && (d.where.offset < 0 || d.where.offset > std::int64_t(textSize)))
      return broken("diagnostic offset outside the text", &d);
    if (d.where.line != -1 && d.where.line < 1) return broken("diagnostic line < 1", &d);
    if (d.where.column != -1 && d.where.column < 1) return broken("diagnostic column < 1", &d);
    if (!file.empty() && std::string_view(d.where.file).substr(0, file.size()) != file)
      return broken("diagnostic does not name the file", &d);
  }
  return true;
}

// A scratch file name of this process's own, "<dir>/bifa-fuzz-<what>-<pid><ext>",
// for readers that take a path. <dir> is $BIFA_FUZZ_TMP, else /dev/shm (a
// tmpfs: rewriting a small file on ext4 costs a writeback per run, which
// made image_fuzz 8 times slower), else the temp directory.
inline std::string scratchPath(std::string_view what, std::string_view ext) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::path dir;
  if (const char* env = std::getenv("BIFA_FUZZ_TMP"); env != nullptr && *env != '\0') dir = env;
  else if (::access("/dev/shm", W_OK) == 0 && fs::is_directory("/dev/shm", ec)) dir = "/dev/shm";
  else dir = fs::temp_directory_path(ec);
  if (dir.empty()) dir = "/tmp";
  return (dir / ("bifa-fuzz-" + std::string(what) + "-" + std::to_string(::getpid()) + std::string(ext))).string();
}

inline std::string_view asText(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

}  // namespace bifa::fuzz
