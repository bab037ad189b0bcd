#include "scoretrack/tune/detector_stats.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_map>

#include "scoretrack/core/error.hpp"

namespace scoretrack::tune {

void ErrorMoments::add(double ex, double ey) {
  ++n;
  sum_x += ex;
  sum_y += ey;
  sum_xx += ex * ex;
  sum_yy += ey * ey;
}

double ErrorMoments::sigma() const {
  return n ? std::sqrt((sum_xx + sum_yy) / (2.0 * n)) : 0.0;
}

std::vector<std::vector<std::optional<Vec2>>> gt_velocities(const eval::GtScene& scene) {
  // (sample index, box index) of each instance's annotations, in sample order.
  std::unordered_map<std::string_view, std::vector<std::pair<std::size_t, std::size_t>>> seen;
  std::vector<std::vector<std::optional<Vec2>>> out(scene.samples.size());
  for (std::size_t s = 0; s < scene.samples.size(); ++s) {
    out[s].resize(scene.samples[s].boxes.size());
    for (std::size_t b = 0; b < scene.samples[s].boxes.size(); ++b)
      seen[scene.samples[s].boxes[b].instance_token].emplace_back(s, b);
  }
  for (const auto& [token, refs] : seen) {
    if (refs.size() < 2) continue;
    for (std::size_t i = 0; i < refs.size(); ++i) {
      const auto& [s0, b0] = refs[i == 0 ? 0 : i - 1];
      const auto& [s1, b1] = refs[i + 1 == refs.size() ? i : i + 1];
      const double dt = 1e-6 * static_cast<double>(scene.samples[s1].timestamp - scene.samples[s0].timestamp);
      if (!(dt > 0)) continue;
      const auto& a = scene.samples[s0].boxes[b0].translation;
      const auto& b = scene.samples[s1].boxes[b1].translation;
      out[refs[i].first][refs[i].second] = Vec2{(b[0] - a[0]) / dt, (b[1] - a[1]) / dt};
    }
  }
  return out;
}

DetectorStats measure_detector(const sweep::DetectionStore& detections, const eval::GroundTruth& gt) {
  DetectorStats stats;
  std::vector<Box> boxes;
  std::size_t frame = 0;
  for (const auto& scene : gt.scenes) {
    const auto velocities = gt_velocities(scene);
    for (std::size_t s = 0; s < scene.samples.size(); ++s, ++frame) {
      const eval::GtSample& sample = scene.samples[s];
      if (frame >= detections.size() || detections.frames()[frame].token != sample.token)
        throw Error("measure_detector: detection frames are not in the ground truth's sample order");
      ++stats.samples;
      detections.expand(frame, boxes);
      std::vector<double> range(sample.boxes.size());
      for (std::size_t g = 0; g < sample.boxes.size(); ++g) {
        const auto& t = sample.boxes[g].translation;
        range[g] = std::hypot(t[0] - sample.ego_translation[0], t[1] - sample.ego_translation[1]);
        ClassStats& cs = stats.classes[class_index(sample.boxes[g].name)];
        ++cs.gt;
        ++cs.by_range[std::min(kRangeBins - 1, static_cast<std::size_t>(range[g] / kRangeBin))].gt;
      }
      // Detections by descending score (stable: file order on ties), as the devkit's matching serves them.
      std::vector<std::size_t> order(boxes.size());
      std::iota(order.begin(), order.end(), 0);
      std::stable_sort(order.begin(), order.end(),
                       [&](std::size_t a, std::size_t b) { return boxes[a].score > boxes[b].score; });
      std::vector<char> taken(sample.boxes.size(), 0);
      for (const std::size_t i : order) {
        const Box& d = boxes[i];
        if (!is_tracking_class(d.name)) continue;
        ClassStats& cs = stats.classes[class_index(d.name)];
        ++cs.detections;
        if (d.velocity[0] == 0.0 && d.velocity[1] == 0.0) ++cs.zero_velocity;
        std::optional<std::size_t> best;
        double best_distance = kMatchDistance;
        bool near_taken = false;
        for (std::size_t g = 0; g < sample.boxes.size(); ++g) {
          const eval::GtBox& b = sample.boxes[g];
          if (b.name != d.name) continue;
          const double dist =
              std::hypot(d.translation[0] - b.translation[0], d.translation[1] - b.translation[1]);
          if (dist > kMatchDistance) continue;
          if (taken[g]) {
            near_taken = true;
            continue;
          }
          if (!best || dist < best_distance) {
            best = g;
            best_distance = dist;
          }
        }
        const std::size_t score_bin =
            std::min(kScoreBins - 1, static_cast<std::size_t>(std::max(0.0, d.score) * kScoreBins));
        ++cs.by_score[score_bin].detections;
        if (!best) {
          if (near_taken) ++cs.duplicates;
          continue;
        }
        taken[*best] = 1;
        ++cs.true_positives;
        ++cs.by_score[score_bin].true_positives;
        const eval::GtBox& b = sample.boxes[*best];
        RangeBinStats& rb =
            cs.by_range[std::min(kRangeBins - 1, static_cast<std::size_t>(range[*best] / kRangeBin))];
        ++rb.matched_gt;
        const double ex = d.translation[0] - b.translation[0], ey = d.translation[1] - b.translation[1];
        cs.position.add(ex, ey);
        rb.position.add(ex, ey);
        if (const auto& v = velocities[s][*best]) {
          cs.velocity.add(d.velocity[0] - (*v)[0], d.velocity[1] - (*v)[1]);
          rb.velocity.add(d.velocity[0] - (*v)[0], d.velocity[1] - (*v)[1]);
        }
      }
    }
  }
  return stats;
}

nlohmann::ordered_json to_json(const DetectorStats& stats) {
  nlohmann::ordered_json j;
  j["samples"] = stats.samples;
  j["match_distance_m"] = kMatchDistance;
  nlohmann::ordered_json classes = nlohmann::ordered_json::object();
  for (std::size_t c = 0; c < kNumTrackingClasses; ++c) {
    const ClassStats& cs = stats.classes[c];
    nlohmann::ordered_json e;
    e["gt"] = cs.gt;
    e["detections"] = cs.detections;
    e["true_positives"] = cs.true_positives;
    e["recall"] = cs.recall();
    e["duplicate_rate"] = cs.duplicate_rate();
    e["zero_velocity_rate"] = cs.zero_velocity_rate();
    e["position"] = {{"bias_x", cs.position.bias_x()},
                     {"bias_y", cs.position.bias_y()},
                     {"sigma", cs.position.sigma()},
                     {"n", cs.position.n}};
    e["velocity"] = {{"bias_x", cs.velocity.bias_x()},
                     {"bias_y", cs.velocity.bias_y()},
                     {"sigma", cs.velocity.sigma()},
                     {"n", cs.velocity.n}};
    nlohmann::ordered_json ranges = nlohmann::ordered_json::array();
    for (std::size_t r = 0; r < kRangeBins; ++r) {
      const RangeBinStats& rb = cs.by_range[r];
      ranges.push_back({{"from_m", r * kRangeBin},
                        {"to_m", r + 1 == kRangeBins ? nlohmann::ordered_json(nullptr)
                                                     : nlohmann::ordered_json((r + 1) * kRangeBin)},
                        {"gt", rb.gt},
                        {"recall", rb.recall()},
                        {"position_sigma", rb.position.sigma()},
                        {"velocity_sigma", rb.velocity.sigma()}});
    }
    e["by_range"] = ranges;
    nlohmann::ordered_json scores = nlohmann::ordered_json::array();
    for (std::size_t b = 0; b < kScoreBins; ++b) {
      const ScoreBinStats& sb = cs.by_score[b];
      scores.push_back({{"from", b / static_cast<double>(kScoreBins)},
                        {"detections", sb.detections},
                        {"precision", sb.precision()}});
    }
    e["by_score"] = scores;
    classes[std::string(kClassNames[c])] = e;
  }
  j["classes"] = classes;
  return j;
}

}  // namespace scoretrack::tune
