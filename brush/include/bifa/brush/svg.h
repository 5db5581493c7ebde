#pragma once
// SVG output sink: one <g> per character, one <path> per stroke, with the
// metadata attributes data-stroke (index), data-type (segment code),
// data-style (style code) and data-rule (the rule that chose it). Paths are
// filled with fill-rule="nonzero", the rule the outlines are built for.
#include "bifa/brush/render.h"

#include <string>

namespace bifa::brush {

class SvgWriter : public StrokeSink {
public:
  // width x height is the document size in user units (the output frame).
  // Each character group is placed with translate(offset), see setOffset().
  explicit SvgWriter(int width = 400, int height = 400);
  void setOffset(Point offset) { m_offset = offset; }
  void beginCharacter(const CharacterMeta& character) override;
  void stroke(const StrokeMeta& meta, const std::vector<Polyline>& outline) override;
  void endCharacter() override;
  // The whole document (XML declaration, <svg>, the groups so far).
  [[nodiscard]] std::string document() const;
  Diagnostics write(const std::string& path) const;

private:
  int m_width, m_height;
  Point m_offset{0.0, 0.0};
  std::string m_body;
  bool m_open = false;
};

// XML-escapes text for attribute values.
[[nodiscard]] std::string xmlEscape(std::string_view text);

}  // namespace bifa::brush
