#pragma once
// How a matched tracklet's score is refined (Benbarka et al. 2021): a = the new detection's score,
// b = the tracklet's score after the per-frame decay. `learned` (CBMOT's network, Gherri et al. 2021) needs
// its model: refine_score (tracker_config.hpp) evaluates it; fuse_scores covers the closed forms.
#include <algorithm>
#include <optional>
#include <string_view>

namespace scoretrack::tracking {

enum class ScoreUpdate { multiplication, parallel_addition, addition, max, learned };

constexpr double fuse_scores(ScoreUpdate f, double a, double b) {
  switch (f) {
    case ScoreUpdate::multiplication:
      return 1.0 - (1.0 - a) * (1.0 - b);
    case ScoreUpdate::parallel_addition: {
      const double denom = (1.0 - a) + (1.0 - b);
      // CBMOT divides 0 by 0 here and gets NaN; the limit of the formula is 1.
      if (denom == 0.0) return 1.0;
      return 1.0 - ((1.0 - a) * (1.0 - b)) / denom;
    }
    case ScoreUpdate::addition:
      return std::clamp(a + b, 0.0, 1.0);
    case ScoreUpdate::max:
      return std::max(a, b);
    case ScoreUpdate::learned:
      break;
  }
  return a;
}

// Accepts our short names and CBMOT's long ones.
constexpr std::optional<ScoreUpdate> parse_score_update(std::string_view s) {
  if (s == "mul" || s == "multiplication") return ScoreUpdate::multiplication;
  if (s == "parallel" || s == "parallel_addition") return ScoreUpdate::parallel_addition;
  if (s == "add" || s == "addition") return ScoreUpdate::addition;
  if (s == "max") return ScoreUpdate::max;
  if (s == "learned" || s == "nn") return ScoreUpdate::learned;
  return std::nullopt;
}

constexpr std::string_view score_update_name(ScoreUpdate f) {
  switch (f) {
    case ScoreUpdate::multiplication:
      return "mul";
    case ScoreUpdate::parallel_addition:
      return "parallel";
    case ScoreUpdate::addition:
      return "add";
    case ScoreUpdate::max:
      return "max";
    case ScoreUpdate::learned:
      return "learned";
  }
  return "mul";
}

}  // namespace scoretrack::tracking
