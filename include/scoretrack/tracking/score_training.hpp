#pragma once
// Training of the learned score update (`scoretrack learn-update`), from CBMOT's training pairs
// (train_data_2input.json: {"data": [[[track_score, detection_score], label], ...]}, label 1 for a match
// whose detection is a true positive, 0 otherwise).
//
// fit_network follows CBMOT's lsuf_train.py: 2 -> 4 x 100 (LeakyReLU 0.01, dropout 0.5 while training) -> 1
// (sigmoid), SmoothL1 loss, SGD (lr 0.01, momentum 0.9), one full batch per epoch made of n true positives
// drawn with replacement, 0.75 n false positives, and 2 x 5000 "confident" pairs drawn without replacement
// from the grids where one of the two scores is >= 0.94 (label 1). CBMOT indexes the false positives with
// the first 0.75 n true-positive draws; with fewer false positives than true positives (where CBMOT's
// script fails) they are drawn uniformly instead. Random numbers come from sim::Rng (seeded): the same
// seed gives the same weights on every platform and for every thread count (the batch is cut into fixed
// chunks whose gradients are summed in order, and every sum has one fixed order whatever the instruction
// set).
//
// fit_isotonic_table is the cheap alternative: the fraction of true positives on a grid of (track,
// detection) cells, made monotone non-decreasing in both scores by isotonic regression, evaluated with
// bilinear interpolation.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "scoretrack/tracking/score_model.hpp"

namespace scoretrack::tracking {

struct TrainingPair {
  double track_score = 0;  // the tracklet's score (CBMOT: before the decay)
  double detection_score = 0;
  bool positive = false;
};

// Reads CBMOT's file; InputError naming the file and the pair index for anything else.
std::vector<TrainingPair> read_training_pairs(const std::string& path);

// The gradient kernels: `automatic` takes the AVX-512 or else the AVX2 version where the CPU has it;
// `generic` is the baseline x86-64 (SSE2) one. All give the same bits (a test checks it); asking for one
// the CPU lacks is a ConfigError.
enum class TrainingKernel { automatic, generic, avx2, avx512 };

struct NetworkTrainingOptions {
  int epochs = 1051;  // lsuf_train.py saves the model of epoch index 1050
  std::uint64_t seed = 0;
  std::vector<int> hidden{100, 100, 100, 100};
  float negative_slope = 0.01f;
  float dropout = 0.5f;
  float learning_rate = 0.01f;
  float momentum = 0.9f;
  int confident_pairs = 5000;                         // per grid and epoch
  int threads = 2;                                    // speed only: the result does not depend on it
  TrainingKernel kernel = TrainingKernel::automatic;  // speed only, as threads
  // Called after each epoch with its loss (before the step).
  std::function<void(int epoch, double loss)> progress;
};

// ConfigError unless `bins` is in [1, 1000] (--bins of the isotonic table).
void check_isotonic_bins(int bins);
// ConfigError when the pairs are empty or all of one label: neither method can learn from them.
void check_both_labels(const std::vector<TrainingPair>& pairs);

ScoreModel fit_network(const std::vector<TrainingPair>& pairs, const NetworkTrainingOptions& options);

// A (bins + 1) x (bins + 1) grid of knots over [0, 1]^2, each pair counted at its nearest knot; half a
// pseudo-pair of the overall true-positive rate per knot keeps empty knots defined.
ScoreModel fit_isotonic_table(const std::vector<TrainingPair>& pairs, int bins = 20);

// The mean SmoothL1 loss of a model on pairs (no augmentation), and the fraction classified right at 0.5.
struct PairFit {
  double loss = 0;
  double accuracy = 0;
};
PairFit evaluate_pairs(const ScoreModel& model, const std::vector<TrainingPair>& pairs);

}  // namespace scoretrack::tracking
