// The allowlist of `bifa pack verify` (issue 15). A pack comes from a
// stranger: its rules may only match segments, compute with comparison,
// boolean and arithmetic functions, and assert, modify or retract facts of
// its own templates. Anything else is refused before CLIPS sees the text.
#include "bifa/inference/rules_allowlist.h"

#include <algorithm>
#include <array>
#include <map>
#include <set>

namespace bifa::inference {

namespace {

using K = ClipsTokenKind;

// Sorted, for binary_search; docs/style-pack.md lists the same groups.
constexpr std::array<std::string_view, 30> kFunctions = {
    "*",      "+",       "-",       "/",        "<",       "<=",    "<>",   "=",
    ">",      ">=",      "abs",     "and",      "div",     "eq",    "evenp", "float",
    "floatp", "integer", "integerp", "lexemep", "max",     "min",   "mod",  "neq",
    "not",    "numberp", "oddp",    "or",       "stringp", "symbolp"};
static_assert(std::is_sorted(kFunctions.begin(), kFunctions.end()));

// The deftemplate slot attributes of BPG §3.3 and §11 (constraint attributes).
constexpr std::array<std::string_view, 12> kSlotAttributes = {
    "allowed-floats", "allowed-instance-names", "allowed-integers", "allowed-lexemes",
    "allowed-numbers", "allowed-strings", "allowed-symbols", "allowed-values",
    "cardinality", "default", "default-dynamic", "range"};

bool isFunction(std::string_view name) {
  return std::binary_search(kFunctions.begin(), kFunctions.end(), name);
}

// One parsed form: an atom (a token) or a parenthesised list.
struct Node {
  const ClipsToken* token = nullptr;  // the atom, or the list's '('
  bool list = false;
  std::vector<Node> kids;
};

constexpr int kMaxDepth = 128;

// Tokens -> top-level nodes, without recursion (a hostile file may nest deeply).
std::vector<Node> parseForms(const std::vector<ClipsToken>& tokens, const std::string& file, Diagnostics& diags) {
  std::vector<Node> top;
  std::vector<Node> stack;  // open lists
  for (const ClipsToken& t : tokens) {
    if (t.kind == K::LParen) {
      if (int(stack.size()) >= kMaxDepth) {
        diags.push_back({Severity::Error, "rules.too-deep", "forms nested deeper than " + std::to_string(kMaxDepth),
                         {file, t.line, t.column, t.offset, {}}});
        return {};
      }
      stack.push_back({&t, true, {}});
      continue;
    }
    if (t.kind == K::RParen) {
      if (stack.empty()) {
        diags.push_back({Severity::Error, "rules.unbalanced", "a ')' closes nothing", {file, t.line, t.column, t.offset, {}}});
        return {};
      }
      Node done = std::move(stack.back());
      stack.pop_back();
      (stack.empty() ? top : stack.back().kids).push_back(std::move(done));
      continue;
    }
    (stack.empty() ? top : stack.back().kids).push_back({&t, false, {}});
  }
  if (!stack.empty()) {
    const ClipsToken& t = *stack.front().token;
    diags.push_back({Severity::Error, "rules.unbalanced", "this '(' is never closed", {file, t.line, t.column, t.offset, {}}});
    return {};
  }
  return top;
}

bool isSymbol(const Node& n, std::string_view text = {}) {
  return !n.list && n.token->kind == K::Symbol && (text.empty() || n.token->text == text);
}

// A constant or an ordinary variable: what may stand as a value or argument.
bool isValueAtom(const Node& n) {
  if (n.list) return false;
  const K k = n.token->kind;
  return k == K::Symbol || k == K::String || k == K::Integer || k == K::Float || k == K::Variable ||
         k == K::MultiVariable || k == K::Wildcard;
}

class Checker {
 public:
  Checker(const std::string& file, RulesCheck& out) : m_file(file), m_out(out) {}

  void run(const std::vector<Node>& forms) {
    for (const Node& form : forms) {
      m_path.clear();
      if (!form.list) {
        error("rules.not-a-form", "text outside any construct: '" + form.token->text + "'", form);
        continue;
      }
      construct(form);
    }
  }

 private:
  void error(const char* code, std::string message, const Node& at) {
    const ClipsToken& t = *at.token;
    m_out.diagnostics.push_back({Severity::Error, code, std::move(message), {m_file, t.line, t.column, t.offset, m_path}});
  }

  // Every symbol of a form is checked once for a module qualifier, and every
  // global variable refused, wherever they stand.
  void scanAtoms(const Node& n) {
    if (n.list) {
      for (const Node& k : n.kids) scanAtoms(k);
      return;
    }
    if (n.token->kind == K::GlobalVariable)
      error("rules.global-variable", "global variable ?*" + n.token->text + "* (defglobal is not allowed)", n);
    else if (n.token->kind == K::Symbol && n.token->text.find("::") != std::string::npos)
      error("rules.module-name", "module-qualified name '" + n.token->text + "' (modules are not allowed)", n);
  }

  void construct(const Node& form) {
    if (form.kids.empty() || !isSymbol(form.kids[0])) {
      error("rules.bad-form", "a construct must start with its keyword", form);
      return;
    }
    const std::string& kind = form.kids[0].token->text;
    const bool named = form.kids.size() > 1 && isSymbol(form.kids[1]);
    m_path = kind + (named ? " " + form.kids[1].token->text : "");
    if (kind != "deftemplate" && kind != "defrule" && kind != "deffacts") {
      error("rules.forbidden-construct",
            "construct '" + kind + "' is not allowed in a pack (only deftemplate, defrule, deffacts)", form.kids[0]);
      return;
    }
    scanAtoms(form);
    if (!named) {
      error("rules.bad-form", kind + " needs a name", form);
      return;
    }
    // An optional comment string follows the name.
    std::size_t body = 2;
    if (body < form.kids.size() && !form.kids[body].list && form.kids[body].token->kind == K::String) ++body;
    const std::string& name = form.kids[1].token->text;
    if (kind == "deftemplate") deftemplate(form, name, body);
    else if (kind == "defrule") defrule(form, name, body);
    else deffacts(form, name, body);
  }

  void deftemplate(const Node& form, const std::string& name, std::size_t body) {
    std::set<std::string>& slots = m_templates[name];
    slots.clear();
    m_out.templates.push_back(name);
    for (std::size_t i = body; i < form.kids.size(); ++i) {
      const Node& s = form.kids[i];
      if (!s.list || s.kids.size() < 2 || !(isSymbol(s.kids[0], "slot") || isSymbol(s.kids[0], "multislot")) ||
          !isSymbol(s.kids[1])) {
        error("rules.bad-form", "a deftemplate holds (slot NAME ...) or (multislot NAME ...)", s);
        continue;
      }
      slots.insert(s.kids[1].token->text);
      for (std::size_t a = 2; a < s.kids.size(); ++a) slotAttribute(s.kids[a]);
    }
  }

  void slotAttribute(const Node& a) {
    if (!a.list || a.kids.empty() || !isSymbol(a.kids[0])) {
      error("rules.bad-form", "a slot attribute is a list such as (type SYMBOL)", a);
      return;
    }
    const std::string& attr = a.kids[0].token->text;
    const bool known = attr == "type" ||
                       std::find(kSlotAttributes.begin(), kSlotAttributes.end(), attr) != kSlotAttributes.end();
    if (!known) {
      error("rules.bad-form", "unknown slot attribute '" + attr + "'", a.kids[0]);
      return;
    }
    for (std::size_t k = 1; k < a.kids.size(); ++k) value(a.kids[k]);
  }

  // A value: a constant, a variable, or a call of an allowed function.
  void value(const Node& n) {
    if (isValueAtom(n)) return;
    if (!n.list) {
      error("rules.bad-form", std::string("a ") + tokenKindName(n.token->kind) + " cannot stand here", n);
      return;
    }
    call(n);
  }

  void call(const Node& n) {
    if (n.kids.empty() || !isSymbol(n.kids[0])) {
      error("rules.bad-form", "a function call starts with the function's name", n);
      return;
    }
    const std::string& f = n.kids[0].token->text;
    if (!isFunction(f)) {
      error("rules.forbidden-function",
            "function '" + f + "' is not allowed in a pack (only comparison, boolean and arithmetic functions)",
            n.kids[0]);
      return;
    }
    for (std::size_t k = 1; k < n.kids.size(); ++k) value(n.kids[k]);
  }

  void defrule(const Node& form, const std::string& name, std::size_t body) {
    m_out.rules.push_back(name);
    m_factVariables.clear();
    std::size_t i = body;
    if (i < form.kids.size() && form.kids[i].list && !form.kids[i].kids.empty() &&
        isSymbol(form.kids[i].kids[0], "declare")) {
      declare(form.kids[i]);
      ++i;
    }
    bool arrow = false;
    for (; i < form.kids.size(); ++i) {
      const Node& n = form.kids[i];
      if (isSymbol(n, "=>")) {
        arrow = true;
        ++i;
        break;
      }
      if (!n.list && n.token->kind == K::Variable && i + 2 < form.kids.size() && isSymbol(form.kids[i + 1], "<-")) {
        // ?f <- (template ...): modify ?f may name only that template's slots.
        if (pattern(form.kids[i + 2]) != nullptr) m_factVariables[n.token->text] = form.kids[i + 2].kids[0].token->text;
        i += 2;
        continue;
      }
      conditionalElement(n);
    }
    if (!arrow) {
      error("rules.bad-form", "defrule " + name + " has no '=>'", form);
      return;
    }
    for (; i < form.kids.size(); ++i) action(form.kids[i]);
  }

  void declare(const Node& d) {
    for (std::size_t k = 1; k < d.kids.size(); ++k) {
      const Node& p = d.kids[k];
      const bool salience = p.list && p.kids.size() == 2 && isSymbol(p.kids[0], "salience") && !p.kids[1].list &&
                            p.kids[1].token->kind == K::Integer;
      if (!salience) error("rules.bad-form", "only (declare (salience INTEGER)) is allowed", p);
    }
  }

  void conditionalElement(const Node& n) {
    if (!n.list || n.kids.empty() || !isSymbol(n.kids[0])) {
      error("rules.bad-form", "a conditional element is a pattern, (test ...), (not ...), (and ...), (or ...) or (exists ...)", n);
      return;
    }
    const std::string& head = n.kids[0].token->text;
    if (head == "test") {
      if (n.kids.size() != 2 || !n.kids[1].list) error("rules.bad-form", "(test ...) holds one function call", n);
      else call(n.kids[1]);
      return;
    }
    if (head == "not" || head == "and" || head == "or" || head == "exists") {
      for (std::size_t k = 1; k < n.kids.size(); ++k) conditionalElement(n.kids[k]);
      return;
    }
    if (head == "forall" || head == "logical" || head == "object") {
      error("rules.bad-form", "conditional element '" + head + "' is not allowed in a pack", n.kids[0]);
      return;
    }
    pattern(n);
  }

  // (template (slot constraint...) ...) on a template defined above; its
  // slots, or nullptr (reported) when the template is foreign.
  const std::set<std::string>* pattern(const Node& n) {
    const std::set<std::string>* slots = ownTemplate(n, "pattern");
    if (slots == nullptr) return nullptr;
    for (std::size_t k = 1; k < n.kids.size(); ++k) {
      const Node& s = n.kids[k];
      if (!slotHead(s, *slots)) continue;
      for (std::size_t c = 1; c < s.kids.size(); ++c) {
        const Node& x = s.kids[c];
        if (!x.list) {
          if (x.token->kind == K::Connective || isValueAtom(x)) continue;
          error("rules.bad-form", std::string("a ") + tokenKindName(x.token->kind) + " cannot stand in a constraint", x);
          continue;
        }
        // A list in a constraint must follow ':' (predicate) or '=' (return value).
        const Node& before = s.kids[c - 1];
        if (c > 1 && (isSymbol(before, ":") || isSymbol(before, "="))) call(x);
        else error("rules.bad-form", "a function call in a constraint must follow ':' or '='", x);
      }
    }
    return slots;
  }

  // The template a pattern, an assert or a fact names; nullptr (reported) when foreign.
  const std::set<std::string>* ownTemplate(const Node& n, const char* what) {
    if (!n.list || n.kids.empty() || !isSymbol(n.kids[0])) {
      error("rules.bad-form", std::string("a ") + what + " starts with its template's name", n);
      return nullptr;
    }
    const auto it = m_templates.find(n.kids[0].token->text);
    if (it == m_templates.end()) {
      error("rules.foreign-template",
            std::string(what) + " of '" + n.kids[0].token->text + "', which no deftemplate of the pack defines above",
            n.kids[0]);
      return nullptr;
    }
    return &it->second;
  }

  bool slotHead(const Node& s, const std::set<std::string>& slots) {
    if (!s.list || s.kids.empty() || !isSymbol(s.kids[0])) {
      error("rules.bad-form", "a slot is written (NAME ...)", s);
      return false;
    }
    if (!slots.count(s.kids[0].token->text)) {
      error("rules.unknown-slot", "the template has no slot '" + s.kids[0].token->text + "'", s.kids[0]);
      return false;
    }
    return true;
  }

  // (template (slot value...)...) as asserted or listed in deffacts.
  void fact(const Node& n, const char* what) {
    const std::set<std::string>* slots = ownTemplate(n, what);
    if (slots == nullptr) return;
    for (std::size_t k = 1; k < n.kids.size(); ++k) {
      const Node& s = n.kids[k];
      if (!slotHead(s, *slots)) continue;
      for (std::size_t v = 1; v < s.kids.size(); ++v) value(s.kids[v]);
    }
  }

  void action(const Node& n) {
    if (!n.list || n.kids.empty() || !isSymbol(n.kids[0])) {
      error("rules.bad-form", "an action is a call such as (assert ...)", n);
      return;
    }
    const std::string& head = n.kids[0].token->text;
    if (head == "assert") {
      for (std::size_t k = 1; k < n.kids.size(); ++k) fact(n.kids[k], "assert");
    } else if (head == "retract") {
      for (std::size_t k = 1; k < n.kids.size(); ++k)
        if (n.kids[k].list || (n.kids[k].token->kind != K::Variable && n.kids[k].token->kind != K::Integer))
          error("rules.bad-form", "retract takes fact variables", n.kids[k]);
    } else if (head == "modify") {
      const auto bound = n.kids.size() < 2 || n.kids[1].list || n.kids[1].token->kind != K::Variable
                             ? m_factVariables.end()
                             : m_factVariables.find(n.kids[1].token->text);
      if (bound == m_factVariables.end()) {
        error("rules.bad-form", "modify takes a fact variable bound by ?f <- (template ...), then (slot value) pairs", n);
        return;
      }
      const std::set<std::string>& slots = m_templates[bound->second];
      for (std::size_t k = 2; k < n.kids.size(); ++k) {
        const Node& s = n.kids[k];
        if (!slotHead(s, slots)) continue;
        for (std::size_t v = 1; v < s.kids.size(); ++v) value(s.kids[v]);
      }
    } else {
      error("rules.forbidden-function",
            "action '" + head + "' is not allowed in a pack (only assert, modify and retract of its own templates)",
            n.kids[0]);
    }
  }

  void deffacts(const Node& form, const std::string& name, std::size_t body) {
    m_out.factSets.push_back(name);
    for (std::size_t i = body; i < form.kids.size(); ++i) fact(form.kids[i], "fact");
  }

  const std::string& m_file;
  RulesCheck& m_out;
  std::string m_path;
  std::map<std::string, std::set<std::string>> m_templates;
  std::map<std::string, std::string> m_factVariables;  // ?f -> its template, in the current defrule
};

}  // namespace

std::span<const std::string_view> allowedRuleFunctions() {
  return kFunctions;
}

RulesCheck checkRules(std::string_view text, const std::string& file) {
  RulesCheck out;
  const ClipsLex lex = tokenizeClips(text, file);
  out.diagnostics = lex.diagnostics;
  if (!lex.ok()) return out;
  const std::vector<Node> forms = parseForms(lex.tokens, file, out.diagnostics);
  Checker(file, out).run(forms);
  return out;
}

}  // namespace bifa::inference
