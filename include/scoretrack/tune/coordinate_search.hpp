#pragma once
// The budgeted search of `tune`: a coordinate search with per-class selection. The tracker's classes are
// associated separately, so one evaluation of a candidate (a key changed for every class at once) scores
// every class: each class keeps the value that scored best for it. Each round tries every key in turn
// with two candidates around the current value (x/÷ a factor, or ± a step); a key's factor narrows (its
// square root, half the step) after a round in which moving it helped no class.
// Derivative-free, deterministic (the same evaluations give the same path), and stoppable after any
// evaluation.
#include <array>
#include <chrono>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "scoretrack/core/classes.hpp"
#include "scoretrack/tracking/tracker_config.hpp"

namespace scoretrack::tune {

// The scores of one evaluated config: per tracking class (NaN where the class has no GT) and overall.
struct Score {
  std::array<double, kNumTrackingClasses> classes{};
  double overall = 0.0;
};

// Evaluates configs (two at a time where it can: `batch` may run them in parallel). nullopt entries are
// configs the evaluator declined because the budget is spent.
using BatchEvaluator =
    std::function<std::vector<std::optional<Score>>(const std::vector<tracking::TrackerConfig>&)>;

struct SearchKey {
  std::string name;     // a tracker config key: "kalman.r_pos" (per class) or "decay" (shared)
  bool per_class;       // name + "." + class for every written class
  bool multiplicative;  // candidates value x/÷ factor; else value ± step
  double first_step;    // the first factor (> 1) or step
  double lo, hi;        // candidates are clamped into [lo, hi]
};

// Kalman tracker keys: measurement and process noise, gate and search radius, score floor, the two-stage
// split, and the shared decay and activation threshold.
std::vector<SearchKey> kalman_search_keys();
// The keys worth searching from `base`: kalman_search_keys() without decay when base's lifecycle is count
// (where decay acts not and validate refuses any value but 0).
std::vector<SearchKey> kalman_search_keys(const tracking::TrackerConfig& base);

struct SearchProgress {
  std::size_t round = 0;
  std::string key;
  std::size_t evaluations = 0;
  double best_overall = 0.0;
};

struct SearchResult {
  tracking::TrackerConfig config;
  Score score;
  std::size_t evaluations = 0;
  std::size_t rounds = 0;  // rounds completed
  bool budget_spent = false;
};

// Starts from `start` (scored `start_score`). `max_rounds` bounds the work when the budget does not.
SearchResult coordinate_search(const tracking::TrackerConfig& start, const Score& start_score,
                               const std::vector<SearchKey>& keys, const BatchEvaluator& evaluate,
                               std::size_t max_rounds,
                               const std::function<void(const SearchProgress&)>& progress = {});

// The current value of a key (for a class) in a config, as set_parameter reads it back.
double key_value(const tracking::TrackerConfig& config, const std::string& key);

}  // namespace scoretrack::tune
