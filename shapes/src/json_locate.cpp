#include "json_locate_p.h"

#include <charconv>
#include <vector>

namespace bifa::shapes::detail {

namespace {

constexpr std::size_t npos = std::string_view::npos;

std::size_t skipSpace(std::string_view t, std::size_t i) {
  while (i < t.size() && (t[i] == ' ' || t[i] == '\t' || t[i] == '\n' || t[i] == '\r')) ++i;
  return i;
}

void appendUtf8(std::string& out, unsigned cp) {
  if (cp < 0x80) out += char(cp);
  else if (cp < 0x800) { out += char(0xC0 | (cp >> 6)); out += char(0x80 | (cp & 0x3F)); }
  else if (cp < 0x10000) { out += char(0xE0 | (cp >> 12)); out += char(0x80 | ((cp >> 6) & 0x3F)); out += char(0x80 | (cp & 0x3F)); }
  else { out += char(0xF0 | (cp >> 18)); out += char(0x80 | ((cp >> 12) & 0x3F)); out += char(0x80 | ((cp >> 6) & 0x3F)); out += char(0x80 | (cp & 0x3F)); }
}

unsigned hex4(std::string_view t, std::size_t i) {
  unsigned v = 0;
  for (std::size_t k = i; k < i + 4 && k < t.size(); ++k) {
    const char c = t[k];
    v = v * 16 + unsigned(c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10 : c - 'A' + 10);
  }
  return v;
}

// The string starting at t[i] == '"', decoded; i moves past its closing quote.
std::string readString(std::string_view t, std::size_t& i) {
  std::string out;
  ++i;
  while (i < t.size() && t[i] != '"') {
    if (t[i] != '\\') {
      out += t[i++];
      continue;
    }
    const char e = i + 1 < t.size() ? t[i + 1] : '\\';
    i += 2;
    switch (e) {
      case 'b': out += '\b'; break;
      case 'f': out += '\f'; break;
      case 'n': out += '\n'; break;
      case 'r': out += '\r'; break;
      case 't': out += '\t'; break;
      case 'u': {
        unsigned cp = hex4(t, i);
        i += 4;
        if (cp >= 0xD800 && cp < 0xDC00 && i + 1 < t.size() && t[i] == '\\' && t[i + 1] == 'u') {
          cp = 0x10000 + ((cp - 0xD800) << 10) + (hex4(t, i + 2) - 0xDC00);
          i += 6;
        }
        appendUtf8(out, cp);
        break;
      }
      default: out += e;  // " \ /
    }
  }
  ++i;
  return out;
}

// Moves i past the value that starts at t[i], without recursion.
void skipValue(std::string_view t, std::size_t& i) {
  int depth = 0;
  do {
    i = skipSpace(t, i);
    if (i >= t.size()) return;
    const char c = t[i];
    if (c == '"') readString(t, i);
    else if (c == '{' || c == '[') { ++depth; ++i; }
    else if (c == '}' || c == ']') { --depth; ++i; }
    else if (c == ',' || c == ':') ++i;
    else while (i < t.size() && t[i] != ',' && t[i] != ']' && t[i] != '}' && t[i] != ' ' && t[i] != '\n' &&
                t[i] != '\t' && t[i] != '\r') ++i;
  } while (depth > 0);
}

std::vector<std::string> tokens(std::string_view pointer) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i < pointer.size() && pointer[i] == '/') {
    std::string tok;
    for (++i; i < pointer.size() && pointer[i] != '/'; ++i) {
      if (pointer[i] == '~' && i + 1 < pointer.size()) {
        tok += pointer[i + 1] == '1' ? '/' : '~';
        ++i;
      } else {
        tok += pointer[i];
      }
    }
    out.push_back(std::move(tok));
  }
  return out;
}

}  // namespace

std::size_t offsetOfPointer(std::string_view t, std::string_view pointer) {
  std::size_t i = skipSpace(t, 0);
  for (const std::string& tok : tokens(pointer)) {
    if (i >= t.size()) return npos;
    if (t[i] == '{') {
      i = skipSpace(t, i + 1);
      bool found = false;
      while (i < t.size() && t[i] == '"') {
        const std::string key = readString(t, i);
        i = skipSpace(t, i);
        if (i < t.size() && t[i] == ':') i = skipSpace(t, i + 1);
        if (key == tok) {
          found = true;
          break;
        }
        skipValue(t, i);
        i = skipSpace(t, i);
        if (i < t.size() && t[i] == ',') i = skipSpace(t, i + 1);
      }
      if (!found) return npos;
    } else if (t[i] == '[') {
      std::size_t index = 0;
      const auto [end, ec] = std::from_chars(tok.data(), tok.data() + tok.size(), index);
      if (ec != std::errc() || end != tok.data() + tok.size()) return npos;
      i = skipSpace(t, i + 1);
      for (std::size_t k = 0; k < index; ++k) {
        if (i >= t.size() || t[i] == ']') return npos;
        skipValue(t, i);
        i = skipSpace(t, i);
        if (i < t.size() && t[i] == ',') i = skipSpace(t, i + 1);
      }
      if (i >= t.size() || t[i] == ']') return npos;
    } else {
      return npos;
    }
  }
  return i;
}

}  // namespace bifa::shapes::detail
