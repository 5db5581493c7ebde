#include "bifa/pipeline/fidelity.h"

#include "bifa/brush/stroke.h"
#include "bifa/geometry/transform.h"

#include <algorithm>

namespace bifa::pipeline {
namespace {

std::vector<geometry::Polyline> scaled(const Outline& outline, double k) {
  std::vector<geometry::Polyline> out = outline;
  for (geometry::Polyline& p : out)
    for (geometry::Point& q : p) q *= k;
  return out;
}

}  // namespace

geometry::GreyImage outlineRaster(const std::vector<Outline>& outlines, int size) {
  geometry::GreyImage image(std::max(0, size), std::max(0, size));
  std::vector<geometry::Polyline> all;
  for (const Outline& o : outlines) {
    std::vector<geometry::Polyline> s = scaled(o, size / 400.0);
    all.insert(all.end(), s.begin(), s.end());
  }
  // The same fill as the renderer's RasterCanvas, so both masks share one
  // pixel convention and one AA (issue 4: "on the same raster").
  brush::fillNonZero(image, all);
  return image;
}

namespace {

template <typename Render>
CharacterScore score(const StyledCharacter& styled, const std::vector<Outline>& outlines, int size, bool perStroke,
                     const Render& render) {
  CharacterScore out;
  Rendered r = render(styled);
  out.rendered = std::move(r.image);
  out.reference = outlineRaster(outlines, size);
  if (out.rendered.width != out.reference.width) return out;
  out.iou = geometry::iou(out.rendered, out.reference);
  if (!perStroke) return out;
  out.strokeIou.assign(outlines.size(), 0.0);
  for (std::size_t i = 0; i < outlines.size(); ++i) {
    StyledCharacter one;
    one.trajectories = styled.trajectories;  // the press law counts the whole character
    for (const StyledSegment& s : styled.segments)
      if (s.stroke == int(i)) one.segments.push_back(s);
    const geometry::GreyImage mine = render(one).image;
    out.strokeIou[i] = geometry::iou(mine, outlineRaster({outlines[i]}, size));
  }
  return out;
}

}  // namespace

CharacterScore scoreCharacter(const StyledCharacter& styled, const brush::ProfileSet& profiles,
                              const std::vector<Outline>& outlines, int size, bool perStroke) {
  return score(styled, outlines, size, perStroke,
               [&](const StyledCharacter& c) { return renderStyled(c, profiles, size, false); });
}

CharacterScore scoreCharacter(const StyledCharacter& styled, const Style& style, const std::vector<Outline>& outlines,
                              int size, bool perStroke) {
  return score(styled, outlines, size, perStroke,
               [&](const StyledCharacter& c) { return renderStyled(c, style, size, false); });
}

Summary summarize(std::vector<double> values) {
  Summary s;
  s.count = values.size();
  if (values.empty()) return s;
  std::sort(values.begin(), values.end());
  double sum = 0;
  for (double v : values) sum += v;
  s.mean = sum / double(values.size());
  const std::size_t n = values.size();
  s.median = n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
  s.min = values.front();
  return s;
}

void FidelityTally::add(const CharacterScore& score, const std::vector<std::string>& strokeTypes) {
  characterIou.push_back(score.iou);
  for (std::size_t i = 0; i < score.strokeIou.size(); ++i)
    strokeIouByType[i < strokeTypes.size() ? strokeTypes[i] : "?"].push_back(score.strokeIou[i]);
}

std::vector<std::pair<std::string, Summary>> FidelityTally::perType() const {
  std::vector<std::pair<std::string, Summary>> rows;
  for (const auto& [type, values] : strokeIouByType) rows.push_back({type, summarize(values)});
  std::sort(rows.begin(), rows.end(), [](const auto& l, const auto& r) {
    return l.second.count != r.second.count ? l.second.count > r.second.count : l.first < r.first;
  });
  return rows;
}

std::vector<std::size_t> FidelityTally::worst(int n) const {
  std::vector<std::pair<double, std::size_t>> ranked;
  for (std::size_t i = 0; i < characterIou.size(); ++i) ranked.push_back({characterIou[i], i});
  std::sort(ranked.begin(), ranked.end());
  std::vector<std::size_t> out;
  for (std::size_t k = 0; k < ranked.size() && int(k) < n; ++k) out.push_back(ranked[k].second);
  return out;
}

}  // namespace bifa::pipeline
