#include "scoretrack/tune/coordinate_search.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "scoretrack/core/error.hpp"

namespace scoretrack::tune {
namespace {

// A score is better only by more than rounding noise; NaN (no GT) never is.
bool better(double a, double b) {
  return std::isfinite(a) && (!std::isfinite(b) || a > b + 1e-12);
}

std::string number_text(double v) {
  return fmt::format("{}", v);
}

double step_of(const SearchKey& k, std::size_t round) {
  double s = k.first_step;
  for (std::size_t r = 0; r < round; ++r) s = k.multiplicative ? std::sqrt(s) : s / 2;
  return s;
}

// `config` with `key` set to `value` for the classes in `classes` (per-class keys) or shared; nullopt
// when the value is refused (out of the key's range).
std::optional<tracking::TrackerConfig> with_value(
    tracking::TrackerConfig config, const SearchKey& key,
    const std::array<std::optional<double>, kNumTrackingClasses>& values, std::optional<double> shared) {
  try {
    if (key.per_class) {
      for (std::size_t c = 0; c < kNumTrackingClasses; ++c) {
        if (values[c])
          tracking::set_parameter(config, key.name + "." + std::string(kClassNames[c]),
                                  number_text(*values[c]));
      }
    } else if (shared) {
      tracking::set_parameter(config, key.name, number_text(*shared));
    }
    tracking::validate(config);
  } catch (const ConfigError&) {
    return std::nullopt;
  }
  return config;
}

}  // namespace

std::vector<SearchKey> kalman_search_keys() {
  return {
      {"kalman.r_pos", true, true, 2.0, 0.02, 20.0},
      {"kalman.gate", true, true, 2.0, 0.1, 100.0},
      {"kalman.r_vel", true, true, 2.0, 0.02, 50.0},
      {"kalman.q_acc", true, true, 2.0, 0.05, 50.0},
      {"kalman.search_radius", true, true, 1.6, 0.5, 60.0},
      {"kalman.score_floor", true, false, 0.1, 0.0, 0.9},
      {"kalman.high_score", true, false, 0.1, 0.0, 0.9},
      {"decay", false, false, 0.05, 0.0, 0.5},
      {"activation_threshold", false, false, 0.1, 0.0, 1.0},
  };
}

std::vector<SearchKey> kalman_search_keys(const tracking::TrackerConfig& base) {
  std::vector<SearchKey> keys = kalman_search_keys();
  if (base.lifecycle == tracking::Lifecycle::count)
    std::erase_if(keys, [](const SearchKey& k) { return k.name == "decay"; });
  return keys;
}

double key_value(const tracking::TrackerConfig& config, const std::string& key) {
  // Through the config's JSON, so every sweepable key reads back the way set_parameter writes it.
  nlohmann::json j = tracking::to_json(config);
  std::size_t start = 0;
  for (;;) {
    const auto dot = key.find('.', start);
    const std::string part = key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (!j.is_object() || !j.contains(part)) throw Error("tune: the config has no key " + key);
    j = j[part];
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  if (j.is_null()) return 0.0;  // a disabled threshold searches from 0
  if (!j.is_number()) throw Error("tune: key " + key + " is not a number");
  return j.get<double>();
}

SearchResult coordinate_search(const tracking::TrackerConfig& start, const Score& start_score,
                               const std::vector<SearchKey>& keys, const BatchEvaluator& evaluate,
                               std::size_t max_rounds,
                               const std::function<void(const SearchProgress&)>& progress) {
  SearchResult best{start, start_score, 0, 0, false};
  // Pattern search: a key's step narrows only in a round where moving it helped no class.
  std::vector<std::size_t> level(keys.size(), 0);
  for (std::size_t round = 0; round < max_rounds && !best.budget_spent; ++round) {
    for (std::size_t key_index = 0; key_index < keys.size(); ++key_index) {
      const SearchKey& key = keys[key_index];
      const double step = step_of(key, level[key_index]);
      const std::string before = tracking::to_json(best.config).dump();
      // Two candidates, each moving every class (or the shared value) the same way.
      std::vector<tracking::TrackerConfig> candidates;
      for (const int dir : {-1, +1}) {
        std::array<std::optional<double>, kNumTrackingClasses> values{};
        std::optional<double> shared;
        const auto moved = [&](double v) {
          const double m = key.multiplicative ? (dir > 0 ? v * step : v / step) : v + dir * step;
          return std::clamp(m, key.lo, key.hi);
        };
        if (key.per_class) {
          for (std::size_t c = 0; c < kNumTrackingClasses; ++c) {
            const auto cls = static_cast<ObjectClass>(c);
            if (!best.config.output_classes.contains(cls)) continue;
            values[c] = moved(key_value(best.config, key.name + "." + std::string(kClassNames[c])));
          }
        } else {
          shared = moved(key_value(best.config, key.name));
        }
        if (auto c = with_value(best.config, key, values, shared)) candidates.push_back(std::move(*c));
      }
      if (candidates.empty()) {
        ++level[key_index];
        continue;
      }
      const auto scores = evaluate(candidates);
      best.evaluations +=
          std::count_if(scores.begin(), scores.end(), [](const auto& s) { return s.has_value(); });
      if (std::any_of(scores.begin(), scores.end(), [](const auto& s) { return !s; })) {
        best.budget_spent = true;
        break;
      }
      // Per class: the candidate that scored best for that class; shared keys: the best overall.
      tracking::TrackerConfig composed = best.config;
      bool changed = false;
      if (key.per_class) {
        std::array<std::optional<double>, kNumTrackingClasses> values{};
        for (std::size_t c = 0; c < kNumTrackingClasses; ++c) {
          double top = best.score.classes[c];
          for (std::size_t i = 0; i < candidates.size(); ++i) {
            if (better(scores[i]->classes[c], top)) {
              top = scores[i]->classes[c];
              values[c] = key_value(candidates[i], key.name + "." + std::string(kClassNames[c]));
            }
          }
          changed = changed || values[c].has_value();
        }
        if (changed) {
          if (auto c = with_value(best.config, key, values, std::nullopt)) composed = std::move(*c);
        }
      } else {
        double top = best.score.overall;
        for (std::size_t i = 0; i < candidates.size(); ++i) {
          if (better(scores[i]->overall, top)) {
            top = scores[i]->overall;
            composed = candidates[i];
            changed = true;
          }
        }
      }
      if (changed) {
        // The composition is scored itself: classes interact a little (empty frames, the box limit).
        std::optional<Score> composed_score;
        std::size_t single = candidates.size();
        for (std::size_t i = 0; i < candidates.size(); ++i) {
          if (tracking::to_json(candidates[i]) == tracking::to_json(composed)) single = i;
        }
        if (single < candidates.size()) {
          composed_score = scores[single];
        } else {
          const auto s = evaluate({composed});
          if (!s.front()) {
            best.budget_spent = true;
            break;
          }
          ++best.evaluations;
          composed_score = s.front();
        }
        if (better(composed_score->overall, best.score.overall)) {
          best.config = std::move(composed);
          best.score = *composed_score;
        } else {
          // Keep the better single candidate, if any beats the current config overall.
          for (std::size_t i = 0; i < candidates.size(); ++i) {
            if (better(scores[i]->overall, best.score.overall)) {
              best.config = candidates[i];
              best.score = *scores[i];
            }
          }
        }
      }
      if (tracking::to_json(best.config).dump() == before) ++level[key_index];
      if (progress) progress({round, key.name, best.evaluations, best.score.overall});
    }
    if (!best.budget_spent) best.rounds = round + 1;
  }
  return best;
}

}  // namespace scoretrack::tune
