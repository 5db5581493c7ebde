#pragma once
// Label-preserving stress transforms of labelled trajectories, to measure
// phase 1 on traces that differ from the corpus's medians the way people's
// tracing does (`bifa eval phase1 --stress NAME`; issue 12). Each transform
// is deterministic for a seed and keeps the standard name of every stroke it
// changes; where a transform can make a name truly ambiguous, its note says so.
//
// Labels are read only to find what to transform (a hook is the piece after
// a hooked stroke's last corner): the namer under test never sees them.
#include "bifa/engine/analysis.h"
#include "bifa/engine/stroke_names.h"

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace bifa::engine {

struct StressTransform {
  std::string_view name;  // as given to --stress
  std::string_view note;  // what it does, and its natural range
};

// The transforms, in the order `--stress all` runs them:
//   hook-0.35, hook-0.5, hook-1.5  the hook of every hooked stroke (竖钩, 横折钩, 弯钩,
//                                  竖弯钩, 横斜钩, 斜钩|卧钩, 横折折折钩, 竖折折钩)
//                                  scaled about its corner
//   length      each stroke scaled about its middle by [0.8, 1.25]
//   angle       each stroke turned about its middle by [-4, 4] degrees
//   curvature   each stroke bowed sideways by up to 3% of its length
//   small       the whole character drawn at half size (short strokes)
//   component   the first half of the strokes (a component) drawn at 0.6x
//   tablet      tablet sampling: points at a steady time step along a speed
//               that slows into corners and ends, 0.8 px jitter
inline constexpr std::array<StressTransform, 9> kStressTransforms = {{
    {"hook-0.35", "every hook scaled to 0.35x about its corner (a flick of ~14 px)"},
    {"hook-0.5", "every hook scaled to 0.5x about its corner (~20 px, as people trace them)"},
    {"hook-1.5", "every hook scaled to 1.5x about its corner"},
    {"length", "each stroke scaled about its middle by [0.8, 1.25]"},
    {"angle", "each stroke turned about its middle by [-4, 4] degrees (a 横 near 16 degrees may become 提)"},
    {"curvature", "each stroke bowed sideways by up to 3% of its length"},
    {"small", "the whole character at half size: every stroke short"},
    {"component", "the first half of the strokes drawn at 0.6x about their box centre"},
    {"tablet", "steady-rate tablet sampling, slower into corners and ends, 0.8 px jitter"},
}};

// The corner index (into `points`) where a hooked stroke's hook starts: the
// sharpest turn (>= 45 degrees over a 6 px window each side) in the last 45%
// of the arc. nullopt when the class has no hook or no such turn is found.
[[nodiscard]] std::optional<std::size_t> hookCorner(const geometry::Polyline& points, StrokeClass label);

struct StressedCharacter {
  CharacterTraces traces;
  std::vector<bool> changed;  // per stroke: did the transform apply to it
};

// Applies transform `name` to a character whose strokes carry `labels` (one
// per stroke). nullopt for an unknown name or a label count that differs
// from the stroke count.
[[nodiscard]] std::optional<StressedCharacter> applyStress(std::string_view name, const CharacterTraces& traces,
                                             const std::vector<StrokeClass>& labels, std::uint64_t seed);

}  // namespace bifa::engine
