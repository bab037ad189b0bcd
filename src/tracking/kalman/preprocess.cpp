#include "scoretrack/tracking/kalman/preprocess.hpp"

#include <algorithm>

#include "scoretrack/tracking/kalman/bev_box.hpp"
#include "scoretrack/tracking/kalman/neighbour_grid.hpp"

namespace scoretrack::tracking::kalman {

std::vector<Box> preprocess(std::span<const Box> detections, const KalmanConfig& config, ClassSet tracked) {
  std::vector<Box> kept;
  for (const Box& d : detections) {
    if (tracked.contains(d.name) && d.score >= config.classes[class_index(d.name)].score_floor)
      kept.push_back(d);
  }
  std::stable_sort(kept.begin(), kept.end(), [](const Box& a, const Box& b) { return a.score > b.score; });

  std::vector<Box> out;
  out.reserve(kept.size());
  std::vector<Box> of_class;
  std::vector<BevBox> bevs;
  std::vector<Eigen::Vector2d> centres;
  for (std::size_t c = 0; c < kNumDetectionClasses; ++c) {
    const auto cls = static_cast<ObjectClass>(c);
    const ClassParams& p = config.classes[c];
    of_class.clear();
    for (const Box& d : kept) {
      if (d.name == cls) of_class.push_back(d);
    }
    if (of_class.empty()) continue;
    if (p.nms_iou >= 1.0) {
      out.insert(out.end(), of_class.begin(), of_class.end());
      continue;
    }
    bevs.clear();
    centres.clear();
    double reach = 0;  // overlapping boxes have centres closer than the sum of their half diagonals
    for (const Box& d : of_class) {
      bevs.push_back(bev_of(d));
      centres.push_back(bevs.back().centre);
      reach = std::max(reach, std::hypot(bevs.back().length, bevs.back().width));
    }
    const NeighbourGrid grid(centres, std::max(reach, 1e-3));
    std::vector<char> suppressed(of_class.size(), 0);
    for (std::size_t i = 0; i < of_class.size(); ++i) {
      if (suppressed[i]) continue;
      out.push_back(of_class[i]);
      for (int j : grid.within(centres[i])) {
        const auto k = static_cast<std::size_t>(j);
        if (k <= i || suppressed[k]) continue;
        if (overlap(bevs[i], bevs[k]).iou() > p.nms_iou) suppressed[k] = 1;
      }
    }
  }
  std::stable_sort(out.begin(), out.end(), [](const Box& a, const Box& b) { return a.score > b.score; });
  return out;
}

}  // namespace scoretrack::tracking::kalman
