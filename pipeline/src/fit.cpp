#include "bifa/pipeline/fit.h"

#include "bifa/brush/context.h"
#include "bifa/brush/stroke.h"
#include "bifa/brush/style_codes.h"
#include "bifa/geometry/ray.h"
#include "bifa/geometry/transform.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <set>

namespace bifa::pipeline {
namespace {

using geometry::Point;
using geometry::Polyline;
using geometry::rayHit;

constexpr double kMaxReach = 80.0;    // frame px; rays longer than this missed the stroke
constexpr double kCropMargin = 30.0;  // frame px around a stroke's box when refining

// One range's parameters (seed 000 §4.1: deviation, radii, orientation).
struct Knot {
  double across = 6.0;  // minor semi-axis, px (orientation 0 = along travel)
  double along = 6.0;   // major semi-axis, px
  double angle = 0.0;   // degrees, relative to travel
  double deviation = 0.0;
  // Context slopes per doubling of length (L) and of stroke count (S),
  // brush::ProfileRange::byLength / byStrokes.
  double acrossL = 0, acrossS = 0, alongL = 0, alongS = 0, deviationL = 0, deviationS = 0;
  // Join deltas (brush::ProfileRange::joinedStart / joinedEnd), found by
  // the descent only (step 2): rays cast at a corner run along the other
  // arm, so step 1 cannot measure them.
  brush::ProfileRange::Slopes joinedStart, joinedEnd;
  // Knot context slopes (brush::ProfileRange::byContext), found by step 3.
  std::array<brush::ProfileRange::Slopes, brush::kContextTerms> byContext{};
};

// The context of a code's segments: where its slopes are zero.
struct Reference {
  double length = 100.0;
  double strokes = 10.0;
  double anchoredEnds = 0.0;  // brush::StrokeProfile::anchoredEnds
  double room = 24.0;         // brush::StrokeProfile::roomReference, set by step 3
  double touchGap = 10.0;     // brush::StrokeProfile::touchGapReference, set by step 3
};

brush::StrokeProfile toProfile(const std::string& code, const std::vector<Knot>& knots,
                               const std::vector<double>& bounds, const Reference& ref) {
  brush::StrokeProfile p;
  p.lengthReference = ref.length;
  p.strokesReference = ref.strokes;
  p.anchoredEnds = ref.anchoredEnds;
  p.roomReference = ref.room;
  p.touchGapReference = ref.touchGap;
  p.code = code;
  p.description = "fitted from TRAIN outlines (bifa fit-profiles)";
  p.orientation = brush::OrientationMode::Relative;
  p.interpolation = brush::Interpolation::Linear;
  for (std::size_t i = 0; i < knots.size(); ++i) {
    brush::ProfileRange r;
    r.from = bounds[i];
    r.to = bounds[i + 1];
    // Round to 0.01 so the committed file is short and stable.
    const auto round2 = [](double v) { return std::round(v * 100.0) / 100.0; };
    r.deviation = round2(knots[i].deviation);
    r.major = round2(std::max(0.3, knots[i].along));
    r.minor = round2(std::max(0.3, knots[i].across));
    r.angle = round2(knots[i].angle);
    r.byLength = {round2(knots[i].deviationL), round2(knots[i].alongL), round2(knots[i].acrossL), 0.0};
    r.byStrokes = {round2(knots[i].deviationS), round2(knots[i].alongS), round2(knots[i].acrossS), 0.0};
    for (auto [to, from] : {std::pair{&r.joinedStart, &knots[i].joinedStart}, std::pair{&r.joinedEnd, &knots[i].joinedEnd}})
      *to = {round2(from->deviation), round2(from->major), round2(from->minor), round2(from->angle)};
    const auto round3 = [](const brush::ProfileRange::Slopes& v) {
      const auto q = [](double x) { return std::round(x * 1000.0) / 1000.0; };
      return brush::ProfileRange::Slopes{q(v.deviation), q(v.major), q(v.minor), q(v.angle)};
    };
    for (std::size_t j = 0; j < brush::kContextTerms; ++j) r.byContext[j] = round3(knots[i].byContext[j]);
    p.ranges.push_back(r);
  }
  return p;
}

double median(std::vector<double> v, double fallback) {
  if (v.empty()) return fallback;
  const auto mid = v.begin() + std::ptrdiff_t(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

// A stroke prepared for refinement: its crop, map and reference mask.
struct Prepared {
  const FitStroke* stroke = nullptr;
  geometry::Affine map;
  int width = 0, height = 0;
  geometry::GreyImage reference;
  // Character objective: pixels inside another stroke's outline (neither
  // right nor wrong in the character's union) and 1 / the character's union
  // area in raster px; weight 0 = the stroke's own IoU.
  geometry::GreyImage context;
  double weight = 0.0;
  // Per segment of the stroke: its knots' contexts (brush/context.h), for
  // profiles with room / touch slopes; empty otherwise.
  std::vector<std::vector<brush::KnotContext>> knots;
};

// The other trajectories' segments of a stroke's character, as
// brush::knotContexts sees them (empty without FitStroke::characterSegments).
std::vector<brush::Neighbour> neighboursOf(const FitStroke& s, int stroke) {
  std::vector<brush::Neighbour> out;
  if (!s.characterSegments) return out;
  for (const StyledSegment& g : *s.characterSegments)
    if (g.stroke != stroke) out.push_back({&g.points, !g.start.joined, !g.end.joined});
  return out;
}

std::vector<brush::KnotContext> contextsOf(const FitStroke& s, const StyledSegment& g,
                                           const brush::StrokeProfile& profile) {
  const std::vector<brush::Neighbour> others = neighboursOf(s, g.stroke);
  const std::vector<double> u = brush::knotFractions(profile, geometry::length(g.points));
  return brush::knotContexts(g.points, u, others);
}

Prepared prepare(const FitStroke& s, double scale, const brush::ProfileSet& pack, bool characterObjective) {
  Prepared p;
  p.stroke = &s;
  for (const StyledSegment& g : s.segments) {
    Diagnostics ignored;
    const brush::StrokeProfile* prof = pack.resolve(g.style, ignored);
    p.knots.push_back(prof && prof->usesContext() ? contextsOf(s, g, *prof) : std::vector<brush::KnotContext>{});
  }
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  const auto grow = [&](const Polyline& line) {
    for (const Point& q : line) {
      x0 = std::min(x0, q.x), y0 = std::min(y0, q.y), x1 = std::max(x1, q.x), y1 = std::max(y1, q.y);
    }
  };
  for (const Polyline& l : s.outline) grow(l);
  for (const StyledSegment& g : s.segments) grow(g.points);
  x0 -= kCropMargin, y0 -= kCropMargin, x1 += kCropMargin, y1 += kCropMargin;
  p.map = geometry::Affine::translate(-x0, -y0).then(geometry::Affine::scale(scale, scale));
  p.width = std::max(1, int(std::ceil((x1 - x0) * scale)));
  p.height = std::max(1, int(std::ceil((y1 - y0) * scale)));
  p.reference = geometry::GreyImage(p.width, p.height);
  std::vector<Polyline> polys;
  for (const Polyline& l : s.outline) polys.push_back(p.map.apply(l));
  brush::fillNonZero(p.reference, polys);
  if (characterObjective && s.character && s.index >= 0 && std::size_t(s.index) < s.character->size()) {
    p.context = geometry::GreyImage(p.width, p.height);
    geometry::GreyImage all(int(std::ceil(400 * scale)), int(std::ceil(400 * scale)));
    const geometry::Affine whole = geometry::Affine::scale(scale, scale);
    for (std::size_t i = 0; i < s.character->size(); ++i) {
      std::vector<Polyline> a, c;
      for (const Polyline& l : (*s.character)[i]) a.push_back(whole.apply(l)), c.push_back(p.map.apply(l));
      brush::fillNonZero(all, a);
      if (int(i) != s.index) brush::fillNonZero(p.context, c);
    }
    std::size_t area = 0;
    for (std::uint8_t v : all.pixels) area += v >= 128;
    p.weight = area ? 1.0 / double(area) : 0.0;
  }
  return p;
}

double strokeIou(const Prepared& p, const brush::ProfileSet& pack) {
  geometry::GreyImage image(p.width, p.height);
  std::vector<Polyline> polys;
  Diagnostics ignored;  // fallbacks to base codes are expected here
  const brush::SweepParams sweep;
  for (std::size_t j = 0; j < p.stroke->segments.size(); ++j) {
    const StyledSegment& g = p.stroke->segments[j];
    const brush::StrokeProfile* prof = pack.resolve(g.style, ignored);
    if (!prof) continue;
    std::vector<Polyline> o =
        prof->adaptive() ? brush::sweepOutline(g.points, brush::adapted(*prof, geometry::length(g.points),
                                                                        p.stroke->characterStrokes, g.start, g.end,
                                                                        p.knots[j]),
                                               pack.brush, p.map, sweep, ignored)
                         : brush::sweepOutline(g.points, *prof, pack.brush, p.map, sweep, ignored);
    polys.insert(polys.end(), o.begin(), o.end());
  }
  brush::fillNonZero(image, polys);
  if (p.weight == 0.0) return geometry::iou(image, p.reference);
  // The character's 1 - IoU is its XOR pixels over its union; a stroke's
  // share is the XOR pixels it alone decides (outside the other strokes'
  // outlines) over that union. Scaled by 10 (a typical stroke count) so the
  // value reads like a character IoU.
  std::size_t wrong = 0;
  for (std::size_t i = 0; i < image.pixels.size(); ++i)
    wrong += p.context.pixels[i] < 128 && ((image.pixels[i] >= 128) != (p.reference.pixels[i] >= 128));
  return 1.0 - 10.0 * double(wrong) * p.weight;
}

double objective(const std::vector<Prepared>& set, const brush::ProfileSet& pack) {
  if (set.empty()) return 0.0;
  double sum = 0.0;
  for (const Prepared& p : set) sum += strokeIou(p, pack);
  return sum / double(set.size());
}

// Step 1: measured knots from the segments (seed 000 §4.1's parameters read
// off the outline: width across travel, offset, overhang at the ends).
struct SegmentRef {
  const StyledSegment* segment = nullptr;
  const Outline* outline = nullptr;
  int characterStrokes = 0;
  const FitStroke* stroke = nullptr;
};

// Half-width across travel at fraction u of a segment (ray casts to the
// outline both ways), or NaN when the point is outside or the rays miss.
double halfWidthAt(const Polyline& line, double len, double u, const Outline& outline, double* deviation = nullptr) {
  const double s = u * len;
  const Point p = geometry::pointAt(line, s);
  if (geometry::windingNumber(p, outline) == 0) return std::nan("");
  const Point d = brush::travelDirection(line, s, len);
  const Point nrm{-d.y, d.x};
  const double rp = rayHit(p, nrm, outline), rm = rayHit(p, -nrm, outline);
  if (!(rp < kMaxReach && rm < kMaxReach)) return std::nan("");
  if (deviation) *deviation = 0.5 * (rp - rm);
  return 0.5 * (rp + rm);
}

// One measured value in its context: v ~ a + b * tl + c * ts, with tl, ts
// the clamped log2 ratios of brush::adapted.
struct Sample {
  double value, tl, ts;
};

double logTerm(double value, double reference) {
  if (!(value > 0.0) || !(reference > 0.0)) return 0.0;
  return std::clamp(std::log2(value / reference), -3.0, 3.0);
}

struct Line {
  double a = 0, b = 0, c = 0;
};

// Least squares of v on (1, tl, ts), trimmed once: residuals beyond 2.5
// median absolute deviations (ray casts that slipped into a crossing stroke)
// are dropped and the fit repeated. Fewer than `minCount` samples, or a
// singular system: the median with zero slopes (the plain profile).
Line robustLine(const std::vector<Sample>& samples, double fallback, std::size_t minCount) {
  Line out;
  std::vector<double> vs;
  for (const Sample& s : samples) vs.push_back(s.value);
  out.a = median(vs, fallback);
  if (samples.size() < minCount) return out;
  std::vector<char> keep(samples.size(), 1);
  for (int round = 0; round < 2; ++round) {
    double m[3][4] = {};
    for (std::size_t k = 0; k < samples.size(); ++k) {
      if (!keep[k]) continue;
      const double x[3] = {1.0, samples[k].tl, samples[k].ts};
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) m[i][j] += x[i] * x[j];
        m[i][3] += x[i] * samples[k].value;
      }
    }
    // Gauss-Jordan with partial pivoting on the 3x3 normal equations.
    for (int c = 0; c < 3; ++c) {
      int piv = c;
      for (int r = c + 1; r < 3; ++r)
        if (std::fabs(m[r][c]) > std::fabs(m[piv][c])) piv = r;
      if (std::fabs(m[piv][c]) < 1e-9) return out;
      for (int j = 0; j < 4; ++j) std::swap(m[c][j], m[piv][j]);
      for (int r = 0; r < 3; ++r) {
        if (r == c) continue;
        const double f = m[r][c] / m[c][c];
        for (int j = 0; j < 4; ++j) m[r][j] -= f * m[c][j];
      }
    }
    const Line fit{m[0][3] / m[0][0], m[1][3] / m[1][1], m[2][3] / m[2][2]};
    if (!(std::isfinite(fit.a) && std::isfinite(fit.b) && std::isfinite(fit.c))) return out;
    out = fit;
    if (round == 1) break;
    std::vector<double> res;
    for (const Sample& s : samples) res.push_back(std::fabs(s.value - (fit.a + fit.b * s.tl + fit.c * s.ts)));
    const double mad = std::max(1e-6, median(res, 0.0));
    for (std::size_t k = 0; k < samples.size(); ++k) keep[k] = res[k] <= 2.5 * 1.4826 * mad;
  }
  return out;
}

// The reference context of a code: the median segment length and stroke
// count of its sample, rounded (so that the slopes' zero is a typical case).
Reference referenceOf(const std::vector<SegmentRef>& segs) {
  std::vector<double> lengths, counts;
  for (const SegmentRef& r : segs) {
    lengths.push_back(geometry::length(r.segment->points));
    if (r.characterStrokes > 0) counts.push_back(double(r.characterStrokes));
  }
  Reference ref;
  ref.length = std::max(1.0, std::round(median(lengths, 100.0)));
  ref.strokes = std::max(1.0, std::round(median(counts, 10.0)));
  return ref;
}

std::vector<Knot> measure(const std::vector<SegmentRef>& segs, const std::vector<double>& bounds, const Reference& ref,
                          bool slopes) {
  const std::size_t n = bounds.size() - 1;
  std::vector<std::vector<Sample>> across(n), dev(n);
  std::vector<Sample> head, tail;
  for (const SegmentRef& sref : segs) {
    const Polyline& line = sref.segment->points;
    const Outline* outline = sref.outline;
    if (line.size() < 2) continue;
    const double len = geometry::length(line);
    if (len < 1.0) continue;
    const double tl = logTerm(len, ref.length), ts = logTerm(double(sref.characterStrokes), ref.strokes);
    for (std::size_t i = 0; i < n; ++i) {
      double deviation = 0.0;
      const auto at = [&](double b) { return brush::anchoredPercent(b, ref.anchoredEnds, ref.length, len); };
      const double w = halfWidthAt(line, len, 0.005 * (at(bounds[i]) + at(bounds[i + 1])), *outline, &deviation);
      if (!std::isfinite(w)) continue;
      across[i].push_back({w, tl, ts});
      dev[i].push_back({deviation, tl, ts});
    }
    const Point p0 = line.front(), p1 = line.back();
    if (geometry::windingNumber(p0, *outline) != 0) {
      const double e = rayHit(p0, -brush::travelDirection(line, 0.0, len), *outline);
      if (e < kMaxReach) head.push_back({e, tl, ts});
    }
    if (geometry::windingNumber(p1, *outline) != 0) {
      const double e = rayHit(p1, brush::travelDirection(line, len, len), *outline);
      if (e < kMaxReach) tail.push_back({e, tl, ts});
    }
  }
  // Slopes need enough samples to mean something: below this a knot keeps
  // the plain median (as every knot does with slopes off).
  const std::size_t minCount = slopes ? 80 : std::numeric_limits<std::size_t>::max();
  const auto clampSlope = [](double v) { return std::clamp(v, -8.0, 8.0); };
  std::vector<Knot> knots(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Line w = robustLine(across[i], 6.0, minCount), d = robustLine(dev[i], 0.0, minCount);
    knots[i].across = std::clamp(w.a, 0.5, 60.0);
    knots[i].acrossL = clampSlope(w.b), knots[i].acrossS = clampSlope(w.c);
    knots[i].deviation = std::clamp(d.a, -30.0, 30.0);
    knots[i].deviationL = clampSlope(d.b), knots[i].deviationS = clampSlope(d.c);
    knots[i].along = knots[i].across;
    knots[i].alongL = knots[i].acrossL, knots[i].alongS = knots[i].acrossS;
  }
  const Line h = robustLine(head, knots.front().across, minCount), t = robustLine(tail, knots.back().across, minCount);
  knots.front().along = std::clamp(h.a, 0.5, 60.0);
  knots.front().alongL = clampSlope(h.b), knots.front().alongS = clampSlope(h.c);
  knots.back().along = std::clamp(t.a, 0.5, 60.0);
  knots.back().alongL = clampSlope(t.b), knots.back().alongS = clampSlope(t.c);
  return knots;
}

// Least squares of y on the columns of x (x[k][0] = 1) over the rows whose
// y lies within 2.5 robust standard deviations (1.4826 MAD) of the median
// of y: the ray casts near a stroke's tip or hook that run along the
// outline are dropped before they can tilt the fit. Empty when fewer than
// minCount rows remain or the system is singular; `means` gets the column
// means of the rows used.
std::vector<double> robustFit(const std::vector<std::vector<double>>& x, const std::vector<double>& y,
                              std::size_t minCount, std::vector<double>* means = nullptr) {
  if (x.size() < minCount || x.empty()) return {};
  const std::size_t d = x[0].size();
  const double m = median(y, 0.0);
  std::vector<double> spread;
  for (double v : y) spread.push_back(std::fabs(v - m));
  const double limit = 2.5 * 1.4826 * median(spread, 0.0) + 1e-6;
  std::vector<std::vector<double>> a(d, std::vector<double>(d + 1, 0.0));
  std::vector<double> mu(d, 0.0);
  std::size_t used = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    if (std::fabs(y[k] - m) > limit) continue;
    ++used;
    for (std::size_t i = 0; i < d; ++i) {
      mu[i] += x[k][i];
      for (std::size_t j = 0; j < d; ++j) a[i][j] += x[k][i] * x[k][j];
      a[i][d] += x[k][i] * y[k];
    }
  }
  if (used < minCount) return {};
  // A term that is constant over the rows (no touches in this code, every
  // segment level) says nothing: its slope is 0 and the intercept keeps it.
  for (std::size_t i = 1; i < d; ++i) {
    const double m1 = mu[i] / double(used), var = a[i][i] / double(used) - m1 * m1;
    if (var > 1e-10) continue;
    for (std::size_t j = 0; j < d; ++j) a[i][j] = a[j][i] = 0.0;
    a[i][i] = 1.0, a[i][d] = 0.0;
  }
  // Gauss-Jordan with partial pivoting.
  for (std::size_t c = 0; c < d; ++c) {
    std::size_t piv = c;
    for (std::size_t r = c + 1; r < d; ++r)
      if (std::fabs(a[r][c]) > std::fabs(a[piv][c])) piv = r;
    if (std::fabs(a[piv][c]) < 1e-9) return {};
    std::swap(a[c], a[piv]);
    for (std::size_t r = 0; r < d; ++r) {
      if (r == c) continue;
      const double f = a[r][c] / a[c][c];
      for (std::size_t j = c; j <= d; ++j) a[r][j] -= f * a[c][j];
    }
  }
  std::vector<double> coef(d);
  for (std::size_t i = 0; i < d; ++i) {
    coef[i] = a[i][d] / a[i][i];
    if (!std::isfinite(coef[i])) return {};
  }
  if (means) {
    for (double& v : mu) v /= double(used);
    *means = mu;
  }
  return coef;
}

// Step 3: the knot context slopes. At each knot of each segment, the
// residual of the measured half-width and offset (rays to the outline, as
// step 1) against the fitted profile in its context is regressed on the
// knot's context terms (brush::contextTerms) and the log length term. The
// slopes go into the knot and their mean effect over the sample comes off
// its value, so that the profile keeps the level the descent found and only
// its spread follows the context (docs/rendering.md, "Knot context").
void fitContextSlopes(const std::vector<SegmentRef>& segs, const brush::StrokeProfile& profile,
                      std::vector<Knot>& knots, Reference& ref, std::size_t minCount) {
  const std::size_t n = knots.size(), terms = brush::kContextTerms;
  std::vector<std::vector<std::vector<double>>> xs(n);
  std::vector<std::vector<double>> across(n), dev(n);
  // Each segment's knot contexts, measured once.
  std::vector<std::vector<brush::KnotContext>> contexts(segs.size());
  for (std::size_t k = 0; k < segs.size(); ++k)
    if (segs[k].stroke && segs[k].segment->points.size() >= 2)
      contexts[k] = contextsOf(*segs[k].stroke, *segs[k].segment, profile);
  // The references are the sample's median room and touch gap (whole px),
  // so that the terms are about zero on a typical knot and taking the
  // slopes' mean effect off a value moves it little.
  std::vector<double> rooms, gaps;
  for (const std::vector<brush::KnotContext>& cs : contexts)
    for (const brush::KnotContext& c : cs) {
      rooms.push_back(c.roomRight), rooms.push_back(c.roomLeft);
      if (c.touched) gaps.push_back(c.touchGap);
    }
  ref.room = std::max(1.0, std::round(median(rooms, 24.0)));
  ref.touchGap = std::max(1.0, std::round(median(gaps, 10.0)));
  brush::StrokeProfile terms0 = profile;  // the references the terms are measured with
  terms0.roomReference = ref.room, terms0.touchGapReference = ref.touchGap;
  for (std::size_t k = 0; k < segs.size(); ++k) {
    const SegmentRef& r = segs[k];
    const Polyline& line = r.segment->points;
    const double len = geometry::length(line);
    if (line.size() < 2 || len < 5.0 || !r.stroke) continue;
    const std::vector<brush::KnotContext>& ctx = contexts[k];
    // Residuals against the profile as drawn, its current context slopes
    // included, so that a second pass only adds what the first left.
    const brush::StrokeProfile a =
        brush::adapted(profile, len, r.characterStrokes, r.segment->start, r.segment->end, ctx);
    if (a.ranges.size() != n) continue;
    const std::vector<double> u = brush::knotFractions(profile, len);
    for (std::size_t i = 0; i < n; ++i) {
      double deviation = 0.0;
      const double w = halfWidthAt(line, len, u[i], *r.outline, &deviation);
      if (!std::isfinite(w)) continue;
      const std::array<double, brush::kContextTerms> t = brush::contextTerms(ctx[i], terms0);
      std::vector<double> x = {1.0};
      x.insert(x.end(), t.begin(), t.end());
      x.push_back(logTerm(len, profile.lengthReference));
      x.push_back(logTerm(double(r.characterStrokes), profile.strokesReference));
      xs[i].push_back(std::move(x));
      across[i].push_back(w - a.ranges[i].minor);
      dev[i].push_back(deviation - a.ranges[i].deviation);
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    for (int which = 0; which < 2; ++which) {
      std::vector<double> mu;
      const std::vector<double> c = robustFit(xs[i], which ? dev[i] : across[i], minCount, &mu);
      if (c.size() != terms + 3) continue;  // intercept, terms, length, strokes
      // Limits: px per unit of each term (the room's per doubling).
      const auto limit = [](std::size_t j) {
        const auto t = brush::ContextTerm(j);
        return t == brush::ContextTerm::TouchGap ? 2.0 : 8.0;
      };
      Knot& k = knots[i];
      double shift = 0.0;
      for (std::size_t j = 0; j < terms; ++j) {
        const double cj = std::clamp(c[j + 1], -limit(j), limit(j));
        shift += cj * mu[j + 1];
        double& slope = which ? k.byContext[j].deviation : k.byContext[j].minor;
        slope = std::clamp(slope + cj, -limit(j), limit(j));
      }
      const double cl = std::clamp(c[terms + 1], -8.0, 8.0), cs = std::clamp(c[terms + 2], -8.0, 8.0);
      shift += cl * mu[terms + 1];
      shift += cs * mu[terms + 2];
      if (which == 0) {
        k.acrossL = std::clamp(k.acrossL + cl, -8.0, 8.0);
        k.acrossS = std::clamp(k.acrossS + cs, -8.0, 8.0);
        k.across = std::clamp(k.across - shift, 0.3, 60.0);
      } else {
        k.deviationL = std::clamp(k.deviationL + cl, -8.0, 8.0);
        k.deviationS = std::clamp(k.deviationS + cs, -8.0, 8.0);
        k.deviation -= shift;
      }
    }
  }
}

std::vector<std::size_t> strided(std::size_t count, int limit) {
  std::vector<std::size_t> idx;
  if (limit <= 0 || count <= std::size_t(limit)) {
    for (std::size_t i = 0; i < count; ++i) idx.push_back(i);
    return idx;
  }
  // Fixed stride over the whole list (deterministic; spreads the sample over
  // code points, since the input is sorted by code point).
  for (int k = 0; k < limit; ++k) idx.push_back(std::size_t(double(k) * double(count) / double(limit)));
  return idx;
}

// Which strokes and segments carry each code, and each base code's type.
struct CodeIndex {
  std::map<std::string, std::vector<std::size_t>> strokesOf;  // code -> stroke indices
  std::map<std::string, std::vector<SegmentRef>> segsOf;
  std::map<std::string, std::vector<std::size_t>> strokesOfBase;  // base -> any stroke with that type
  std::map<std::string, std::vector<SegmentRef>> segsOfBase;
};

CodeIndex indexCodes(const std::vector<FitStroke>& strokes) {
  CodeIndex byCode;
  for (std::size_t i = 0; i < strokes.size(); ++i) {
    std::set<std::string> seen, seenBase;
    for (const StyledSegment& g : strokes[i].segments) {
      byCode.segsOf[g.style].push_back({&g, &strokes[i].outline, strokes[i].characterStrokes, &strokes[i]});
      byCode.segsOfBase[g.type].push_back({&g, &strokes[i].outline, strokes[i].characterStrokes, &strokes[i]});
      if (seen.insert(g.style).second) byCode.strokesOf[g.style].push_back(i);
      if (seenBase.insert(g.type).second) byCode.strokesOfBase[g.type].push_back(i);
    }
  }
  return byCode;
}

// A fit in progress: the inputs, and per code its knots, their reference
// context, its record and its samples; `out.pack` holds the profiles they
// make (rebuildPack).
struct FitState {
  const std::vector<FitStroke>& strokes;
  const brush::ProfileSet& templatePack;
  const FitOptions& options;
  FitResult& out;
  std::set<std::string> codes;  // FitOptions::codes, the base codes and every code in the input
  std::map<std::string, std::vector<Knot>> knots;
  std::map<std::string, Reference> refs;
  std::map<std::string, CodeFit> fits;
  std::map<std::string, std::vector<std::size_t>> sampleOf;       // step 2's sample: stroke indices
  std::map<std::string, std::vector<SegmentRef>> segmentSampleOf;  // step 3's sample: all the code's segments
};

// Step 1 for every code with enough strokes (FitOptions::minStrokes); the
// others are marked to take their base code's profile or the template's.
void measureCodes(FitState& st, CodeIndex& byCode) {
  const FitOptions& options = st.options;
  for (const std::string& code : st.codes) {
    CodeFit f;
    f.code = code;
    const bool isBase = code.size() == 2;
    auto segs = byCode.segsOf[code];
    auto strk = byCode.strokesOf[code];
    f.segments = int(segs.size());
    if (isBase && int(strk.size()) < options.minStrokes) {
      // A base code is the default of segments the rules left unstyled; with
      // too few of those, all segments of the type stand in.
      segs = byCode.segsOfBase[code];
      strk = byCode.strokesOfBase[code];
    }
    if (int(strk.size()) >= options.minStrokes) {
      std::vector<SegmentRef> sample;
      // Slopes need a wider sample than the medians did (three unknowns).
      for (std::size_t k : strided(segs.size(), (options.slopes ? 12 : 4) * options.maxStrokes))
        sample.push_back(segs[k]);
      st.refs[code] = options.slopes ? referenceOf(sample) : Reference{};
      st.refs[code].anchoredEnds = options.anchoredEnds;
      st.knots[code] = measure(sample, options.bounds, st.refs[code], options.slopes);
      st.segmentSampleOf[code] = segs;  // step 3 regresses residuals: cheap enough for all
      for (std::size_t k : strided(strk.size(), options.maxStrokes)) st.sampleOf[code].push_back(strk[k]);
      f.source = ProfileSource::Fitted;
    } else if (!isBase) {
      f.source = ProfileSource::Base;
    } else {
      f.source = ProfileSource::Template;
    }
    st.fits[code] = f;
  }
}

// Rebuilds the pack from the knots: fitted codes' profiles first, then the
// others copied from their base code's fitted profile or from the template
// pack (their source corrected where that is what they got, None when
// neither has one).
void rebuildPack(FitState& st) {
  FitResult& out = st.out;
  out.pack.profiles.clear();
  for (const std::string& code : st.codes) {
    const CodeFit& f = st.fits[code];
    if (f.source == ProfileSource::Fitted) {
      out.pack.profiles[code] = toProfile(code, st.knots[code], st.options.bounds, st.refs[code]);
    }
  }
  for (const std::string& code : st.codes) {
    CodeFit& f = st.fits[code];
    if (f.source == ProfileSource::Fitted) continue;
    const std::string base(brush::baseCode(code));
    const brush::StrokeProfile* src = nullptr;
    if (f.source == ProfileSource::Base && out.pack.profiles.count(base)) src = &out.pack.profiles[base];
    if (!src) src = st.templatePack.find(code) ? st.templatePack.find(code) : st.templatePack.find(base);
    if (!src) {
      f.source = ProfileSource::None;
      continue;
    }
    brush::StrokeProfile p = *src;
    p.code = code;
    out.pack.profiles[code] = p;
    if (f.source == ProfileSource::Base && !out.pack.profiles.count(base)) f.source = ProfileSource::Template;
  }
}

// Step 3 for every fitted code (when FitOptions::contextSlopes).
void contextStep(FitState& st) {
  if (!st.options.contextSlopes) return;
  for (const std::string& code : st.codes) {
    if (st.fits[code].source != ProfileSource::Fitted) continue;
    fitContextSlopes(st.segmentSampleOf[code], st.out.pack.profiles[code], st.knots[code], st.refs[code], 80);
    st.out.pack.profiles[code] = toProfile(code, st.knots[code], st.options.bounds, st.refs[code]);
  }
}

// One parameter of step 2's descent.
struct Move {
  std::size_t knot;
  // field % 4: 0 across, 1 deviation, 2 along, 3 angle; field / 4: the
  // knot itself, joinedStart, joinedEnd.
  int field;
};

// The parameters of one pass over n knots, in the order they are tried.
// joinedEnds[1] and [2]: the sample's segments with a joined start and a
// joined end (indexed like Move::field / 4).
std::vector<Move> descentMoves(std::size_t n, const std::array<int, 3>& joinedEnds, const FitOptions& options) {
  std::vector<Move> moves;
  for (std::size_t i = 0; i < n; ++i) moves.push_back({i, 0});
  for (std::size_t i = 0; i < n; ++i) moves.push_back({i, 1});
  for (std::size_t i : {std::size_t(0), std::size_t(1), n - 2, n - 1}) moves.push_back({i, 2});
  // Orientation at every knot (only the end knots: TEST 0.8842 ->
  // 0.8852 with all, docs/rendering.md).
  for (std::size_t i = 0; i < n; ++i) moves.push_back({i, 3});
  // Join deltas on the knots at a joined end (joinKnots of them), where
  // the sample has enough such ends to judge them.
  for (int group = 1; group <= 2; ++group) {
    if (joinedEnds[std::size_t(group)] < options.minStrokes) continue;
    const bool atStart = group == 1;
    for (std::size_t j = 0; j < std::size_t(options.joinKnots) && j < n; ++j)
      for (int field = 0; field < 4; ++field) moves.push_back({atStart ? j : n - 1 - j, 4 * group + field});
  }
  return moves;
}

// One step of parameter m of knot q in direction sign (+1 or -1), h the
// pass's step scale (1, 1/2, 1/4, ...): radii by 20 % (across) and 30 %
// (along), deviation by 1.5 px, angle by 20 degrees, each times h; join
// deltas by the same amounts (radii relative to the knot's), clamped.
void stepMove(Knot& q, const Move& m, int sign, double h) {
  if (m.field < 4) {
    switch (m.field) {
      case 0: q.across = std::clamp(q.across * (1.0 + sign * 0.2 * h), 0.3, 60.0); break;
      case 1: q.deviation += sign * 1.5 * h; break;
      case 2: q.along = std::clamp(q.along * (1.0 + sign * 0.3 * h), 0.3, 60.0); break;
      default: q.angle += sign * 20.0 * h; break;
    }
    return;
  }
  brush::ProfileRange::Slopes& jd = m.field / 4 == 1 ? q.joinedStart : q.joinedEnd;
  switch (m.field % 4) {
    case 0: jd.minor = std::clamp(jd.minor + sign * 0.2 * h * q.across, -60.0, 60.0); break;
    case 1: jd.deviation = std::clamp(jd.deviation + sign * 1.5 * h, -60.0, 60.0); break;
    case 2: jd.major = std::clamp(jd.major + sign * 0.3 * h * q.along, -60.0, 60.0); break;
    default: jd.angle = std::clamp(jd.angle + sign * 20.0 * h, -180.0, 180.0); break;
  }
}

// Step 2 for one code in round `round` (seed 000 §4.1: the parameters
// "specify the stroke shape"; here IoU judges the shape): coordinate
// descent on its knots, the other codes' profiles held. Sets the code's
// profile in the pack and its CodeFit's strokes, fittedIou and, in round
// 0, measuredIou. Does nothing for codes that are not fitted.
void refineCode(FitState& st, const std::string& code, int round) {
  CodeFit& f = st.fits[code];
  if (f.source != ProfileSource::Fitted) return;
  const FitOptions& options = st.options;
  brush::ProfileSet& pack = st.out.pack;
  std::vector<Prepared> set;
  for (std::size_t i : st.sampleOf[code])
    set.push_back(prepare(st.strokes[i], options.fitScale, pack, options.characterObjective));
  f.strokes = int(set.size());
  std::vector<Knot>& k = st.knots[code];
  const Reference& ref = st.refs[code];
  // Segments of this code in the set with a joined start and end.
  std::array<int, 3> ends = {0, 0, 0};  // indexed like Move::field / 4
  for (const Prepared& p : set)
    for (const StyledSegment& g : p.stroke->segments)
      if (g.style == code) ends[1] += g.start.joined, ends[2] += g.end.joined;
  const auto eval = [&]() {
    pack.profiles[code] = toProfile(code, k, options.bounds, ref);
    return objective(set, pack);
  };
  double best = eval();
  if (round == 0) f.measuredIou = best;
  for (int pass = 0; pass < options.passes; ++pass) {
    const double h = std::ldexp(1.0, -pass);
    for (const Move& m : descentMoves(k.size(), ends, options)) {
      for (int sign : {+1, -1}) {
        Knot saved = k[m.knot];
        stepMove(k[m.knot], m, sign, h);
        double v = eval();
        if (!(v > best + 1e-6)) {
          k[m.knot] = saved;
          continue;
        }
        // Improving: keep stepping the same way while it pays (join deltas
        // start at 0 and a corner's shoulder can be 15 px out; one step
        // per pass capped them at 2.6 px).
        best = v;
        for (int more = 0; more < options.maxRepeats; ++more) {
          saved = k[m.knot];
          stepMove(k[m.knot], m, sign, h);
          v = eval();
          if (!(v > best + 1e-6)) {
            k[m.knot] = saved;
            break;
          }
          best = v;
        }
        break;  // the next parameter
      }
    }
  }
  pack.profiles[code] = toProfile(code, k, options.bounds, ref);
  f.fittedIou = best;
}

}  // namespace

const char* sourceName(ProfileSource source) {
  switch (source) {
    case ProfileSource::Fitted: return "fitted";
    case ProfileSource::Base: return "base";
    case ProfileSource::Template: return "template";
    case ProfileSource::None: break;
  }
  return "none";
}

// The steps are those of fit.h; each is a function above.
FitResult fitProfiles(const std::vector<FitStroke>& strokes, const brush::ProfileSet& templatePack,
                      const std::string& name, const FitOptions& options) {
  FitResult out;
  out.pack.name = name;
  out.pack.description = "Kai reference pack fitted by bifa fit-profiles from TRAIN reference outlines";
  out.pack.brush = templatePack.brush;

  CodeIndex byCode = indexCodes(strokes);
  FitState st{strokes, templatePack, options, out, {}, {}, {}, {}, {}, {}};
  for (std::string_view c : brush::kBaseCodes) st.codes.insert(std::string(c));
  for (const std::string& c : options.codes.codes()) st.codes.insert(c);
  for (const auto& [c, v] : byCode.strokesOf) st.codes.insert(c);

  measureCodes(st, byCode);
  rebuildPack(st);
  for (int round = 0; round < options.rounds + options.contextRounds; ++round) {
    if (round == options.rounds) contextStep(st);
    for (const std::string& code : st.codes) refineCode(st, code, round);
  }
  if (options.contextRounds == 0) contextStep(st);
  rebuildPack(st);

  for (auto& [code, f] : st.fits) out.codes.push_back(f);
  for (const auto& [code, p] : out.pack.profiles) {
    Diagnostics d = brush::validate(p, "/profiles/" + code);
    out.diagnostics.insert(out.diagnostics.end(), d.begin(), d.end());
  }
  return out;
}

}  // namespace bifa::pipeline
