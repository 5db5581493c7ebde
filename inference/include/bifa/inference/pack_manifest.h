#pragma once
// manifest.json of a `bifa-pack/2` pack (issue 15; docs/style-pack.md and
// the JSON schema docs/pack-manifest.schema.json): what the pack is, the
// attribute schema and frame its rules read, the CLIPS version they need,
// and the SHA-256 and size of every other file of the pack.
#include "bifa/geometry/diagnostic.h"
#include "bifa/inference/pack_archive.h"

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace bifa::inference {

inline constexpr std::string_view kManifestFormat = "bifa-pack/2";
inline constexpr int kManifestFormatVersion = 2;   // the "N" of "bifa-pack/N" this Bifa reads
inline constexpr std::string_view kManifestFile = "manifest.json";
inline constexpr std::string_view kClipsVersion = "6.30";  // what compiled rules need (Debian's clips)

// One attribute of the rules' `segment` facts, as engine::kAttributeSchema
// declares it: "type" is code, real, integer, touch or neighbour; numbers
// have a unit ("px", "count") and a closed domain [min, max].
struct ManifestAttribute {
  std::string name, type, unit, description;
  double min = 0, max = 0;
  bool operator==(const ManifestAttribute&) const = default;
};

// The coordinate frame of the attributes: seed 000 §3.1's 400 x 400 copybook
// square, origin top-left, y down, in px.
struct ManifestFrame {
  double width = 400, height = 400;
  std::string unit = "px", origin = "top-left", yAxis = "down";
  bool operator==(const ManifestFrame&) const = default;
};

struct ManifestFile {
  std::string path;    // relative, '/'-separated (checkPackPath)
  std::string sha256;  // 64 lower-case hex digits
  std::uint64_t size = 0;
  bool operator==(const ManifestFile&) const = default;
};

struct Manifest {
  std::string format = std::string(kManifestFormat);
  std::string name;          // [A-Za-z0-9._-], 1..64, not starting with '.': a folder and rule-name prefix
  std::string description;   // free text
  std::string calligrapher;  // e.g. "Yan Zhenqing (顏真卿, 709-785)"
  std::string script;        // e.g. "Kai"
  std::string packVersion;   // the pack's own version, e.g. "1.0.0"
  std::string clipsVersion = std::string(kClipsVersion);
  std::string license;       // e.g. an SPDX identifier
  std::string author;        // who made the pack
  ManifestFrame frame;
  std::vector<ManifestAttribute> attributes;  // engine::kAttributeSchema's order
  std::vector<ManifestFile> files;            // sorted by path; every file but manifest.json
  bool operator==(const Manifest&) const = default;
};

// The attribute schema of this Bifa (engine::kAttributeSchema), as a manifest lists it.
[[nodiscard]] std::vector<ManifestAttribute> currentAttributeSchema();

struct ManifestParse {
  Manifest manifest;        // the fields read; meaningful only when ok()
  Diagnostics diagnostics;  // file = fileName, path = the JSON pointer
  [[nodiscard]] bool ok() const { return !hasErrors(diagnostics); }
};

// Reads manifest.json. Strict: a manifest of format 2 holds exactly the keys
// of docs/pack-manifest.schema.json (newer keys come with a newer format).
// Errors:
//   json.*                     not JSON, above 1 MiB, nested deeper than 16
//   manifest.newer-format      "format" is "bifa-pack/N" with N > 2
//   manifest.bad-format        "format" is missing or another string
//   manifest.missing-field     a required key is absent
//   manifest.bad-field         a key of the wrong type or an empty required string
//   manifest.unknown-key       a key the format does not define
//   manifest.bad-name          "name" is not a safe folder name
//   manifest.clips-version     the rules need a CLIPS other than 6.3x
//   manifest.schema-mismatch   the attributes differ from this Bifa's schema
//   manifest.frame-mismatch    the frame is not 400 x 400 px, top-left, y down
//   manifest.bad-checksum      a sha256 that is not 64 lower-case hex digits
//   pack.* (checkPackPath)     a listed path that is unsafe
//   pack.too-large             a listed size above PackLimits
// Never throws (std::bad_alloc aside), never prints.
[[nodiscard]] ManifestParse parseManifest(std::string_view text, const std::string& fileName = {},
                                          const PackLimits& limits = {});

// manifest.json's text: keys in the schema's order, two-space indent, files
// sorted, one trailing newline. parseManifest(manifestJson(m)) gives m back.
[[nodiscard]] std::string manifestJson(const Manifest& manifest);

// True when `name` is a safe pack name (see Manifest::name).
[[nodiscard]] bool isSafePackName(std::string_view name);

}  // namespace bifa::inference
