#pragma once
// Builders for tiny hand-computed evaluation scenarios.
#include <cstdint>
#include <string>
#include <vector>

#include "scoretrack/eval/evaluate.hpp"

namespace scoretrack::eval::testing {

struct Pt {
  int frame;
  double x;
  double y;
  std::uint32_t id;
  double score = -1.0;
  ObjectClass cls = ObjectClass::car;
};

// One scene of already filtered/interpolated tracks (frames 0.5 s apart).
inline SceneTracks make_scene(int frames, const std::vector<Pt>& gt, const std::vector<Pt>& pred,
                              const std::string& name = "scene-0001") {
  SceneTracks s;
  s.token = name + "-token";
  s.name = name;
  s.gt.resize(frames);
  s.pred.resize(frames);
  for (int f = 0; f < frames; ++f) s.timestamps.push_back(1'000'000 + 500'000LL * f);
  for (const auto& p : gt) {
    s.gt[p.frame].push_back({p.x, p.y, -1.0, p.id, p.cls});
    s.num_gt_ids = std::max(s.num_gt_ids, p.id + 1);
  }
  for (const auto& p : pred) {
    s.pred[p.frame].push_back({p.x, p.y, p.score, p.id, p.cls});
    s.num_pred_ids = std::max(s.num_pred_ids, p.id + 1);
  }
  return s;
}

inline double car(const EvalResult& r, Metric m) {
  return r.label(m, ObjectClass::car);
}

}  // namespace scoretrack::eval::testing
