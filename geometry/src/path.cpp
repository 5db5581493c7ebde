#include "bifa/geometry/path.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <string>

namespace bifa::geometry {
namespace {

// A small recursive-descent reader for the SVG path grammar (SVG 1.1 §8.3.9),
// restricted to M L H V Q C S Z (upper case absolute, lower case relative).
// Numbers may be separated by spaces or commas; a command letter may be
// repeated implicitly by giving more coordinates. S (the smooth cubic) is
// what KanjiVG's hand-drawn centre lines use besides C; its first control
// point is the previous cubic's second one reflected about the current
// point, or the current point when the previous segment was no cubic.
class PathReader {
 public:
  explicit PathReader(std::string_view text) : m_text(text) {}

  PathParseResult run() {
    PathParseResult result;
    char command = 0;
    Point current{0, 0};
    Contour* contour = nullptr;
    std::size_t commandAt = 0;  // offset of the current command letter
    skipSeparators();
    while (m_pos < m_text.size()) {
      const char c = m_text[m_pos];
      if (std::isalpha(static_cast<unsigned char>(c))) {
        command = c;
        commandAt = m_pos;
        ++m_pos;
        if (std::string_view("MmLlHhVvQqCcSsZz").find(c) == std::string_view::npos) {
          fail(result, m_pos - 1, "path.unknown-command",
               std::string("unsupported path command '") + c + "' (expected one of M L H V Q C S Z)");
          return result;
        }
      } else if (command == 0) {
        fail(result, m_pos, "path.expected-command", "path must start with a command letter");
        return result;
      } else if (command == 'Z' || command == 'z') {
        fail(result, m_pos, "path.expected-command", "expected a command letter after Z");
        return result;
      }
      const bool rel = std::islower(static_cast<unsigned char>(command));
      const Point base = rel ? current : Point{0, 0};
      switch (command) {
        case 'M': case 'm': {
          Point p;
          if (!readPoint(result, p)) return result;
          result.path.push_back({});
          contour = &result.path.back();
          contour->start = current = base + p;
          command = rel ? 'l' : 'L';  // further pairs are implicit line-tos
          break;
        }
        case 'L': case 'l': case 'H': case 'h': case 'V': case 'v':
        case 'Q': case 'q': case 'C': case 'c': case 'S': case 's': {
          if (!contour) { fail(result, commandAt, "path.no-moveto", "drawing command before any M"); return result; }
          PathSegment seg;
          const char up = char(std::toupper(static_cast<unsigned char>(command)));
          if (up == 'L') {
            seg.kind = SegmentKind::Line;
            if (!readPoint(result, seg.to)) return result;
            seg.to += base;
          } else if (up == 'H' || up == 'V') {
            seg.kind = SegmentKind::Line;
            double v = 0;
            if (!readNumber(result, v)) return result;
            seg.to = current;
            (up == 'H' ? seg.to.x : seg.to.y) = rel ? (up == 'H' ? current.x : current.y) + v : v;
          } else if (up == 'S') {
            seg.kind = SegmentKind::Cubic;
            const bool afterCubic = !contour->segments.empty() && contour->segments.back().kind == SegmentKind::Cubic;
            seg.c1 = afterCubic ? 2.0 * current - contour->segments.back().c2 : current;
            if (!readPoint(result, seg.c2) || !readPoint(result, seg.to)) return result;
            seg.c2 += base; seg.to += base;
          } else if (up == 'Q') {
            seg.kind = SegmentKind::Quad;
            if (!readPoint(result, seg.c1) || !readPoint(result, seg.to)) return result;
            seg.c1 += base; seg.to += base;
          } else {
            seg.kind = SegmentKind::Cubic;
            if (!readPoint(result, seg.c1) || !readPoint(result, seg.c2) || !readPoint(result, seg.to)) return result;
            seg.c1 += base; seg.c2 += base; seg.to += base;
          }
          contour->segments.push_back(seg);
          current = seg.to;
          break;
        }
        case 'Z': case 'z':
          if (!contour) { fail(result, commandAt, "path.no-moveto", "Z before any M"); return result; }
          contour->closed = true;
          current = contour->start;
          break;
      }
      skipSeparators();
    }
    return result;
  }

 private:
  void skipSeparators() {
    while (m_pos < m_text.size() && (std::isspace(static_cast<unsigned char>(m_text[m_pos])) || m_text[m_pos] == ','))
      ++m_pos;
  }

  bool readNumber(PathParseResult& result, double& out) {
    skipSeparators();
    const char* begin = m_text.data() + m_pos;
    const char* end = m_text.data() + m_text.size();
    if (begin < end && *begin == '+') ++begin;  // from_chars rejects a leading '+'
    const auto [ptr, ec] = std::from_chars(begin, end, out);
    if (ec != std::errc() || ptr == begin) {
      fail(result, m_pos, "path.expected-number",
           m_pos >= m_text.size() ? "unexpected end of path, expected a number" : "expected a number");
      return false;
    }
    if (!std::isfinite(out)) {
      fail(result, m_pos, "path.non-finite", "number is not finite");
      return false;
    }
    m_pos = std::size_t(ptr - m_text.data());
    return true;
  }

  bool readPoint(PathParseResult& result, Point& p) { return readNumber(result, p.x) && readNumber(result, p.y); }

  static void fail(PathParseResult& result, std::size_t offset, const char* code, std::string message) {
    Diagnostic d;
    d.code = code;
    d.message = std::move(message);
    d.where.offset = std::int64_t(offset);
    result.diagnostics.push_back(std::move(d));
  }

  std::string_view m_text;
  std::size_t m_pos = 0;
};

// Pieces per curve, at most kMaxPieces: a curve with control points far out
// (a hostile file's 1e300) would otherwise ask for more points than memory
// holds, or overflow the count. No real outline comes near the cap.
constexpr double kMaxPieces = 4096;
int pieces(double wanted) {
  return std::isfinite(wanted) ? int(std::clamp(std::ceil(wanted), 1.0, kMaxPieces)) : int(kMaxPieces);
}

void flattenQuad(Polyline& out, Point p0, Point p1, Point p2, double tol) {
  // Segment count from the second difference bound: error <= |p0-2p1+p2|/(8 n^2).
  const double dd = glm::length(p0 - 2.0 * p1 + p2);
  const int n = pieces(std::sqrt(dd / (8.0 * tol)));
  for (int i = 1; i <= n; ++i) {
    const double t = double(i) / n, u = 1 - t;
    out.push_back(u * u * p0 + 2 * u * t * p1 + t * t * p2);
  }
}

void flattenCubic(Polyline& out, Point p0, Point p1, Point p2, Point p3, double tol) {
  const double dd = std::max(glm::length(p0 - 2.0 * p1 + p2), glm::length(p1 - 2.0 * p2 + p3));
  const int n = pieces(std::sqrt(6.0 * dd / (8.0 * tol)));
  for (int i = 1; i <= n; ++i) {
    const double t = double(i) / n, u = 1 - t;
    out.push_back(u * u * u * p0 + 3 * u * u * t * p1 + 3 * u * t * t * p2 + t * t * t * p3);
  }
}

}  // namespace

PathParseResult parsePath(std::string_view text) { return PathReader(text).run(); }

Path transformed(const Path& path, const Affine& map) {
  Path out = path;
  for (Contour& c : out) {
    c.start = map.apply(c.start);
    for (PathSegment& s : c.segments) {
      s.c1 = map.apply(s.c1);
      s.c2 = map.apply(s.c2);
      s.to = map.apply(s.to);
    }
  }
  return out;
}

Polyline flattenContour(const Contour& contour, double tolerance) {
  Polyline poly{contour.start};
  for (const PathSegment& s : contour.segments) {
    const Point from = poly.back();
    switch (s.kind) {
      case SegmentKind::Line: poly.push_back(s.to); break;
      case SegmentKind::Quad: flattenQuad(poly, from, s.c1, s.to, tolerance); break;
      case SegmentKind::Cubic: flattenCubic(poly, from, s.c1, s.c2, s.to, tolerance); break;
    }
  }
  return poly;
}

std::vector<Polyline> flatten(const Path& path, double tolerance) {
  std::vector<Polyline> out;
  for (const Contour& c : path) {
    Polyline poly = flattenContour(c, tolerance);
    if (poly.size() >= 3) out.push_back(std::move(poly));
  }
  return out;
}

}  // namespace bifa::geometry
