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

}  // namespace

Diagnostics writeFileAtomic(const std::filesystem::path& path, std::string_view bytes) {
  // The temporary sits beside the target so the rename stays on one file
  // system (rename(2) is atomic only there).
  std::filesystem::path tmp = path;
  tmp += ".tmp";
  std::error_code ec;
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) return {writeError(path, std::strerror(errno))};
    out.write(bytes.data(), std::streamsize(bytes.size()));
    out.flush();
    if (!out) {
      const std::string why = std::strerror(errno);
      out.close();
      std::filesystem::remove(tmp, ec);
      return {writeError(path, why)};
    }
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    const std::string why = ec.message();
    std::filesystem::remove(tmp, ec);
    return {writeError(path, why)};
  }
  return {};
}

}  // namespace bifa::geometry
