#include "bifa/engine/stroke_model.h"

#include "bifa/engine/analysis.h"
#include "bifa/geometry/file_io.h"

#include "arc_p.h"
#include "phase1_p.h"
#include "random_p.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <fstream>
#include <sstream>

namespace bifa::engine {
namespace {

using geometry::Point;
using geometry::Polyline;

}  // namespace

// Feature layout (124 floats). Shape features are normalised by the arc
// length, so they describe the form; position features are in the 400 frame.
//   [0,48)    24 resampled points relative to the start, / length
//   [48,94)   23 unit directions between them (cos, sin)
//   [94,106)  the last 25% of the arc, 6 points relative to its start, / window length
//   [106,112) the first 20% of the arc, 3 points relative to the start, / window length
//   [112,116) start and end, / 400 - 0.5
//   [116,120) log(length / 100), chord / length, box width / length, box height / length
//   [120,124) length / longest stroke, writing order / count, start relative to the character box
FeatureVector detail::strokeFeaturesMeasured(std::span<const Point> points, std::span<const double> seg,
                                             double length, const geometry::Box& box, const StrokeContext& context) {
  FeatureVector f{};
  const double len = std::max(length, 1e-6);
  Point r[24];
  resampleMeasured(points, seg, length, 24, r);
  int k = 0;
  const Point start = r[0];
  for (const Point& p : r) {
    f[std::size_t(k++)] = float((p.x - start.x) / len);
    f[std::size_t(k++)] = float((p.y - start.y) / len);
  }
  for (std::size_t i = 1; i < 24; ++i) {
    const Point d = r[i] - r[i - 1];
    const double n = glm::length(d);
    f[std::size_t(k++)] = n > 0 ? float(d.x / n) : 0.f;
    f[std::size_t(k++)] = n > 0 ? float(d.y / n) : 0.f;
  }
  Point w[6];
  resampleRangeMeasured(points, seg, 0.75 * len, len, 6, w);
  for (const Point& p : w) {
    f[std::size_t(k++)] = float((p.x - w[0].x) / (0.25 * len));
    f[std::size_t(k++)] = float((p.y - w[0].y) / (0.25 * len));
  }
  resampleRangeMeasured(points, seg, 0.0, 0.2 * len, 4, w);
  for (std::size_t i = 1; i < 4; ++i) {
    f[std::size_t(k++)] = float((w[i].x - w[0].x) / (0.2 * len));
    f[std::size_t(k++)] = float((w[i].y - w[0].y) / (0.2 * len));
  }
  f[std::size_t(k++)] = float(points.front().x / 400.0 - 0.5);
  f[std::size_t(k++)] = float(points.front().y / 400.0 - 0.5);
  f[std::size_t(k++)] = float(points.back().x / 400.0 - 0.5);
  f[std::size_t(k++)] = float(points.back().y / 400.0 - 0.5);
  f[std::size_t(k++)] = float(std::log(len / 100.0));
  f[std::size_t(k++)] = float(glm::distance(points.front(), points.back()) / len);
  f[std::size_t(k++)] = float(box.width() / len);
  f[std::size_t(k++)] = float(box.height() / len);
  f[std::size_t(k++)] = float(len / std::max(context.longestStroke, 1e-6));
  f[std::size_t(k++)] = context.count > 1 ? float(context.index) / float(context.count - 1) : 0.f;
  const geometry::Box& cb = context.characterBox;
  f[std::size_t(k++)] = float((points.front().x - cb.min.x) / std::max(cb.width(), 1.0));
  f[std::size_t(k++)] = float((points.front().y - cb.min.y) / std::max(cb.height(), 1.0));
  assert(k == kFeatureCount);
  return f;
}

FeatureVector strokeFeatures(const Polyline& points, const StrokeContext& context) {
  std::vector<double> seg;
  detail::measureSegments(points, seg);
  return detail::strokeFeaturesMeasured(points, seg, detail::measuredLength(seg), geometry::bounds(points), context);
}

namespace {

// The kernels below compute, for every output j,
//   out[j] = b[j] + w[0][j] * x[0] + w[1][j] * x[1] + ...   (rows w[i] in order)
// with each product rounded, then each sum, exactly as the plain loop
//   for (j) out[j] = b[j];  for (i) for (j) out[j] += w[i][j] * x[i];
// does. Lanes are 8 independent outputs; GCC's vector extensions round each
// lane like the scalar operation (no FMA: -ffp-contract=off, engine/CMakeLists.txt), so
// the blocked order changes no bit. What changes is where the partial sums
// live: a block of up to 80 outputs stays in registers for the whole pass
// over the inputs instead of being loaded and stored once per input.
// 8 lanes (one AVX2 register) rather than 16: GCC splits a 16-lane type
// badly in the AVX2 build (through the stack); the AVX-512 build runs the
// same 8-lane code with 32 registers.
typedef float Lanes __attribute__((vector_size(32)));
constexpr int kLanes = 8;
constexpr int kMaxBlock = 10;  // vectors per block: 10 accumulators + 2 temporaries fit AVX2's 16 registers

// One block of kBlocks * 8 outputs over all the inputs. rows(i) is the
// start of input i's weights for this block.
template <int kBlocks, class Rows>
[[gnu::always_inline]] inline void affineBlock(const float* b, const float* x, int inputs, Rows rows, float* out) {
  Lanes acc[kBlocks];
  for (int v = 0; v < kBlocks; ++v) __builtin_memcpy(&acc[v], b + v * kLanes, sizeof(Lanes));
  for (int i = 0; i < inputs; ++i) {
    const Lanes xi = x[i] - Lanes{};  // broadcast; x - (+0) is x, also for -0
    const float* row = rows(i);
    for (int v = 0; v < kBlocks; ++v) {
      Lanes wv;
      __builtin_memcpy(&wv, row + v * kLanes, sizeof(Lanes));
      acc[v] += wv * xi;
    }
  }
  for (int v = 0; v < kBlocks; ++v) __builtin_memcpy(out + v * kLanes, &acc[v], sizeof(Lanes));
}

// All `outputs` (a multiple of 8) in as few blocks as possible, of equal
// size (160 hidden units: two blocks of 10 vectors).
template <class Rows>
[[gnu::always_inline]] inline void affineAll(const float* b, const float* x, int inputs, int outputs, Rows rows,
                                             float* out) {
  const int vectors = outputs / kLanes;
  const int blocks = (vectors + kMaxBlock - 1) / kMaxBlock;
  for (int done = 0, k = 0; k < blocks; ++k) {
    const int size = (vectors - done) / (blocks - k);
    const int o = done * kLanes;
    const auto at = [&](int i) { return rows(i) + o; };
    switch (size) {
      case 10: affineBlock<10>(b + o, x, inputs, at, out + o); break;
      case 9: affineBlock<9>(b + o, x, inputs, at, out + o); break;
      case 8: affineBlock<8>(b + o, x, inputs, at, out + o); break;
      case 7: affineBlock<7>(b + o, x, inputs, at, out + o); break;
      case 6: affineBlock<6>(b + o, x, inputs, at, out + o); break;
      case 5: affineBlock<5>(b + o, x, inputs, at, out + o); break;
      case 4: affineBlock<4>(b + o, x, inputs, at, out + o); break;
      case 3: affineBlock<3>(b + o, x, inputs, at, out + o); break;
      case 2: affineBlock<2>(b + o, x, inputs, at, out + o); break;
      default: affineBlock<1>(b + o, x, inputs, at, out + o); break;
    }
    done += size;
  }
}

// The hidden layer: w is inputs x outputs (row i at w + i * outputs).
// target_clones adds AVX-512 and AVX2 builds chosen at run time; all round
// identically (-ffp-contract=off keeps the AVX-512 build from using FMA).
__attribute__((target_clones("avx512f", "avx2", "default")))
void hiddenLayer(const float* w, const float* b, const float* x, int inputs, int outputs, float* out) {
  affineAll(b, x, inputs, outputs, [&](int i) { return w + std::size_t(i) * outputs; }, out);
}

// The output layer over the active hidden units only: x[k] is the value of
// unit rowIndex[k]. A unit that ReLU set to 0 adds w * 0 = +-0 to a logit,
// which changes no logit other than possibly the sign of an exact zero, and
// exp(+-0 - max) is the same number: the softmax is bit for bit the one of
// the full sum. About half the units are inactive on the corpus.
__attribute__((target_clones("avx512f", "avx2", "default")))
void outputLayer(const float* w, const float* b, const float* x, const int* rowIndex, int inputs, int outputs,
                 float* out) {
  affineAll(b, x, inputs, outputs, [&](int k) { return w + std::size_t(rowIndex[k]) * outputs; }, out);
}

}  // namespace

// The output layer is padded from 26 to 32 classes, and the hidden layer to
// a multiple of 8 units, with zero weights, so every row is whole vectors
// (no scalar tail). A padded hidden unit is 0 after ReLU and so never
// active; padded logits are never read.
constexpr int kPaddedClasses = 32;

int StrokeModel::paddedHidden() const { return (m_hidden + kLanes - 1) / kLanes * kLanes; }

void StrokeModel::buildTransposed() {
  const int F = kFeatureCount, H = m_hidden, HP = paddedHidden(), C = kStrokeClassCount;
  m_w1t.assign(std::size_t(F) * HP, 0.f);
  m_b1p.assign(std::size_t(HP), 0.f);
  m_w2t.assign(std::size_t(HP) * kPaddedClasses, 0.f);
  m_b2p.assign(kPaddedClasses, 0.f);
  for (int j = 0; j < H; ++j) {
    m_b1p[std::size_t(j)] = m_b1[std::size_t(j)];
    for (int i = 0; i < F; ++i) m_w1t[std::size_t(i) * HP + j] = m_w1[std::size_t(j) * F + i];
  }
  for (int c = 0; c < C; ++c) {
    m_b2p[c] = m_b2[c];
    for (int j = 0; j < H; ++j) m_w2t[std::size_t(j) * kPaddedClasses + c] = m_w2[std::size_t(c) * H + j];
  }
}

std::array<float, kStrokeClassCount> StrokeModel::predict(const FeatureVector& x) const {
  std::array<float, kStrokeClassCount> out{};
  if (isEmpty()) return out;
  const int HP = paddedHidden();
  float xs[kFeatureCount];
  for (int i = 0; i < kFeatureCount; ++i) xs[i] = (x[i] - m_mean[i]) * m_scale[i];
  float h[4096];
  hiddenLayer(m_w1t.data(), m_b1p.data(), xs, kFeatureCount, HP, h);
  // ReLU, keeping only the active units, compacted in place (n <= j) and
  // without a branch (about half the units are active, unpredictably).
  int activeIndex[4096];
  int n = 0;
  for (int j = 0; j < HP; ++j) {
    const float v = h[j];
    h[n] = v;
    activeIndex[n] = j;
    n += v > 0;
  }
  float logits[kPaddedClasses];
  outputLayer(m_w2t.data(), m_b2p.data(), h, activeIndex, n, kPaddedClasses, logits);
  std::copy(logits, logits + kStrokeClassCount, out.begin());
  float maxLogit = -1e30f;
  for (float v : out) maxLogit = std::max(maxLogit, v);
  float sum = 0;
  for (float& v : out) sum += (v = std::exp(v - maxLogit));
  for (float& v : out) v /= sum;
  return out;
}

StrokeClass StrokeModel::classify(const FeatureVector& features, float* confidence) const {
  const auto p = predict(features);
  const auto best = std::max_element(p.begin(), p.end());
  if (confidence) *confidence = *best;
  return StrokeClass(best - p.begin());
}

StrokeModel StrokeModel::train(const Sampler& sampler, const TrainingOptions& options) {
  StrokeModel m;
  const int H = options.hidden, F = kFeatureCount, C = kStrokeClassCount;
  m.m_hidden = H;
  Rng rng(options.seed);
  std::vector<TrainingSample> samples;
  sampler(0, samples);
  assert(!samples.empty());
  // Standardise each feature with the first epoch's mean and deviation.
  m.m_mean.assign(std::size_t(F), 0.f);
  m.m_scale.assign(std::size_t(F), 1.f);
  std::vector<double> sum(static_cast<std::size_t>(F)), sum2(static_cast<std::size_t>(F));
  for (const TrainingSample& s : samples)
    for (int i = 0; i < F; ++i) { sum[std::size_t(i)] += s.features[std::size_t(i)]; sum2[std::size_t(i)] += double(s.features[std::size_t(i)]) * s.features[std::size_t(i)]; }
  for (int i = 0; i < F; ++i) {
    const double mean = sum[std::size_t(i)] / double(samples.size());
    const double var = sum2[std::size_t(i)] / double(samples.size()) - mean * mean;
    m.m_mean[std::size_t(i)] = float(mean);
    m.m_scale[std::size_t(i)] = float(1.0 / std::sqrt(std::max(var, 1e-8)));
  }
  // He initialisation.
  m.m_w1.resize(std::size_t(H) * F);
  m.m_b1.assign(std::size_t(H), 0.f);
  m.m_w2.resize(std::size_t(C) * H);
  m.m_b2.assign(std::size_t(C), 0.f);
  for (float& w : m.m_w1) w = float(rng.normal() * std::sqrt(2.0 / F));
  for (float& w : m.m_w2) w = float(rng.normal() * std::sqrt(2.0 / H));

  // Adam (Kingma & Ba 2015) with plain L2 decay; moments per parameter.
  struct Param { std::vector<float>* w; std::vector<float> g, m1, m2; };
  std::vector<Param> params;
  for (std::vector<float>* w : {&m.m_w1, &m.m_b1, &m.m_w2, &m.m_b2})
    params.push_back({w, std::vector<float>(w->size()), std::vector<float>(w->size()), std::vector<float>(w->size())});
  const double b1 = 0.9, b2 = 0.999, eps = 1e-8;
  long step = 0;
  std::vector<float> xs(static_cast<std::size_t>(F)), h(static_cast<std::size_t>(H)), dh(static_cast<std::size_t>(H)), p(static_cast<std::size_t>(C));
  std::vector<std::size_t> order;
  for (int epoch = 0; epoch < options.epochs; ++epoch) {
    if (epoch > 0) { samples.clear(); sampler(epoch, samples); }
    order.resize(samples.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    for (std::size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[rng.below(i)]);
    // Cosine decay of the learning rate over the epochs.
    const double lr = options.learningRate * 0.5 * (1 + std::cos(M_PI * epoch / options.epochs));
    for (std::size_t start = 0; start < order.size(); start += std::size_t(options.batch)) {
      const std::size_t end = std::min(order.size(), start + std::size_t(options.batch));
      for (Param& pr : params) std::fill(pr.g.begin(), pr.g.end(), 0.f);
      for (std::size_t bi = start; bi < end; ++bi) {
        const TrainingSample& s = samples[order[bi]];
        for (int i = 0; i < F; ++i) xs[std::size_t(i)] = (s.features[std::size_t(i)] - m.m_mean[std::size_t(i)]) * m.m_scale[std::size_t(i)];
        for (int j = 0; j < H; ++j) {
          const float* w = &m.m_w1[std::size_t(j) * F];
          float a = m.m_b1[std::size_t(j)];
          for (int i = 0; i < F; ++i) a += w[i] * xs[std::size_t(i)];
          h[std::size_t(j)] = a > 0 ? a : 0;
        }
        float mx = -1e30f;
        for (int c = 0; c < C; ++c) {
          const float* w = &m.m_w2[std::size_t(c) * H];
          float a = m.m_b2[std::size_t(c)];
          for (int j = 0; j < H; ++j) a += w[j] * h[std::size_t(j)];
          p[std::size_t(c)] = a;
          mx = std::max(mx, a);
        }
        float z = 0;
        for (float& v : p) z += (v = std::exp(v - mx));
        for (float& v : p) v /= z;
        p[std::size_t(s.label)] -= 1.f;  // dLoss/dlogits of softmax cross-entropy
        std::fill(dh.begin(), dh.end(), 0.f);
        for (int c = 0; c < C; ++c) {
          const float g = p[std::size_t(c)];
          float* gw = &params[2].g[std::size_t(c) * H];
          const float* w = &m.m_w2[std::size_t(c) * H];
          for (int j = 0; j < H; ++j) { gw[j] += g * h[std::size_t(j)]; dh[std::size_t(j)] += g * w[j]; }
          params[3].g[std::size_t(c)] += g;
        }
        for (int j = 0; j < H; ++j) {
          if (h[std::size_t(j)] <= 0) continue;
          const float g = dh[std::size_t(j)];
          float* gw = &params[0].g[std::size_t(j) * F];
          for (int i = 0; i < F; ++i) gw[i] += g * xs[std::size_t(i)];
          params[1].g[std::size_t(j)] += g;
        }
      }
      ++step;
      const float inv = 1.f / float(end - start);
      const double c1 = 1 - std::pow(b1, double(step)), c2 = 1 - std::pow(b2, double(step));
      for (Param& pr : params) {
        std::vector<float>& w = *pr.w;
        for (std::size_t i = 0; i < w.size(); ++i) {
          const double g = pr.g[i] * inv + options.weightDecay * w[i];
          pr.m1[i] = float(b1 * pr.m1[i] + (1 - b1) * g);
          pr.m2[i] = float(b2 * pr.m2[i] + (1 - b2) * g * g);
          w[i] -= float(lr * (pr.m1[i] / c1) / (std::sqrt(pr.m2[i] / c2) + eps));
        }
      }
    }
  }
  m.buildTransposed();
  return m;
}

bool StrokeModel::save(const std::filesystem::path& file, Diagnostics& diagnostics) const {
  std::ostringstream out;
  out << "bifa-phase1-mlp/1\n" << kFeatureCount << ' ' << m_hidden << ' ' << kStrokeClassCount << '\n';
  out.precision(9);
  for (const std::vector<float>* v : {&m_mean, &m_scale, &m_w1, &m_b1, &m_w2, &m_b2}) {
    for (std::size_t i = 0; i < v->size(); ++i) out << (*v)[i] << (i + 1 == v->size() ? '\n' : ' ');
  }
  const Diagnostics written = geometry::writeFileAtomic(file, out.str());
  for (const Diagnostic& w : written)
    diagnostics.push_back({Severity::Error, "model.write", w.message, {file.string(), -1, -1, -1, {}}});
  return written.empty();
}

std::optional<StrokeModel> StrokeModel::load(const std::filesystem::path& file, Diagnostics& diagnostics) {
  std::ifstream in(file);
  if (!in) {
    diagnostics.push_back({Severity::Error, "model.malformed",
                           "cannot read the phase-1 model (build it with `bifa train phase1`)",
                           {file.string(), -1, -1, -1, {}}});
    return std::nullopt;
  }
  return read(in, file.string(), diagnostics);
}

std::optional<StrokeModel> StrokeModel::parse(std::string_view text, const std::string& source,
                                              Diagnostics& diagnostics) {
  std::istringstream in{std::string(text)};
  return read(in, source, diagnostics);
}

std::optional<StrokeModel> StrokeModel::read(std::istream& in, const std::string& source, Diagnostics& diagnostics) {
  const auto fail = [&](int line, std::string msg) -> std::optional<StrokeModel> {
    Diagnostic d{Severity::Error, "model.malformed", std::move(msg), {source, line, -1, -1, {}}};
    diagnostics.push_back(d);
    return std::nullopt;
  };
  std::string header;
  std::getline(in, header);
  if (header != "bifa-phase1-mlp/1") return fail(1, "not a bifa-phase1-mlp/1 model");
  int features = 0, hidden = 0, classes = 0;
  if (!(in >> features >> hidden >> classes) || features != kFeatureCount || classes != kStrokeClassCount ||
      hidden <= 0 || hidden > 4096)
    return fail(2, "model sizes do not match this build (features " + std::to_string(kFeatureCount) + ", classes " +
                       std::to_string(kStrokeClassCount) + ")");
  StrokeModel m;
  m.m_hidden = hidden;
  const std::size_t sizes[] = {std::size_t(features), std::size_t(features), std::size_t(hidden) * features,
                               std::size_t(hidden), std::size_t(classes) * hidden, std::size_t(classes)};
  std::vector<float>* vecs[] = {&m.m_mean, &m.m_scale, &m.m_w1, &m.m_b1, &m.m_w2, &m.m_b2};
  for (int v = 0; v < 6; ++v) {
    vecs[v]->resize(sizes[v]);
    for (float& x : *vecs[v])
      if (!(in >> x) || !std::isfinite(x)) return fail(3 + v, "truncated or non-finite weights");
  }
  m.buildTransposed();
  return m;
}

Analyzer loadAnalyzer(const std::filesystem::path& file, Diagnostics& diagnostics, const AnalyzerOptions& options) {
  std::optional<StrokeModel> model = StrokeModel::load(file, diagnostics);
  if (model) return Analyzer(std::make_shared<const StrokeModel>(std::move(*model)), options);
  Diagnostic d;
  d.severity = Severity::Warning;
  d.code = "phase1.model-fallback";
  d.message = "no learned namer; naming strokes with the hand rules";
  d.where.file = file.string();
  diagnostics.push_back(std::move(d));
  return Analyzer(nullptr, options);
}

}  // namespace bifa::engine
