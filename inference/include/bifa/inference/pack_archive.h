#pragma once
// A pack's files, in memory (issue 15): a `bifa-pack/2` pack is a folder or
// the same tree as one .zip file (read and written with libzip). The reader
// is the gate for a stranger's archive: it refuses unsafe names (zip-slip
// "../", absolute paths, symlinks, non-UTF-8 names) and sizes above its
// limits before reading a byte of content, and it writes nothing.
#include "bifa/geometry/diagnostic.h"

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace bifa::inference {

// One file of a pack: `path` relative to the pack's root, '/'-separated,
// checked by checkPackPath(); `bytes` its content.
struct PackFile {
  std::string path;
  std::string bytes;
  bool operator==(const PackFile&) const = default;
};

// The files of a pack, sorted by path, no duplicates. Folders are implied.
struct PackTree {
  std::vector<PackFile> files;
  [[nodiscard]] const std::string* find(std::string_view path) const;  // nullptr when absent
  void put(std::string path, std::string bytes);                        // insert or replace, keeps the order
  bool operator==(const PackTree&) const = default;
};

// What a reader accepts. A pack is a few hundred KB; the limits are far above
// that and far below what would hurt the host.
struct PackLimits {
  std::size_t maxFiles = 4096;                          // pack.too-many-files
  std::uint64_t maxFileBytes = std::uint64_t(64) << 20;  // 64 MiB a file: pack.too-large
  std::uint64_t maxTotalBytes = std::uint64_t(256) << 20;  // 256 MiB in all: pack.too-large
  std::size_t maxPathBytes = 255;                       // pack.bad-name
};

struct PackTreeRead {
  PackTree tree;            // empty when !ok()
  Diagnostics diagnostics;  // file = the folder or archive, path = the entry's name
  [[nodiscard]] bool ok() const { return !hasErrors(diagnostics); }
};

// The code for an unsafe entry name, or "" when `path` is safe:
//   pack.absolute-path  starts with '/' or a drive letter ("C:")
//   pack.parent-path    a ".." component (zip-slip)
//   pack.bad-name       empty, a "." or empty component, a backslash, a control
//                       character, above maxPathBytes, or not UTF-8
[[nodiscard]] std::string checkPackPath(std::string_view path, const PackLimits& limits = {});

// Reads a pack folder: every regular file below `dir`. Errors (nothing is
// returned): pack.not-found, pack.symlink (a symbolic link anywhere below),
// pack.special-file (a device, FIFO or socket), pack.bad-name (a name that
// is not UTF-8 ...), pack.too-many-files, pack.too-large, pack.read-failed.
[[nodiscard]] PackTreeRead readPackFolder(const std::filesystem::path& dir, const PackLimits& limits = {});

// Reads a .zip pack with libzip. Every entry's name, type and declared
// (uncompressed) size is checked before any content is read. Errors:
// pack.not-found, pack.zip (libzip cannot open or read it; its message),
// the name codes of checkPackPath, pack.symlink (an entry whose Unix mode is
// a link), pack.special-file, pack.duplicate-name, pack.too-many-files,
// pack.too-large (declared above the limits), pack.size-mismatch (an entry
// inflates to another size than it declares).
[[nodiscard]] PackTreeRead readPackZip(const std::filesystem::path& file, const PackLimits& limits = {});

// A folder is read as a folder; anything else as a zip.
[[nodiscard]] PackTreeRead readPackTree(const std::filesystem::path& path, const PackLimits& limits = {});

// Writes the tree into `dir`, which must not exist yet (its parent must).
// Every byte is written inside `dir`; on a failure `dir` is removed again,
// so nothing is left behind. Errors: pack.exists, pack.bad-name (a path
// checkPackPath refuses), pack.write-failed.
[[nodiscard]] Diagnostics writePackFolder(const PackTree& tree, const std::filesystem::path& dir);

// Writes the tree as one .zip (deflate, fixed timestamps, files 0644):
// the same tree gives the same bytes. Written to a temporary file beside
// `file` and renamed over it. Errors: pack.bad-name, pack.zip, pack.write-failed.
[[nodiscard]] Diagnostics writePackZip(const PackTree& tree, const std::filesystem::path& file);

// SHA-256 of `bytes` as 64 lower-case hex digits (OpenSSL's libcrypto).
[[nodiscard]] std::string sha256Hex(std::string_view bytes);

}  // namespace bifa::inference
