#include "bifa/geometry/file_io.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <system_error>

namespace bifa::geometry {

namespace {

Diagnostic writeError(const std::filesystem::path& path, const std::string& why) {
  Diagnostic d;
  d.code = "io.write";
  d.message = "cannot write " + path.string() + (why.empty() ? "" : ": " + why);
  d.where.file = path.string();
  return d;
}

// Writes `bytes` into `file` (truncating a regular one); "" or the
// system's reason.
std::string writeBytes(const std::filesystem::path& file, std::string_view bytes) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  if (!out) return std::strerror(errno);
  out.write(bytes.data(), std::streamsize(bytes.size()));
  out.flush();
  return out ? std::string() : std::string(std::strerror(errno));
}

}  // namespace

Diagnostics writeFileAtomic(const std::filesystem::path& given, std::string_view bytes) {
  std::error_code ec;
  // What `given` is, symlinks followed. A device or a FIFO (`-o /dev/null`,
  // `-o /dev/stdout`, a pipe) is written in place: renaming a temporary over
  // it would replace the device node with a plain file (as root, /dev/null
  // itself). A symlink is kept: the file it points to is replaced.
  const std::filesystem::file_status status = std::filesystem::status(given, ec);
  if (!ec && std::filesystem::exists(status) && !std::filesystem::is_regular_file(status)) {
    if (std::filesystem::is_directory(status)) return {writeError(given, "it is a folder")};
    const std::string why = writeBytes(given, bytes);
    if (!why.empty()) return {writeError(given, why)};
    return {};
  }
  // Symlinks are followed link by link (a dangling one names the file to
  // make), at most 40 deep as the kernel allows.
  std::filesystem::path path = given;
  for (int depth = 0; std::filesystem::is_symlink(std::filesystem::symlink_status(path, ec)); ++depth) {
    if (depth == 40) return {writeError(given, "too many levels of symbolic links")};
    const std::filesystem::path target = std::filesystem::read_symlink(path, ec);
    if (ec) return {writeError(given, ec.message())};
    path = target.is_absolute() ? target : path.parent_path() / target;
  }
  // The temporary sits beside the target so the rename stays on one file
  // system (rename(2) is atomic only there).
  std::filesystem::path tmp = path;
  tmp += ".tmp";
  if (const std::string why = writeBytes(tmp, bytes); !why.empty()) {
    std::filesystem::remove(tmp, ec);
    return {writeError(given, why)};
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    const std::string why = ec.message();
    std::filesystem::remove(tmp, ec);
    return {writeError(given, why)};
  }
  return {};
}

}  // namespace bifa::geometry
