#include "bifa/workbench/labelling.h"

#include "bifa/grids/grid.h"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <set>

namespace bifa::workbench {

std::vector<std::string> labelCodesFor(engine::SegmentCode input, const codes::StyleCodeList& list) {
  const std::string base(engine::name(input));
  std::vector<std::string> out;
  // The codes the pack declares for INPUT; the base code alone is not a label.
  for (const codes::StyleCode& code : list.entries())
    if (code.input == base) out.push_back(code.code);
  return out;
}

bool splitSegmentLabel(const std::string& label, std::string& character, int& segment) {
  const auto hash = label.rfind('#');
  if (hash == std::string::npos || hash == 0) return false;
  int k = 0;
  const char* begin = label.data() + hash + 1;
  const char* end = label.data() + label.size();
  const auto [ptr, ec] = std::from_chars(begin, end, k);
  if (ec != std::errc() || ptr != end || k < 1) return false;
  character = label.substr(0, hash);
  segment = k;
  return true;
}

bool toStoredLabel(const induction::Example& e, project::StoredLabel& out, const std::string& labeller,
                   const std::string& labelledAt) {
  project::StoredLabel l;
  if (!splitSegmentLabel(e.label, l.character, l.segment)) return false;
  l.stroke = std::max(0, e.stroke);
  l.attributes = induction::attributesJson(e.attributes);
  l.style = e.style;
  l.labeller = labeller;
  l.labelledAt = labelledAt;
  out = std::move(l);
  return true;
}

std::vector<induction::Example> examplesOf(const std::vector<project::StoredLabel>& labels, const std::string& file,
                                           Diagnostics& diagnostics) {
  std::vector<induction::Example> out;
  out.reserve(labels.size());
  for (const project::StoredLabel& l : labels) {
    induction::Example e;
    e.label = l.character + "#" + std::to_string(l.segment);
    std::string why;
    if (!induction::attributesFromJson(l.attributes, e.attributes, why)) {
      Location at;
      at.file = file;
      at.path = e.label;
      diagnostics.push_back({Severity::Error, "labels.bad-snapshot",
                             "the label of " + e.label + " has attributes that do not read: " + why, at});
      continue;
    }
    e.style = l.style;
    e.stroke = l.stroke;
    out.push_back(std::move(e));
  }
  return out;
}

induction::LabelSet labelSetOf(const std::vector<project::StoredLabel>& labels, const std::string& file,
                               const codes::StyleCodeList& codes) {
  Diagnostics snapshot;
  const std::vector<induction::Example> examples = examplesOf(labels, file, snapshot);
  // The bifa-labels reader's checks, run on the canonical CSV of the
  // examples: one rule for a file and a project. Line L of that CSV is
  // example L - 2; its diagnostics are moved from lines to segments.
  induction::LabelSet set = induction::readLabels(induction::writeLabels(examples), file, codes);
  auto labelOfLine = [&](int line) -> const std::string* {
    return line >= 2 && std::size_t(line - 2) < examples.size() ? &examples[std::size_t(line - 2)].label : nullptr;
  };
  for (Diagnostic& d : set.diagnostics) {
    if (d.code == "labels.contradiction") continue;  // rewritten below
    if (const std::string* label = labelOfLine(d.where.line)) {
      const auto dot = d.where.path.find('.');
      d.where.path = *label + (dot == std::string::npos ? "" : d.where.path.substr(dot));
      d.message = *label + ": " + d.message;
    }
    d.where.line = d.where.column = -1;
    d.where.offset = -1;
  }
  std::size_t next = 0;
  for (Diagnostic& d : set.diagnostics) {
    if (d.code != "labels.contradiction" || next >= set.contradictions.size()) continue;
    const induction::Contradiction& c = set.contradictions[next++];
    std::string which, styles;
    for (std::size_t i : c.examples)
      which += (which.empty() ? "" : ", ") + set.examples[i].label + " (" + set.examples[i].style + ")";
    for (const std::string& s : c.styles) styles += (styles.empty() ? "" : " and ") + s;
    d.message = "identical attributes labelled " + styles + " on " + which + "; induction will not choose between them";
    d.where.path = set.examples[c.examples.front()].label;
    d.where.line = -1;
  }
  for (induction::Example& e : set.examples) e.line = -1;
  set.diagnostics.insert(set.diagnostics.begin(), snapshot.begin(), snapshot.end());
  return set;
}

AskQueue askQueue(const CorpusIndex& index, const std::vector<induction::Example>& labels, std::size_t n,
                  std::uint64_t seed) {
  AskQueue out;
  const auto t0 = std::chrono::steady_clock::now();
  std::set<std::string> named;
  for (const induction::Example& e : labels) named.insert(e.label);
  std::vector<engine::SegmentAttributes> pool;
  std::vector<std::pair<std::size_t, int>> from;
  for (std::size_t c = 0; c < index.size(); ++c) {
    // TRAIN only: TEST stays out of anything fitted (README, the honesty rule).
    if (index.character(c).split() != corpus::Split::Train) continue;
    const engine::CharacterAnalysis& a = index.analysis(c);
    for (std::size_t k = 0; k < a.segments.size(); ++k)
      if (!named.count(index.text(c) + "#" + std::to_string(k + 1))) {
        pool.push_back(a.segments[k].attributes);
        from.emplace_back(c, int(k));
      }
  }
  out.pool = pool.size();
  out.labelled = labels.size();
  induction::Induction in;
  if (!labels.empty()) {
    induction::InductionOptions io;
    io.explain = false;
    in = induction::induce(labels, io);
    out.diagnostics = in.diagnostics;
  }
  out.rows = in.grid.rows.size();
  for (const induction::AskPick& p : induction::ask(in, pool, n, seed)) {
    AskItem item;
    item.character = from[p.index].first;
    item.segment = from[p.index].second;
    item.label = index.text(item.character) + "#" + std::to_string(item.segment + 1);
    item.stroke = index.analysis(item.character).segments[std::size_t(item.segment)].stroke + 1;
    item.attributes = pool[p.index];
    item.guess = in.predict(item.attributes).value_or("");
    item.reason = p.reason;
    item.score = p.score;
    out.items.push_back(std::move(item));
  }
  out.milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace bifa::workbench
