// Pack folders and .zip packs (issue 15). The zip side uses Debian's libzip,
// linked PRIVATE; <zip.h> appears only in this file. The readers check every
// name, type and declared size before reading content, so a hostile archive
// costs at most the limits (PackLimits) and writes nothing.
#include "bifa/inference/pack_archive.h"

#include "bifa/geometry/file_io.h"

#include "utf8_p.h"

#include <openssl/evp.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zip.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <memory>
#include <system_error>

namespace bifa::inference {

namespace {

namespace fs = std::filesystem;

constexpr char kHex[] = "0123456789abcdef";

Diagnostic error(std::string code, std::string message, const fs::path& file, std::string path = {}) {
  return {Severity::Error, std::move(code), std::move(message), {file.string(), -1, -1, -1, std::move(path)}};
}

// The messages of checkPackPath's codes.
std::string nameMessage(const std::string& code) {
  if (code == "pack.absolute-path") return "an absolute path inside the pack";
  if (code == "pack.parent-path") return "a \"..\" path inside the pack would write outside it";
  return "an unusable file name inside the pack (empty part, backslash, control character, too long or not UTF-8)";
}

struct ZipCloser {
  void operator()(zip_t* z) const { zip_discard(z); }
};
struct ZipFileCloser {
  void operator()(zip_file_t* f) const { zip_fclose(f); }
};

std::string zipMessage(int code) {
  zip_error_t e;
  zip_error_init_with_code(&e, code);
  std::string m = zip_error_strerror(&e);
  zip_error_fini(&e);
  return m;
}

// Checks one zip entry's name, type and declared size; returns false (reported) to refuse the archive.
bool checkZipEntry(zip_t* z, zip_uint64_t i, const fs::path& file, const PackLimits& limits, std::string& name,
                   zip_uint64_t& size, bool& isDir, Diagnostics& diags) {
  // The raw name: libzip would otherwise re-encode a CP437 name as UTF-8
  // and hide a non-UTF-8 name from the check.
  const char* raw = zip_get_name(z, i, ZIP_FL_ENC_RAW);
  if (raw == nullptr) {
    diags.push_back(error("pack.zip", zipMessage(zip_error_code_zip(zip_get_error(z))), file));
    return false;
  }
  name = raw;
  isDir = !name.empty() && name.back() == '/';
  const std::string checked = isDir ? name.substr(0, name.size() - 1) : name;
  if (const std::string code = checkPackPath(checked, limits); !code.empty()) {
    diags.push_back(error(code, nameMessage(code), file, detail::firstBadUtf8(name) == std::string::npos ? name : ""));
    return false;
  }
  zip_uint8_t opsys = 0;
  zip_uint32_t attributes = 0;
  if (zip_file_get_external_attributes(z, i, 0, &opsys, &attributes) == 0 && opsys == ZIP_OPSYS_UNIX) {
    const auto mode = mode_t(attributes >> 16);
    if (S_ISLNK(mode)) {
      diags.push_back(error("pack.symlink", "a symbolic link inside the pack", file, name));
      return false;
    }
    if ((mode & S_IFMT) != 0 && !S_ISREG(mode) && !S_ISDIR(mode)) {
      diags.push_back(error("pack.special-file", "an entry that is neither a file nor a folder", file, name));
      return false;
    }
  }
  zip_stat_t st;
  zip_stat_init(&st);
  if (zip_stat_index(z, i, 0, &st) != 0 || !(st.valid & ZIP_STAT_SIZE)) {
    diags.push_back(error("pack.zip", "cannot read the entry's size", file, name));
    return false;
  }
  size = st.size;
  if (size > limits.maxFileBytes) {
    diags.push_back(error("pack.too-large",
                          "the entry declares " + std::to_string(size) + " bytes, above the limit of " +
                              std::to_string(limits.maxFileBytes),
                          file, name));
    return false;
  }
  return true;
}

bool readZipEntry(zip_t* z, zip_uint64_t i, zip_uint64_t size, const fs::path& file, const std::string& name,
                  std::string& out, Diagnostics& diags) {
  std::unique_ptr<zip_file_t, ZipFileCloser> f(zip_fopen_index(z, i, 0));
  if (!f) {
    diags.push_back(error("pack.zip", zipMessage(zip_error_code_zip(zip_get_error(z))), file, name));
    return false;
  }
  // One byte more than declared, to catch an entry that inflates beyond it.
  out.assign(std::size_t(size) + 1, '\0');
  std::size_t got = 0;
  while (got < out.size()) {
    const zip_int64_t n = zip_fread(f.get(), out.data() + got, out.size() - got);
    if (n < 0) {
      diags.push_back(error("pack.zip", zipMessage(zip_error_code_zip(zip_file_get_error(f.get()))), file, name));
      return false;
    }
    if (n == 0) break;
    got += std::size_t(n);
  }
  if (got != size) {
    diags.push_back(error("pack.size-mismatch", "the entry's content does not have its declared size", file, name));
    return false;
  }
  out.resize(got);
  return true;
}

bool readFileBytes(const fs::path& file, std::string& out) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return false;
  out.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return !in.bad();
}

}  // namespace

const std::string* PackTree::find(std::string_view path) const {
  const auto it = std::lower_bound(files.begin(), files.end(), path,
                                   [](const PackFile& f, std::string_view p) { return f.path < p; });
  return it != files.end() && it->path == path ? &it->bytes : nullptr;
}

void PackTree::put(std::string path, std::string bytes) {
  const auto it = std::lower_bound(files.begin(), files.end(), path,
                                   [](const PackFile& f, const std::string& p) { return f.path < p; });
  if (it != files.end() && it->path == path) it->bytes = std::move(bytes);
  else files.insert(it, {std::move(path), std::move(bytes)});
}

std::string checkPackPath(std::string_view path, const PackLimits& limits) {
  if (!path.empty() && path.front() == '/') return "pack.absolute-path";
  if (path.size() >= 2 && path[1] == ':' && std::isalpha(static_cast<unsigned char>(path[0]))) return "pack.absolute-path";
  if (path.empty() || path.size() > limits.maxPathBytes) return "pack.bad-name";
  if (detail::firstBadUtf8(path) != std::string_view::npos) return "pack.bad-name";
  for (char c : path)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7F || c == '\\') return "pack.bad-name";
  std::size_t from = 0;
  while (from <= path.size()) {
    const std::size_t slash = std::min(path.find('/', from), path.size());
    const std::string_view part = path.substr(from, slash - from);
    if (part == "..") return "pack.parent-path";
    if (part.empty() || part == ".") return "pack.bad-name";
    from = slash + 1;
  }
  return {};
}

PackTreeRead readPackFolder(const fs::path& dir, const PackLimits& limits) {
  PackTreeRead out;
  std::error_code ec;
  if (!fs::is_directory(fs::symlink_status(dir, ec))) {
    out.diagnostics.push_back(error(fs::is_symlink(fs::symlink_status(dir, ec)) ? "pack.symlink" : "pack.not-found",
                                    "no pack folder here (a symbolic link is not followed)", dir));
    return out;
  }
  std::uint64_t total = 0;
  // The iterator does not follow links (no follow_directory_symlink).
  for (fs::recursive_directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const fs::file_status st = it->symlink_status(ec);
    const std::string rel = it->path().lexically_relative(dir).generic_string();
    const std::string shown = detail::firstBadUtf8(rel) == std::string::npos ? rel : "";
    if (fs::is_symlink(st)) {
      out.diagnostics.push_back(error("pack.symlink", "a symbolic link inside the pack", dir, shown));
      return {{}, std::move(out.diagnostics)};
    }
    if (const std::string code = checkPackPath(rel, limits); !code.empty()) {
      out.diagnostics.push_back(error(code, nameMessage(code), dir, shown));
      return {{}, std::move(out.diagnostics)};
    }
    if (fs::is_directory(st)) continue;
    if (!fs::is_regular_file(st)) {
      out.diagnostics.push_back(error("pack.special-file", "neither a file nor a folder", dir, rel));
      return {{}, std::move(out.diagnostics)};
    }
    const std::uint64_t size = it->file_size(ec);
    if (ec || size > limits.maxFileBytes || (total += size) > limits.maxTotalBytes) {
      out.diagnostics.push_back(error("pack.too-large", "a file above the pack's size limits", dir, rel));
      return {{}, std::move(out.diagnostics)};
    }
    if (out.tree.files.size() >= limits.maxFiles) {
      out.diagnostics.push_back(error("pack.too-many-files", "more than " + std::to_string(limits.maxFiles) + " files", dir));
      return {{}, std::move(out.diagnostics)};
    }
    std::string bytes;
    if (!readFileBytes(it->path(), bytes) || bytes.size() != size) {
      out.diagnostics.push_back(error("pack.read-failed", "cannot read the file", dir, rel));
      return {{}, std::move(out.diagnostics)};
    }
    out.tree.put(rel, std::move(bytes));
  }
  if (ec) {
    out.diagnostics.push_back(error("pack.read-failed", "cannot list the folder: " + ec.message(), dir));
    out.tree = {};
  }
  return out;
}

PackTreeRead readPackZip(const fs::path& file, const PackLimits& limits) {
  PackTreeRead out;
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) {
    out.diagnostics.push_back(error("pack.not-found", "no pack file here", file));
    return out;
  }
  int code = 0;
  std::unique_ptr<zip_t, ZipCloser> z(zip_open(file.c_str(), ZIP_RDONLY, &code));
  if (!z) {
    out.diagnostics.push_back(error("pack.zip", "not a readable zip file: " + zipMessage(code), file));
    return out;
  }
  const zip_int64_t count = zip_get_num_entries(z.get(), 0);
  if (count < 0 || std::uint64_t(count) > limits.maxFiles) {
    out.diagnostics.push_back(error("pack.too-many-files", "more than " + std::to_string(limits.maxFiles) + " entries", file));
    return out;
  }
  // First every entry's name, type and size, then the content.
  struct Entry { zip_uint64_t index; std::string name; zip_uint64_t size; };
  std::vector<Entry> entries;
  std::uint64_t total = 0;
  for (zip_uint64_t i = 0; i < zip_uint64_t(count); ++i) {
    Entry e{i, {}, 0};
    bool isDir = false;
    if (!checkZipEntry(z.get(), i, file, limits, e.name, e.size, isDir, out.diagnostics)) return out;
    if (isDir) continue;
    if ((total += e.size) > limits.maxTotalBytes) {
      out.diagnostics.push_back(error("pack.too-large", "the entries declare more than " +
                                      std::to_string(limits.maxTotalBytes) + " bytes in all", file, e.name));
      return out;
    }
    entries.push_back(std::move(e));
  }
  for (const Entry& e : entries) {
    if (out.tree.find(e.name) != nullptr) {
      out.diagnostics.push_back(error("pack.duplicate-name", "two entries of the same name", file, e.name));
      out.tree = {};
      return out;
    }
    std::string bytes;
    if (!readZipEntry(z.get(), e.index, e.size, file, e.name, bytes, out.diagnostics)) {
      out.tree = {};
      return out;
    }
    out.tree.put(e.name, std::move(bytes));
  }
  return out;
}

PackTreeRead readPackTree(const fs::path& path, const PackLimits& limits) {
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(path, ec);
  if (fs::is_directory(st) || fs::is_symlink(st)) return readPackFolder(path, limits);
  return readPackZip(path, limits);
}

Diagnostics writePackFolder(const PackTree& tree, const fs::path& dir) {
  Diagnostics diags;
  std::error_code ec;
  if (fs::exists(fs::symlink_status(dir, ec))) {
    diags.push_back(error("pack.exists", "the target already exists; nothing was written", dir));
    return diags;
  }
  for (const PackFile& f : tree.files)
    if (const std::string code = checkPackPath(f.path); !code.empty()) {
      diags.push_back(error(code, nameMessage(code), dir, f.path));
      return diags;
    }
  // The target itself is created first (create_directory, not
  // create_directories: its parent must exist, and a folder that appeared
  // meanwhile is not written into), so every byte goes inside it; on a
  // failure it is removed again.
  if (!fs::create_directory(dir, ec) || ec) {
    diags.push_back(error(ec ? "pack.write-failed" : "pack.exists",
                          "cannot create the folder (does its parent exist?): " + ec.message(), dir));
    return diags;
  }
  for (const PackFile& f : tree.files) {
    const fs::path target = dir / fs::path(f.path);
    fs::create_directories(target.parent_path(), ec);
    const Diagnostics written = geometry::writeFileAtomic(target, f.bytes);
    if (ec || !written.empty()) {
      diags.push_back(error("pack.write-failed", written.empty() ? ec.message() : written.front().message, dir, f.path));
      fs::remove_all(dir, ec);
      return diags;
    }
  }
  return diags;
}

Diagnostics writePackZip(const PackTree& tree, const fs::path& file) {
  Diagnostics diags;
  for (const PackFile& f : tree.files)
    if (const std::string code = checkPackPath(f.path); !code.empty()) {
      diags.push_back(error(code, nameMessage(code), file, f.path));
      return diags;
    }
  const fs::path tmp = file.string() + ".part-" + std::to_string(::getpid());
  std::error_code ec;
  fs::remove(tmp, ec);
  int code = 0;
  zip_t* z = zip_open(tmp.c_str(), ZIP_CREATE | ZIP_EXCL, &code);
  if (z == nullptr) {
    diags.push_back(error("pack.write-failed", "cannot create the zip file: " + zipMessage(code), file));
    return diags;
  }
  // A fixed time (2000-01-01 00:00 UTC): the same tree gives the same bytes.
  // Zip stores DOS local time, so the bytes are the same under one TZ.
  constexpr time_t kFixedTime = 946684800;
  for (const PackFile& f : tree.files) {
    zip_source_t* src = zip_source_buffer(z, f.bytes.data(), f.bytes.size(), 0);
    const zip_int64_t index = src ? zip_file_add(z, f.path.c_str(), src, ZIP_FL_ENC_UTF_8) : -1;
    if (index < 0) {
      if (src) zip_source_free(src);
      diags.push_back(error("pack.zip", zip_strerror(z), file, f.path));
      zip_discard(z);
      fs::remove(tmp, ec);
      return diags;
    }
    const auto i = zip_uint64_t(index);
    zip_set_file_compression(z, i, ZIP_CM_DEFLATE, 9);
    zip_file_set_mtime(z, i, kFixedTime, 0);
    zip_file_set_external_attributes(z, i, 0, ZIP_OPSYS_UNIX, zip_uint32_t(S_IFREG | 0644) << 16);
  }
  if (zip_close(z) != 0) {
    diags.push_back(error("pack.zip", zip_strerror(z), file));
    zip_discard(z);
    fs::remove(tmp, ec);
    return diags;
  }
  fs::rename(tmp, file, ec);
  if (ec) {
    diags.push_back(error("pack.write-failed", "cannot move the zip into place: " + ec.message(), file));
    fs::remove(tmp, ec);
  }
  return diags;
}

std::string sha256Hex(std::string_view bytes) {
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  EVP_Digest(bytes.data(), bytes.size(), digest, &length, EVP_sha256(), nullptr);
  std::string out;
  out.reserve(2 * length);
  for (unsigned int k = 0; k < length; ++k) {
    out += kHex[digest[k] >> 4];
    out += kHex[digest[k] & 15];
  }
  return out;
}

}  // namespace bifa::inference
