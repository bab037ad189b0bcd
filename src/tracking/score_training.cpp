#include "scoretrack/tracking/score_training.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>
#include <thread>
#include <unordered_set>

#include "scoretrack/core/error.hpp"
#include "scoretrack/core/excerpt.hpp"
#include "scoretrack/core/input_file.hpp"
#include "scoretrack/core/interrupt.hpp"
#include "scoretrack/core/threads.hpp"
#include "scoretrack/io/json_parse.hpp"
#include "scoretrack/sim/random.hpp"

namespace scoretrack::tracking {
namespace {

// The batch is cut into this many chunks whatever the thread count, so that the summed gradient (and so
// the trained weights) do not depend on it.
constexpr int kChunks = 4;

// Each chunk goes through the network in tiles of kTile rows of the batch (the columns of the per-layer
// unit x kTile activation blocks, a tile's activations stay in the cache). The kernels below compute every
// sum in one fixed order, whatever the instruction set: a product's element is summed over its inputs in
// index order, starting from 0; a weight's gradient over a tile is summed in kLanes interleaved partial
// sums (lane j takes the tile rows j, j + kLanes, ...) joined by a fixed tree, and the tiles' sums are
// added in order. The vector type's lanes are independent and no multiply-add is fused (the project
// compiles with -ffp-contract=off), so the AVX-512, AVX2 and generic (SSE2) versions of the kernels, which
// differ only in their register blocking, give the same bits, and so do all machines.
constexpr int kLanes = 16;
constexpr int kTile = 256;  // a multiple of 64 (see the dropout masks)
typedef float Lanes __attribute__((vector_size(kLanes * sizeof(float))));
// The kernels' helpers are always inlined: no vector crosses a call, so the ABI note does not apply.
#pragma GCC diagnostic ignored "-Wpsabi"

// lsuf_train.py's grids: np.mgrid[0.94:1:0.0001, 0.1:1:0.0001] (601 x 9000 points) and its transpose.
constexpr int kHighKnots = 601, kLowKnots = 9000;
constexpr double kStep = 0.0001, kHighStart = 0.94, kLowStart = 0.1;

struct Layer {
  int in = 0, out = 0;
  std::vector<float> w;   // out x in, row-major (torch's nn.Linear.weight)
  std::vector<float> b;   // out
  std::vector<float> wv;  // the momentum buffers
  std::vector<float> bv;
};

struct Gradient {
  std::vector<std::vector<float>> w;  // as Layer::w
  std::vector<std::vector<float>> b;
  double loss_sum = 0;
};

// The activations of one tile, allocated once per chunk.
struct Workspace {
  std::vector<std::vector<float>> h;  // h[l]: layer l's input, sizes[l] x kTile (h[0]: the two scores)
  std::vector<std::vector<float>> z;  // z[l]: layer l's output before the activation, sizes[l+1] x kTile
  std::vector<float> delta, back;     // max width x kTile
};

[[gnu::always_inline]] inline Lanes load(const float* p) {
  Lanes v;
  __builtin_memcpy(&v, p, sizeof v);
  return v;
}

[[gnu::always_inline]] inline void store(float* p, Lanes v) {
  __builtin_memcpy(p, &v, sizeof v);
}

[[gnu::always_inline]] inline float lane_sum(Lanes v) {
  return (((v[0] + v[1]) + (v[2] + v[3])) + ((v[4] + v[5]) + (v[6] + v[7]))) +
         (((v[8] + v[9]) + (v[10] + v[11])) + ((v[12] + v[13]) + (v[14] + v[15])));
}
static_assert(kLanes == 16, "lane_sum joins 16 lanes");

// The pairwise sums of neighbouring lanes of a then of b: (a0 + a1, a2 + a3, ..., b14 + b15).
[[gnu::always_inline]] inline Lanes pair_sums(Lanes a, Lanes b) {
  return __builtin_shufflevector(a, b, 0, 2, 4, 6, 8, 10, 12, 14, 16, 18, 20, 22, 24, 26, 28, 30) +
         __builtin_shufflevector(a, b, 1, 3, 5, 7, 9, 11, 13, 15, 17, 19, 21, 23, 25, 27, 29, 31);
}

// lane_sum of 16 vectors at once: lane i of the result is lane_sum(v[i]), to the bit (four levels of
// pair_sums build lane_sum's tree, level by level).
[[gnu::always_inline]] inline Lanes lane_sums(const Lanes* v) {
  Lanes p[8], q[4], r[2];
  for (int j = 0; j < 8; ++j) p[j] = pair_sums(v[2 * j], v[2 * j + 1]);
  for (int j = 0; j < 4; ++j) q[j] = pair_sums(p[2 * j], p[2 * j + 1]);
  for (int j = 0; j < 2; ++j) r[j] = pair_sums(q[2 * j], q[2 * j + 1]);
  return pair_sums(r[0], r[1]);
}

// The register blocking of the kernels, per instruction set (it changes no sum's order).
template <int ProductRows, int ProductVectors, int GradientRows, int GradientCols>
struct Blocking {
  static constexpr int kProductRows = ProductRows, kProductVectors = ProductVectors;
  static constexpr int kGradientRows = GradientRows, kGradientCols = GradientCols;
};
using Avx512Blocking = Blocking<8, 2, 4, 4>;   // 16 of the 32 zmm registers accumulate
using Avx2Blocking = Blocking<4, 1, 2, 2>;     // 8 of the 16 ymm registers
using GenericBlocking = Blocking<2, 1, 2, 1>;  // 8 of the 16 xmm registers

// c (rows x kTile) = A (rows x inner, A(r, k) = a[r * rs + k * ks]) times b (inner x kTile).
template <class B>
[[gnu::always_inline]] inline void product_tile(int rows, int inner, const float* a, int rs, int ks,
                                                const float* b, float* c) {
  constexpr int kRowBlock = B::kProductRows, kVectors = B::kProductVectors, kCols = kVectors * kLanes;
  static_assert(kTile % kCols == 0);
  int r = 0;
  for (; r + kRowBlock <= rows; r += kRowBlock) {
    for (int t = 0; t < kTile; t += kCols) {
      Lanes acc[kRowBlock][kVectors] = {};
      for (int k = 0; k < inner; ++k) {
        Lanes bk[kVectors];
        for (int v = 0; v < kVectors; ++v) bk[v] = load(b + k * kTile + t + v * kLanes);
        for (int i = 0; i < kRowBlock; ++i) {
          const float s = a[(r + i) * rs + k * ks];
          for (int v = 0; v < kVectors; ++v) acc[i][v] = acc[i][v] + s * bk[v];
        }
      }
      for (int i = 0; i < kRowBlock; ++i)
        for (int v = 0; v < kVectors; ++v) store(c + (r + i) * kTile + t + v * kLanes, acc[i][v]);
    }
  }
  for (; r < rows; ++r) {
    for (int t = 0; t < kTile; t += kLanes) {
      Lanes acc = {};
      for (int k = 0; k < inner; ++k) acc = acc + a[r * rs + k * ks] * load(b + k * kTile + t);
      store(c + r * kTile + t, acc);
    }
  }
}

// g (rows x cols, row-major) += d (rows x kTile) times h (cols x kTile) transposed; gb (rows) += the sums of
// d's rows.
template <class B>
[[gnu::always_inline]] inline void gradient_tile(int rows, int cols, const float* d, const float* h, float* g,
                                                 float* gb) {
  constexpr int kRowBlock = B::kGradientRows, kColBlock = B::kGradientCols;
  int r = 0;
  const auto one = [&](int i, int k) {
    Lanes acc = {};
    for (int t = 0; t < kTile; t += kLanes) acc = acc + load(d + i * kTile + t) * load(h + k * kTile + t);
    g[i * cols + k] += lane_sum(acc);
  };
  for (; r + kRowBlock <= rows; r += kRowBlock) {
    int k = 0;
    for (; k + kColBlock <= cols; k += kColBlock) {
      Lanes acc[kRowBlock][kColBlock] = {};
      for (int t = 0; t < kTile; t += kLanes) {
        Lanes hk[kColBlock];
        for (int j = 0; j < kColBlock; ++j) hk[j] = load(h + (k + j) * kTile + t);
        for (int i = 0; i < kRowBlock; ++i) {
          const Lanes di = load(d + (r + i) * kTile + t);
          for (int j = 0; j < kColBlock; ++j) acc[i][j] = acc[i][j] + di * hk[j];
        }
      }
      if constexpr (kRowBlock * kColBlock == kLanes) {
        const Lanes sums = lane_sums(&acc[0][0]);
        for (int i = 0; i < kRowBlock; ++i)
          for (int j = 0; j < kColBlock; ++j) g[(r + i) * cols + k + j] += sums[i * kColBlock + j];
      } else {
        for (int i = 0; i < kRowBlock; ++i)
          for (int j = 0; j < kColBlock; ++j) g[(r + i) * cols + k + j] += lane_sum(acc[i][j]);
      }
    }
    for (; k < cols; ++k)
      for (int i = 0; i < kRowBlock; ++i) one(r + i, k);
  }
  for (; r < rows; ++r)
    for (int k = 0; k < cols; ++k) one(r, k);
  for (int i = 0; i < rows; ++i) {
    Lanes acc = {};
    for (int t = 0; t < kTile; t += kLanes) acc = acc + load(d + i * kTile + t);
    gb[i] += lane_sum(acc);
  }
}

// The sigmoid in double, rounded once (as the inference computes it).
inline float sigmoid(float v) {
  return static_cast<float>(1.0 / (1.0 + std::exp(-static_cast<double>(v))));
}

struct ChunkInput {
  const float* x0;  // the track scores of the chunk's rows
  const float* x1;  // their detection scores
  const float* target;
  int rows;
  const std::vector<std::vector<float>>* masks;  // per hidden layer: tiles x units x kTile
  float slope;
  float inv_n;  // 1 / the batch size (the loss is the batch mean)
};

// One chunk of the batch through the network and back: g = the gradient of the chunk's summed loss / n.
template <class B>
[[gnu::always_inline]] inline void chunk_gradient_body(const std::vector<Layer>& net, const ChunkInput& in,
                                                       Workspace& ws, Gradient& g) {
  const std::size_t L = net.size();
  for (std::size_t l = 0; l < L; ++l) {
    std::fill(g.w[l].begin(), g.w[l].end(), 0.0f);
    std::fill(g.b[l].begin(), g.b[l].end(), 0.0f);
  }
  double loss = 0;
  const Lanes slope = Lanes{} + in.slope;
  const int tiles = (in.rows + kTile - 1) / kTile;
  for (int tile = 0; tile < tiles; ++tile) {
    const int base = tile * kTile, valid = std::min(kTile, in.rows - base);
    float* x = ws.h[0].data();
    for (int t = 0; t < kTile; ++t) {
      x[t] = t < valid ? in.x0[base + t] : 0.0f;
      x[kTile + t] = t < valid ? in.x1[base + t] : 0.0f;
    }
    for (std::size_t l = 0; l < L; ++l) {
      const Layer& layer = net[l];
      float* z = ws.z[l].data();
      product_tile<B>(layer.out, layer.in, layer.w.data(), layer.in, 1, ws.h[l].data(), z);
      for (int i = 0; i < layer.out; ++i) {
        const float b = layer.b[static_cast<std::size_t>(i)];
        for (int t = i * kTile; t < (i + 1) * kTile; t += kLanes) store(z + t, load(z + t) + b);
      }
      if (l + 1 < L) {
        const float* m = (*in.masks)[l].data() + static_cast<std::size_t>(tile) * layer.out * kTile;
        float* h = ws.h[l + 1].data();
        for (int e = 0; e < layer.out * kTile; e += kLanes) {
          const Lanes v = load(z + e);
          store(h + e, (v > 0.0f ? v : v * slope) * load(m + e));  // LeakyReLU, then the dropout
        }
      }
    }
    // The loss (SmoothL1, beta 1) and its gradient through the sigmoid; 0 for the padding.
    float* delta = ws.delta.data();
    const float* out = ws.z[L - 1].data();
    for (int t = 0; t < kTile; ++t) {
      if (t >= valid) {
        delta[t] = 0.0f;
        continue;
      }
      const float y = sigmoid(out[t]);
      const float d = y - in.target[base + t];
      const float ad = std::abs(d);
      loss += ad < 1.0f ? 0.5 * static_cast<double>(d) * d : static_cast<double>(ad) - 0.5;
      const float dl = ad < 1.0f ? d : (d > 0 ? 1.0f : -1.0f);
      delta[t] = dl * in.inv_n * y * (1.0f - y);
    }
    for (std::size_t l = L; l-- > 0;) {
      const Layer& layer = net[l];
      gradient_tile<B>(layer.out, layer.in, ws.delta.data(), ws.h[l].data(), g.w[l].data(), g.b[l].data());
      if (l == 0) break;
      float* back = ws.back.data();
      product_tile<B>(layer.in, layer.out, layer.w.data(), 1, layer.in, ws.delta.data(), back);
      const float* m = (*in.masks)[l - 1].data() + static_cast<std::size_t>(tile) * layer.in * kTile;
      const float* z = ws.z[l - 1].data();
      for (int e = 0; e < layer.in * kTile; e += kLanes) {
        const Lanes v = load(back + e) * load(m + e);
        store(back + e, load(z + e) > 0.0f ? v : v * slope);
      }
      ws.delta.swap(ws.back);
    }
  }
  g.loss_sum = loss;
}

// The same body compiled for three instruction sets, picked at run time (the .deb runs on any x86-64).
__attribute__((target("avx512f"))) void chunk_gradient_avx512(const std::vector<Layer>& net,
                                                              const ChunkInput& in, Workspace& ws,
                                                              Gradient& g) {
  chunk_gradient_body<Avx512Blocking>(net, in, ws, g);
}

__attribute__((target("avx2"))) void chunk_gradient_avx2(const std::vector<Layer>& net, const ChunkInput& in,
                                                         Workspace& ws, Gradient& g) {
  chunk_gradient_body<Avx2Blocking>(net, in, ws, g);
}

void chunk_gradient_generic(const std::vector<Layer>& net, const ChunkInput& in, Workspace& ws, Gradient& g) {
  chunk_gradient_body<GenericBlocking>(net, in, ws, g);
}

using ChunkGradient = void (*)(const std::vector<Layer>&, const ChunkInput&, Workspace&, Gradient&);

ChunkGradient pick_kernel(TrainingKernel k) {
  __builtin_cpu_init();
  const bool avx512 = __builtin_cpu_supports("avx512f"), avx2 = __builtin_cpu_supports("avx2");
  switch (k) {
    case TrainingKernel::generic:
      return chunk_gradient_generic;
    case TrainingKernel::avx2:
      if (!avx2) throw ConfigError("learn-update: this CPU has no AVX2");
      return chunk_gradient_avx2;
    case TrainingKernel::avx512:
      if (!avx512) throw ConfigError("learn-update: this CPU has no AVX-512");
      return chunk_gradient_avx512;
    case TrainingKernel::automatic:
      break;
  }
  return avx512 ? chunk_gradient_avx512 : avx2 ? chunk_gradient_avx2 : chunk_gradient_generic;
}

double grid_value(int k, double start) {
  return start + static_cast<double>(k) * kStep;
}

// `count` distinct indices below `n` (Floyd's algorithm), in the order drawn.
std::vector<std::uint64_t> distinct_indices(sim::Rng& rng, std::uint64_t n, std::uint64_t count) {
  std::unordered_set<std::uint64_t> seen;
  std::vector<std::uint64_t> out;
  out.reserve(count);
  for (std::uint64_t j = n - count; j < n; ++j) {
    const std::uint64_t t = rng.below(j + 1);
    if (seen.insert(t).second) {
      out.push_back(t);
    } else {
      seen.insert(j);
      out.push_back(j);
    }
  }
  return out;
}

float torch_uniform(sim::Rng& rng, float bound) {
  return static_cast<float>(rng.uniform(-static_cast<double>(bound), static_cast<double>(bound)));
}

}  // namespace

std::vector<TrainingPair> read_training_pairs(const std::string& path) {
  const std::string text = read_input_file(path);
  nlohmann::json j;
  try {
    j = io::parse_json(text, path, io::JsonKind::input);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path, "", "malformed JSON" + std::string(e.id == 101 ? "" : " (a number out of range)"));
  }
  const auto data = j.is_object() ? j.find("data") : j.end();
  if (!j.is_object() || data == j.end() || !data->is_array())
    throw InputError(path, "", "expected {\"data\": [[[track_score, detection_score], label], ...]}");
  std::vector<TrainingPair> pairs;
  pairs.reserve(data->size());
  for (std::size_t i = 0; i < data->size(); ++i) {
    const auto& e = (*data)[i];
    const std::string place = "data[" + std::to_string(i) + "]";
    if (!e.is_array() || e.size() != 2 || !e[0].is_array() || e[0].size() != 2 || !e[0][0].is_number() ||
        !e[0][1].is_number() || !e[1].is_number())
      throw InputError(path, place, "expected [[track_score, detection_score], label]");
    TrainingPair p{e[0][0].get<double>(), e[0][1].get<double>(), false};
    const double label = e[1].get<double>();
    if (label != 0.0 && label != 1.0) throw InputError(path, place, "the label must be 0 or 1");
    // Scores are probabilities; anything else (1e39 is NaN as float32) would train every epoch on garbage.
    for (int k = 0; k < 2; ++k) {
      const double v = k == 0 ? p.track_score : p.detection_score;
      if (!(v >= 0.0 && v <= 1.0))
        throw InputError(path, place + "[0][" + std::to_string(k) + "]",
                         std::string(k == 0 ? "the track score" : "the detection score") +
                             " must be a number in [0, 1], got " + excerpt(e[0][k].dump()));
    }
    p.positive = label == 1.0;
    pairs.push_back(p);
  }
  return pairs;
}

void check_isotonic_bins(int bins) {
  if (bins < 1 || bins > 1000) throw ConfigError("learn-update: --bins must be in [1, 1000]");
}

void check_both_labels(const std::vector<TrainingPair>& pairs) {
  if (pairs.empty()) throw ConfigError("learn-update: no training pairs");
  const auto positive = static_cast<std::size_t>(
      std::count_if(pairs.begin(), pairs.end(), [](const TrainingPair& p) { return p.positive; }));
  if (positive == 0 || positive == pairs.size())
    throw ConfigError("learn-update: the training pairs need both labels (" + std::to_string(positive) +
                      " positive, " + std::to_string(pairs.size() - positive) + " negative)");
}

ScoreModel fit_network(const std::vector<TrainingPair>& pairs, const NetworkTrainingOptions& o) {
  check_both_labels(pairs);
  std::vector<const TrainingPair*> tp, fp;
  for (const auto& p : pairs) (p.positive ? tp : fp).push_back(&p);
  if (o.epochs < 1) throw ConfigError("learn-update: --epochs must be >= 1");
  if (o.hidden.empty() || std::any_of(o.hidden.begin(), o.hidden.end(), [](int h) { return h < 1; }))
    throw ConfigError("learn-update: hidden layer sizes must be >= 1");
  if (o.confident_pairs < 0 ||
      static_cast<std::int64_t>(o.confident_pairs) > static_cast<std::int64_t>(kHighKnots) * kLowKnots)
    throw ConfigError("learn-update: confident pair count out of range");

  sim::Rng rng(o.seed);
  std::vector<int> sizes{2};
  sizes.insert(sizes.end(), o.hidden.begin(), o.hidden.end());
  sizes.push_back(1);
  std::vector<Layer> net;
  for (std::size_t l = 0; l + 1 < sizes.size(); ++l) {
    // torch's nn.Linear initialisation: U(-1/sqrt(in), 1/sqrt(in)) for weights and biases.
    const float bound = 1.0f / std::sqrt(static_cast<float>(sizes[l]));
    Layer layer;
    layer.in = sizes[l];
    layer.out = sizes[l + 1];
    const auto weights = static_cast<std::size_t>(layer.in) * static_cast<std::size_t>(layer.out);
    layer.w.resize(weights);
    layer.b.resize(static_cast<std::size_t>(layer.out));
    for (auto& w : layer.w) w = torch_uniform(rng, bound);
    for (auto& b : layer.b) b = torch_uniform(rng, bound);
    layer.wv.assign(weights, 0.0f);
    layer.bv.assign(layer.b.size(), 0.0f);
    net.push_back(std::move(layer));
  }

  const std::size_t n_tp = tp.size(), n_fp_draw = n_tp * 3 / 4;
  const auto n_conf = static_cast<std::size_t>(o.confident_pairs);
  const std::size_t n = n_fp_draw + n_tp + 2 * n_conf;
  const std::size_t L = net.size();
  const int threads = std::clamp(o.threads, 1, kChunks);
  const float keep = 1.0f - o.dropout;
  const float scale = keep > 0 ? 1.0f / keep : 0.0f;
  const ChunkGradient chunk_gradient = pick_kernel(o.kernel);
  const int widest = *std::max_element(sizes.begin(), sizes.end());

  std::vector<float> x0(n), x1(n), target(n);
  std::vector<std::size_t> bounds(kChunks + 1);
  for (int k = 0; k <= kChunks; ++k)
    bounds[static_cast<std::size_t>(k)] = n * static_cast<std::size_t>(k) / kChunks;
  std::vector<Gradient> grads(kChunks);
  std::vector<Workspace> spaces(kChunks);
  // Dropout masks, per chunk and hidden layer: tiles x units x kTile (0 in the padding of the last tile).
  std::vector<std::vector<std::vector<float>>> masks(kChunks, std::vector<std::vector<float>>(L - 1));
  for (int k = 0; k < kChunks; ++k) {
    const auto ku = static_cast<std::size_t>(k);
    Gradient& g = grads[ku];
    for (const auto& layer : net) {
      g.w.emplace_back(layer.w.size(), 0.0f);
      g.b.emplace_back(layer.b.size(), 0.0f);
    }
    Workspace& ws = spaces[ku];
    for (std::size_t l = 0; l < L; ++l) {
      ws.h.emplace_back(static_cast<std::size_t>(sizes[l]) * kTile, 0.0f);
      ws.z.emplace_back(static_cast<std::size_t>(sizes[l + 1]) * kTile, 0.0f);
    }
    ws.delta.assign(static_cast<std::size_t>(widest) * kTile, 0.0f);
    ws.back.assign(ws.delta.size(), 0.0f);
    const std::size_t tiles = (bounds[ku + 1] - bounds[ku] + kTile - 1) / kTile;
    for (std::size_t l = 0; l + 1 < L; ++l)
      masks[ku][l].assign(tiles * static_cast<std::size_t>(net[l].out) * kTile, 0.0f);
  }
  std::vector<std::uint64_t> tp_idx(n_tp);
  // The mask of 8 rows for each byte of random bits.
  std::vector<std::array<float, 8>> byte_masks(256);
  for (std::size_t v = 0; v < 256; ++v)
    for (std::size_t t = 0; t < 8; ++t)
      byte_masks[v][t] = (v >> t) & 1u ? (o.dropout <= 0.0f ? 1.0f : scale) : 0.0f;

  for (int epoch = 0; epoch < o.epochs; ++epoch) {
    throw_if_interrupted();  // between epochs no worker runs: SIGINT/SIGTERM stop within one epoch
    // The batch: false positives, true positives, the confident pairs (lsuf_train.py's order).
    for (auto& i : tp_idx) i = rng.below(n_tp);
    std::size_t row = 0;
    const auto put = [&](double t, double d, float label) {
      x0[row] = static_cast<float>(t);
      x1[row] = static_cast<float>(d);
      target[row] = label;
      ++row;
    };
    for (std::size_t k = 0; k < n_fp_draw; ++k) {
      const std::uint64_t i = fp.size() >= n_tp ? tp_idx[k] : rng.below(fp.size());
      put(static_cast<float>(fp[i]->track_score), static_cast<float>(fp[i]->detection_score), 0.0f);
    }
    for (const auto i : tp_idx)
      put(static_cast<float>(tp[i]->track_score), static_cast<float>(tp[i]->detection_score), 1.0f);
    const std::uint64_t grid = static_cast<std::uint64_t>(kHighKnots) * kLowKnots;
    for (const auto r : distinct_indices(rng, grid, n_conf))
      put(grid_value(static_cast<int>(r / kLowKnots), kHighStart),
          grid_value(static_cast<int>(r % kLowKnots), kLowStart), 1.0f);
    for (const auto r : distinct_indices(rng, grid, n_conf))
      put(grid_value(static_cast<int>(r / kHighKnots), kLowStart),
          grid_value(static_cast<int>(r % kHighKnots), kHighStart), 1.0f);
    // Dropout masks: one random bit per unit and row, drawn in chunk, layer, tile and unit order, a 64-bit
    // number for each 64 rows of a unit in a tile (none for the padding).
    static_assert(kTile % 64 == 0, "64 rows a random number");
    for (int k = 0; k < kChunks; ++k) {
      const auto ku = static_cast<std::size_t>(k);
      const std::size_t rows = bounds[ku + 1] - bounds[ku];
      for (std::size_t l = 0; l + 1 < L; ++l) {
        float* m = masks[ku][l].data();
        const auto units = static_cast<std::size_t>(net[l].out);
        for (std::size_t base = 0; base < rows; base += kTile) {
          for (std::size_t u = 0; u < units; ++u, m += kTile) {
            for (std::size_t group = 0; group < kTile; group += 64) {
              const std::size_t first = base + group,
                                valid = first < rows ? std::min<std::size_t>(64, rows - first) : 0;
              std::uint64_t bits = 0;  // keep with probability 1/2 (dropout 0.5)
              if (valid > 0) bits = o.dropout <= 0.0f ? ~std::uint64_t{0} : rng.next_u64();
              if (valid < 64) bits &= (std::uint64_t{1} << valid) - 1;
              for (std::size_t byte = 0; byte < 8; ++byte)
                std::memcpy(m + group + 8 * byte, byte_masks[(bits >> (8 * byte)) & 0xffu].data(),
                            8 * sizeof(float));
            }
          }
        }
      }
    }
    const auto run_chunk = [&](int k) {
      const auto ku = static_cast<std::size_t>(k);
      const std::size_t begin = bounds[ku];
      const ChunkInput in{x0.data() + begin,
                          x1.data() + begin,
                          target.data() + begin,
                          static_cast<int>(bounds[ku + 1] - begin),
                          &masks[ku],
                          o.negative_slope,
                          1.0f / static_cast<float>(n)};
      chunk_gradient(net, in, spaces[ku], grads[ku]);
    };
    if (threads == 1) {
      for (int k = 0; k < kChunks; ++k) run_chunk(k);
    } else {
      ThreadGroup pool("the training's gradient chunks");  // each ends with its chunks
      for (int t = 0; t < threads; ++t) {
        pool.start([&, t] {
          for (int k = t; k < kChunks; k += threads) run_chunk(k);
        });
      }
      pool.join();
    }
    double loss = 0;
    for (const auto& g : grads) loss += g.loss_sum;
    if (o.progress) o.progress(epoch, loss / static_cast<double>(n));
    // The chunks' gradients summed in chunk order, then torch.optim.SGD with momentum, no dampening:
    // v = momentum v + g; p -= lr v.
    const auto step = [&](std::vector<float>& p, std::vector<float>& v, auto part) {
      for (std::size_t e = 0; e < p.size(); ++e) {
        float gsum = part(grads[0])[e];
        for (std::size_t k = 1; k < kChunks; ++k) gsum += part(grads[k])[e];
        v[e] = o.momentum * v[e] + gsum;
        p[e] -= o.learning_rate * v[e];
      }
    };
    for (std::size_t l = 0; l < L; ++l) {
      step(net[l].w, net[l].wv, [l](const Gradient& g) -> const std::vector<float>& { return g.w[l]; });
      step(net[l].b, net[l].bv, [l](const Gradient& g) -> const std::vector<float>& { return g.b[l]; });
    }
  }

  std::vector<DenseLayer> layers;
  for (std::size_t l = 0; l < L; ++l) {
    DenseLayer d;
    d.in = net[l].in;
    d.out = net[l].out;
    d.weight = net[l].w;
    d.bias = net[l].b;
    d.activation = l + 1 < L ? Activation::leaky_relu : Activation::sigmoid;
    d.negative_slope = o.negative_slope;
    layers.push_back(std::move(d));
  }
  return ScoreModel(std::move(layers));
}

namespace {

// Weighted pool-adjacent-violators: the non-decreasing sequence nearest to `v` (weights `w`).
void isotonic_1d(std::vector<double>& v, const std::vector<double>& w) {
  struct Block {
    double sum, weight;
    std::size_t count;
  };
  std::vector<Block> blocks;
  for (std::size_t i = 0; i < v.size(); ++i) {
    blocks.push_back({v[i] * w[i], w[i], 1});
    while (blocks.size() > 1) {
      const Block& b = blocks.back();
      const Block& a = blocks[blocks.size() - 2];
      if (a.sum / a.weight <= b.sum / b.weight) break;
      const Block merged{a.sum + b.sum, a.weight + b.weight, a.count + b.count};
      blocks.pop_back();
      blocks.back() = merged;
    }
  }
  std::size_t i = 0;
  for (const Block& b : blocks)
    for (std::size_t k = 0; k < b.count; ++k) v[i++] = b.sum / b.weight;
}

}  // namespace

ScoreModel fit_isotonic_table(const std::vector<TrainingPair>& pairs, int bins) {
  check_isotonic_bins(bins);
  // As the network: a table of one label is a constant, not a model of the pairs.
  check_both_labels(pairs);
  const auto n = static_cast<std::size_t>(bins + 1);
  std::vector<double> pos(n * n, 0.0), weight(n * n, 0.0);
  double total_pos = 0;
  for (const auto& p : pairs) {
    const auto knot = [&](double s) {
      return static_cast<std::size_t>(
          std::lround(std::clamp(static_cast<double>(static_cast<float>(s)), 0.0, 1.0) * bins));
    };
    const std::size_t k = knot(p.track_score) * n + knot(p.detection_score);
    weight[k] += 1;
    pos[k] += p.positive ? 1 : 0;
    total_pos += p.positive ? 1 : 0;
  }
  const double prior = total_pos / static_cast<double>(pairs.size());
  std::vector<double> value(n * n), w(n * n);
  for (std::size_t k = 0; k < n * n; ++k) {
    w[k] = weight[k] + 0.5;  // half a pair of the overall rate: empty knots stay defined
    value[k] = (pos[k] + 0.5 * prior) / w[k];
  }
  // Alternating row and column isotonic passes, then a running maximum down the columns, which keeps the
  // rows non-decreasing and makes the columns so.
  std::vector<double> line(n), lw(n);
  for (int pass = 0; pass < 50; ++pass) {
    for (std::size_t r = 0; r < n; ++r) {
      for (std::size_t c = 0; c < n; ++c) line[c] = value[r * n + c], lw[c] = w[r * n + c];
      isotonic_1d(line, lw);
      for (std::size_t c = 0; c < n; ++c) value[r * n + c] = line[c];
    }
    for (std::size_t c = 0; c < n; ++c) {
      for (std::size_t r = 0; r < n; ++r) line[r] = value[r * n + c], lw[r] = w[r * n + c];
      isotonic_1d(line, lw);
      for (std::size_t r = 0; r < n; ++r) value[r * n + c] = line[r];
    }
  }
  for (std::size_t r = 1; r < n; ++r)
    for (std::size_t c = 0; c < n; ++c) value[r * n + c] = std::max(value[r * n + c], value[(r - 1) * n + c]);
  ScoreTable table;
  table.bins = bins;
  for (const double v : value) table.values.push_back(static_cast<float>(v));
  return ScoreModel(std::move(table));
}

PairFit evaluate_pairs(const ScoreModel& model, const std::vector<TrainingPair>& pairs) {
  PairFit f;
  if (pairs.empty()) return f;
  std::size_t right = 0;
  for (const auto& p : pairs) {
    const double y = model.score(p.track_score, p.detection_score);
    const double d = std::abs(y - (p.positive ? 1.0 : 0.0));
    f.loss += d < 1 ? 0.5 * d * d : d - 0.5;
    right += (y >= 0.5) == p.positive ? 1 : 0;
  }
  f.loss /= static_cast<double>(pairs.size());
  f.accuracy = static_cast<double>(right) / static_cast<double>(pairs.size());
  return f;
}

}  // namespace scoretrack::tracking
