#include "bifa/engine/analysis.h"

#include "bifa/engine/segmentation.h"
#include "bifa/engine/stroke_model.h"

#include "arc_p.h"
#include "phase1_p.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <limits>
#include <span>

namespace bifa::engine {
namespace {

// The three most probable names, best first; ties go to the lower class
// index, as StrokeModel::classify's max_element does.
void topNames(const std::array<float, kStrokeClassCount>& p, std::array<NameAlternative, 3>& out) {
  std::array<bool, kStrokeClassCount> taken{};
  for (NameAlternative& alt : out) {
    int best = -1;
    for (int k = 0; k < kStrokeClassCount; ++k)
      if (!taken[std::size_t(k)] && (best < 0 || p[std::size_t(k)] > p[std::size_t(best)])) best = k;
    taken[std::size_t(best)] = true;
    alt = {StrokeClass(best), p[std::size_t(best)]};
  }
}

using geometry::Point;
using geometry::Polyline;

Diagnostic strokeError(int stroke, std::string code, std::string message, Severity severity = Severity::Error) {
  Diagnostic d;
  d.severity = severity;
  d.code = std::move(code);
  d.message = std::move(message);
  d.where.path = "strokes[" + std::to_string(stroke) + "]";
  return d;
}

// Cleans one trajectory at the entry point; afterwards everything may assume
// >= 2 distinct finite points inside the (generous) frame. Appends the
// cleaned line's measured segments (arc_p.h) to seg and sets length to
// their sum; on failure seg is left as it was.
bool cleanTrajectory(const Trajectory& t, int index, const AnalyzerOptions& o, Polyline& out, std::vector<double>& seg,
                     double& length, Diagnostics& diags) {
  if (t.points.size() < 2) {
    diags.push_back(strokeError(index, "traces.too-few-points",
                                "a trajectory needs at least 2 points, this one has " + std::to_string(t.points.size())));
    return false;
  }
  for (std::size_t i = 0; i < t.points.size(); ++i) {
    const Point p = t.points[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
      diags.push_back(strokeError(index, "traces.non-finite", "point " + std::to_string(i) + " is not finite"));
      return false;
    }
    if (p.x < -o.frameMargin || p.y < -o.frameMargin || p.x > 400 + o.frameMargin || p.y > 400 + o.frameMargin) {
      diags.push_back(strokeError(index, "traces.outside-frame",
                                  "point " + std::to_string(i) + " lies far outside the 400x400 frame"));
      return false;
    }
  }
  if (!t.pressure.empty() && t.pressure.size() != t.points.size())
    diags.push_back(strokeError(index, "traces.pressure-count", "pressure has a different count than points; ignored",
                                Severity::Warning));
  out = geometry::dedupe(t.points, 1e-6);
  const std::size_t from = seg.size();
  seg.resize(from + out.size());
  const std::span<double> mine = std::span<double>(seg).subspan(from);
  detail::measureSegments(out, mine);
  length = detail::measuredLength(mine);
  if (out.size() < 2 || length < 1e-3) {
    seg.resize(from);
    diags.push_back(strokeError(index, "traces.zero-length", "the trajectory has zero length"));
    return false;
  }
  return true;
}

double clampFrame(double v) { return std::clamp(v, 0.0, 400.0); }

// A coarse copy of a segment for touch tests: distances to it are exact for
// the copy, which departs from the segment by well under a pixel. At most
// 24 points (longer segments are resampled to 24), with each piece's length
// and the arc length at its start measured once, so that a touch test costs
// one square root per piece (geometry::distanceToPolyline then
// projectArcLength cost three).
struct TouchShape {
  static constexpr int kPoints = 24;
  std::array<Point, kPoints> line;
  std::array<double, kPoints> piece;  // piece[i] = glm::distance(line[i-1], line[i]), i >= 1
  std::array<double, kPoints> start;  // arc length at line[i-1], i >= 1
  int size = 0;
  geometry::Box box;  // of the segment's own points
  double length = 0;  // geometry::length of the copy
};

// The segment given as its points and their measured segments (arc_p.h);
// its arc length is segmentLength. Same copy as
//   line = points.size() > 24 ? geometry::resample(points, 24) : points.
void makeTouchShape(const Polyline& points, std::span<const double> seg, double segmentLength, TouchShape& t) {
  t.box = geometry::bounds(points);
  if (points.size() > std::size_t(TouchShape::kPoints)) {
    t.size = TouchShape::kPoints;
    detail::resampleMeasured(points, seg, segmentLength, TouchShape::kPoints, t.line.data());
  } else {
    t.size = int(points.size());
    std::copy(points.begin(), points.end(), t.line.begin());
  }
  double s = 0.0;
  for (int i = 1; i < t.size; ++i) {
    t.start[std::size_t(i)] = s;
    t.piece[std::size_t(i)] = glm::distance(t.line[std::size_t(i) - 1], t.line[std::size_t(i)]);
    s += t.piece[std::size_t(i)];
  }
  t.length = s;
}

// Distance from p to the copy and the arc length of its nearest point:
// bit for bit geometry::distanceToPolyline(p, line) and
// geometry::projectArcLength(p, line), in one pass. Both take, per piece,
// d = |p - (a + t ab)| with t = clamp((p - a).ab / |ab|^2, 0, 1) (t = 0 for a
// point piece); the distance is the least d, the arc length that of the
// first piece reaching it.
double nearestOnTouchShape(Point p, const TouchShape& t, double& arc) {
  arc = 0.0;
  if (t.size == 1) return glm::distance(p, t.line[0]);
  double best = std::numeric_limits<double>::infinity();
  for (int i = 1; i < t.size; ++i) {
    const Point a = t.line[std::size_t(i) - 1], ab = t.line[std::size_t(i)] - a;
    const double len2 = glm::dot(ab, ab);
    const double u = len2 > 0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
    const double d = glm::distance(p, a + u * ab);
    if (d < best) {
      best = d;
      arc = t.start[std::size_t(i)] + u * t.piece[std::size_t(i)];
    }
  }
  return best;
}

Touch findTouch(Point p, int self, const std::vector<TouchShape>& shapes, const std::vector<Segment>& segments,
                double tolerance) {
  Touch best;
  double bestDistance = std::numeric_limits<double>::infinity();
  for (std::size_t t = 0; t < shapes.size(); ++t) {
    if (int(t) == self) continue;
    const TouchShape& s = shapes[t];
    if (p.x < s.box.min.x - tolerance || p.x > s.box.max.x + tolerance || p.y < s.box.min.y - tolerance ||
        p.y > s.box.max.y + tolerance)
      continue;
    double u = 0;
    const double d = nearestOnTouchShape(p, s, u);
    if (d > tolerance || d >= bestDistance) continue;
    bestDistance = d;
    const double end = std::max(tolerance, 0.15 * s.length);
    best.touches = true;
    best.code = segments[t].code;
    best.segment = int(t);
    best.part = u <= end ? Part::Head : u >= s.length - end ? Part::Tail : Part::Body;
  }
  return best;
}

// seed 000 §4.3.2.1 and the Appendix: the attribute set of every segment.
// shapes[i] is segment i's touch shape.
void computeAttributes(std::vector<Segment>& segments, const std::vector<TouchShape>& shapes, double tolerance) {
  const int n = int(segments.size());
  assert(shapes.size() == segments.size());
  double maxX = 0, maxY = 0;
  for (int i = 0; i < n; ++i) {
    Segment& s = segments[std::size_t(i)];
    const geometry::Box& box = shapes[std::size_t(i)].box;
    SegmentAttributes& a = s.attributes;
    a.input = s.code;
    a.headX = clampFrame(s.points.front().x);
    a.headY = clampFrame(s.points.front().y);
    a.tailX = clampFrame(s.points.back().x);
    a.tailY = clampFrame(s.points.back().y);
    a.lengX = std::min(box.width(), 400.0);
    a.lengY = std::min(box.height(), 400.0);
    a.nth = i + 1;
    a.strkn = n;
    maxX = std::max(maxX, a.lengX);
    maxY = std::max(maxY, a.lengY);
  }
  for (int i = 0; i < n; ++i) {
    SegmentAttributes& a = segments[std::size_t(i)].attributes;
    a.maxX = maxX;
    a.maxY = maxY;
    const auto code = [&](int j) -> std::optional<SegmentCode> {
      if (j < 0 || j >= n) return std::nullopt;
      return segments[std::size_t(j)].code;
    };
    a.before1 = code(i - 1);
    a.before2 = code(i - 2);
    a.next1 = code(i + 1);
    a.next2 = code(i + 2);
    a.head = findTouch(segments[std::size_t(i)].points.front(), i, shapes, segments, tolerance);
    a.tail = findTouch(segments[std::size_t(i)].points.back(), i, shapes, segments, tolerance);
  }
}

// Context check "namesakes" (docs/phase1.md): seed 000 §4.3.1 names a
// stroke from its own trajectory, and a learned namer that sees one stroke
// at a time can name a dot with an upward flick a 卧钩 (the middle dot of
// 心), giving a character two of a stroke that is written once and large.
// Of two strokes with such a name, one under `namesakeRatio` of the other's
// arc length is suspicious; it takes the namer's best name that differs.
bool sweepsOnce(StrokeClass c) {
  switch (c) {
    case StrokeClass::XieGouWoGou:
    case StrokeClass::ShuWanGou:
    case StrokeClass::HengXieGou:
    case StrokeClass::WanGou:
    case StrokeClass::HengZheZheZheGou:
    case StrokeClass::ShuZheZheGou: return true;
    default: return false;
  }
}

}  // namespace

void Analyzer::checkNamesakes(const std::vector<StrokeGeometry>& geometries, CharacterAnalysis& result) const {
  const std::size_t count = result.strokes.size();
  // The diagonal of the character's box over its accepted strokes, measured
  // only when a stroke is a candidate (the check runs on every character):
  // 斜钩 and 卧钩 share one name, and a character may hold both (忒, 惑), the
  // 卧钩 much the shorter; a stroke short for the whole character is the case.
  double diagonal = -1;
  const auto characterDiagonal = [&] {
    geometry::Point lo{1e300, 1e300}, hi{-1e300, -1e300};
    for (std::size_t j = 0; j < count; ++j)
      if (result.strokes[j].valid)
        for (const geometry::Point& q : geometries[j].points) lo = glm::min(lo, q), hi = glm::max(hi, q);
    return hi.x >= lo.x ? double(glm::length(hi - lo)) : 0.0;
  };
  for (std::size_t i = 0; i < count; ++i) {
    StrokeResult& r = result.strokes[i];
    if (!r.valid || r.namedBy != NamedBy::Learned || !sweepsOnce(r.name)) continue;
    double longest = 0;
    for (std::size_t j = 0; j < count; ++j)
      if (j != i && result.strokes[j].valid && result.strokes[j].name == r.name)
        longest = std::max(longest, geometries[j].length);
    if (longest == 0 || geometries[i].length >= m_options.namesakeRatio * longest) continue;
    if (diagonal < 0) diagonal = characterDiagonal();
    if (geometries[i].length >= m_options.namesakeShare * diagonal) continue;
    for (std::size_t k = 1; k < r.alternatives.size(); ++k) {
      const NameAlternative& alt = r.alternatives[k];
      if (alt.probability <= 0 || alt.name == r.name) continue;
      Diagnostic d;
      d.severity = Severity::Info;
      d.code = "phase1.context-renamed";
      d.message = "stroke " + std::to_string(i + 1) + " is named " + std::string(engine::name(alt.name)) + ", not " +
                  std::string(engine::name(r.name)) + ": it is under " +
                  std::to_string(int(std::lround(100 * m_options.namesakeRatio))) +
                  "% of the length of another stroke of that name";
      d.where.path = "strokes[" + std::to_string(i) + "]";
      result.diagnostics.push_back(std::move(d));
      r.name = alt.name;
      r.confidence = alt.probability;
      r.namedBy = NamedBy::Context;
      break;
    }
  }
}

Analyzer::Analyzer() = default;

Analyzer::Analyzer(std::shared_ptr<const StrokeModel> model, AnalyzerOptions options)
    : m_model(model && !model->isEmpty() ? std::move(model) : nullptr), m_options(options) {}

struct Analyzer::Prepared {
  std::vector<Polyline> cleaned;
  // The cleaned strokes' measured segments (arc_p.h), back to back: stroke
  // i's are seg[segStart[i], segStart[i] + cleaned[i].size()).
  std::vector<double> seg;
  std::vector<std::size_t> segStart;
  std::vector<geometry::Box> boxes;  // of the cleaned strokes
  std::vector<bool> valid;
  std::vector<StrokeGeometry> geometries;
  StrokeContext context;

  std::span<const double> segOf(std::size_t i) const {
    return std::span<const double>(seg).subspan(segStart[i], cleaned[i].size());
  }
  FeatureVector features(std::size_t i) const {
    return detail::strokeFeaturesMeasured(cleaned[i], segOf(i), geometries[i].length, boxes[i], context);
  }
};

Analyzer::Prepared Analyzer::prepare(const CharacterTraces& traces, Diagnostics& diagnostics) const {
  Prepared p;
  const int count = int(traces.strokes.size());
  const auto n = static_cast<std::size_t>(count);
  p.cleaned.resize(n);
  p.segStart.assign(n, 0);
  p.boxes.resize(n);
  p.valid.assign(n, false);
  p.geometries.resize(n);
  std::size_t points = 0;
  for (const Trajectory& t : traces.strokes) points += t.points.size();
  p.seg.reserve(points);
  std::vector<double> lengths(n, 0.0);
  for (int i = 0; i < count; ++i) {
    if (i >= m_options.maxStrokes) {
      if (i == m_options.maxStrokes)
        diagnostics.push_back(strokeError(i, "traces.too-many-strokes",
                                          "more than " + std::to_string(m_options.maxStrokes) +
                                              " strokes; the rest are not analysed"));
      continue;
    }
    p.segStart[i] = p.seg.size();
    p.valid[i] = cleanTrajectory(traces.strokes[i], i, m_options, p.cleaned[i], p.seg, lengths[i], diagnostics);
  }
  // What the features may know of the other strokes: their box and lengths.
  std::vector<double> cosTurn;  // scratch for every stroke's geometry
  bool first = true;
  for (int i = 0; i < count; ++i) {
    if (!p.valid[i]) continue;
    const geometry::Box b = p.boxes[i] = geometry::bounds(p.cleaned[i]);
    if (first) p.context.characterBox = b;
    p.context.characterBox.min = glm::min(p.context.characterBox.min, b.min);
    p.context.characterBox.max = glm::max(p.context.characterBox.max, b.max);
    first = false;
    detail::strokeGeometryMeasured(p.cleaned[i], p.segOf(std::size_t(i)), lengths[i], p.geometries[i], cosTurn);
    p.context.longestStroke = std::max(p.context.longestStroke, p.geometries[i].length);
  }
  p.context.count = count;
  return p;
}

std::vector<std::optional<FeatureVector>> Analyzer::features(const CharacterTraces& traces) const {
  Diagnostics ignored;
  Prepared p = prepare(traces, ignored);
  std::vector<std::optional<FeatureVector>> out(traces.strokes.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (!p.valid[i]) continue;
    p.context.index = int(i);
    out[i] = p.features(i);
  }
  return out;
}

CharacterAnalysis Analyzer::analyze(const CharacterTraces& traces) const {
  CharacterAnalysis result;
  result.id = traces.id;
  const int count = int(traces.strokes.size());
  result.strokes.resize(static_cast<std::size_t>(count));
  if (count == 0) {
    Diagnostic d;
    d.severity = Severity::Warning;
    d.code = "traces.empty-character";
    d.message = "the character has no strokes; nothing to classify";
    result.diagnostics.push_back(d);
    return result;
  }
  Prepared p = prepare(traces, result.diagnostics);
  const std::vector<bool>& valid = p.valid;
  const std::vector<StrokeGeometry>& geometries = p.geometries;
  StrokeContext& context = p.context;
  // First the names and the corners they call for, so that the segments
  // are allocated once, at their final count.
  std::vector<std::array<int, detail::kMaxCorners>> corners(static_cast<std::size_t>(count));
  std::vector<Corner> byStrength;  // scratch for chooseCorners
  std::size_t segmentCount = 0;
  for (int i = 0; i < count; ++i) {
    StrokeResult& r = result.strokes[std::size_t(i)];
    if (!valid[std::size_t(i)]) {
      r.valid = false;
      continue;
    }
    const StrokeGeometry& g = geometries[std::size_t(i)];
    const bool learned = m_model && m_options.namer == AnalyzerOptions::Namer::Learned;
    if (learned) {
      context.index = i;
      const std::array<float, kStrokeClassCount> probabilities = m_model->predict(p.features(std::size_t(i)));
      topNames(probabilities, r.alternatives);
      r.name = r.alternatives[0].name;
      r.confidence = r.alternatives[0].probability;
      r.namedBy = NamedBy::Learned;
      r.ruleName = m_options.ruleNames ? nameByRules(g) : r.name;
      // The two namers fail differently: the learned one on shapes unlike
      // the corpus's medians (hand-drawn dots, curled hooks), the rules on
      // the fine distinctions the learned one gets right. Where the learned
      // one doubts between two names and the rules pick one of them, the
      // rules' pick is right more often (docs/phase1.md).
      if (m_options.ruleNames && m_options.ruleTieBreak && r.confidence < m_options.unsure &&
          r.ruleName != r.name && r.alternatives[1].probability > 0 && r.alternatives[1].name == r.ruleName) {
        r.name = r.ruleName;
        r.confidence = r.alternatives[1].probability;
        r.namedBy = NamedBy::RulesTieBreak;
      }
    } else {
      r.name = r.ruleName = nameByRules(g);
      r.confidence = 1.0;
      r.namedBy = NamedBy::HandRules;
    }
    // An expert's stated name wins over both namers (traces "name").
    if (const auto& stated = traces.strokes[std::size_t(i)].statedName) {
      r.name = *stated;
      r.confidence = 1.0;
      r.namedBy = NamedBy::Stated;
    }
  }
  if (m_options.contextChecks) checkNamesakes(geometries, result);
  bool segmentsCapped = false;
  for (int i = 0; i < count; ++i) {
    StrokeResult& r = result.strokes[std::size_t(i)];
    if (!r.valid) continue;
    const StrokeGeometry& g = geometries[std::size_t(i)];
    const SegmentRange range = segmentRange(r.name);
    assert(range.max - 1 <= detail::kMaxCorners);
    r.segmentCount = 1 + detail::chooseCornersInto(g, range.min, range.max, byStrength, corners[std::size_t(i)].data());
    // STRKN and NTH live in [1, kMaxSegments] (attributes.h): maxStrokes caps
    // the strokes, and this the segments that compound strokes add.
    if (segmentCount + std::size_t(r.segmentCount) > std::size_t(kMaxSegments)) {
      if (!segmentsCapped)
        result.diagnostics.push_back(strokeError(i, "traces.too-many-segments",
                                                 "more than " + std::to_string(int(kMaxSegments)) +
                                                     " segments; this stroke and the rest are not analysed"));
      segmentsCapped = true;
    }
    if (segmentsCapped) {
      r.valid = false;
      r.segmentCount = 0;
      continue;
    }
    segmentCount += std::size_t(r.segmentCount);
  }
  result.segments.reserve(segmentCount);
  std::vector<TouchShape> touchShapes(segmentCount);
  std::vector<double> pointSeg;  // scratch: the resampled points' measured segments
  for (int i = 0; i < count; ++i) {
    StrokeResult& r = result.strokes[std::size_t(i)];
    r.firstSegment = int(result.segments.size());
    if (!r.valid) continue;
    // Cut the resampled points at the corners (the corner point is shared):
    // splitAt, without the copies.
    const Polyline& points = geometries[std::size_t(i)].points;
    detail::measureSegments(points, pointSeg);
    std::array<std::size_t, detail::kMaxCorners + 2> cut{};
    const int parts = r.segmentCount;
    for (int k = 1; k < parts; ++k) cut[std::size_t(k)] = std::size_t(corners[std::size_t(i)][std::size_t(k) - 1]);
    cut[std::size_t(parts)] = points.size() - 1;
    std::array<SegmentShape, detail::kMaxCorners + 1> shapes;
    for (int k = 0; k < parts; ++k) {
      const std::size_t from = cut[std::size_t(k)], size = cut[std::size_t(k) + 1] - from + 1;
      shapes[std::size_t(k)] = detail::segmentShapeMeasured(std::span<const Point>(points).subspan(from, size),
                                                            std::span<const double>(pointSeg).subspan(from, size));
    }
    std::array<SegmentCode, detail::kMaxCorners + 1> codes;
    detail::codesForNameInto(r.name, std::span<const SegmentShape>(shapes.data(), std::size_t(parts)), codes.data());
    for (int k = 0; k < parts; ++k) {
      const std::size_t from = cut[std::size_t(k)], size = cut[std::size_t(k) + 1] - from + 1;
      Segment s;
      s.stroke = i;
      s.code = codes[std::size_t(k)];
      s.length = shapes[std::size_t(k)].length;
      s.deviation = shapes[std::size_t(k)].deviation;
      s.points.assign(points.begin() + std::ptrdiff_t(from), points.begin() + std::ptrdiff_t(from + size));
      makeTouchShape(s.points, std::span<const double>(pointSeg).subspan(from, size), s.length,
                     touchShapes[result.segments.size()]);
      result.segments.push_back(std::move(s));
    }
  }
  computeAttributes(result.segments, touchShapes, m_options.touchTolerance);
  return result;
}

}  // namespace bifa::engine
