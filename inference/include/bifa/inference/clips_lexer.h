#pragma once
// A tokenizer for CLIPS 6.30 source text, as its own scanner reads it
// (CLIPS 6.30 Basic Programming Guide §2.3.1, "Primitive Data Types"), so
// that `bifa pack verify` sees the same calls CLIPS would see: text inside a
// string or after ';' is never a call, and parentheses nest.
//
// Delimiters end a symbol: any non-printable character (spaces, tabs,
// CR, LF), '"', '(', ')', '&', '|', '~', ';', and '<' (which may start a
// symbol: "<=", "<-"). A symbol may not start with '?' or "$?": those are
// variables. Numbers are symbols that read fully as a CLIPS integer or float.
// Strings run from '"' to the next unescaped '"'; '\' escapes the next byte.
//
// Stricter than CLIPS on purpose (a pack is plain ASCII CLIPS outside its
// strings and comments): bytes >= 0x80 outside strings and comments, and
// control characters other than tab, CR and LF, are refused; the text must
// be UTF-8 as a whole.
#include "bifa/geometry/diagnostic.h"

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace bifa::inference {

enum class ClipsTokenKind : std::uint8_t {
  LParen,       // (
  RParen,       // )
  Symbol,       // defrule, =>, <-, <=, eq, A1a, ...
  String,       // "..." (text holds the decoded contents, escapes removed)
  Integer,      // 12, -3, +4
  Float,        // 1.5, 1e3, -.5
  Variable,     // ?x (text is "x")
  MultiVariable,// $?x (text is "x")
  Wildcard,     // ? or $? (text is "?" / "$?")
  GlobalVariable,  // ?*x* (text is "x")
  Connective,   // & | ~ (text is the one character)
};

const char* tokenKindName(ClipsTokenKind kind);  // "symbol", "string", ...

struct ClipsToken {
  ClipsTokenKind kind = ClipsTokenKind::Symbol;
  std::string text;         // see ClipsTokenKind
  int line = 1;             // 1-based line of its first byte
  int column = 1;           // 1-based byte column of its first byte
  std::int64_t offset = 0;  // 0-based byte offset of its first byte
};

struct ClipsLex {
  std::vector<ClipsToken> tokens;  // every token up to the first error
  Diagnostics diagnostics;         // Errors only; each names file, line, column, offset
  [[nodiscard]] bool ok() const { return !hasErrors(diagnostics); }
};

// Limits that keep a hostile file from costing much (the compiled Yan grid
// is about 20 KB and 3,000 tokens).
struct ClipsLexLimits {
  std::size_t maxBytes = std::size_t(16) << 20;  // 16 MiB: clips.too-large
  std::size_t maxTokens = 4'000'000;             // clips.too-many-tokens
};

// Codes (all Error; lexing stops at the first):
//   clips.too-large / clips.too-many-tokens  above ClipsLexLimits
//   clips.utf8                 the text is not valid UTF-8 (offset of the bad byte)
//   clips.non-ascii            a byte >= 0x80 outside strings and comments
//   clips.control-character    a control character other than tab, CR, LF
//   clips.unterminated-string  a '"' with no closing '"' (offset of the opening one)
//   clips.bad-variable         "?*x" without its closing '*', or "$?*"
// Never throws (std::bad_alloc aside), never prints.
[[nodiscard]] ClipsLex tokenizeClips(std::string_view text, const std::string& file = {},
                                     const ClipsLexLimits& limits = {});

}  // namespace bifa::inference
