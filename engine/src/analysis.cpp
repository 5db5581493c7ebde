#include "bifa/engine/analysis.h"

#include "bifa/engine/segmentation.h"
#include "bifa/engine/stroke_model.h"

#include <glm/common.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace bifa::engine {
namespace {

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
// >= 2 distinct finite points inside the (generous) frame.
bool cleanTrajectory(const Trajectory& t, int index, const AnalyzerOptions& o, Polyline& out, Diagnostics& diags) {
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
  if (out.size() < 2 || geometry::length(out) < 1e-3) {
    diags.push_back(strokeError(index, "traces.zero-length", "the trajectory has zero length"));
    return false;
  }
  return true;
}

double clampFrame(double v) { return std::clamp(v, 0.0, 400.0); }

// A coarse copy of a segment for touch tests: distances to it are exact for
// the copy, which departs from the segment by well under a pixel.
struct TouchShape {
  Polyline line;
  geometry::Box box;
  double length = 0;
};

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
    const double d = geometry::distanceToPolyline(p, s.line);
    if (d > tolerance || d >= bestDistance) continue;
    bestDistance = d;
    const double u = geometry::projectArcLength(p, s.line);
    const double end = std::max(tolerance, 0.15 * s.length);
    best.touches = true;
    best.code = segments[t].code;
    best.segment = int(t);
    best.part = u <= end ? Part::Head : u >= s.length - end ? Part::Tail : Part::Body;
  }
  return best;
}

// seed 000 §4.3.2.1 and the Appendix: the attribute set of every segment.
void computeAttributes(std::vector<Segment>& segments, double tolerance) {
  const int n = int(segments.size());
  double maxX = 0, maxY = 0;
  std::vector<TouchShape> shapes(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    Segment& s = segments[std::size_t(i)];
    const geometry::Box box = geometry::bounds(s.points);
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
    TouchShape& t = shapes[std::size_t(i)];
    t.line = s.points.size() > 24 ? geometry::resample(s.points, 24) : s.points;
    t.box = box;
    t.length = geometry::length(t.line);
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

}  // namespace

Analyzer::Analyzer() = default;

Analyzer::Analyzer(std::shared_ptr<const StrokeModel> model, AnalyzerOptions options)
    : m_model(model && !model->isEmpty() ? std::move(model) : nullptr), m_options(options) {}

struct Analyzer::Prepared {
  std::vector<Polyline> cleaned;
  std::vector<bool> valid;
  std::vector<StrokeGeometry> geometries;
  StrokeContext context;
};

Analyzer::Prepared Analyzer::prepare(const CharacterTraces& traces, Diagnostics& diagnostics) const {
  Prepared p;
  const int count = int(traces.strokes.size());
  p.cleaned.resize(static_cast<std::size_t>(count));
  p.valid.assign(static_cast<std::size_t>(count), false);
  p.geometries.resize(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) {
    if (i >= m_options.maxStrokes) {
      if (i == m_options.maxStrokes)
        diagnostics.push_back(strokeError(i, "traces.too-many-strokes",
                                          "more than " + std::to_string(m_options.maxStrokes) +
                                              " strokes; the rest are not analysed"));
      continue;
    }
    p.valid[i] = cleanTrajectory(traces.strokes[i], i, m_options, p.cleaned[i], diagnostics);
  }
  // What the features may know of the other strokes: their box and lengths.
  bool first = true;
  for (int i = 0; i < count; ++i) {
    if (!p.valid[i]) continue;
    const geometry::Box b = geometry::bounds(p.cleaned[i]);
    if (first) p.context.characterBox = b;
    p.context.characterBox.min = glm::min(p.context.characterBox.min, b.min);
    p.context.characterBox.max = glm::max(p.context.characterBox.max, b.max);
    first = false;
    p.geometries[i] = strokeGeometry(p.cleaned[i]);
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
    out[i] = strokeFeatures(p.cleaned[i], p.context);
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
  const std::vector<Polyline>& cleaned = p.cleaned;
  const std::vector<StrokeGeometry>& geometries = p.geometries;
  StrokeContext& context = p.context;
  for (int i = 0; i < count; ++i) {
    StrokeResult& r = result.strokes[std::size_t(i)];
    r.firstSegment = int(result.segments.size());
    if (!valid[std::size_t(i)]) {
      r.valid = false;
      continue;
    }
    const StrokeGeometry& g = geometries[std::size_t(i)];
    const bool learned = m_model && m_options.namer == AnalyzerOptions::Namer::Learned;
    if (learned) {
      context.index = i;
      float confidence = 0;
      r.name = m_model->classify(strokeFeatures(cleaned[i], context), &confidence);
      r.confidence = confidence;
      r.ruleName = m_options.ruleNames ? nameByRules(g) : r.name;
    } else {
      r.name = r.ruleName = nameByRules(g);
      r.confidence = 1.0;
    }
    const SegmentRange range = segmentRange(r.name);
    std::vector<Polyline> parts = splitAt(g.points, chooseCorners(g, range.min, range.max));
    std::vector<SegmentShape> shapes;
    for (const Polyline& part : parts) shapes.push_back(segmentShape(part));
    const std::vector<SegmentCode> codes = codesForName(r.name, shapes);
    for (std::size_t k = 0; k < parts.size(); ++k) {
      Segment s;
      s.stroke = i;
      s.code = codes[k];
      s.length = shapes[k].length;
      s.deviation = shapes[k].deviation;
      s.points = std::move(parts[k]);
      result.segments.push_back(std::move(s));
    }
    r.segmentCount = int(result.segments.size()) - r.firstSegment;
  }
  computeAttributes(result.segments, m_options.touchTolerance);
  return result;
}

}  // namespace bifa::engine
