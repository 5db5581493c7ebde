#pragma once
// The real-data corpus: hanzi-writer-data@2.0.1 (medians and AR PL Kai
// outlines) joined with cnchar-order@3.2.6 (standard stroke names), both
// unpacked by scripts/setup into a data folder (.cache/data by default).
//
// Frames: everything this module returns is in the seed's copybook frame,
// 400x400, y down, origin top-left (seed 000 §3.1). The source frame is
// 1024 units, y up, top-left of the em box at (0, 900).
//
// Honesty rule: the character's identity (codePoint, text) is for loading,
// splitting and scoring only. Classification, inference and rendering take
// trajectories, never a CorpusCharacter.
#include "bifa/engine/analysis.h"
#include "bifa/engine/evaluation.h"
#include "bifa/engine/stroke_names.h"
#include "bifa/geometry/diagnostic.h"
#include "bifa/geometry/path.h"
#include "bifa/geometry/polyline.h"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace bifa::corpus {

// TEST when the code point mod 5 == 0, otherwise TRAIN. Fixed; nothing
// shipped may be fitted or tuned on TEST.
enum class Split { Train, Test };
inline Split splitOf(char32_t codePoint) { return codePoint % 5 == 0 ? Split::Test : Split::Train; }
const char* splitName(Split split);

struct CorpusStroke {
  geometry::Polyline median;  // writing order, copybook frame
  std::string outline;        // SVG path text, source frame (see outlinePolygons)
  std::optional<engine::StrokeClass> type;  // cnchar's standard name, if known
};

struct CorpusCharacter {
  char32_t codePoint = 0;
  std::string text;  // UTF-8
  std::vector<CorpusStroke> strokes;
  Split split() const { return splitOf(codePoint); }
  // True when cnchar-order gives a type for every stroke (stroke counts agree).
  [[nodiscard]] bool labelled() const;
};

// The character's medians as trajectories, the stand-in for a tablet trace.
// The id is the character's text, a display label only: nothing downstream
// reads it (the honesty rule above).
engine::CharacterTraces tracesOf(const CorpusCharacter& character);

// The character as phase 1's labelled input: its traces, cnchar's name of
// every stroke as the truth, and its code point as the key that seeds
// augmentation and perturbation. nullopt when a stroke has no known name.
[[nodiscard]] std::optional<engine::LabelledCharacter> labelledCharacter(const CorpusCharacter& character);

// The outline of one stroke as closed polygons in a size x size copybook frame.
[[nodiscard]] std::vector<geometry::Polyline> outlinePolygons(const CorpusStroke& stroke, double size = 400.0,
                                                Diagnostics* diagnostics = nullptr);

struct CorpusLoad {
  std::vector<CorpusCharacter> characters;  // sorted by code point
  Diagnostics diagnostics;                  // missing files, malformed JSON, ...
  [[nodiscard]] bool ok() const { return !hasErrors(diagnostics); }
};

struct CorpusOptions {
  // Keep only characters whose stroke counts agree in both sources (6,807).
  bool labelledOnly = true;
  // Load only this split (nullopt: both).
  std::optional<Split> split;
};

// Loads every character that cnchar-order lists and hanzi-writer-data has.
// Never throws (std::bad_alloc aside), never prints: a damaged data file is
// a diagnostic (the json.* codes of bifa/json/reader.h, corpus.malformed).
[[nodiscard]] CorpusLoad loadCorpus(const std::filesystem::path& dataDir, const CorpusOptions& options = {});

struct CharacterLoad {
  std::optional<CorpusCharacter> character;
  Diagnostics diagnostics;
};
// Loads one character by its UTF-8 text; a clear error if the data has none.
[[nodiscard]] CharacterLoad loadCharacter(const std::filesystem::path& dataDir, const std::string& text);
// Loads several, reading cnchar-order's tables once: one result per text, in order.
[[nodiscard]] std::vector<CharacterLoad> loadCharacters(const std::filesystem::path& dataDir, const std::vector<std::string>& texts);

// Decodes the first UTF-8 code point of text; nullopt if malformed.
[[nodiscard]] std::optional<char32_t> firstCodePoint(const std::string& text);
std::string toUtf8(char32_t codePoint);

}  // namespace bifa::corpus
