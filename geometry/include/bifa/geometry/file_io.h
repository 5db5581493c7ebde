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
// exist. Errors: "io.write" naming the file (and the system's reason).
[[nodiscard]] Diagnostics writeFileAtomic(const std::filesystem::path& path, std::string_view bytes);

}  // namespace bifa::geometry
