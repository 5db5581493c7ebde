#pragma once
// A rule session: one sandboxed CLIPS environment that holds a compiled rule
// set and classifies characters segment by segment (issue 3, "The engine").
//
// Contract with the compiler (clips_contract.h): the loaded text holds the two
// deftemplates of clipsTemplates() and defrules whose right-hand sides assert
//   (conclusion (segment ?id) (style <SYMBOL>) (rule "<row id>"))
// The session asserts one `segment` fact per segment, with id = the segment's
// 0-based index in the span given to classify(), runs, and reads back the
// conclusion facts in fact-index order, which is firing order.
//
// Sandbox: at construction every CLIPS function that reaches outside the
// process (files, shell, stdin, exit, process-global state) or that would let
// a rule reshape the session mid-run is undefined; see sandboxedFunctions()
// and docs/rule-session.md. A construct that calls one of them fails to load.
//
// Output: CLIPS never prints. Everything it writes to its logical names is
// captured by a router and returned as Diagnostics (werror -> Error,
// wwarning -> Warning, anything else -> Info).
//
// Threads: a session is used by one thread at a time. Distinct sessions are
// independent, but CLIPS 6.30 keeps a process-wide registry of environments,
// so create and destroy sessions from one thread.
#include "bifa/engine/attributes.h"
#include "bifa/geometry/diagnostic.h"

#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace bifa::engine {

// One fired rule's conclusion for a segment.
struct Conclusion {
  std::string style;  // the style code symbol, e.g. "A1a"
  std::string rule;   // the rule's row id as the compiler wrote it
  bool operator==(const Conclusion&) const = default;
};

// How many styles a segment received.
enum class Outcome : std::uint8_t {
  NoStyle,      // no rule fired for it
  Single,       // exactly one rule fired
  Agreeing,     // several rules fired, all with the same style
  Conflicting,  // several rules fired with different styles
};
const char* outcomeName(Outcome outcome);  // "no-style", "single", "agreeing", "conflicting"

struct SegmentConclusions {
  int segment = 0;                       // 0-based index into classify()'s input
  std::vector<Conclusion> conclusions;   // firing order
  Outcome outcome = Outcome::NoStyle;
};

struct CharacterConclusions {
  std::vector<SegmentConclusions> segments;  // one per input segment, input order
  long firings = 0;        // rules fired for this character
  // False when the run did not complete (rules not loaded, an assert was
  // refused, a runtime error in a rule, the firing limit was hit). The
  // conclusions gathered so far are still returned.
  bool complete = true;
  // Warnings "rules.no-style" / "rules.several-styles", Info
  // "rules.several-rules", runtime errors; paths like "segments[3]".
  Diagnostics diagnostics;
};

struct RuleSessionOptions {
  // Stops a run after this many rule firings per character, so a looping rule
  // set cannot hang the host. Compiled grids fire about one rule per segment.
  long maxFiringsPerCharacter = 10'000;
  // Reference path: assert each segment by parsing clipsFact()'s text. The
  // default builds the identical fact slot by slot, about 3x faster.
  bool assertFromText = false;
};

// The functions undefined in every session, sorted by name.
std::span<const std::string_view> sandboxedFunctions();

// Owns one CLIPS environment. Movable, not copyable. A moved-from session
// holds no environment: load() and classify() then return an Error
// diagnostic "rules.no-environment"; it may be destroyed or assigned to.
class RuleSession {
 public:
  // Creates the environment, installs the capturing router and undefines the
  // sandboxed functions. Throws std::bad_alloc if CLIPS cannot allocate.
  explicit RuleSession(RuleSessionOptions options = {});
  ~RuleSession();
  RuleSession(RuleSession&&) noexcept;
  RuleSession& operator=(RuleSession&&) noexcept;
  RuleSession(const RuleSession&) = delete;
  RuleSession& operator=(const RuleSession&) = delete;

  // Builds the constructs of `text`, one top-level form at a time. Only
  // deftemplate, defrule, deffacts, deffunction and defglobal are accepted.
  // Diagnostics carry `sourceName` as file, the 1-based line where the form
  // starts, and "defrule <name>" as path; Error diagnostics carry CLIPS's own
  // message. Transactional: if any form fails (or the text leaves the session
  // without the `segment` and `conclusion` templates), the session is rebuilt
  // as it was before the call. May be called several times; constructs add up.
  [[nodiscard]] Diagnostics load(std::string_view text, std::string_view sourceName = "<rules>");

  // True once a load() succeeded: the templates exist and rules can run.
  [[nodiscard]] bool isLoaded() const;
  int ruleCount() const;  // defrules currently defined

  // Per character: reset, assert one segment fact per element (clipsFact),
  // run, collect. Deterministic: the same session and input give the same
  // result. Never throws for bad rules; see CharacterConclusions::complete.
  CharacterConclusions classify(std::span<const SegmentAttributes> segments);

 private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;  // heap-stable: the CLIPS router points at it
};

}  // namespace bifa::engine
