// The fit's input, built from one styled character: a profile is fitted
// to the outlines of the strokes the rules assign to its code.
#include "bifa/pipeline/fit.h"

namespace bifa::pipeline {

std::vector<FitStroke> fitStrokes(const StyledCharacter& styled, std::vector<Outline> outlines) {
  const auto character = std::make_shared<const std::vector<Outline>>(std::move(outlines));
  const auto segments = std::make_shared<const std::vector<StyledSegment>>(styled.segments);
  std::vector<FitStroke> out;
  for (std::size_t i = 0; i < character->size(); ++i) {
    FitStroke fs;
    fs.character = character;
    fs.index = int(i);
    fs.characterSegments = segments;
    for (const StyledSegment& g : styled.segments)
      if (g.stroke == int(i)) fs.segments.push_back(g);
    fs.outline = (*character)[i];
    fs.characterStrokes = styled.trajectories;
    if (!fs.segments.empty() && !fs.outline.empty()) out.push_back(std::move(fs));
  }
  return out;
}

}  // namespace bifa::pipeline
