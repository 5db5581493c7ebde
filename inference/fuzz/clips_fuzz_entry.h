#pragma once
// Fuzz entry of clips_fuzz (docs/fuzzing.md): the CLIPS tokenizer and the
// allowlist of `bifa pack verify` (inference::tokenizeClips, checkRules) on
// the input as rules.clp. Shared by the libFuzzer target (clips_fuzz.cpp)
// and the replay test (tests/inference/fuzz_replay_test.cpp).
// Invariants (false = broken, the fuzzer saves the input):
//   - diagnostics follow fuzz_checks.h;
//   - tokens lie inside the text in increasing order, each at the line and
//     column its offset gives; a symbol, number or connective is the bytes
//     at its offset; a string starts with '"', a variable with '?' or "$?";
//   - text the allowlist accepts calls nothing off the list: every '('
//     is followed by a construct, CE or action keyword, a slot keyword, a
//     template or slot the text defines, or an allowed function.
#include "fuzz_checks.h"

#include "bifa/inference/clips_lexer.h"
#include "bifa/inference/rules_allowlist.h"

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <set>
#include <string>

namespace bifa::fuzz::clips_fuzz {

inline constexpr const char* kFile = "fuzz.clp";

inline bool checkToken(const inference::ClipsToken& t, std::string_view text, std::int64_t& last, int& line,
                       std::int64_t& lineStart, std::int64_t& scanned) {
  using K = inference::ClipsTokenKind;
  if (t.offset <= last || t.offset >= std::int64_t(text.size())) return broken("a token outside the text or out of order");
  for (; scanned < t.offset; ++scanned)
    if (text[std::size_t(scanned)] == '\n') ++line, lineStart = scanned + 1;
  if (t.line != line || t.column != int(t.offset - lineStart) + 1) return broken("a token's line or column is wrong");
  last = t.offset;
  const std::string_view at = text.substr(std::size_t(t.offset));
  switch (t.kind) {
    case K::String: return at.front() == '"' || broken("a string token not at a '\"'");
    case K::Variable: case K::GlobalVariable:
      return at.front() == '?' || broken("a variable not at a '?'");
    case K::MultiVariable: return at.substr(0, 2) == "$?" || broken("a multifield variable not at \"$?\"");
    case K::Wildcard: return at.substr(0, t.text.size()) == t.text || broken("a wildcard not at its text");
    default: return at.substr(0, t.text.size()) == t.text || broken("a token is not the bytes at its offset");
  }
}

// Words that may follow '(' in text the allowlist accepts, besides the
// text's own templates and slots and the allowed functions.
inline constexpr std::array<std::string_view, 29> kKeywords = {
    "deftemplate", "defrule", "deffacts", "slot", "multislot", "type", "default", "default-dynamic",
    "allowed-floats", "allowed-instance-names", "allowed-integers", "allowed-lexemes", "allowed-numbers",
    "allowed-strings", "allowed-symbols", "allowed-values", "cardinality", "range", "declare", "salience",
    "test", "not", "and", "or", "exists", "assert", "modify", "retract", "=>"};

inline bool checkAccepted(const inference::ClipsLex& lex, const inference::RulesCheck& check) {
  using K = inference::ClipsTokenKind;
  std::set<std::string> names(check.templates.begin(), check.templates.end());
  // Slot names: the symbol after "slot" / "multislot".
  for (std::size_t k = 0; k + 1 < lex.tokens.size(); ++k)
    if (lex.tokens[k].kind == K::Symbol && (lex.tokens[k].text == "slot" || lex.tokens[k].text == "multislot"))
      names.insert(lex.tokens[k + 1].text);
  const auto allowed = inference::allowedRuleFunctions();
  for (std::size_t k = 0; k + 1 < lex.tokens.size(); ++k) {
    if (lex.tokens[k].kind != K::LParen || lex.tokens[k + 1].kind != K::Symbol) continue;
    const std::string& w = lex.tokens[k + 1].text;
    if (names.count(w) || std::find(kKeywords.begin(), kKeywords.end(), w) != kKeywords.end() ||
        std::binary_search(allowed.begin(), allowed.end(), w))
      continue;
    return broken("accepted text calls something off the allowlist: " + w);
  }
  return true;
}

inline bool fuzzOne(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = asText(data, size);
  const inference::ClipsLex lex = inference::tokenizeClips(text, kFile);
  if (!checkDiagnostics(lex.diagnostics, text.size(), kFile)) return false;
  if (lex.ok() != lex.diagnostics.empty()) return broken("the tokenizer reports only errors");
  std::int64_t last = -1, lineStart = 0, scanned = 0;
  int line = 1;
  for (const inference::ClipsToken& t : lex.tokens)
    if (!checkToken(t, text, last, line, lineStart, scanned)) return false;
  const inference::RulesCheck check = inference::checkRules(text, kFile);
  if (!checkDiagnostics(check.diagnostics, text.size(), kFile)) return false;
  if (!lex.ok() && check.ok()) return broken("text the tokenizer refuses passes the allowlist");
  return !check.ok() || checkAccepted(lex, check);
}

}  // namespace bifa::fuzz::clips_fuzz
