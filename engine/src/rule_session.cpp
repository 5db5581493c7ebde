#include "bifa/engine/rule_session.h"

#include "bifa/engine/clips_contract.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cstdio>
#include <new>
#include <system_error>
#include <utility>

// CLIPS 6.30's headers have no extern "C" guard and define short macros
// (TRUE, SYMBOL, GetType, ...), so they come last and stay in this file.
extern "C" {
#include <clips/clips.h>
}

namespace bifa::engine {

namespace {

// Every function undefined at session start, sorted, with the reason
// (docs/rule-session.md repeats this table). The list was taken from the
// function table of a fresh libclips 6.30 environment (413 functions).
constexpr std::array<std::string_view, 72> kSandboxed = {
    // --- reach outside the process: files, shell, terminal, exit
    //     batch, batch*, load, load*, bload, bsave, save, constructs-to-c:
    //     read or write construct files; dribble-*: transcript files;
    //     open/close/read/readline/read-number/get-char: files and stdin;
    //     remove/rename: delete or move files; fetch/toss/get-region/
    //     print-region: the text-processing file cache; *-facts and
    //     *-instances: fact and instance files; system: a shell; exit: ends
    //     the host.
    // --- process-global state: set-locale calls setlocale(3); seed and
    //     random use the C library's rand(3) state; time and timer read the
    //     wall clock (determinism: a rule must not depend on them).
    // --- indirect calls: eval and funcall resolve a name only at run time,
    //     so a rule could reach a function that no text of it names (issue
    //     15: packs come from strangers; the static allowlist of
    //     inference/rules_allowlist.h refuses them too, the first wall).
    // --- session integrity: the host alone resets, runs and (re)defines;
    //     a rule must not clear the environment, start a nested run, build
    //     or undefine constructs, or change settings that alter later
    //     characters (strategy, duplication, constraint checking, watch).
    "batch", "batch*", "bload", "bload-instances", "bsave", "bsave-instances", "build", "clear",
    "close", "conserve-mem", "constructs-to-c", "dribble-off", "dribble-on", "eval", "exit", "fetch",
    "funcall",
    "get-char", "get-region", "load", "load*", "load-facts", "load-instances", "open",
    "print-region", "profile", "random", "read", "read-number", "readline", "remove",
    "remove-break", "rename", "reset", "restore-instances", "run", "save", "save-facts",
    "save-instances", "seed", "set-auto-float-dividend", "set-beta-memory-resizing",
    "set-break", "set-class-defaults-mode", "set-current-module",
    "set-dynamic-constraint-checking", "set-fact-duplication", "set-incremental-reset",
    "set-locale", "set-profile-percent-threshold", "set-reset-globals",
    "set-salience-evaluation", "set-sequence-operator-recognition",
    "set-static-constraint-checking", "set-strategy", "setgen", "system", "time", "timer",
    "toss", "undefclass", "undeffacts", "undeffunction", "undefgeneric", "undefglobal",
    "undefinstances", "undefmessage-handler", "undefmethod", "undefrule", "undeftemplate",
    "unwatch", "watch",
};

constexpr std::array<std::string_view, 5> kAcceptedConstructs = {
    "deftemplate", "defrule", "deffacts", "deffunction", "defglobal"};

// Logical names the capture router claims. Everything CLIPS prints by
// itself goes to one of these; `t` is printout's alias for stdout.
constexpr std::array<std::string_view, 9> kCapturedNames = {
    "stdout", "stdin", "t", WPROMPT_STRING, "wdisplay", "werror", "wwarning", "wtrace", "wdialog"};

// Above the file and string routers (priority 0) and the dribble router (40).
constexpr int kRouterPriority = 50;
constexpr const char* kRouterName = "bifa-capture";

// Collapses CLIPS's multi-line messages (it echoes the failing construct)
// into one line: runs of whitespace become one space, ends trimmed.
std::string oneLine(std::string_view text) {
  std::string out;
  bool space = false;
  for (char c : text) {
    if (c == ' ' || c == '\n' || c == '\t' || c == '\r') {
      space = !out.empty();
      continue;
    }
    if (space) out += ' ';
    space = false;
    out += c;
  }
  return out;
}

// One top-level form of a rule text.
struct Form {
  std::string text;
  int line = 1;       // 1-based line of its opening parenthesis
  std::string kind;   // first symbol: "defrule", ...
  std::string name;   // second symbol, may be empty
};

bool isDelimiter(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '(' || c == ')' || c == '"' ||
         c == ';';
}

// Reads the symbol at `pos` inside a form (skipping blanks), for naming.
std::string symbolAt(std::string_view form, std::size_t& pos) {
  while (pos < form.size() && (form[pos] == ' ' || form[pos] == '\t' || form[pos] == '\n' ||
                               form[pos] == '\r'))
    ++pos;
  const std::size_t start = pos;
  while (pos < form.size() && !isDelimiter(form[pos])) ++pos;
  return std::string(form.substr(start, pos - start));
}

// Splits `text` into top-level parenthesised forms. Strings ("..." with
// backslash escapes) and ';' comments are honoured so that parentheses in
// them do not count. Text between forms other than blanks and comments is an
// error, as is a form left open at the end.
std::vector<Form> splitForms(std::string_view text, const std::string& file, Diagnostics& diags) {
  std::vector<Form> forms;
  std::size_t i = 0;
  int line = 1;
  while (i < text.size()) {
    const char c = text[i];
    if (c == '\n') { ++line; ++i; continue; }
    if (c == ' ' || c == '\t' || c == '\r') { ++i; continue; }
    if (c == ';') {
      while (i < text.size() && text[i] != '\n') ++i;
      continue;
    }
    if (c != '(') {
      const std::size_t start = i;
      while (i < text.size() && text[i] != '(' && text[i] != '\n') ++i;
      diags.push_back({Severity::Error, "rules.stray-text",
                       "text outside any construct: '" + oneLine(text.substr(start, i - start)) + "'",
                       {file, line, -1, std::int64_t(start), {}}});
      continue;
    }
    const std::size_t start = i;
    const int startLine = line;
    int depth = 0;
    bool closed = false;
    while (i < text.size()) {
      const char d = text[i];
      if (d == '\n') {
        ++line;
      } else if (d == '"') {
        for (++i; i < text.size() && text[i] != '"'; ++i) {
          if (text[i] == '\\' && i + 1 < text.size()) ++i;
          if (text[i] == '\n') ++line;
        }
      } else if (d == ';') {
        while (i + 1 < text.size() && text[i + 1] != '\n') ++i;
      } else if (d == '(') {
        ++depth;
      } else if (d == ')') {
        if (--depth == 0) { ++i; closed = true; break; }
      }
      ++i;
    }
    if (!closed) {
      diags.push_back({Severity::Error, "rules.unbalanced",
                       "construct is not closed: missing ')' before the end of the text",
                       {file, startLine, -1, std::int64_t(start), {}}});
      break;
    }
    Form form;
    form.text = std::string(text.substr(start, i - start));
    form.line = startLine;
    std::size_t pos = 1;
    form.kind = symbolAt(form.text, pos);
    form.name = symbolAt(form.text, pos);
    forms.push_back(std::move(form));
  }
  return forms;
}

}  // namespace

std::span<const std::string_view> sandboxedFunctions() { return kSandboxed; }

const char* outcomeName(Outcome outcome) {
  switch (outcome) {
    case Outcome::NoStyle: return "no-style";
    case Outcome::Single: return "single";
    case Outcome::Agreeing: return "agreeing";
    case Outcome::Conflicting: return "conflicting";
  }
  return "?";
}

struct RuleSession::Impl {
  void* env = nullptr;
  RuleSessionOptions options;
  // Text captured by the router since the last takeOutput().
  std::string errorText, warningText, infoText;
  // Every form accepted so far, in order: replayed after a failed load.
  std::vector<std::string> accepted;
  bool loaded = false;
  // Cached after each load; EnvClear invalidates them.
  void* conclusionTemplate = nullptr;
  void* segmentTemplate = nullptr;
  // "HEADX", ... as NUL-terminated names for EnvPutFactSlot.
  std::array<std::string, kAttributeCount> slotNames;

  explicit Impl(RuleSessionOptions o) : options(o) {
    env = CreateEnvironment();
    if (env == nullptr) throw std::bad_alloc();
    // The router context is this Impl, whose address survives moves of the
    // owning RuleSession (only the unique_ptr moves).
    EnvAddRouterWithContext(env, kRouterName, kRouterPriority, &Impl::query, &Impl::print,
                            &Impl::getChar, &Impl::ungetChar, &Impl::exitHook, this);
    for (std::string_view name : kSandboxed) UndefineFunction(env, std::string(name).c_str());
    for (const AttributeSpec& spec : kAttributeSchema) slotNames[std::size_t(spec.id)] = spec.name;
  }
  ~Impl() {
    if (env != nullptr) DestroyEnvironment(env);
  }
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  static Impl* self(void* environment) {
    return static_cast<Impl*>(GetEnvironmentRouterContext(environment));
  }
  // Called for every character CLIPS reads from any router (its string
  // parser included), so it rejects on the first letter before comparing.
  static int query(void*, const char* logicalName) {
    const char first = logicalName[0];
    if (first != 's' && first != 't' && first != 'w') return FALSE;
    const std::string_view n(logicalName);
    return std::find(kCapturedNames.begin(), kCapturedNames.end(), n) != kCapturedNames.end()
               ? TRUE
               : FALSE;
  }
  static int print(void* environment, const char* logicalName, const char* text) {
    Impl* s = self(environment);
    const std::string_view n(logicalName);
    if (n == "werror")
      s->errorText += text;
    else if (n == "wwarning")
      s->warningText += text;
    else
      s->infoText += text;
    return TRUE;
  }
  // stdin is claimed too, so nothing ever blocks on the host's terminal.
  static int getChar(void*, const char*) { return EOF; }
  static int ungetChar(void*, int, const char*) { return EOF; }
  static int exitHook(void*, int) { return TRUE; }

  void clearOutput() {
    errorText.clear();
    warningText.clear();
    infoText.clear();
  }
  // Turns captured output into diagnostics at `where` and clears it.
  void takeOutput(Diagnostics& diags, const Location& where, const char* errorCode) {
    if (!errorText.empty())
      diags.push_back({Severity::Error, errorCode, oneLine(errorText), where});
    if (!warningText.empty())
      diags.push_back({Severity::Warning, "rules.clips-warning", oneLine(warningText), where});
    if (!infoText.empty())
      diags.push_back({Severity::Info, "rules.output", oneLine(infoText), where});
    clearOutput();
  }

  bool build(const std::string& text) { return EnvBuild(env, text.c_str()) != FALSE; }

  // Checks the contract templates exist with the slots the session uses.
  bool checkTemplates(Diagnostics& diags, const std::string& file) {
    void* segment = EnvFindDeftemplate(env, kSegmentTemplate);
    void* conclusion = EnvFindDeftemplate(env, kConclusionTemplate);
    if (segment == nullptr || conclusion == nullptr) {
      diags.push_back({Severity::Error, "rules.missing-template",
                       "the rule text must define the deftemplates 'segment' and 'conclusion' "
                       "(clipsTemplates())",
                       {file, -1, -1, -1, {}}});
      return false;
    }
    bool ok = EnvDeftemplateSlotExistP(env, segment, "id") != FALSE;
    for (const AttributeSpec& s : kAttributeSchema)
      ok = ok && EnvDeftemplateSlotExistP(env, segment, std::string(s.name).c_str()) != FALSE;
    for (const char* slot : {"segment", "style", "rule"})
      ok = ok && EnvDeftemplateSlotExistP(env, conclusion, slot) != FALSE;
    if (!ok) {
      diags.push_back({Severity::Error, "rules.template-mismatch",
                       "the 'segment' or 'conclusion' deftemplate lacks slots of clipsTemplates()",
                       {file, -1, -1, -1, {}}});
      return false;
    }
    conclusionTemplate = conclusion;
    segmentTemplate = segment;
    return true;
  }

  // A number slot value exactly as CLIPS would read shortestNumber()'s text:
  // "12" is an INTEGER, "12.5" and "1e+20" are FLOATs. Keeping the types
  // identical matters because (eq 12 12.0) is false in CLIPS.
  void setNumber(DATA_OBJECT& value, double number) {
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, number);
    const std::string_view text(buf, std::size_t(r.ptr - buf));
    const bool integral = text.find_first_not_of("-0123456789") == std::string_view::npos;
    long long whole = 0;
    if (integral && std::from_chars(text.data(), text.data() + text.size(), whole).ec == std::errc{}) {
      SetType(value, INTEGER);
      SetValue(value, EnvAddLong(env, whole));
    } else {
      SetType(value, FLOAT);
      SetValue(value, EnvAddDouble(env, number));
    }
  }

  // The fast path: builds the same fact as EnvAssertString(clipsFact(id, a))
  // slot by slot, without CLIPS's tokenizer. Parsing the text cost about 3/4
  // of classify() (every character read walks the router list); the
  // RuleSession.DirectFactsMatchTextFacts test checks both paths agree.
  bool assertDirect(int id, const SegmentAttributes& a) {
    struct fact* f = EnvCreateFact(env, segmentTemplate);
    if (f == nullptr) return false;
    DATA_OBJECT value;
    SetType(value, INTEGER);
    SetValue(value, EnvAddLong(env, id));
    bool ok = EnvPutFactSlot(env, f, "id", &value) != FALSE;
    for (const AttributeSpec& spec : kAttributeSchema) {
      if (spec.type == AttrType::Real || spec.type == AttrType::Integer) {
        setNumber(value, a.number(spec.id));
      } else {
        SetType(value, SYMBOL);
        SetValue(value, EnvAddSymbol(env, a.symbol(spec.id).c_str()));
      }
      ok = ok && EnvPutFactSlot(env, f, slotNames[std::size_t(spec.id)].c_str(), &value) != FALSE;
    }
    if (!ok) {
      ReturnFact(env, f);
      return false;
    }
    return EnvAssert(env, f) != nullptr;
  }

  // Restores the state before a failed load: clear, replay accepted forms.
  void rollback() {
    EnvClear(env);
    conclusionTemplate = nullptr;
    for (const std::string& form : accepted) build(form);
    clearOutput();
    if (loaded) {
      Diagnostics ignored;
      loaded = checkTemplates(ignored, {});
    }
  }
};

RuleSession::RuleSession(RuleSessionOptions options)
    : m_impl(std::make_unique<Impl>(options)) {}
RuleSession::~RuleSession() = default;
RuleSession::RuleSession(RuleSession&&) noexcept = default;
RuleSession& RuleSession::operator=(RuleSession&&) noexcept = default;

bool RuleSession::isLoaded() const { return m_impl && m_impl->loaded; }

int RuleSession::ruleCount() const {
  if (!m_impl) return 0;
  int count = 0;
  for (void* r = EnvGetNextDefrule(m_impl->env, nullptr); r != nullptr;
       r = EnvGetNextDefrule(m_impl->env, r))
    ++count;
  return count;
}

Diagnostics RuleSession::load(std::string_view text, std::string_view sourceName) {
  Diagnostics diags;
  const std::string file(sourceName);
  if (!m_impl) {
    diags.push_back({Severity::Error, "rules.no-environment", "the session was moved from",
                     {file, -1, -1, -1, {}}});
    return diags;
  }
  Impl& s = *m_impl;
  s.clearOutput();
  std::vector<Form> forms = splitForms(text, file, diags);
  std::vector<std::string> built;
  for (Form& form : forms) {
    Location where{file, form.line, -1, -1, form.kind + (form.name.empty() ? "" : " " + form.name)};
    if (std::find(kAcceptedConstructs.begin(), kAcceptedConstructs.end(), form.kind) ==
        kAcceptedConstructs.end()) {
      diags.push_back({Severity::Error, "rules.not-a-construct",
                       "'" + form.kind + "' is not an accepted construct (deftemplate, defrule, "
                       "deffacts, deffunction, defglobal)",
                       where});
      continue;
    }
    const bool ok = s.build(form.text);
    if (!ok && s.errorText.empty()) s.errorText = "CLIPS did not accept the construct";
    s.takeOutput(diags, where, "rules.syntax");
    if (ok) built.push_back(std::move(form.text));
  }
  // Keep going after the first error so the author sees every problem, but
  // commit nothing unless everything (and the template check) passed.
  if (!hasErrors(diags) && s.checkTemplates(diags, file)) {
    for (std::string& form : built) s.accepted.push_back(std::move(form));
    s.loaded = true;
  } else {
    s.rollback();
  }
  return diags;
}

CharacterConclusions RuleSession::classify(std::span<const SegmentAttributes> segments) {
  CharacterConclusions result;
  if (!m_impl || !m_impl->loaded) {
    result.complete = false;
    result.diagnostics.push_back(
        {Severity::Error, m_impl ? "rules.not-loaded" : "rules.no-environment",
         m_impl ? "no rule set is loaded" : "the session was moved from", {}});
    return result;
  }
  Impl& s = *m_impl;
  void* env = s.env;
  s.clearOutput();
  SetHaltExecution(env, FALSE);
  SetEvaluationError(env, FALSE);
  EnvReset(env);

  result.segments.resize(segments.size());
  for (std::size_t i = 0; i < segments.size(); ++i) {
    result.segments[i].segment = int(i);
    const bool asserted = s.options.assertFromText
                              ? EnvAssertString(env, clipsFact(int(i), segments[i]).c_str()) != nullptr
                              : s.assertDirect(int(i), segments[i]);
    if (!asserted) {
      if (s.errorText.empty()) s.errorText = "CLIPS refused the fact " + clipsFact(int(i), segments[i]);
      result.complete = false;
    }
    s.takeOutput(result.diagnostics, {{}, -1, -1, -1, "segments[" + std::to_string(i) + "]"},
                 "rules.assert-failed");
  }

  const long long limit = s.options.maxFiringsPerCharacter;
  result.firings = long(EnvRun(env, limit));
  if (result.firings >= limit && EnvGetNextActivation(env, nullptr) != nullptr) {
    result.complete = false;
    result.diagnostics.push_back(
        {Severity::Error, "rules.run-limit",
         "stopped after " + std::to_string(limit) + " rule firings; the rule set may loop", {}});
  }
  if (!s.errorText.empty()) result.complete = false;
  s.takeOutput(result.diagnostics, {}, "rules.runtime-error");

  // Conclusions in fact-index order (= firing order). The template's fact
  // list is already in assertion order; the sort only guards that assumption.
  struct Found {
    long long index;
    long long segment;
    Conclusion conclusion;
  };
  std::vector<Found> found;
  for (void* f = EnvGetNextFactInTemplate(env, s.conclusionTemplate, nullptr); f != nullptr;
       f = EnvGetNextFactInTemplate(env, s.conclusionTemplate, f)) {
    DATA_OBJECT seg, style, rule;
    const bool ok = EnvGetFactSlot(env, f, "segment", &seg) && EnvGetFactSlot(env, f, "style", &style) &&
                    EnvGetFactSlot(env, f, "rule", &rule) && GetType(seg) == INTEGER &&
                    (GetType(style) == SYMBOL || GetType(style) == STRING) &&
                    (GetType(rule) == STRING || GetType(rule) == SYMBOL);
    const long long index = EnvFactIndex(env, f);
    if (!ok) {
      result.diagnostics.push_back({Severity::Error, "rules.bad-conclusion",
                                    "conclusion fact f-" + std::to_string(index) +
                                        " lacks an integer segment, a style symbol or a rule string",
                                    {}});
      continue;
    }
    found.push_back({index, DOToLong(seg), {DOToString(style), DOToString(rule)}});
  }
  std::stable_sort(found.begin(), found.end(),
                   [](const Found& a, const Found& b) { return a.index < b.index; });
  for (Found& f : found) {
    if (f.segment < 0 || f.segment >= (long long)segments.size()) {
      result.diagnostics.push_back({Severity::Error, "rules.unknown-segment",
                                    "rule " + f.conclusion.rule + " concluded for segment " +
                                        std::to_string(f.segment) + ", which does not exist",
                                    {}});
      continue;
    }
    result.segments[std::size_t(f.segment)].conclusions.push_back(std::move(f.conclusion));
  }

  for (SegmentConclusions& seg : result.segments) {
    const Location where{{}, -1, -1, -1, "segments[" + std::to_string(seg.segment) + "]"};
    const auto& c = seg.conclusions;
    if (c.empty()) {
      seg.outcome = Outcome::NoStyle;
      result.diagnostics.push_back(
          {Severity::Warning, "rules.no-style", "no rule gave this segment a style", where});
    } else if (c.size() == 1) {
      seg.outcome = Outcome::Single;
    } else {
      const bool agree = std::all_of(c.begin(), c.end(),
                                     [&](const Conclusion& x) { return x.style == c.front().style; });
      std::string rules;
      for (const Conclusion& x : c) rules += (rules.empty() ? "" : ", ") + x.rule + " -> " + x.style;
      if (agree) {
        seg.outcome = Outcome::Agreeing;
        result.diagnostics.push_back({Severity::Info, "rules.several-rules",
                                      "several rules gave the same style: " + rules, where});
      } else {
        seg.outcome = Outcome::Conflicting;
        result.diagnostics.push_back({Severity::Warning, "rules.several-styles",
                                      "rules disagree on this segment's style: " + rules, where});
      }
    }
  }
  return result;
}

}  // namespace bifa::engine
