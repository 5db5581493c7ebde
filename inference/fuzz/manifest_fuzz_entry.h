#pragma once
// Fuzz entry of manifest_fuzz (docs/fuzzing.md): a bifa-pack/2 pack's
// manifest.json (inference::parseManifest) and, for odd byte 0, the pack as
// a .zip (inference::readPackZip, from a scratch file). Shared by the
// libFuzzer target (manifest_fuzz.cpp) and the replay test
// (tests/inference/fuzz_replay_test.cpp).
// Input layout: byte 0 selects the reader, the rest is the file.
//   even (e.g. '0'): manifest.json     odd (e.g. '1'): a zip archive
// Invariants (false = broken, the fuzzer saves the input):
//   - diagnostics follow fuzz_checks.h and json_checks.h;
//   - a manifest read with no error has a safe name, this Bifa's attribute
//     schema (name, type, unit, domain), sorted files with safe paths, 64-hex checksums and sizes within
//     the limits, and manifestJson -> parseManifest gives it back exactly;
//   - a zip read with no error holds sorted, unique, safe paths, each file
//     within the size limits; a refused zip returns no files.
#include "fuzz_checks.h"
#include "json_checks.h"

#include "bifa/inference/pack_archive.h"
#include "bifa/inference/pack_manifest.h"

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

namespace bifa::fuzz::manifest_fuzz {

inline constexpr const char* kFile = "fuzz.manifest.json";

inline bool fuzzManifest(std::string_view text) {
  const inference::ManifestParse r = inference::parseManifest(text, kFile);
  if (!checkDiagnostics(r.diagnostics, text.size(), kFile) || !checkJsonDiagnostics(r.diagnostics, text)) return false;
  if (!r.ok()) return true;
  const inference::Manifest& m = r.manifest;
  if (!inference::isSafePackName(m.name)) return broken("a manifest read with no error has an unsafe name");
  // The schema must match in name, type, unit and domain (the descriptions are prose).
  const std::vector<inference::ManifestAttribute> mine = inference::currentAttributeSchema();
  if (m.attributes.size() != mine.size()) return broken("a manifest read with no error has another schema");
  for (std::size_t k = 0; k < mine.size(); ++k) {
    const inference::ManifestAttribute& a = m.attributes[k];
    if (a.name != mine[k].name || a.type != mine[k].type || a.unit != mine[k].unit || a.min != mine[k].min ||
        a.max != mine[k].max)
      return broken("a manifest read with no error has another schema");
  }
  const inference::PackLimits limits;
  for (std::size_t k = 0; k < m.files.size(); ++k) {
    const inference::ManifestFile& f = m.files[k];
    if (!inference::checkPackPath(f.path).empty()) return broken("a manifest read with no error lists an unsafe path");
    if (k > 0 && !(m.files[k - 1].path < f.path)) return broken("the manifest's files are not sorted and unique");
    if (f.sha256.size() != 64 || f.size > limits.maxFileBytes) return broken("a bad checksum or size was accepted");
  }
  const inference::ManifestParse back = inference::parseManifest(inference::manifestJson(m), kFile);
  if (!back.ok()) return broken("manifestJson's text does not read back");
  if (!(back.manifest == m)) return broken("manifestJson -> parseManifest changed the manifest");
  return true;
}

inline bool fuzzZip(std::string_view bytes) {
  const std::string path = scratchPath("manifest", ".zip");
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), std::streamsize(bytes.size()));
  }
  const inference::PackLimits limits;
  const inference::PackTreeRead r = inference::readPackZip(path, limits);
  for (const Diagnostic& d : r.diagnostics) {
    if (d.code.empty() || d.message.empty()) return broken("a zip diagnostic without code or message", &d);
    if (d.where.file != path) return broken("a zip diagnostic does not name the archive", &d);
  }
  if (!r.ok()) return r.tree.files.empty() || broken("a refused zip returned files");
  for (std::size_t k = 0; k < r.tree.files.size(); ++k) {
    const inference::PackFile& f = r.tree.files[k];
    if (!inference::checkPackPath(f.path).empty()) return broken("a zip read with no error holds an unsafe path");
    if (k > 0 && !(r.tree.files[k - 1].path < f.path)) return broken("the zip's files are not sorted and unique");
    if (f.bytes.size() > limits.maxFileBytes) return broken("a zip entry above the size limit was read");
  }
  return true;
}

inline bool fuzzOne(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return true;
  const std::string_view text = asText(data, size).substr(1);
  return (data[0] & 1) == 0 ? fuzzManifest(text) : fuzzZip(text);
}

}  // namespace bifa::fuzz::manifest_fuzz
