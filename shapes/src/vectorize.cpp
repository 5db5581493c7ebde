#include "bifa/shapes/vectorize.h"

#include "shapes_common_p.h"

#include "bifa/geometry/path.h"

#include <glm/geometric.hpp>
#include <potracelib.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <memory>
#include <string>

namespace bifa::shapes {
namespace {

using detail::makeDiagnostic;

// A binary mask, 1 = ink, row-major like GreyImage.
struct Mask {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> bits;
  std::uint8_t at(int x, int y) const { return bits[std::size_t(y) * width + x]; }
};

// Removes the connected components of `value` smaller than minArea. Ink is
// 8-connected and paper 4-connected, the usual dual pair, so that a
// diagonal chain of ink pixels is one stroke and never cuts the paper
// around it in two. Paper components that touch the border are the
// background, never a hole, and are kept. Returns how many were removed.
int removeSmallComponents(Mask& mask, std::uint8_t value, int minArea) {
  const int w = mask.width, h = mask.height;
  std::vector<std::uint8_t> seen(mask.bits.size(), 0);
  std::vector<int> stack, component;
  const bool eight = value == 1;
  int removed = 0;
  for (int start = 0; start < w * h; ++start) {
    if (seen[start] || mask.bits[start] != value) continue;
    component.clear();
    stack.assign(1, start);
    seen[start] = 1;
    bool touchesBorder = false;
    while (!stack.empty()) {
      const int i = stack.back();
      stack.pop_back();
      component.push_back(i);
      const int x = i % w, y = i / w;
      if (x == 0 || y == 0 || x == w - 1 || y == h - 1) touchesBorder = true;
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          if ((dx == 0 && dy == 0) || (!eight && dx != 0 && dy != 0)) continue;
          const int nx = x + dx, ny = y + dy;
          if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
          const int j = ny * w + nx;
          if (seen[j] || mask.bits[j] != value) continue;
          seen[j] = 1;
          stack.push_back(j);
        }
      }
    }
    if (int(component.size()) >= minArea) continue;
    if (value == 0 && touchesBorder) continue;  // the background, not a hole
    for (int i : component) mask.bits[i] = std::uint8_t(1 - value);
    ++removed;
  }
  return removed;
}

struct BitmapDeleter {
  void operator()(potrace_state_t* state) const { potrace_state_free(state); }
};
struct ParamDeleter {
  void operator()(potrace_param_t* param) const { potrace_param_free(param); }
};

// potrace's curve as a closed polygon in the image frame. potrace numbers
// its scanlines from y = 0 and we hand it image row n as scanline n, so its
// coordinates are already the image's (y down); only the orientation it
// reports is mirrored, and orient() below sets that from the area.
geometry::Polyline flattenCurve(const potrace_curve_t& curve, double flatness) {
  geometry::Contour contour;
  if (curve.n <= 0) return {};
  const potrace_dpoint_t last = curve.c[curve.n - 1][2];
  contour.start = {last.x, last.y};
  contour.closed = true;
  for (int i = 0; i < curve.n; ++i) {
    const auto& c = curve.c[i];
    if (curve.tag[i] == POTRACE_CORNER) {
      contour.segments.push_back({geometry::SegmentKind::Line, {}, {}, {c[1].x, c[1].y}});
      contour.segments.push_back({geometry::SegmentKind::Line, {}, {}, {c[2].x, c[2].y}});
    } else {
      contour.segments.push_back(
          {geometry::SegmentKind::Cubic, {c[0].x, c[0].y}, {c[1].x, c[1].y}, {c[2].x, c[2].y}});
    }
  }
  std::vector<geometry::Polyline> polys = geometry::flatten({contour}, flatness);
  if (polys.empty()) return {};
  geometry::Polyline poly = geometry::dedupe(polys.front(), 1e-9);
  if (poly.size() > 1 && glm::length(poly.front() - poly.back()) < 1e-9) poly.pop_back();
  return poly;
}

void orient(geometry::Polyline& contour, bool clockwise) {
  if ((signedArea(contour) > 0) != clockwise) std::reverse(contour.begin(), contour.end());
}

// Walks potrace's tree (seed 001 §4.3: outer clockwise, holes
// anticlockwise). A '+' path is an outer contour; its children are its
// holes, and their children are islands inside the holes, new outers.
void collect(const potrace_path_t* path, double flatness, std::vector<Shape>& out) {
  for (; path != nullptr; path = path->sibling) {
    if (path->sign != '+') continue;
    Shape shape;
    shape.outer = flattenCurve(path->curve, flatness);
    orient(shape.outer, true);
    for (const potrace_path_t* hole = path->childlist; hole != nullptr; hole = hole->sibling) {
      geometry::Polyline h = flattenCurve(hole->curve, flatness);
      if (h.size() >= 3) {
        orient(h, false);
        shape.holes.push_back(std::move(h));
      }
      collect(hole->childlist, flatness, out);
    }
    if (shape.outer.size() >= 3) out.push_back(std::move(shape));
  }
}

}  // namespace

double signedArea(const geometry::Polyline& contour) {
  double a = 0.0;
  const std::size_t n = contour.size();
  for (std::size_t i = 0; i < n; ++i) {
    const geometry::Point& p = contour[i];
    const geometry::Point& q = contour[(i + 1) % n];
    a += p.x * q.y - q.x * p.y;
  }
  return 0.5 * a;
}

int otsuLevel(const geometry::GreyImage& image) {
  std::array<double, 256> histogram{};
  for (std::uint8_t v : image.pixels) histogram[v] += 1.0;
  const double total = double(image.pixels.size());
  double sumAll = 0.0;
  for (int v = 0; v < 256; ++v) sumAll += v * histogram[v];
  // Otsu (1979): maximise w0 w1 (mu0 - mu1)^2 over the split {< level}, {>= level}.
  double w0 = 0.0, sum0 = 0.0, best = -1.0;
  int level = 128;
  for (int t = 1; t < 256; ++t) {
    w0 += histogram[t - 1];
    sum0 += (t - 1) * histogram[t - 1];
    const double w1 = total - w0;
    if (w0 <= 0.0 || w1 <= 0.0) continue;
    const double mu0 = sum0 / w0, mu1 = (sumAll - sum0) / w1;
    const double between = w0 * w1 * (mu0 - mu1) * (mu0 - mu1);
    if (between > best) {
      best = between;
      level = t;
    }
  }
  if (best <= 0.0) return 128;  // one grey value: no split to choose
  // Every level from `level` up to the next populated bin gives the same
  // split; take the middle of that empty run, so that a clean black-on-white
  // image splits at mid-grey rather than just above the paper.
  int hi = level;
  while (hi < 255 && histogram[hi] == 0.0) ++hi;
  return std::clamp((level + hi) / 2, 1, 255);
}

Vectorization vectorize(const geometry::GreyImage& image, const VectorizeOptions& options) {
  Vectorization result;
  if (options.level != -1 && (options.level < 1 || options.level > 255)) {
    result.diagnostics.push_back(makeDiagnostic(Severity::Error, "vectorize.bad-option",
                                                "level must be -1 (Otsu) or 1..255, not " +
                                                    std::to_string(options.level)));
  }
  if (options.minSpeckArea < 0 || !(options.flatness > 0.0) || !(options.alphaMax >= 0.0) ||
      !(options.optTolerance >= 0.0)) {
    result.diagnostics.push_back(makeDiagnostic(
        Severity::Error, "vectorize.bad-option",
        "minSpeckArea, alphaMax and optTolerance must be >= 0 and flatness > 0"));
  }
  if (image.width <= 0 || image.height <= 0 ||
      image.pixels.size() != std::size_t(std::max(image.width, 0)) * std::size_t(std::max(image.height, 0))) {
    result.diagnostics.push_back(makeDiagnostic(Severity::Error, "vectorize.empty-image",
                                                "the image has no pixels (or its size and pixels disagree)"));
  }
  if (image.width > kMaxTraceSide || image.height > kMaxTraceSide ||
      std::int64_t(image.width) * image.height > kMaxTracePixels) {
    result.diagnostics.push_back(makeDiagnostic(
        Severity::Error, "vectorize.too-large",
        "the image is " + std::to_string(image.width) + "x" + std::to_string(image.height) +
            " px; the tracer takes at most " + std::to_string(kMaxTraceSide) + " px a side and " +
            std::to_string(kMaxTracePixels) + " px in all (cut a page into characters first)"));
  }
  if (hasErrors(result.diagnostics)) return result;

  result.level = options.level == -1 ? otsuLevel(image) : options.level;
  Mask mask{image.width, image.height, std::vector<std::uint8_t>(image.pixels.size(), 0)};
  for (std::size_t i = 0; i < image.pixels.size(); ++i) mask.bits[i] = image.pixels[i] >= result.level ? 1 : 0;
  if (options.minSpeckArea > 1) {
    result.specksRemoved = removeSmallComponents(mask, 1, options.minSpeckArea) +
                           removeSmallComponents(mask, 0, options.minSpeckArea);
  }
  if (result.specksRemoved > 0) {
    result.diagnostics.push_back(makeDiagnostic(
        Severity::Info, "vectorize.specks-removed",
        std::to_string(result.specksRemoved) + " ink specks or holes under " +
            std::to_string(options.minSpeckArea) + " px were removed"));
  }
  const auto inkCount = std::count(mask.bits.begin(), mask.bits.end(), std::uint8_t(1));
  if (inkCount == 0) {
    result.diagnostics.push_back(makeDiagnostic(Severity::Warning, "vectorize.no-ink",
                                                "no ink at level " + std::to_string(result.level) +
                                                    " after speck removal: no shapes"));
    return result;
  }
  if (std::size_t(inkCount) == mask.bits.size()) {
    result.diagnostics.push_back(makeDiagnostic(Severity::Warning, "vectorize.all-ink",
                                                "every pixel is ink: the one shape is the image frame "
                                                "(an inverted scan?)"));
  }

  // potrace's bitmap: words of bits, the leftmost pixel in the most
  // significant bit (potracelib.h).
  constexpr int kBits = int(sizeof(potrace_word) * 8);
  const int dy = (image.width + kBits - 1) / kBits;
  std::vector<potrace_word> words(std::size_t(dy) * image.height, 0);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      if (mask.at(x, y)) {
        words[std::size_t(y) * dy + x / kBits] |= potrace_word(1) << (kBits - 1 - x % kBits);
      }
    }
  }
  potrace_bitmap_t bitmap{image.width, image.height, dy, words.data()};
  std::unique_ptr<potrace_param_t, ParamDeleter> param(potrace_param_default());
  if (!param) {
    result.diagnostics.push_back(
        makeDiagnostic(Severity::Error, "vectorize.potrace-failed", "potrace could not allocate its parameters"));
    return result;
  }
  param->turdsize = 0;  // specks are already removed above, with a count
  param->turnpolicy = POTRACE_TURNPOLICY_MINORITY;
  param->alphamax = options.alphaMax;
  param->opticurve = options.optimizeCurve ? 1 : 0;
  param->opttolerance = options.optTolerance;
  std::unique_ptr<potrace_state_t, BitmapDeleter> state(potrace_trace(param.get(), &bitmap));
  if (!state || state->status != POTRACE_STATUS_OK) {
    result.diagnostics.push_back(
        makeDiagnostic(Severity::Error, "vectorize.potrace-failed", "potrace could not trace the bitmap"));
    return result;
  }
  collect(state->plist, options.flatness, result.shapes);
  std::stable_sort(result.shapes.begin(), result.shapes.end(), [](const Shape& a, const Shape& b) {
    const geometry::Box ba = geometry::bounds(a.outer), bb = geometry::bounds(b.outer);
    if (ba.min.y != bb.min.y) return ba.min.y < bb.min.y;
    return ba.min.x < bb.min.x;
  });
  return result;
}

}  // namespace bifa::shapes
