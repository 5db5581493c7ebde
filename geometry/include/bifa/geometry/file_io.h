#pragma once
// Whole-file output shared by every writer in Bifa (CLI verbs, pack export,
// the workbench): one function, so every output is written the same way.
//
// Contract: never throws (std::bad_alloc aside) and never prints.
#include "bifa/geometry/diagnostic.h"

#include <filesystem>
#include <string_view>

namespace bifa::geometry {

// Writes `bytes` to `path` atomically: into a temporary file in the same
// folder, flushed, then renamed over `path`. A failed write leaves whatever
// was at `path` untouched and removes the temporary file. The folder must
// exist. A symlink stays a symlink: the file it points to is replaced so. An
// existing path that is neither a regular file nor a folder (a device such
// as /dev/null, a FIFO) is written in place, not replaced. Errors:
// "io.write" naming the file (and the system's reason; a folder at `path`
// is one).
[[nodiscard]] Diagnostics writeFileAtomic(const std::filesystem::path& path, std::string_view bytes);

}  // namespace bifa::geometry
