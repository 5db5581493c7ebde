#pragma once
// The rule gallery (issue 14; the design card's "each fired rule's rendered
// stroke next to the copybook"): for one row of the grid, the corpus
// segments it fires on, ranked by how typical they are of that row, each
// drawn in the row's style inside its character beside the copybook glyph.
//
// The corpus is analysed once (phase 1 and the attribute set of every
// character, TRAIN and TEST); a row's firings are then the segments whose
// attributes meet every cell (grids::rowMatches, the reference semantics,
// which the differential tests hold equal to the compiled CLIPS rules).
// The character's text only labels a tile and picks its copybook glyph:
// classification and rendering see the trajectory alone.
#include "bifa/brush/copybook.h"
#include "bifa/corpus/corpus.h"
#include "bifa/engine/analysis.h"
#include "bifa/grids/grid.h"

#include <filesystem>
#include <string>
#include <vector>

namespace bifa::workbench {

// Phase 1 over the whole corpus, kept for the gallery's queries.
class CorpusIndex {
 public:
  // Loads the labelled corpus from `dataDir` and analyses every character
  // with `analyzer`. A missing or damaged corpus gives an empty index and
  // its diagnostics.
  static CorpusIndex build(const std::filesystem::path& dataDir, const engine::Analyzer& analyzer, Diagnostics& diagnostics);

  [[nodiscard]] std::size_t size() const { return m_traces.size(); }
  [[nodiscard]] const engine::CharacterTraces& traces(std::size_t i) const { return m_traces[i]; }
  [[nodiscard]] const engine::CharacterAnalysis& analysis(std::size_t i) const { return m_analyses[i]; }
  [[nodiscard]] const std::string& text(std::size_t i) const { return m_texts[i]; }
  // The corpus character, with its reference outlines (for scoring only).
  [[nodiscard]] const corpus::CorpusCharacter& character(std::size_t i) const { return m_characters[i]; }
  [[nodiscard]] long segments() const { return m_segments; }

 private:
  std::vector<std::string> m_texts;
  std::vector<corpus::CorpusCharacter> m_characters;
  std::vector<engine::CharacterTraces> m_traces;
  std::vector<engine::CharacterAnalysis> m_analyses;
  long m_segments = 0;
};

// A corpus segment a row fires on.
struct RowFiring {
  std::size_t character = 0;  // CorpusIndex index
  int segment = 0;            // index into its analysis's segments
  double typicality = 0;      // distance from the row's median segment; 0 = most typical
  std::vector<std::string> rules;   // every row that fires on it, in row order (>1 with other styles: a conflict)
  std::vector<std::string> styles;  // their distinct styles
};

// Every segment row `row` of `grid` fires on, most typical first. The
// distance sums, over the Real attributes, |value - the firings' median|
// divided by that attribute's median absolute deviation (1 px at least);
// ties keep corpus order.
[[nodiscard]] std::vector<RowFiring> rowFirings(const CorpusIndex& index, const grids::Grid& grid, int row);

struct GalleryTile {
  std::string character;          // its text (a label only)
  int segment = 0, stroke = 0;    // indices in the character's analysis
  std::string type;               // phase-1 code
  engine::SegmentAttributes attributes;  // the segment's, as phase 1 gave them (what a label stores)
  RowFiring firing;
  geometry::GreyImage copybook;   // size x size glyph of the character
  geometry::GreyImage rendered;   // the character as the grid styles it, the segment in the row's style
  geometry::GreyImage segmentInk; // that segment alone, same frame
  geometry::Polyline trajectory;  // the segment's points in the size frame
};

struct GalleryPage {
  std::string rowId, style;  // the row shown and its conclusion
  bool rowFound = false;
  long total = 0;            // segments it fires on
  long conflicting = 0;      // of them, where rows of other styles fire too
  int page = 0, pages = 0;
  std::vector<GalleryTile> tiles;
  Diagnostics diagnostics;
  double milliseconds = 0;   // the firings and the page's rendering
};

}  // namespace bifa::workbench
