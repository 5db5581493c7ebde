#include "bifa/engine/segmentation.h"

#include "arc_p.h"
#include "phase1_p.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace bifa::engine {
namespace {

using geometry::Point;
using geometry::Polyline;

constexpr double kDeg = 180.0 / M_PI;

// Direction in degrees with y up (the copybook frame is y down).
double angleOf(Point d) { return std::atan2(-d.y, d.x) * kDeg; }

bool inRange(double a, double lo, double hi) { return a > lo && a <= hi; }

// Coarse groups of codes for the hand namer's patterns.
enum class Group { H, V, L, R, U, K, G, W, Q, Dot };

Group groupOf(SegmentCode c) {
  switch (c) {
    case SegmentCode::A1: return Group::H;
    case SegmentCode::B1: case SegmentCode::F5: return Group::V;
    case SegmentCode::C1: case SegmentCode::C2: case SegmentCode::C3: case SegmentCode::F2: return Group::L;
    case SegmentCode::D1: case SegmentCode::F4: return Group::R;
    case SegmentCode::F1: case SegmentCode::E4: return Group::U;
    case SegmentCode::F3: return Group::K;
    case SegmentCode::G1: return Group::G;
    case SegmentCode::H1: return Group::W;
    case SegmentCode::B2: return Group::Q;
    case SegmentCode::E1: case SegmentCode::E2: case SegmentCode::E3: return Group::Dot;
  }
  return Group::Dot;
}

}  // namespace

namespace detail {

void strokeGeometryMeasured(std::span<const Point> cleaned, std::span<const double> seg, double length,
                            StrokeGeometry& g, std::vector<double>& cosTurn) {
  g.length = length;
  const int n = std::max(3, int(std::lround(g.length / kStep)) + 1);
  g.points.resize(std::size_t(n));
  resampleMeasured(cleaned, seg, length, n, g.points.data());
  g.corners.clear();
  // Turning angle over a window of about 10 px (or a tenth of a short
  // stroke) on each side, clipped at the ends so that a short hook at the
  // tail still shows as a sharp turn. Worked in cosines (a local maximum of
  // the angle is a local minimum of its cosine); acos only for the few
  // candidates. Same result as comparing angles, 3x cheaper per point.
  const double step = g.length / (n - 1);
  const int w = std::clamp(int(std::lround(std::min(10.0, 0.12 * g.length) / std::max(step, 1e-9))), 1, 8);
  cosTurn.assign(static_cast<std::size_t>(n), 1.0);
  for (int i = 1; i + 1 < n; ++i) {
    const int back = std::min(w, i), fwd = std::min(w, n - 1 - i);
    const Point a = g.points[i] - g.points[i - back], b = g.points[i + fwd] - g.points[i];
    const double na2 = glm::dot(a, a), nb2 = glm::dot(b, b);
    if (na2 > 0 && nb2 > 0) cosTurn[i] = std::clamp(glm::dot(a, b) / std::sqrt(na2 * nb2), -1.0, 1.0);
  }
  const double candidateCos = std::cos(kMinCandidateTurn / kDeg);
  for (int i = 1; i + 1 < n; ++i) {
    const double c = cosTurn[i];
    if (c > candidateCos) continue;
    bool isMin = true;
    for (int j = std::max(1, i - w); j <= std::min(n - 2, i + w) && isMin; ++j)
      if (cosTurn[j] < c || (cosTurn[j] == c && j < i)) isMin = false;
    if (isMin) g.corners.push_back({i, std::acos(c) * kDeg});
  }
}

int chooseCornersInto(const StrokeGeometry& g, int minSegments, int maxSegments, std::vector<Corner>& byStrength,
                      int* out) {
  // The medians (like a tablet trace) start with the brush's entry, a short
  // spur at the head; it is part of the first segment, never one of its
  // own. Hooks at the tail are real and may be short.
  const double headGuard = std::max(12.0, std::min(25.0, 0.3 * g.length)), tailGuard = 5.0;
  byStrength.clear();
  const double step = g.length / double(std::max<std::size_t>(1, g.points.size() - 1));
  for (const Corner& c : g.corners) {
    const double s = c.index * step;
    // A short flat head is a real 横 (the 横 of 横折钩 in 门), not an entry
    // spur, which leans down into the stroke.
    const Point head = g.points[c.index] - g.points.front();
    const bool flatHead = s >= 10.0 && std::abs(angleOf(head)) < 20.0;
    if ((s >= headGuard || flatHead) && g.length - s >= tailGuard) byStrength.push_back(c);
  }
  std::stable_sort(byStrength.begin(), byStrength.end(), [](const Corner& a, const Corner& b) { return a.turn > b.turn; });
  int take = 0;
  while (take < int(byStrength.size()) && byStrength[std::size_t(take)].turn >= kCornerTurn) ++take;
  take = std::clamp(take, minSegments - 1, maxSegments - 1);
  take = std::min(take, int(byStrength.size()));
  for (int i = 0; i < take; ++i) out[i] = byStrength[std::size_t(i)].index;
  std::sort(out, out + take);
  return take;
}

SegmentShape segmentShapeMeasured(std::span<const Point> s, std::span<const double> seg) {
  SegmentShape shape;
  if (s.size() < 2) return shape;
  const Point d = s.back() - s.front();
  shape.angle = angleOf(d);
  shape.chord = glm::length(d);
  shape.length = measuredLength(seg);
  // Deviation: the largest distance from the chord's line, |cross| / chord.
  double dev = 0;
  for (const Point& p : s) dev = std::max(dev, std::abs((p.x - s.front().x) * d.y - (p.y - s.front().y) * d.x));
  shape.deviation = shape.chord > 0 ? dev / (shape.chord * shape.chord) : 0;
  const double part = 0.2 * shape.length;
  shape.startAngle = angleOf(pointAtMeasured(s, seg, part) - s.front());
  shape.endAngle = angleOf(s.back() - pointAtMeasured(s, seg, shape.length - part));
  return shape;
}

}  // namespace detail

StrokeGeometry strokeGeometry(const Polyline& cleaned) {
  std::vector<double> seg, cosTurn;
  detail::measureSegments(cleaned, seg);
  StrokeGeometry g;
  detail::strokeGeometryMeasured(cleaned, seg, detail::measuredLength(seg), g, cosTurn);
  return g;
}

std::vector<int> chooseCorners(const StrokeGeometry& g, int minSegments, int maxSegments) {
  std::vector<Corner> scratch;
  std::vector<int> out(static_cast<std::size_t>(std::max(0, maxSegments - 1)));
  out.resize(std::size_t(detail::chooseCornersInto(g, minSegments, maxSegments, scratch, out.data())));
  return out;
}

std::vector<Polyline> splitAt(const Polyline& points, const std::vector<int>& corners) {
  std::vector<Polyline> out;
  int from = 0;
  for (int c : corners) {
    out.emplace_back(points.begin() + from, points.begin() + c + 1);
    from = c;
  }
  out.emplace_back(points.begin() + from, points.end());
  return out;
}

SegmentShape segmentShape(const Polyline& s) {
  std::vector<double> seg;
  detail::measureSegments(s, seg);
  return detail::segmentShapeMeasured(s, seg);
}

// seed 000 §4.3.1, Figure 4.6. The figure itself did not survive the OCR;
// its text gives the rings (E up to 60-80 px, F up to 120 px, the long
// types beyond), E1's and E2's sectors, and the deviation order C1 < C2 < C3
// and B1 < G1. The other sectors are our reading, documented in docs/phase1.md.
// Angles: degrees, y up; slope s corresponds to angle atan(s).
SegmentCode classifySegment(const SegmentShape& sh) {
  const double a = sh.angle, len = sh.chord;
  // Ring E: spots, "independent" sectors (no overlap).
  if (len < 80 && inRange(a, -45.0, -5.7)) return SegmentCode::E1;  // slope -1 .. -0.1
  if (len < 60) {
    if (inRange(a, -71.6, -45.0)) return SegmentCode::E1;   // slope -3 .. -1
    if (inRange(a, -116.6, -71.6)) return SegmentCode::E2;  // slope 2..inf and -inf..-3, downwards
    if (inRange(a, -165.0, -116.6)) return SegmentCode::E3; // short down-left spot
    if (inRange(a, 20.0, 70.0)) return SegmentCode::E4;     // short rising spot
  }
  // Ring F: medium strokes, and hooks (which turn up or left) at any length.
  // Hooks turn up or left. A long stroke travelling left is a flat 撇.
  if (inRange(a, 70.0, 150.0) || ((a > 150.0 || a <= -165.0) && len < 60)) return SegmentCode::F3;
  if (inRange(a, 20.0, 70.0)) return SegmentCode::F1;  // a rise at any length
  if (len < 120) {
    if (inRange(a, 20.0, 70.0)) return SegmentCode::F1;      // rise 挑
    if (inRange(a, -165.0, -116.6)) return SegmentCode::F2;  // short left-falling
    if (inRange(a, -62.0, -45.0)) return SegmentCode::F4;    // medium right-falling
    if (inRange(a, -116.6, -62.0)) return SegmentCode::F5;   // medium vertical (Kai verticals lean)
  }
  // Long ring: the sectors overlap, deviation decides.
  // B2 is a vertical that bends into a horizontal: starts down, ends right.
  if (sh.deviation > 0.2 && inRange(sh.startAngle, -120.0, -60.0) && inRange(sh.endAngle, -30.0, 30.0))
    return SegmentCode::B2;
  if (inRange(a, -25.0, 20.0)) return SegmentCode::A1;
  if (inRange(a, -62.0, -25.0)) return sh.deviation < 0.12 ? SegmentCode::D1 : SegmentCode::H1;
  if (inRange(a, -110.0, -62.0)) return sh.deviation < 0.08 ? SegmentCode::B1 : SegmentCode::G1;
  if (sh.deviation < 0.06) return SegmentCode::C1;
  return sh.deviation < 0.15 ? SegmentCode::C2 : SegmentCode::C3;
}

namespace {

// Expected segment families per standard name, one pattern per segment
// count; '|' separates alternatives at one position. Families: H 横, V 竖,
// L 撇, R 捺, U 提, K 钩, G 弯 (vertical arc), W 卧 (long arc), Q 竖弯 (B2),
// D 点. See docs/phase1.md, "From names to segment codes".
struct NamePattern {
  const char* patterns[2];  // by segment count, ascending; nullptr if unused
};

NamePattern patternOf(StrokeClass c) {
  switch (c) {
    case StrokeClass::HengZheZhePie: return {{"H L|V H L", nullptr}};
    case StrokeClass::ShuWan: return {{"Q", "V H"}};
    case StrokeClass::HengZhe: return {{"H V|L", nullptr}};
    case StrokeClass::Dian2: return {{"U|D", nullptr}};
    case StrokeClass::HengPieHengGou: return {{"H L|K", nullptr}};
    case StrokeClass::Shu: return {{"V", nullptr}};
    case StrokeClass::ShuGou: return {{"V|G K", nullptr}};
    case StrokeClass::ShuTi: return {{"V U", nullptr}};
    case StrokeClass::Ti: return {{"U", nullptr}};
    case StrokeClass::Heng: return {{"H", nullptr}};
    case StrokeClass::Dian: return {{"D", nullptr}};
    case StrokeClass::Na: return {{"R|W", nullptr}};
    case StrokeClass::PieDian: return {{"L R|D", nullptr}};
    case StrokeClass::PieZhe: return {{"L H|U", nullptr}};
    case StrokeClass::HengXieGou: return {{"H R|W|Q K", nullptr}};
    case StrokeClass::HengZheTi: return {{"H V|L U", nullptr}};
    case StrokeClass::HengZheZheZhe: return {{"H V H V", nullptr}};
    case StrokeClass::HengZheGou: return {{"H V|L K", nullptr}};
    case StrokeClass::Pie: return {{"L", nullptr}};
    case StrokeClass::WanGou: return {{"G|V|L K", nullptr}};
    case StrokeClass::ShuWanGou: return {{"Q K", "V H K"}};
    case StrokeClass::HengZheZheWan: return {{"H Q", "H V H"}};
    case StrokeClass::HengZheZheZheGou: return {{"H L Q|G K", "H L H V K"}};
    case StrokeClass::ShuZhePieZheZhe: return {{"V H L|V", nullptr}};
    case StrokeClass::XieGouWoGou: return {{"R|W K", nullptr}};
    case StrokeClass::ShuZheZheGou: return {{"V H V K", nullptr}};
  }
  return {{"H", nullptr}};
}

int countTokens(const char* p) {
  int n = 1;
  for (; *p; ++p) n += *p == ' ';
  return n;
}

// The family letters allowed at one position of a pattern (at most 3).
struct Families {
  char letters[4] = {0, 0, 0, 0};
  bool contains(char c) const { return c == letters[0] || c == letters[1] || c == letters[2]; }
};

Families familiesAt(const char* pattern, int position) {
  Families out;
  int pos = 0, k = 0;
  for (const char* p = pattern; *p; ++p) {
    if (*p == ' ') { ++pos; continue; }
    if (pos == position && *p != '|' && k < 3) out.letters[k++] = *p;
  }
  return out;
}

char familyOf(SegmentCode c) {
  switch (groupOf(c)) {
    case Group::H: return 'H';
    case Group::V: return 'V';
    case Group::L: return 'L';
    case Group::R: return 'R';
    case Group::U: return 'U';
    case Group::K: return 'K';
    case Group::G: return 'G';
    case Group::W: return 'W';
    case Group::Q: return 'Q';
    case Group::Dot: return 'D';
  }
  return 'D';
}

// Inside a family the rings of the direction graph (length) and deviation
// pick the code, as in classifySegment.
SegmentCode codeInFamily(char family, const SegmentShape& sh) {
  const double len = sh.chord;
  switch (family) {
    case 'H': return SegmentCode::A1;
    case 'V': return len >= 120 ? (sh.deviation < 0.1 ? SegmentCode::B1 : SegmentCode::G1)
                                : len >= 60 ? SegmentCode::F5 : SegmentCode::E2;
    case 'L': return len >= 120 ? (sh.deviation < 0.06 ? SegmentCode::C1 : sh.deviation < 0.15 ? SegmentCode::C2 : SegmentCode::C3)
                                : len >= 60 ? SegmentCode::F2 : SegmentCode::E3;
    case 'R': return len >= 120 ? (sh.deviation < 0.12 ? SegmentCode::D1 : SegmentCode::H1)
                                : len >= 60 ? SegmentCode::F4 : SegmentCode::E1;
    case 'U': return len >= 60 ? SegmentCode::F1 : SegmentCode::E4;
    case 'K': return SegmentCode::F3;
    case 'G': return SegmentCode::G1;
    case 'W': return SegmentCode::H1;
    case 'Q': return SegmentCode::B2;
    default: break;
  }
  // A spot: its sector of ring E, whatever its length.
  const double a = sh.angle;
  if (inRange(a, -116.6, -71.6)) return SegmentCode::E2;
  if (inRange(a, -180.0, -116.6) || a > 150.0) return SegmentCode::E3;
  if (inRange(a, 5.7, 150.0)) return SegmentCode::E4;
  return SegmentCode::E1;
}

}  // namespace

SegmentRange segmentRange(StrokeClass c) {
  const NamePattern p = patternOf(c);
  const int lo = countTokens(p.patterns[0]);
  return {lo, p.patterns[1] ? countTokens(p.patterns[1]) : lo};
}

std::string expectedCodes(StrokeClass c) {
  const NamePattern p = patternOf(c);
  return p.patterns[1] ? std::string(p.patterns[0]) + " / " + p.patterns[1] : std::string(p.patterns[0]);
}

namespace detail {

void codesForNameInto(StrokeClass name, std::span<const SegmentShape> shapes, SegmentCode* out) {
  const NamePattern np = patternOf(name);
  const char* pattern = np.patterns[0];
  if (np.patterns[1] && int(shapes.size()) == countTokens(np.patterns[1])) pattern = np.patterns[1];
  const int n = countTokens(pattern);
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    Families allowed;
    allowed.letters[0] = 'H';
    if (int(i) < n) allowed = familiesAt(pattern, int(i));
    // The direction graph chooses among the alternatives; if it lands
    // outside them, the first alternative is taken.
    const char raw = familyOf(classifySegment(shapes[i]));
    const char family = allowed.contains(raw) ? raw : allowed.letters[0];
    out[i] = codeInFamily(family, shapes[i]);
  }
}

}  // namespace detail

std::vector<SegmentCode> codesForName(StrokeClass name, const std::vector<SegmentShape>& shapes) {
  std::vector<SegmentCode> out(shapes.size());
  detail::codesForNameInto(name, shapes, out.data());
  return out;
}

StrokeClass nameByRules(const StrokeGeometry& g) {
  const std::vector<int> corners = chooseCorners(g, 1, 5);
  const std::vector<Polyline> parts = splitAt(g.points, corners);
  std::vector<SegmentCode> codes;
  std::vector<Group> gs;
  std::vector<SegmentShape> shapes;
  for (const Polyline& p : parts) {
    shapes.push_back(segmentShape(p));
    codes.push_back(classifySegment(shapes.back()));
    gs.push_back(groupOf(codes.back()));
  }
  using G = Group;
  using S = StrokeClass;
  const auto is = [&](std::initializer_list<G> pattern) {
    return gs.size() == pattern.size() && std::equal(pattern.begin(), pattern.end(), gs.begin());
  };
  // Travel directions at the ends tell a rounded compound stroke (no sharp
  // corner in the trace) from a simple one, and a curving 撇 from a 竖.
  const auto downwards = [](double a) { return inRange(a, -115.0, -65.0); };
  const auto leftDown = [](double a) { return a <= -115.0 || a > 160.0; };
  const auto flat = [](double a) { return inRange(a, -25.0, 25.0); };
  if (gs.size() == 1) {
    const SegmentCode c = codes[0];
    const SegmentShape& sh = shapes[0];
    if (g.length > 60 && flat(sh.startAngle) && sh.deviation > 0.15) {
      if (downwards(sh.endAngle)) return S::HengZhe;
      if (leftDown(sh.endAngle)) return S::HengPieHengGou;
    }
    switch (gs[0]) {
      case G::H: return S::Heng;
      case G::V:
      case G::G: return leftDown(sh.endAngle) && sh.angle < -95.0 ? S::Pie : S::Shu;
      case G::L: return S::Pie;
      case G::R: return g.length > 90 ? S::Na : S::Dian;
      case G::U: return S::Ti;
      case G::K: return S::Dian;
      case G::W: return S::Na;
      case G::Q: return S::ShuWan;
      case G::Dot:
        if (c == SegmentCode::E3 && g.length > 45) return S::Pie;
        if (c == SegmentCode::E2 && g.length > 25) return S::Shu;
        return S::Dian;
    }
  }
  if (gs.size() == 2 && gs[0] == G::H && (gs[1] == G::L || gs[1] == G::R || gs[1] == G::Dot)) {
    // The down stroke of 横折 may lean; what separates it from 横撇 is
    // whether it ends going straight down or sweeping left.
    if (downwards(shapes[1].endAngle) || inRange(shapes[1].angle, -118.0, -62.0)) return S::HengZhe;
  }
  if (gs.size() == 2) {
    if (is({G::H, G::V}) || is({G::H, G::G})) return S::HengZhe;
    if (is({G::H, G::L}) || is({G::H, G::K}) || is({G::H, G::Dot})) return S::HengPieHengGou;
    if (is({G::H, G::Q})) return S::HengZheZheWan;
    if (is({G::V, G::K}) || is({G::G, G::K})) return gs[0] == G::G ? S::WanGou : S::ShuGou;
    if (is({G::V, G::U})) return S::ShuTi;
    if (is({G::V, G::H})) return S::ShuWan;
    if (is({G::Q, G::K})) return S::ShuWanGou;
    if (is({G::L, G::H}) || is({G::L, G::U})) return S::PieZhe;
    if (is({G::L, G::R}) || is({G::L, G::Dot})) return S::PieDian;
    if (is({G::L, G::K})) return S::WanGou;
    if (is({G::R, G::K}) || is({G::W, G::K})) return S::XieGouWoGou;
    if (gs[1] == G::K) return S::ShuGou;
    if (gs[0] == G::H) return S::HengZhe;
    return S::ShuWan;
  }
  if (gs.size() == 3) {
    if (gs[0] == G::H && gs[2] == G::K) return gs[1] == G::R || gs[1] == G::W ? S::HengXieGou : S::HengZheGou;
    if (is({G::H, G::V, G::U}) || is({G::H, G::L, G::U})) return S::HengZheTi;
    if (gs[0] == G::H && gs[2] == G::H) return S::HengZheZheWan;
    if (is({G::V, G::H, G::K})) return S::ShuWanGou;
    if (gs[0] == G::V || gs[0] == G::L) return S::ShuZhePieZheZhe;
    return S::HengZheGou;
  }
  if (gs.size() == 4) {
    if (gs[0] == G::V) return S::ShuZheZheGou;
    if (gs[3] == G::K) return S::HengZheZheZheGou;
    if (gs[1] == G::L || gs[3] == G::L) return S::HengZheZhePie;
    return S::HengZheZheZhe;
  }
  return S::HengZheZheZheGou;
}

}  // namespace bifa::engine
