#include "bifa/brush/svg.h"

#include "bifa/geometry/file_io.h"

#include <cstdio>
#include <fstream>

namespace bifa::brush {
namespace {

void appendNumber(std::string& out, double v) {
  // Two decimals: 0.01 output px is far below visible, and fixed precision
  // keeps documents deterministic and diff-friendly.
  char buf[32];
  const int n = std::snprintf(buf, sizeof buf, "%.2f", v);
  out.append(buf, std::size_t(n));
}

}  // namespace

std::string xmlEscape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

SvgWriter::SvgWriter(int width, int height) : m_width(width), m_height(height) {}

void SvgWriter::beginCharacter(const CharacterMeta& c) {
  if (m_open) endCharacter();
  m_body += "  <g class=\"character\" data-id=\"" + xmlEscape(c.id) + "\" data-text=\"" + xmlEscape(c.text) + "\"";
  if (m_offset.x != 0.0 || m_offset.y != 0.0) {
    m_body += " transform=\"translate(";
    appendNumber(m_body, m_offset.x);
    m_body += ' ';
    appendNumber(m_body, m_offset.y);
    m_body += ")\"";
  }
  m_body += ">\n";
  m_open = true;
}

void SvgWriter::stroke(const StrokeMeta& m, const std::vector<Polyline>& outline) {
  if (!m_open) beginCharacter({});
  m_body += "    <path class=\"stroke\" data-stroke=\"" + std::to_string(m.index) + "\" data-type=\"" + xmlEscape(m.type) +
            "\" data-style=\"" + xmlEscape(m.style) + "\" data-rule=\"" + xmlEscape(m.rule) + "\"" +
            (m.statedName ? " data-named-by=\"stated\"" : "") + " d=\"";
  bool first = true;
  for (const Polyline& poly : outline) {
    if (poly.size() < 3) continue;
    if (!first) m_body += ' ';
    first = false;
    m_body += 'M';
    for (std::size_t i = 0; i < poly.size(); ++i) {
      if (i == 1) m_body += " L";
      m_body += ' ';
      appendNumber(m_body, poly[i].x);
      m_body += ' ';
      appendNumber(m_body, poly[i].y);
    }
    m_body += " Z";
  }
  m_body += "\"/>\n";
}

void SvgWriter::endCharacter() {
  if (!m_open) return;
  m_body += "  </g>\n";
  m_open = false;
}

std::string SvgWriter::document() const {
  std::string doc = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  doc += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + std::to_string(m_width) + "\" height=\"" +
         std::to_string(m_height) + "\" viewBox=\"0 0 " + std::to_string(m_width) + " " + std::to_string(m_height) +
         "\">\n";
  doc += "  <rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n";
  doc += "  <g fill=\"#000000\" fill-rule=\"nonzero\" stroke=\"none\">\n";
  doc += m_body;
  if (m_open) doc += "  </g>\n";
  doc += "  </g>\n</svg>\n";
  return doc;
}

Diagnostics SvgWriter::write(const std::string& path) const {
  Diagnostics ds;
  for (const Diagnostic& w : geometry::writeFileAtomic(path, document())) {
    Diagnostic d;
    d.code = "image.io-error";
    d.message = w.message;
    d.where.file = path;
    ds.push_back(d);
  }
  return ds;
}

}  // namespace bifa::brush
