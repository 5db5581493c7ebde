#include "bifa/brush/render.h"

#include "bifa/brush/context.h"

#include <algorithm>
#include <cmath>

namespace bifa::brush {
namespace {

std::string strokePath(int i) { return "strokes[" + std::to_string(i) + "]"; }

void prefix(Diagnostics& ds, std::size_t from, const std::string& path) {
  for (std::size_t k = from; k < ds.size(); ++k)
    ds[k].where.path = ds[k].where.path.empty() ? path : path + ds[k].where.path;
}

const StrokeProfile* profileFor(const StrokeMeta& meta, const ProfileSet& pack, Diagnostics& ds) {
  // Segments with no style use the base-code default (seed 000 §4.3: phase 1
  // assigns the base code, phase 2 the style letter).
  return pack.resolve(meta.style.empty() ? meta.type : meta.style, ds);
}

// The profile a stroke is drawn with: its style's profile (fallbacks as
// above), adapted to the stroke's length and the character's stroke count
// when it has context slopes (into `scratch`; plain profiles are not copied,
// this runs once per stroke). nullptr when the style is unknown.
const StrokeProfile* strokeProfile(const CharacterInput& character, std::size_t stroke, const ProfileSet& pack,
                                   StrokeProfile& scratch, Diagnostics& diagnostics) {
  const StrokeInput& s = character.strokes[stroke];
  const StrokeProfile* p = profileFor(s.meta, pack, diagnostics);
  if (!p || !p->adaptive()) return p;
  const int n = character.trajectories > 0 ? character.trajectories : int(character.strokes.size());
  scratch = adapted(*p, geometry::length(s.trajectory), n, s.start, s.end, strokeContext(character, stroke, *p));
  return &scratch;
}

}  // namespace

double joinTurn(const Polyline& before, const Polyline& after, double window) {
  const double lb = geometry::length(before), la = geometry::length(after);
  if (!(lb > 1e-9) || !(la > 1e-9)) return 0.0;
  // Directions over a few px either side of the join (seed 000 §3.2's
  // corner): the resampled trace's last step alone is too noisy.
  const Point d0 = before.back() - geometry::pointAt(before, std::max(0.0, lb - window));
  const Point d1 = geometry::pointAt(after, std::min(la, window)) - after.front();
  const double cross = d0.x * d1.y - d0.y * d1.x, dot = d0.x * d1.x + d0.y * d1.y;
  if (cross == 0.0 && dot == 0.0) return 0.0;
  return std::atan2(cross, dot);
}

geometry::Affine frameToOutput(const RenderOptions& o) {
  const double frame = o.frameSize > 0 ? o.frameSize : 400.0;
  const double k = std::min(o.width, o.height) / frame;
  return geometry::Affine::scale(k, k).then(
      geometry::Affine::translate(0.5 * (o.width - k * frame), 0.5 * (o.height - k * frame)));
}

bool checkOutputSize(int& width, int& height, Diagnostics& diagnostics) {
  if (width <= 0 || height <= 0) {
    Diagnostic d;
    d.code = "brush.bad-size";
    d.message = "output size " + std::to_string(width) + "x" + std::to_string(height) + " must be at least 1x1";
    diagnostics.push_back(d);
    return false;
  }
  if (width > kMaxOutputSize || height > kMaxOutputSize) {
    Diagnostic d;
    d.severity = Severity::Warning;
    d.code = "brush.size-clamped";
    d.message = "output size " + std::to_string(width) + "x" + std::to_string(height) + " clamped to at most " +
                std::to_string(kMaxOutputSize);
    diagnostics.push_back(d);
    width = std::min(width, kMaxOutputSize);
    height = std::min(height, kMaxOutputSize);
  }
  return true;
}

Diagnostics renderCharacter(const CharacterInput& character, const ProfileSet& pack, const RenderOptions& options,
                            StrokeSink& sink) {
  Diagnostics ds;
  RenderOptions o = options;
  CharacterMeta meta = character.meta;
  if (!checkOutputSize(o.width, o.height, ds)) return ds;
  meta.width = o.width;
  meta.height = o.height;
  const geometry::Affine map = frameToOutput(o);
  sink.beginCharacter(meta);
  StrokeProfile scratch;
  for (std::size_t i = 0; i < character.strokes.size(); ++i) {
    const StrokeInput& s = character.strokes[i];
    const std::size_t mark = ds.size();
    StrokeMeta sm = s.meta;
    sm.index = int(i);
    if (const StrokeProfile* p = strokeProfile(character, i, pack, scratch, ds)) {
      std::vector<Polyline> outline = sweepOutline(s.trajectory, *p, pack.brush, map, o.sweep, ds);
      if (!outline.empty()) sink.stroke(sm, outline);
    }
    prefix(ds, mark, strokePath(int(i)));
  }
  sink.endCharacter();
  return ds;
}

RasterCanvas::RasterCanvas(int width, int height, std::uint8_t ink)
    : m_image(std::max(0, width), std::max(0, height)), m_ink(ink) {}

void RasterCanvas::beginCharacter(const CharacterMeta& character) {
  if (character.width != m_image.width || character.height != m_image.height)
    m_image = geometry::GreyImage(character.width, character.height);
  m_pending.clear();
}

void RasterCanvas::stroke(const StrokeMeta&, const std::vector<Polyline>& outline) {
  m_pending.insert(m_pending.end(), outline.begin(), outline.end());
}

void RasterCanvas::endCharacter() {
  fillNonZero(m_image, m_pending, m_ink);
  m_pending.clear();
}

RasterResult renderRaster(const CharacterInput& character, const ProfileSet& pack, const RenderOptions& options) {
  RasterResult r;
  RenderOptions o = options;
  if (!checkOutputSize(o.width, o.height, r.diagnostics)) return r;
  RasterCanvas canvas(o.width, o.height, o.ink);
  Diagnostics ds = renderCharacter(character, pack, o, canvas);
  r.diagnostics.insert(r.diagnostics.end(), ds.begin(), ds.end());
  r.image = canvas.takeImage();
  return r;
}

RasterResult renderRasterReference(const CharacterInput& character, const ProfileSet& pack,
                                   const RenderOptions& options) {
  RasterResult r;
  RenderOptions o = options;
  if (!checkOutputSize(o.width, o.height, r.diagnostics)) return r;
  r.image = geometry::GreyImage(o.width, o.height);
  const geometry::Affine map = frameToOutput(o);
  StrokeProfile scratch;
  for (std::size_t i = 0; i < character.strokes.size(); ++i) {
    const std::size_t mark = r.diagnostics.size();
    if (const StrokeProfile* p = strokeProfile(character, i, pack, scratch, r.diagnostics))
      stampReference(r.image, character.strokes[i].trajectory, *p, pack.brush, map, o.sweep, r.diagnostics, o.ink);
    prefix(r.diagnostics, mark, strokePath(int(i)));
  }
  return r;
}

}  // namespace bifa::brush
