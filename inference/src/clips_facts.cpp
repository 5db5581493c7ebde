// bifa facts (issue 15): the segments as one deffacts, in bifa infer --json's order.
#include "bifa/inference/clips_facts.h"

#include "bifa/engine/clips_contract.h"

namespace bifa::inference {

namespace {

// A character id in a ';' comment: a line break would end the comment and
// let the rest be read as CLIPS, so control characters become '?'.
std::string commentSafe(std::string_view text) {
  std::string out(text);
  for (char& c : out)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7F) c = '?';
  return out;
}

}  // namespace

std::string segmentDeffacts(std::span<const engine::CharacterAnalysis> characters, std::string_view name) {
  std::string out = "; segment facts written by bifa facts; ids as bifa infer --json lists the segments\n";
  out += "(deffacts " + std::string(name) + "\n";
  int id = 0;
  for (const engine::CharacterAnalysis& a : characters) {
    for (std::size_t s = 0; s < a.strokes.size(); ++s) {
      const engine::StrokeResult& stroke = a.strokes[s];
      if (!stroke.valid) continue;
      for (int k = 0; k < stroke.segmentCount; ++k) {
        out += "  ; " + commentSafe(a.id) + " stroke " + std::to_string(s + 1) + " segment " + std::to_string(k + 1) + "\n";
        out += "  " + engine::clipsFact(id++, a.segments[std::size_t(stroke.firstSegment + k)].attributes) + "\n";
      }
    }
  }
  out += ")\n";
  return out;
}

}  // namespace bifa::inference
