#include "scoretrack/tracking/training_pairs.hpp"

#include <cmath>

#include "scoretrack/eval/python_json.hpp"

namespace scoretrack::tracking {

void append_training_pairs(std::span<const MatchRecord> matches, std::span<const eval::CbmotGtBox> truth,
                           const std::array<double, kNumDetectionClasses>& gates,
                           std::vector<TrainingPair>& out) {
  std::vector<unsigned char> taken(matches.size(), 0);
  std::vector<std::size_t> true_positives;
  for (const auto& g : truth) {
    const double gate = static_cast<float>(gates[class_index(g.cls)]);
    // greedy_assignment: the first smallest distance of the row among the valid, untaken detections.
    std::size_t best = matches.size();
    double best_d = 0;
    for (std::size_t j = 0; j < matches.size(); ++j) {
      if (taken[j] || matches[j].cls != g.cls) continue;
      const double dx = static_cast<double>(matches[j].x) - g.x;
      const double dy = static_cast<double>(matches[j].y) - g.y;
      const double d = std::sqrt(dx * dx + dy * dy);
      if (d > gate || !(d < 1e16)) continue;
      if (best == matches.size() || d < best_d) {
        best = j;
        best_d = d;
      }
    }
    if (best == matches.size()) continue;
    taken[best] = 1;
    true_positives.push_back(best);
  }
  for (const std::size_t j : true_positives)
    out.push_back({matches[j].track_score, matches[j].detection_score, true});
  for (std::size_t j = 0; j < matches.size(); ++j) {
    if (!taken[j]) out.push_back({matches[j].track_score, matches[j].detection_score, false});
  }
}

std::string training_pairs_json(const std::vector<TrainingPair>& pairs) {
  std::string s = "{\"data\": [";
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    if (i) s += ", ";
    s += "[[";
    s += eval::python_float(pairs[i].track_score);
    s += ", ";
    s += eval::python_float(pairs[i].detection_score);
    s += "], ";
    s += pairs[i].positive ? "1.0" : "0.0";
    s += "]";
  }
  s += "]}";
  return s;
}

}  // namespace scoretrack::tracking
