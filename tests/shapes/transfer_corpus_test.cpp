// Stroke transfer on real data: TRAIN strokes of hanzi-writer-data, whose
// outline and median are a sample and its axis (issue 17). A stroke's outline
// is transferred onto the median of another stroke of the same type and
// compared, by IoU, with that stroke's own outline. Transfer sees only the
// sample and the trajectory; the corpus is read here, in the test, to pick
// pairs and to score (the honesty rule).
#include "bifa/corpus/corpus.h"
#include "bifa/shapes/sample_choice.h"
#include "bifa/shapes/transfer.h"

#include "shape_fixtures.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <map>

using namespace bifa;
using namespace bifa::shapes;

namespace {

// The IoU of two sets of polygons, rasterised at 1 px in the box that holds both.
double overlap(const std::vector<Polyline>& a, const std::vector<Polyline>& b) {
  geometry::Box box = geometry::bounds(a.front());
  for (const auto* set : {&a, &b})
    for (const auto& p : *set) {
      const geometry::Box q = geometry::bounds(p);
      box.min = glm::min(box.min, q.min);
      box.max = glm::max(box.max, q.max);
    }
  const int w = int(box.width()) + 4, h = int(box.height()) + 4;
  const Point offset = Point{2, 2} - box.min;
  return geometry::iou(test::rasterise(a, w, h, 1.0, offset), test::rasterise(b, w, h, 1.0, offset));
}

struct Stroke {
  SampleStroke sample;  // outline + median, copybook frame
};

class TransferCorpus : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    corpus::CorpusOptions o;
    o.split = corpus::Split::Train;
    s_load = new corpus::CorpusLoad(corpus::loadCorpus(BIFA_DATA_DIR, o));
  }
  static void TearDownTestSuite() { delete s_load; }
  static corpus::CorpusLoad* s_load;
};
corpus::CorpusLoad* TransferCorpus::s_load = nullptr;

// The first `count` TRAIN strokes of a type (in code-point order) whose
// outline is one polygon.
std::vector<Stroke> strokesOf(const corpus::CorpusLoad& load, engine::StrokeClass type, std::size_t count) {
  std::vector<Stroke> out;
  for (const auto& ch : load.characters)
    for (const auto& s : ch.strokes) {
      if (out.size() >= count) return out;
      if (s.type != type) continue;
      const auto polys = corpus::outlinePolygons(s);
      if (polys.size() != 1) continue;
      out.push_back({{polys[0], s.median}});
    }
  return out;
}

}  // namespace

TEST_F(TransferCorpus, AStrokeTransferredOntoAnotherOfItsTypeOverlapsThatStrokesOutline) {
  ASSERT_TRUE(s_load->ok());
  using engine::StrokeClass;
  const std::vector<StrokeClass> types{StrokeClass::Heng,   StrokeClass::Shu,     StrokeClass::Pie,
                                       StrokeClass::Na,     StrokeClass::Dian,    StrokeClass::Ti,
                                       StrokeClass::HengZhe, StrokeClass::ShuGou, StrokeClass::HengPieHengGou,
                                       StrokeClass::HengZheGou, StrokeClass::WanGou, StrokeClass::ShuWanGou,
                                       StrokeClass::XieGouWoGou};
  constexpr std::size_t kPerType = 30;
  // Floors, measured on this set (30 pairs per type, stroke k onto stroke k+1
  // in code-point order): mean 0.831 over all 390 pairs, the worst type
  // 横撇|横钩 at 0.76, then 撇 at 0.78; the sample merely shifted onto the
  // target scores 0.43.
  constexpr double kMeanFloor = 0.80, kTypeFloor = 0.70;
  double sumTransfer = 0, sumBaseline = 0, sumSelf = 0;
  int n = 0, failed = 0;
  std::printf("%-24s %5s %9s %9s %9s\n", "type", "pairs", "transfer", "shifted", "self");
  for (StrokeClass type : types) {
    const std::vector<Stroke> strokes = strokesOf(*s_load, type, kPerType + 1);
    ASSERT_EQ(strokes.size(), kPerType + 1) << engine::name(type);
    double t = 0, b = 0, self = 0;
    for (std::size_t k = 0; k < kPerType; ++k) {
      const SampleStroke& sample = strokes[k].sample;
      const SampleStroke& target = strokes[k + 1].sample;
      const Transfer moved = transferStroke(sample, target.axis);
      const Transfer onItself = transferStroke(sample, sample.axis);
      if (!moved.ok() || !onItself.ok()) {
        ++failed;
        continue;
      }
      // The baseline: the sample as it is, shifted so the two medians' midpoints meet.
      const Point shift = geometry::pointAt(target.axis, 0.5 * geometry::length(target.axis)) -
                          geometry::pointAt(sample.axis, 0.5 * geometry::length(sample.axis));
      Polyline shifted = sample.outline;
      for (Point& p : shifted) p += shift;
      t += overlap({moved.outline}, {target.outline});
      b += overlap({shifted}, {target.outline});
      self += overlap({onItself.outline}, {sample.outline});
    }
    const double m = double(kPerType);
    std::printf("%-24s %5zu %9.4f %9.4f %9.4f\n", std::string(engine::name(type)).c_str(), kPerType, t / m, b / m,
                self / m);
    EXPECT_GT(t / m, kTypeFloor) << engine::name(type);
    // A sample on its own median is the identity deformation.
    EXPECT_GT(self / m, 0.999) << engine::name(type);
    sumTransfer += t;
    sumBaseline += b;
    sumSelf += self;
    n += int(kPerType);
  }
  std::printf("%-24s %5d %9.4f %9.4f %9.4f\n", "all", n, sumTransfer / n, sumBaseline / n, sumSelf / n);
  EXPECT_EQ(failed, 0);
  EXPECT_GT(sumTransfer / n, kMeanFloor);
  EXPECT_GT(sumTransfer / n, sumBaseline / n + 0.3);
}

// Choosing the sample by shape: a library of the first 8 TRAIN strokes of a
// type, and the next 30 of that type as targets. Each target gets the
// library's sample whose axis is nearest its median (sample_choice.h); that
// is compared with always taking the library's first sample, and with the
// oracle that knows the target's outline (reference only). Measured over
// 10 types × 30 targets: chosen 0.857, first 0.815, oracle 0.893 (撇 and
// 竖钩 are the two types where the choice does no better than the first).
TEST_F(TransferCorpus, ChoosingTheSampleByShapeBeatsAFixedOne) {
  ASSERT_TRUE(s_load->ok());
  using engine::StrokeClass;
  constexpr std::size_t kLibrary = 8, kTargets = 30;
  double sumChosen = 0, sumFixed = 0, sumOracle = 0;
  int n = 0;
  std::printf("%-24s %8s %8s %8s\n", "type", "chosen", "first", "oracle");
  for (StrokeClass type : {StrokeClass::Heng, StrokeClass::Shu, StrokeClass::Pie, StrokeClass::Na, StrokeClass::Dian,
                           StrokeClass::HengZhe, StrokeClass::ShuGou, StrokeClass::HengZheGou, StrokeClass::WanGou,
                           StrokeClass::XieGouWoGou}) {
    const std::vector<Stroke> strokes = strokesOf(*s_load, type, kLibrary + kTargets);
    ASSERT_EQ(strokes.size(), kLibrary + kTargets);
    std::vector<SampleStroke> library;
    for (std::size_t i = 0; i < kLibrary; ++i) library.push_back(strokes[i].sample);
    double chosen = 0, fixed = 0, oracle = 0;
    for (std::size_t k = kLibrary; k < strokes.size(); ++k) {
      const SampleStroke& target = strokes[k].sample;
      const SampleChoice pick = chooseSample(library, target.axis);
      ASSERT_GE(pick.index, 0);
      double best = 0;
      for (std::size_t i = 0; i < kLibrary; ++i) {
        const Transfer t = transferStroke(library[i], target.axis);
        ASSERT_TRUE(t.ok());
        const double v = overlap({t.outline}, {target.outline});
        best = std::max(best, v);
        if (int(i) == pick.index) chosen += v;
        if (i == 0) fixed += v;
      }
      oracle += best;
    }
    std::printf("%-24s %8.4f %8.4f %8.4f\n", std::string(engine::name(type)).c_str(), chosen / kTargets,
                fixed / kTargets, oracle / kTargets);
    sumChosen += chosen;
    sumFixed += fixed;
    sumOracle += oracle;
    n += int(kTargets);
  }
  std::printf("%-24s %8.4f %8.4f %8.4f\n", "all", sumChosen / n, sumFixed / n, sumOracle / n);
  EXPECT_GT(sumChosen / n, 0.83);
  EXPECT_GT(sumChosen / n, sumFixed / n + 0.02);
}

// A first look at the sample brush on TEST (measured only; nothing is
// chosen or tuned on TEST): every stroke of the first 200 TEST characters
// gets, by shape alone (chooseSample, no stroke type), one of a library of up
// to 8 TRAIN strokes per type (201 samples), transferred onto its median.
// Character IoU at 256 px against the reference outlines, as bifa eval
// fidelity measures it. Measured: 0.834 (kai-ref's fitted profiles: 0.9014
// on all of TEST), about 12 ms per character, most of it in choosing.
TEST_F(TransferCorpus, ShapeChosenSamplesOnTestCharacters) {
  ASSERT_TRUE(s_load->ok());
  std::vector<SampleStroke> library;
  std::map<int, std::size_t> perType;
  for (const auto& ch : s_load->characters)
    for (const auto& s : ch.strokes) {
      if (!s.type || perType[int(*s.type)] >= 8) continue;
      const auto polys = corpus::outlinePolygons(s);
      if (polys.size() != 1) continue;
      const SampleStroke sample{polys[0], s.median};
      if (hasErrors(checkSample(sample))) continue;
      library.push_back(sample);
      ++perType[int(*s.type)];
    }
  corpus::CorpusOptions o;
  o.split = corpus::Split::Test;
  const corpus::CorpusLoad test = corpus::loadCorpus(BIFA_DATA_DIR, o);
  ASSERT_TRUE(test.ok());
  auto raster = [](std::vector<Polyline> polys) {
    for (auto& p : polys)
      for (auto& q : p) q *= 256.0 / 400.0;
    geometry::GreyImage img(256, 256);
    geometry::fillPolygons(img, polys);
    return img;
  };
  double sum = 0;
  int n = 0, failed = 0;
  for (const auto& ch : test.characters) {
    if (n >= 200) break;
    std::vector<Polyline> reference, drawn;
    for (const auto& s : ch.strokes) {
      const auto polys = corpus::outlinePolygons(s);
      reference.insert(reference.end(), polys.begin(), polys.end());
      const SampleChoice pick = chooseSample(library, s.median);
      const Transfer t = pick.index >= 0 ? transferStroke(library[std::size_t(pick.index)], s.median) : Transfer{};
      if (t.outline.empty()) ++failed;
      else drawn.push_back(t.outline);
    }
    sum += geometry::iou(raster(drawn), raster(reference));
    ++n;
  }
  std::printf("library %zu TRAIN samples; %d TEST characters: mean character IoU %.4f\n", library.size(), n, sum / n);
  EXPECT_EQ(failed, 0);
  EXPECT_GT(sum / n, 0.80);
}
