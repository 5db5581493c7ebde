#pragma once
// Labelling in the workbench and the CLI (issue 19, "Labelled examples" and
// "Active learning"): the project's stored labels as induction's examples
// and back, the style codes a segment may be labelled with, and the ask
// queue (induction::ask over the TRAIN corpus segments no label names).
// Qt-free, so that the window, `bifa labels` and the tests share it.
#include "bifa/codes/style_code_list.h"
#include "bifa/induction/induce.h"
#include "bifa/induction/labels.h"
#include "bifa/project/project.h"
#include "bifa/workbench/gallery.h"

#include <cstdint>
#include <string>
#include <vector>

namespace bifa::workbench {

// The codes a segment of phase-1 code `input` may be labelled with: the
// codes `list` declares for that INPUT, in list order (the open pack's
// codes.csv, seed Figure 4.5 by default).
[[nodiscard]] std::vector<std::string> labelCodesFor(engine::SegmentCode input,
                                                     const codes::StyleCodeList& list = codes::StyleCodeList());

// "永#3" -> {"永", 3}; false when the label has no "#<k>" with k >= 1.
[[nodiscard]] bool splitSegmentLabel(const std::string& label, std::string& character, int& segment);

// A labelled example as the project stores it. Precondition: the example's
// label is "<character>#<segment>" (false otherwise, `out` unchanged).
[[nodiscard]] bool toStoredLabel(const induction::Example& example, project::StoredLabel& out,
                                 const std::string& labeller = {}, const std::string& labelledAt = {});
// The stored labels as examples (label "<character>#<segment>"), in the
// order given. A label whose attribute snapshot does not read is skipped
// with an Error "labels.bad-snapshot" naming `file` and the segment; its
// style is not checked here (induction::readLabels does that for CSV).
[[nodiscard]] std::vector<induction::Example> examplesOf(const std::vector<project::StoredLabel>& labels,
                                                         const std::string& file, Diagnostics& diagnostics);

// The project's labels read as a bifa-labels CSV would be: the examples, the
// same checks (unknown style, a style not of its INPUT, contradictions,
// none, one) under the same codes, each naming `file` and the segment.
[[nodiscard]] induction::LabelSet labelSetOf(const std::vector<project::StoredLabel>& labels, const std::string& file,
                                             const codes::StyleCodeList& codes = codes::StyleCodeList());

// One segment to label next.
struct AskItem {
  std::string label;       // "永#3"
  std::size_t character = 0;  // CorpusIndex index
  int segment = 0;         // 0-based, in its character's analysis
  int stroke = 0;          // 1-based stroke of that segment
  engine::SegmentAttributes attributes;
  std::string guess;       // the proposal's style for it, "" in a gap
  std::string reason;      // induction::AskPick::reason
  double score = 0;
};

struct AskQueue {
  std::vector<AskItem> items;  // best first
  std::size_t labelled = 0;    // the examples the proposal was induced from
  std::size_t pool = 0;        // unlabelled TRAIN segments asked about
  std::size_t rows = 0;        // the proposal's rows
  Diagnostics diagnostics;     // induction's (no examples is not an error here: everything is a gap)
  double milliseconds = 0;     // induction and ask together
};

// Induces rows from `labels` (induction::induce with its defaults) and asks
// for the `n` unlabelled TRAIN segments of `index` (no label names them) whose
// label would most change the proposal (induction::ask, seed `seed`).
[[nodiscard]] AskQueue askQueue(const CorpusIndex& index, const std::vector<induction::Example>& labels, std::size_t n,
                                std::uint64_t seed = 1);

}  // namespace bifa::workbench
