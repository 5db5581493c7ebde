#pragma once
// What the workbench does after every change (issue 14, "Responsiveness"):
// compile the grid as edited, validate it, style the character shown and
// render it at 400 px, as `bifa render` does. It is Qt-free so that
// `bifa-bench edit-loop` times the very calls the window makes; the window
// runs refresh() on one worker thread and shows the newest Refresh.
//
// Threads: an EditSession is used from one thread at a time (it owns a CLIPS
// session). refresh() may be cancelled from another thread through `latest`.
#include "bifa/grids/evaluator.h"
#include "bifa/inference/style_pack.h"
#include "bifa/workbench/corpus_report.h"
#include "bifa/workbench/gallery.h"
#include "bifa/workbench/labelling.h"
#include "bifa/pipeline/pipeline.h"
#include "bifa/validation/validate.h"

#include <atomic>
#include <cstdint>
#include <optional>

namespace bifa::workbench {

// Milliseconds each stage took; 0 for a stage that did not run.
struct RefreshTimes {
  double compile = 0;
  double validate = 0;
  double style = 0;
  double render = 0;
  [[nodiscard]] double total() const { return compile + validate + style + render; }
};

// Why a segment got its style: its attributes, every row that met them
// (with each cell's condition and the value that met it), and the rows of
// its INPUT that did not, nearest first in row order (grids::whyNot).
struct SegmentExplanation {
  engine::SegmentAttributes attributes;
  std::vector<grids::RowExplanation> fired;
  std::vector<grids::NearMiss> nearMisses;
};

struct Refresh {
  std::uint64_t generation = 0;  // the request's, echoed back
  bool cancelled = false;        // a newer request came first; nothing else is set
  bool gridChanged = false;      // the grid differed from the last refresh: recompiled and revalidated
  bool compiled = false;         // the grid compiled to rules (else every segment takes its base code)
  Diagnostics diagnostics;       // the compiler's (grid.*, pack.*), then styling's and the brush's
  validation::ValidationReport report;             // of the grid as refreshed
  std::optional<pipeline::StyledCharacter> styled;  // set when the traces have strokes
  geometry::GreyImage result;                      // 400 x 400 ink of `styled`; empty without it
  std::vector<SegmentExplanation> explanations;     // one per styled segment
  RefreshTimes times;
};

// One style code's fidelity over TEST strokes (issue 14, "Profile editor"):
// the mean IoU of each stroke that holds a segment of that code, rendered as
// the grid styles its character, against its reference outline.
struct CodeFidelity {
  std::string code;
  int strokes = 0;    // TEST strokes scored (at most the cap asked for)
  double shipped = 0;  // mean IoU with the profiles the pack shipped
  double edited = 0;   // mean IoU with the profiles as edited
};

// A style code's stroke drawn on a corpus example: the first TEST segment,
// in corpus order, that the grid styles with the code.
struct ProfilePreview {
  std::string code;
  bool found = false;
  GalleryTile tile;  // as in the gallery: copybook | the character, that segment in black
};

// A copybook page of the session's style (pipeline::copybookPage).
struct PageResult {
  geometry::GreyImage image;
  Diagnostics diagnostics;  // characters the corpus lacks, styling, layout
};

class EditSession {
 public:
  // `rules` gives the pack's metadata; its grid is replaced by each
  // refresh's. `profiles` are the brush's; `analyzer` is phase 1;
  // `corpusDir` is the corpus the gallery draws from (empty: no gallery).
  // `samples` are the pack's sample strokes (the sample brush); a code with
  // samples is drawn by stroke transfer, as `bifa render` draws it.
  EditSession(inference::RulePack rules, brush::ProfileSet profiles, engine::Analyzer analyzer,
              std::filesystem::path corpusDir = {}, pipeline::SampleLibrary samples = {});

  // Brings the session to `grid` and shows `traces` (which may have no
  // strokes: then only the grid is compiled and validated). The grid is
  // compiled and validated only when it differs from the last refresh's;
  // otherwise the last report is returned again. Before each stage it reads
  // `latest`: a value above `generation` means a newer request supersedes
  // this one, and refresh returns at once with `cancelled` set.
  [[nodiscard]] Refresh refresh(const grids::Grid& grid, const engine::CharacterTraces& traces,
                                std::uint64_t generation = 0, const std::atomic<std::uint64_t>* latest = nullptr);

  // Page `page` (0-based) of the gallery of row `rowId`: `perPage` tiles of
  // `size` px panes, most typical first (rowFirings). The grid is compiled
  // first if it changed. The first call analyses the corpus (seconds).
  [[nodiscard]] GalleryPage gallery(const grids::Grid& grid, const std::string& rowId, int page, int perPage = 12,
                                    int size = 160);
  // The grid against the whole corpus (corpusReport); the first call
  // analyses the corpus.
  [[nodiscard]] CorpusReport corpusReport(const grids::Grid& grid);
  // Finding `finding` of a report of `grid` drawn at `size` px a pane.
  [[nodiscard]] FindingPicture findingPicture(const grids::Grid& grid, const validation::Finding& finding, int size = 160);

  // The brush profiles that refresh, the gallery and the previews draw
  // with (the profile editor's edits); the pack's own stay the "shipped" ones.
  void setProfiles(brush::ProfileSet profiles) { m_draw.profiles = std::move(profiles); }
  [[nodiscard]] const brush::ProfileSet& profiles() const { return m_draw.profiles; }
  // The style codes the grid is compiled against (the code editor's list,
  // issue 19); the next refresh recompiles.
  void setCodes(codes::StyleCodeList codes);
  [[nodiscard]] const codes::StyleCodeList& codes() const { return m_rules.codes; }
  // The fidelity of `code` over at most `maxStrokes` TEST strokes (a fixed
  // stride over all of them), shipped and edited, at `size` px.
  [[nodiscard]] CodeFidelity codeFidelity(const grids::Grid& grid, const std::string& code, int maxStrokes = 60,
                                          int size = 128);
  [[nodiscard]] ProfilePreview profilePreview(const grids::Grid& grid, const std::string& code, int size = 200);

  // The page of `text` (UTF-8; each character looked up in the corpus) under
  // `grid`, drawn with the profiles as edited.
  [[nodiscard]] PageResult page(const grids::Grid& grid, const std::string& text, const pipeline::PageOptions& options);

  // The ask queue (issue 19, "Active learning"): the `n` unlabelled TRAIN
  // corpus segments whose label would most change the rows induced from
  // `labels` (workbench::askQueue). The first call analyses the corpus.
  [[nodiscard]] AskQueue askQueue(const std::vector<induction::Example>& labels, std::size_t n);

  // The corpus index, built on first use; empty without a corpus.
  [[nodiscard]] const CorpusIndex& corpus();

  // The pipeline of the last refresh; nullptr before the first.
  [[nodiscard]] pipeline::Pipeline* pipeline() { return m_pipeline ? &*m_pipeline : nullptr; }

 private:
  inference::RulePack m_rules;
  brush::ProfileSet m_shippedProfiles;  // the pack's, for the fidelity's "shipped"
  pipeline::Style m_draw;  // what every picture is drawn with: the profiles as edited and the pack's samples
  engine::Analyzer m_analyzer;
  std::optional<grids::Grid> m_lastGrid;
  std::optional<pipeline::Pipeline> m_pipeline;
  Diagnostics m_compileDiagnostics;
  validation::ValidationReport m_report;
  std::filesystem::path m_corpusDir;
  std::optional<CorpusIndex> m_corpus;
  std::optional<std::vector<validation::LabeledVector>> m_vectors;
  Diagnostics m_corpusDiagnostics;
  std::optional<brush::Font> m_font;  // the gallery's copybook glyphs
  bool m_fontTried = false;
};

}  // namespace bifa::workbench
