#include "bifa/corpus/corpus.h"

#include "tables_p.h"

#include "bifa/geometry/transform.h"

#include "bifa/json/reader.h"

#include <algorithm>
#include <fstream>
#include <sstream>

namespace bifa::corpus {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

Diagnostic error(std::string code, std::string message, const fs::path& file, std::string path = {}) {
  Diagnostic d;
  d.code = std::move(code);
  d.message = std::move(message);
  d.where.file = file.string();
  d.where.path = std::move(path);
  return d;
}

}  // namespace

std::optional<std::string> readFile(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

bool loadTables(const fs::path& dataDir, StrokeTables& tables, Diagnostics& diags) {
  const fs::path file = dataDir / "cnchar-order.json";
  const auto text = readFile(file);
  if (!text) {
    diags.push_back(error("corpus.missing-data", "cannot read cnchar-order tables; run scripts/setup", file));
    return false;
  }
  bifa::json::Parsed parsed = bifa::json::parse(*text, file.string());
  if (!parsed.ok()) {
    diags.insert(diags.end(), parsed.diagnostics.begin(), parsed.diagnostics.end());
    return false;
  }
  const json& doc = parsed.value;
  if (!doc.is_object() || !doc.contains("orders") || !doc["orders"].is_object()) {
    diags.push_back(error("corpus.malformed", "cnchar-order tables are not the expected JSON", file));
    return false;
  }
  for (const auto& [ch, letters] : doc["orders"].items())
    if (letters.is_string()) tables.orders.emplace_back(ch, letters.get<std::string>());
  return true;
}

namespace {

bool parseCharacter(const fs::path& file, const std::string& text, const std::string& letters,
                    CorpusCharacter& out, Diagnostics& diags) {
  bifa::json::Parsed parsed = bifa::json::parse(text, file.string());
  if (!parsed.ok()) {
    diags.insert(diags.end(), parsed.diagnostics.begin(), parsed.diagnostics.end());
    return false;
  }
  const json& doc = parsed.value;
  if (!doc.is_object()) {
    diags.push_back(error("corpus.malformed", "not a JSON object", file));
    return false;
  }
  const auto strokes = doc.find("strokes");
  const auto medians = doc.find("medians");
  if (strokes == doc.end() || medians == doc.end() || !strokes->is_array() || !medians->is_array() ||
      strokes->size() != medians->size()) {
    diags.push_back(error("corpus.malformed", "expected arrays 'strokes' and 'medians' of equal length", file));
    return false;
  }
  const geometry::Affine toCopybook = geometry::hanziToCopybook(400.0);
  const bool typed = letters.size() == strokes->size();
  for (std::size_t i = 0; i < strokes->size(); ++i) {
    CorpusStroke stroke;
    const json& m = (*medians)[i];
    if (!(*strokes)[i].is_string() || !m.is_array()) {
      diags.push_back(error("corpus.malformed", "stroke is not a path string with a median array", file,
                            "/strokes/" + std::to_string(i)));
      return false;
    }
    stroke.outline = (*strokes)[i].get<std::string>();
    for (const json& p : m) {
      const auto x = p.is_array() && p.size() == 2 ? bifa::json::number(p[0]) : std::nullopt;
      const auto y = p.is_array() && p.size() == 2 ? bifa::json::number(p[1]) : std::nullopt;
      if (!x || !y) {
        diags.push_back(error("corpus.malformed", "median point is not [x, y]", file,
                              "/medians/" + std::to_string(i)));
        return false;
      }
      stroke.median.push_back(toCopybook.apply(geometry::Point{*x, *y}));
    }
    if (typed) stroke.type = engine::strokeClassFromLetter(letters[i]);
    out.strokes.push_back(std::move(stroke));
  }
  return true;
}

}  // namespace

const char* splitName(Split split) { return split == Split::Test ? "test" : "train"; }

bool CorpusCharacter::labelled() const {
  return !strokes.empty() && std::all_of(strokes.begin(), strokes.end(), [](const CorpusStroke& s) { return s.type.has_value(); });
}

engine::CharacterTraces tracesOf(const CorpusCharacter& character) {
  engine::CharacterTraces t;
  t.id = character.text;
  for (const CorpusStroke& s : character.strokes) t.strokes.push_back({s.median, {}, {}, {}});
  return t;
}

std::optional<engine::LabelledCharacter> labelledCharacter(const CorpusCharacter& character) {
  engine::LabelledCharacter l{character.text, tracesOf(character), {}, {}, character.codePoint};
  for (const CorpusStroke& s : character.strokes) {
    if (!s.type) return std::nullopt;
    l.labels.push_back(*s.type);
  }
  return l;
}

std::vector<geometry::Polyline> outlinePolygons(const CorpusStroke& stroke, double size, Diagnostics* diagnostics) {
  auto parsed = geometry::parsePath(stroke.outline);
  if (diagnostics) diagnostics->insert(diagnostics->end(), parsed.diagnostics.begin(), parsed.diagnostics.end());
  return geometry::flatten(geometry::transformed(parsed.path, geometry::hanziToCopybook(size)), 0.2);
}

std::optional<char32_t> firstCodePoint(const std::string& s) {
  if (s.empty()) return std::nullopt;
  const auto b = [&](std::size_t i) { return static_cast<unsigned char>(s[i]); };
  const unsigned char c = b(0);
  int len = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 0;
  if (len == 0 || s.size() < std::size_t(len)) return std::nullopt;
  char32_t cp = len == 1 ? c : len == 2 ? (c & 0x1F) : len == 3 ? (c & 0x0F) : (c & 0x07);
  for (int i = 1; i < len; ++i) {
    if ((b(std::size_t(i)) >> 6) != 2) return std::nullopt;
    cp = (cp << 6) | (b(std::size_t(i)) & 0x3F);
  }
  return cp;
}

std::string toUtf8(char32_t cp) {
  std::string out;
  if (cp < 0x80) out += char(cp);
  else if (cp < 0x800) { out += char(0xC0 | (cp >> 6)); out += char(0x80 | (cp & 0x3F)); }
  else if (cp < 0x10000) { out += char(0xE0 | (cp >> 12)); out += char(0x80 | ((cp >> 6) & 0x3F)); out += char(0x80 | (cp & 0x3F)); }
  else { out += char(0xF0 | (cp >> 18)); out += char(0x80 | ((cp >> 12) & 0x3F)); out += char(0x80 | ((cp >> 6) & 0x3F)); out += char(0x80 | (cp & 0x3F)); }
  return out;
}

CorpusLoad loadCorpus(const fs::path& dataDir, const CorpusOptions& options) {
  CorpusLoad result;
  StrokeTables tables;
  if (!loadTables(dataDir, tables, result.diagnostics)) return result;
  const fs::path charDir = dataDir / "hanzi-writer-data";
  if (!fs::is_directory(charDir)) {
    result.diagnostics.push_back(error("corpus.missing-data", "hanzi-writer-data is not unpacked; run scripts/setup", charDir));
    return result;
  }
  for (const auto& [text, letters] : tables.orders) {
    const auto cp = firstCodePoint(text);
    if (!cp) continue;
    if (options.split && splitOf(*cp) != *options.split) continue;
    const fs::path file = charDir / (text + ".json");
    const auto content = readFile(file);
    if (!content) continue;  // cnchar lists characters hanzi-writer-data lacks (128 of them)
    CorpusCharacter ch;
    ch.codePoint = *cp;
    ch.text = text;
    if (!parseCharacter(file, *content, letters, ch, result.diagnostics)) continue;
    if (options.labelledOnly && !ch.labelled()) continue;
    result.characters.push_back(std::move(ch));
  }
  std::sort(result.characters.begin(), result.characters.end(),
            [](const CorpusCharacter& a, const CorpusCharacter& b) { return a.codePoint < b.codePoint; });
  return result;
}

std::vector<CharacterLoad> loadCharacters(const fs::path& dataDir, const std::vector<std::string>& texts) {
  std::vector<CharacterLoad> results(texts.size());
  StrokeTables tables;
  Diagnostics ignored;  // without the tables a character still loads, untyped
  const bool haveTables = loadTables(dataDir, tables, ignored);
  for (std::size_t i = 0; i < texts.size(); ++i) {
    const std::string& text = texts[i];
    CharacterLoad& result = results[i];
    const auto cp = firstCodePoint(text);
    if (!cp || toUtf8(*cp) != text) {
      result.diagnostics.push_back(error("corpus.bad-character", "expected exactly one character, got '" + text + "'", {}));
      continue;
    }
    const fs::path file = dataDir / "hanzi-writer-data" / (text + ".json");
    const auto content = readFile(file);
    if (!content) {
      result.diagnostics.push_back(error("corpus.unknown-character", "the corpus has no character '" + text + "'", file));
      continue;
    }
    std::string letters;
    if (haveTables)
      for (const auto& [t, l] : tables.orders)
        if (t == text) letters = l;
    CorpusCharacter ch;
    ch.codePoint = *cp;
    ch.text = text;
    if (parseCharacter(file, *content, letters, ch, result.diagnostics)) result.character = std::move(ch);
  }
  return results;
}

CharacterLoad loadCharacter(const fs::path& dataDir, const std::string& text) {
  return std::move(loadCharacters(dataDir, {text}).front());
}

}  // namespace bifa::corpus
