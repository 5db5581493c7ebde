// The data-driven stylizer (seed 001 §2.3 stage B, §3.6, §3.7). See stylize.h.
#include "bifa/shapes/stylize.h"

#include "plane_p.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <set>

namespace bifa::shapes {

using namespace detail;

namespace {

using Key = std::array<float, StylizeLibrary::kKeySize>;

// The prefilter's key: the cheap parts of the similarity (bounds, length,
// the directions of the end segments, counts, flags), compared by a
// weighted L1 distance (keyWeights).
Key keyOf(const ComponentProfile& p) {
  Key k{};
  if (!p.valid) return k;
  k[0] = float(std::atan2(p.bound.width(), p.bound.height()));
  k[1] = float(p.bound.width() * p.bound.height());
  k[2] = float(p.length);
  const double t0 = p.features.front().theta, t1 = p.features.back().theta;
  k[3] = float(std::cos(t0));
  k[4] = float(std::sin(t0));
  k[5] = float(std::cos(t1));
  k[6] = float(std::sin(t1));
  k[7] = float(p.features.size());
  k[8] = float(p.intersects.size());
  k[9] = float(p.otherDots.size());
  k[10] = p.dot ? 1.f : 0.f;
  k[11] = p.hook[0] ? 1.f : 0.f;
  k[12] = p.hook[1] ? 1.f : 0.f;
  k[13] = p.join[0] ? 1.f : 0.f;
  k[14] = p.join[1] ? 1.f : 0.f;
  return k;
}

Key keyWeights(const SimilarityWeights& w) {
  Key k{};
  k[0] = float(w.aspect);
  k[1] = float(w.area);
  k[2] = float(w.length);
  for (int i = 3; i <= 6; ++i) k[std::size_t(i)] = 0.5f;  // |Δcos| + |Δsin| stands in for the θ terms
  k[7] = float(w.unmatchedPoint);
  k[8] = float(w.unmatchedIntersect);
  k[9] = float(w.unmatchedDot);
  k[10] = float(w.dot);
  k[11] = k[12] = float(w.hook);
  k[13] = k[14] = float(w.join);
  return k;
}

// The weighted L1 distance of two keys, four lanes at a time (GCC / Clang
// vector extensions; |x| by clearing the sign bit), the lanes summed in a
// fixed order. The plain loop, a running scalar sum that the compiler may
// not reorder (so not vectorise), gives the same value up to rounding and
// took 1.6 times as long (6.7 against 4.2 ms wall a TRAIN character).
using Lanes = float __attribute__((vector_size(16)));
using LaneBits = std::int32_t __attribute__((vector_size(16)));

Lanes lanesAt(const float* p) {
  Lanes v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

float keyDistance(const Key& q, const float* k, const Key& w) {
  static_assert(StylizeLibrary::kKeySize == 16);
  Lanes sum{0, 0, 0, 0};
  for (std::size_t i = 0; i < 16; i += 4) {
    const Lanes d = lanesAt(&q[i]) - lanesAt(k + i);
    const Lanes a = reinterpret_cast<Lanes>(reinterpret_cast<LaneBits>(d) & LaneBits{0x7fffffff, 0x7fffffff, 0x7fffffff, 0x7fffffff});
    sum += lanesAt(&w[i]) * a;
  }
  return (sum[0] + sum[1]) + (sum[2] + sum[3]);
}

Diagnostic strokeDiagnostic(Severity s, std::string code, std::string message, std::size_t i) {
  Diagnostic d{s, std::move(code), std::move(message), {}};
  d.where.path = "strokes[" + std::to_string(i) + "]";
  return d;
}

// Wound with positive signed area, so that strokes unite under non-zero fill.
Polyline positive(Polyline ring) {
  if (signedArea(ring) < 0) std::reverse(ring.begin(), ring.end());
  return ring;
}

// The library neighbours of an entry: the strokes of its character it intersects.
bool libraryNeighbours(const StylizeLibrary& lib, int e, int f) {
  const LibraryEntry &a = lib.entries[std::size_t(e)], &b = lib.entries[std::size_t(f)];
  if (a.character != b.character) return false;
  return std::any_of(a.profile.intersects.begin(), a.profile.intersects.end(),
                     [&](const Intersection& x) { return x.other == b.stroke; });
}

// §3.6 "Component matching": the linear search. The prefilter ranks every
// usable entry by its key; the seed's similarity ranks the shortlist. All
// curves of the character are searched in one pass over the keys (58,072
// TRAIN strokes: 3.7 MB), and the `keep` nearest keys of each curve are kept
// in a max-heap (ties keep the earlier entry). The plain twin, a vector of
// every key's distance cut by nth_element per curve, took 1.3 times as long
// (22.7 against 17.1 ms wall a TEST character on the loaded build machine:
// the 460 KB vector per curve went to mmap); one pass for all curves instead
// of one per curve made no measurable difference.
std::vector<std::vector<StrokeCandidate>> searchAll(const StylizeLibrary& lib,
                                                    const std::vector<ComponentProfile>& query,
                                                    const StylizeOptions& o) {
  const Key weights = keyWeights(o.weights);
  const std::size_t n = lib.keyEntry.size();
  const std::size_t keep = o.shortlist <= 0 ? n : std::min(n, std::size_t(o.shortlist));
  std::vector<std::size_t> live;
  std::vector<Key> qk;
  for (std::size_t q = 0; q < query.size(); ++q)
    if (query[q].valid) {
      live.push_back(q);
      qk.push_back(keyOf(query[q]));
    }
  using Heap = std::vector<std::pair<float, int>>;
  std::vector<Heap> heaps(live.size());
  for (Heap& h : heaps) h.reserve(keep + 1);
  for (std::size_t c = 0; c < n && keep > 0; ++c) {
    const float* k = &lib.keys[c * StylizeLibrary::kKeySize];
    for (std::size_t j = 0; j < live.size(); ++j) {
      const float d = keyDistance(qk[j], k, weights);
      Heap& heap = heaps[j];
      if (heap.size() < keep) {
        heap.emplace_back(d, lib.keyEntry[c]);
        std::push_heap(heap.begin(), heap.end());
      } else if (d < heap.front().first) {
        std::pop_heap(heap.begin(), heap.end());
        heap.back() = {d, lib.keyEntry[c]};
        std::push_heap(heap.begin(), heap.end());
      }
    }
  }
  std::vector<std::vector<StrokeCandidate>> all(query.size());
  for (std::size_t j = 0; j < live.size(); ++j) {
    std::vector<StrokeCandidate>& out = all[live[j]];
    for (const auto& [d, e] : heaps[j]) {
      const double s = componentDistance(query[live[j]], lib.entries[std::size_t(e)].profile, o.weights).total;
      if (s <= o.maxDistance) out.push_back({e, s, 0});
    }
    std::sort(out.begin(), out.end(), [](const StrokeCandidate& a, const StrokeCandidate& b) {
      return a.distance != b.distance ? a.distance < b.distance : a.entry < b.entry;
    });
    if (out.size() > std::size_t(std::max(o.candidates, 1))) out.resize(std::size_t(std::max(o.candidates, 1)));
  }
  return all;
}

// §3.6 "Component promotion": a candidate gains support from each input
// neighbour (a curve it intersects) that has a candidate which is, in the
// library, a neighbour of this one in the same character.
void promote(const StylizeLibrary& lib, const std::vector<ComponentProfile>& query,
             std::vector<std::vector<StrokeCandidate>>& candidates) {
  for (std::size_t q = 0; q < query.size(); ++q) {
    std::set<int> neighbours;
    for (const Intersection& x : query[q].intersects) neighbours.insert(x.other);
    for (StrokeCandidate& c : candidates[q])
      for (int n : neighbours) {
        const std::vector<StrokeCandidate>& theirs = candidates[std::size_t(n)];
        if (std::any_of(theirs.begin(), theirs.end(),
                        [&](const StrokeCandidate& d) { return libraryNeighbours(lib, c.entry, d.entry); }))
          ++c.support;
      }
  }
}

}  // namespace

LibraryBuild buildLibrary(const std::vector<LibraryCharacter>& characters, const ComponentOptions& options) {
  LibraryBuild out;
  StylizeLibrary& lib = out.library;
  lib.options = options;
  std::size_t refused = 0;
  for (std::size_t c = 0; c < characters.size(); ++c) {
    const LibraryCharacter& ch = characters[c];
    lib.labels.push_back(ch.label);
    std::vector<Polyline> axes;
    for (const SampleStroke& s : ch.strokes) axes.push_back(s.axis);
    ComponentAnalysis a = analyzeComponents(axes, options);
    std::vector<int>& ids = lib.entriesOf.emplace_back();
    for (std::size_t s = 0; s < ch.strokes.size(); ++s) {
      LibraryEntry e;
      e.character = int(c);
      e.stroke = int(s);
      e.profile = std::move(a.profiles[s]);
      e.sample = ch.strokes[s];
      e.usable = e.profile.valid && !hasErrors(checkSample(e.sample));
      refused += e.usable ? 0 : 1;
      lib.usable += e.usable ? 1 : 0;
      if (e.usable) {
        const Key k = keyOf(e.profile);
        lib.keys.insert(lib.keys.end(), k.begin(), k.end());
        lib.keyEntry.push_back(int(lib.entries.size()));
      }
      ids.push_back(int(lib.entries.size()));
      lib.entries.push_back(std::move(e));
    }
  }
  if (refused > 0)
    out.diagnostics.push_back({Severity::Info, "shapes.library-unusable",
                               std::to_string(refused) + " library strokes are not samples (checkSample refused "
                               "them or their axis is degenerate); they stay in their characters' graphs only",
                               {}});
  return out;
}

std::vector<Polyline> roundPenOutline(const Polyline& curveIn, double width) {
  std::vector<Polyline> out;
  Polyline curve = geometry::dedupe(curveIn);
  if (curve.empty() || !(width > 0)) return out;
  if (curve.size() > 512) curve = geometry::resample(curve, 512);
  const double r = 0.5 * width;
  constexpr int kSides = 16;
  for (const Point& p : curve) {
    Polyline disk;
    for (int k = 0; k < kSides; ++k) disk.push_back(p + r * Point{std::cos(kTwoPi * k / kSides), std::sin(kTwoPi * k / kSides)});
    out.push_back(positive(std::move(disk)));
  }
  for (std::size_t i = 0; i + 1 < curve.size(); ++i) {
    const Point d = curve[i + 1] - curve[i];
    const Point n = perp(d / glm::length(d)) * r;
    out.push_back(positive({curve[i] + n, curve[i + 1] + n, curve[i + 1] - n, curve[i] - n}));
  }
  return out;
}

Stylized stylizeCharacter(const StylizeLibrary& lib, const std::vector<Polyline>& curves, const StylizeOptions& o) {
  Stylized out;
  out.strokes.resize(curves.size());
  // Stage B step 2: component analysis of the input, as of the library.
  ComponentAnalysis query = analyzeComponents(curves, lib.options);
  for (Diagnostic d : query.diagnostics) {
    d.where.path.replace(0, 6, "strokes");  // "curves[i]" -> "strokes[i]"
    out.diagnostics.push_back(std::move(d));
  }
  // Step 3: the best matches, then promotion.
  std::vector<std::vector<StrokeCandidate>> candidates = searchAll(lib, query.profiles, o);
  promote(lib, query.profiles, candidates);
  // Steps 4-5: correspondence and deformation (transferStroke) of the best
  // candidate; the next one when a transfer fails; the round pen when none is left.
  for (std::size_t i = 0; i < curves.size(); ++i) {
    StylizedStroke& s = out.strokes[i];
    if (!query.profiles[i].valid) continue;
    std::vector<StrokeCandidate> order = candidates[i];
    std::stable_sort(order.begin(), order.end(), [&](const StrokeCandidate& a, const StrokeCandidate& b) {
      return a.distance / (1 + o.promotionGain * a.support) < b.distance / (1 + o.promotionGain * b.support);
    });
    s.candidates = std::move(candidates[i]);
    for (const StrokeCandidate& c : order) {
      Transfer t = transferStroke(lib.entries[std::size_t(c.entry)].sample, curves[i], o.transfer);
      if (!t.ok() || t.outline.size() < 3) continue;
      s.outline.push_back(positive(std::move(t.outline)));
      s.entry = c.entry;
      s.promoted = c.entry != s.candidates.front().entry;
      break;
    }
    if (s.entry < 0) {
      s.fallback = true;
      s.outline = roundPenOutline(curves[i], o.fallbackWidth * lib.options.frameSize);
      out.diagnostics.push_back(strokeDiagnostic(Severity::Warning, "shapes.stylize-fallback",
                                                 s.candidates.empty() ? "no library stroke matches; drawn with the round pen"
                                                                      : "no matching library stroke transfers; drawn with the round pen",
                                                 i));
    }
  }
  return out;
}

}  // namespace bifa::shapes
