#include "scoretrack/tracking/score_training.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>
#include <unordered_set>

#include "scoretrack/core/error.hpp"
#include "scoretrack/sim/random.hpp"

namespace scoretrack::tracking {
namespace {

using Matrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic>;  // column-major: one column per row
using Vector = Eigen::Matrix<float, Eigen::Dynamic, 1>;

// The batch is cut into this many chunks whatever the thread count, so that the summed gradient (and so
// the trained weights) do not depend on it.
constexpr int kChunks = 4;

// lsuf_train.py's grids: np.mgrid[0.94:1:0.0001, 0.1:1:0.0001] (601 x 9000 points) and its transpose.
constexpr int kHighKnots = 601, kLowKnots = 9000;
constexpr double kStep = 0.0001, kHighStart = 0.94, kLowStart = 0.1;

struct Layer {
  Matrix w;  // out x in
  Vector b;
  Matrix w_velocity;
  Vector b_velocity;
};

struct Gradient {
  std::vector<Matrix> w;
  std::vector<Vector> b;
  double loss_sum = 0;
};

// One chunk of the batch through the network and back: the gradient of the summed loss over `n_total`.
void chunk_gradient(const std::vector<Layer>& net, const Matrix& x, const Vector& target,
                    const std::vector<Matrix>& masks, float slope, std::size_t n_total, Gradient& g) {
  const std::size_t L = net.size();
  std::vector<Matrix> z(L), h(L + 1);
  h[0] = x;
  for (std::size_t l = 0; l < L; ++l) {
    z[l].noalias() = net[l].w * h[l];
    z[l].colwise() += net[l].b;
    if (l + 1 < L) {
      h[l + 1] = z[l].unaryExpr([slope](float v) { return v > 0.0f ? v : v * slope; });
      h[l + 1].array() *= masks[l].array();
    } else {
      h[l + 1] = z[l].unaryExpr([](float v) { return 1.0f / (1.0f + std::exp(-v)); });
    }
  }
  const float inv_n = 1.0f / static_cast<float>(n_total);
  const Eigen::Index cols = x.cols();
  Matrix delta(1, cols);
  double loss = 0;
  for (Eigen::Index c = 0; c < cols; ++c) {
    const float y = h[L](0, c);
    const float d = y - target(c);
    const float ad = std::abs(d);
    loss += ad < 1.0f ? 0.5 * static_cast<double>(d) * d : static_cast<double>(ad) - 0.5;
    const float dl = ad < 1.0f ? d : (d > 0 ? 1.0f : -1.0f);
    delta(0, c) = dl * inv_n * y * (1.0f - y);  // through the sigmoid
  }
  g.loss_sum = loss;
  for (std::size_t l = L; l-- > 0;) {
    g.w[l].noalias() = delta * h[l].transpose();
    g.b[l] = delta.rowwise().sum();
    if (l == 0) break;
    Matrix back = net[l].w.transpose() * delta;
    back.array() *= masks[l - 1].array();
    const Matrix& zl = z[l - 1];
    for (Eigen::Index k = 0; k < back.size(); ++k) {
      if (!(zl.data()[k] > 0.0f)) back.data()[k] *= slope;
    }
    delta.swap(back);
  }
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
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "cannot open the training pairs");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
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
    if (!std::isfinite(p.track_score) || !std::isfinite(p.detection_score))
      throw InputError(path, place, "scores must be finite");
    p.positive = label == 1.0;
    pairs.push_back(p);
  }
  return pairs;
}

ScoreModel fit_network(const std::vector<TrainingPair>& pairs, const NetworkTrainingOptions& o) {
  std::vector<const TrainingPair*> tp, fp;
  for (const auto& p : pairs) (p.positive ? tp : fp).push_back(&p);
  if (tp.empty() || fp.empty())
    throw ConfigError("learn-update: the training pairs need both labels (" + std::to_string(tp.size()) +
                      " positive, " + std::to_string(fp.size()) + " negative)");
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
    layer.w.resize(sizes[l + 1], sizes[l]);
    layer.b.resize(sizes[l + 1]);
    for (Eigen::Index r = 0; r < layer.w.rows(); ++r)
      for (Eigen::Index c = 0; c < layer.w.cols(); ++c) layer.w(r, c) = torch_uniform(rng, bound);
    for (Eigen::Index r = 0; r < layer.b.size(); ++r) layer.b(r) = torch_uniform(rng, bound);
    layer.w_velocity = Matrix::Zero(layer.w.rows(), layer.w.cols());
    layer.b_velocity = Vector::Zero(layer.b.size());
    net.push_back(std::move(layer));
  }

  const std::size_t n_tp = tp.size(), n_fp_draw = n_tp * 3 / 4;
  const auto n_conf = static_cast<std::size_t>(o.confident_pairs);
  const std::size_t n = n_fp_draw + n_tp + 2 * n_conf;
  const std::size_t L = net.size();
  const int threads = std::clamp(o.threads, 1, kChunks);
  const float keep = 1.0f - o.dropout;
  const float scale = keep > 0 ? 1.0f / keep : 0.0f;

  Matrix x(2, static_cast<Eigen::Index>(n));
  Vector target(static_cast<Eigen::Index>(n));
  std::vector<Gradient> grads(kChunks);
  for (auto& g : grads) {
    for (const auto& layer : net) {
      g.w.push_back(Matrix::Zero(layer.w.rows(), layer.w.cols()));
      g.b.push_back(Vector::Zero(layer.b.size()));
    }
  }
  std::vector<std::vector<Matrix>> masks(kChunks, std::vector<Matrix>(L - 1));
  std::vector<std::size_t> bounds(kChunks + 1);
  for (int k = 0; k <= kChunks; ++k)
    bounds[static_cast<std::size_t>(k)] = n * static_cast<std::size_t>(k) / kChunks;

  for (int epoch = 0; epoch < o.epochs; ++epoch) {
    // The batch: false positives, true positives, the confident pairs (lsuf_train.py's order).
    std::vector<std::uint64_t> tp_idx(n_tp);
    for (auto& i : tp_idx) i = rng.below(n_tp);
    Eigen::Index col = 0;
    const auto put = [&](double t, double d, float label) {
      x(0, col) = static_cast<float>(t);
      x(1, col) = static_cast<float>(d);
      target(col) = label;
      ++col;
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
    // Dropout masks: one random bit per unit and row, drawn in chunk order.
    for (int k = 0; k < kChunks; ++k) {
      const auto cols = static_cast<Eigen::Index>(bounds[static_cast<std::size_t>(k) + 1] -
                                                  bounds[static_cast<std::size_t>(k)]);
      for (std::size_t l = 0; l + 1 < L; ++l) {
        Matrix& m = masks[static_cast<std::size_t>(k)][l];
        m.resize(net[l].w.rows(), cols);
        std::uint64_t bits = 0;
        int left = 0;
        for (Eigen::Index e = 0; e < m.size(); ++e) {
          if (o.dropout <= 0.0f) {
            m.data()[e] = 1.0f;
            continue;
          }
          if (left == 0) {
            bits = rng.next_u64();
            left = 64;
          }
          m.data()[e] = (bits & 1u) ? scale : 0.0f;  // keep with probability 1/2 (dropout 0.5)
          bits >>= 1;
          --left;
        }
      }
    }
    const auto run_chunk = [&](int k) {
      const auto begin = static_cast<Eigen::Index>(bounds[static_cast<std::size_t>(k)]);
      const auto cols = static_cast<Eigen::Index>(bounds[static_cast<std::size_t>(k) + 1]) - begin;
      chunk_gradient(net, x.middleCols(begin, cols), target.segment(begin, cols),
                     masks[static_cast<std::size_t>(k)], o.negative_slope, n,
                     grads[static_cast<std::size_t>(k)]);
    };
    if (threads == 1) {
      for (int k = 0; k < kChunks; ++k) run_chunk(k);
    } else {
      std::vector<std::thread> pool;
      for (int t = 0; t < threads; ++t) {
        pool.emplace_back([&, t] {
          for (int k = t; k < kChunks; k += threads) run_chunk(k);
        });
      }
      for (auto& th : pool) th.join();
    }
    double loss = 0;
    for (const auto& g : grads) loss += g.loss_sum;
    if (o.progress) o.progress(epoch, loss / static_cast<double>(n));
    for (std::size_t l = 0; l < L; ++l) {
      Matrix gw = grads[0].w[l];
      Vector gb = grads[0].b[l];
      for (int k = 1; k < kChunks; ++k) {
        gw += grads[static_cast<std::size_t>(k)].w[l];
        gb += grads[static_cast<std::size_t>(k)].b[l];
      }
      // torch.optim.SGD with momentum, no dampening: v = momentum v + g; p -= lr v.
      net[l].w_velocity = o.momentum * net[l].w_velocity + gw;
      net[l].b_velocity = o.momentum * net[l].b_velocity + gb;
      net[l].w -= o.learning_rate * net[l].w_velocity;
      net[l].b -= o.learning_rate * net[l].b_velocity;
    }
  }

  std::vector<DenseLayer> layers;
  for (std::size_t l = 0; l < L; ++l) {
    DenseLayer d;
    d.in = static_cast<int>(net[l].w.cols());
    d.out = static_cast<int>(net[l].w.rows());
    for (int r = 0; r < d.out; ++r)
      for (int c = 0; c < d.in; ++c) d.weight.push_back(net[l].w(r, c));
    d.bias.assign(net[l].b.data(), net[l].b.data() + net[l].b.size());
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
  if (bins < 1 || bins > 1000) throw ConfigError("learn-update: --bins must be in [1, 1000]");
  if (pairs.empty()) throw ConfigError("learn-update: no training pairs");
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
