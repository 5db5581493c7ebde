#pragma once
// Fuzz entry of project_fuzz (docs/fuzzing.md): the .bifa project file,
// opened with project::Project::open(path, diags, OpenMode::ReadOnly). The
// input's bytes are written to a file of this process's own (fuzz_checks.h,
// scratchPath). When it opens, everything it offers is read back as
// the CLI and workbench read it: every grid (its cells rebuilt into CSV and
// imported, as `bifa grid export --project` does), the style packs, every
// traced character (through engine::parseTraces), every blob (profiles
// through brush::parseStylePack), every label (schema 3), each also looked
// up by its key. Shared by the libFuzzer target
// (project_fuzz.cpp) and the replay test (tests/project/fuzz_replay_test.cpp).
// The input is the whole file.
//
// Invariants (false = broken, the fuzzer saves the input):
//   - diagnostics follow fuzz_checks.h; open()'s name the path;
//   - open() either refuses with at least one Error whose code is one of
//     project.h's list, or opens with no Error at schema kSchemaVersion;
//   - an open read-only project refuses a write (saveStylePack) with an Error;
//   - the file's bytes are the same afterwards: a read-only open never writes.
#include "fuzz_checks.h"

#include "bifa/brush/profile.h"
#include "bifa/engine/traces_io.h"
#include "bifa/grids/csv.h"
#include "bifa/grids/grid.h"
#include "bifa/project/grid_rows.h"
#include "bifa/project/project.h"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <system_error>
#include <vector>

namespace bifa::fuzz::project_fuzz {

// This process's scratch file; removed at exit.
struct Scratch {
  std::string path;
  Scratch() : path(scratchPath("project", ".bifa")) {}
  ~Scratch() {
    std::error_code ec;
    std::filesystem::remove(path, ec);
    std::filesystem::remove(path + "-journal", ec);
  }
};

inline const Scratch& scratch() {
  static const Scratch s;
  return s;
}

inline bool documentedOpenError(const std::string& code) {
  for (const char* c : {"project.not-sqlite", "project.corrupt", "project.not-bifa", "project.newer-version",
                        "project.old-version", "project.io"})
    if (code == c) return true;
  return false;
}

inline bool readAll(const project::Project& p, const std::string& path) {
  Diagnostics d;
  static_cast<void>(p.integrityCheck(d));
  if (!checkDiagnostics(d, std::size_t(-1) / 2, path)) return false;

  for (const std::string& name : p.gridNames()) {
    Diagnostics gd;
    const std::optional<project::Grid> g = p.grid(name, gd);
    if (!checkDiagnostics(gd, std::size_t(-1) / 2, path)) return false;
    if (!g) continue;
    const grids::CsvImport r = project::toGrid(*g, path + ":" + name);
    if (!checkDiagnostics(r.diagnostics, project::gridCsv(*g).size())) return false;
  }
  static_cast<void>(p.stylePacks());
  for (const std::string& label : p.characterLabels()) {
    const std::optional<project::TracedCharacter> c = p.character(label);
    if (!c) continue;
    const engine::TracesLoad t = engine::parseTraces(c->traces, path + ":" + label);
    if (!checkDiagnostics(t.diagnostics, c->traces.size())) return false;
  }
  for (const project::StoredLabel& l : p.labels()) {
    const std::optional<project::StoredLabel> again = p.label(l.character, l.segment);
    if (!again) return broken("a label listed by labels() is not found by its key");
  }
  static_cast<void>(p.labelCount());
  for (const project::BlobKind kind : {project::BlobKind::Profile, project::BlobKind::CopybookImage}) {
    for (const std::string& name : p.blobNames(kind)) {
      const std::optional<project::Blob> b = p.blob(kind, name);
      if (!b || kind != project::BlobKind::Profile) continue;
      const std::string_view text(reinterpret_cast<const char*>(b->data.data()), b->data.size());
      const brush::StylePackParseResult r = brush::parseStylePack(text, name);
      if (!checkDiagnostics(r.diagnostics, text.size())) return false;
    }
  }
  return true;
}

inline bool fuzzOne(const std::uint8_t* data, std::size_t size) {
  const std::string& path = scratch().path;
  {
    std::error_code ec;
    std::filesystem::remove(path + "-journal", ec);
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
    out.close();
    if (!out) return broken("cannot write the scratch file " + path);
  }
  {
    Diagnostics d;
    std::optional<project::Project> p = project::Project::open(path, d, project::OpenMode::ReadOnly);
    if (!checkDiagnostics(d, size, path)) return false;
    for (const Diagnostic& x : d)
      if (x.where.file != path) return broken("an open() diagnostic does not name the path", &x);
    if (!p) {
      bool anyError = false;
      for (const Diagnostic& x : d) {
        if (x.severity != Severity::Error) continue;
        anyError = true;
        if (!documentedOpenError(x.code)) return broken("open() refused with an undocumented code", &x);
      }
      if (!anyError) return broken("open() refused without an Error");
    } else {
      if (hasErrors(d)) return broken("open() succeeded with an Error", &d.front());
      if (p->schemaVersion() != project::kSchemaVersion) return broken("opened read-only at another schema");
      if (!readAll(*p, path)) return false;
      Diagnostics w;
      if (p->saveStylePack({"fuzz-write-probe", "", ""}, w)) return broken("a read-only project took a write");
      if (!hasErrors(w)) return broken("a refused write gave no Error");
      if (!checkDiagnostics(w, size, path)) return false;
    }
  }
  std::ifstream in(path, std::ios::binary);
  const std::string after((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (after.size() != size || (size > 0 && after.compare(0, size, reinterpret_cast<const char*>(data), size) != 0))
    return broken("a read-only open changed the file");
  std::error_code ec;
  if (std::filesystem::exists(path + "-journal", ec)) return broken("a read-only open left a journal file");
  return true;
}

}  // namespace bifa::fuzz::project_fuzz
