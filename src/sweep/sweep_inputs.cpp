#include "scoretrack/sweep/sweep_inputs.hpp"

#include <spdlog/spdlog.h>

#include "scoretrack/core/error.hpp"
#include "scoretrack/core/excerpt.hpp"
#include "scoretrack/fusion/second_source_file.hpp"

namespace scoretrack::sweep {

std::vector<io::Frame> frames_of(const eval::GroundTruth& gt) {
  std::vector<io::Frame> frames;
  frames.reserve(gt.num_samples());
  for (const auto& scene : gt.scenes) {
    for (std::size_t i = 0; i < scene.samples.size(); ++i) {
      const auto& s = scene.samples[i];
      frames.push_back({s.token, static_cast<double>(s.timestamp) * 1e-6, i == 0});
    }
  }
  return frames;
}

SweepData SweepInputs::data() const {
  SweepData d;
  d.detections = &detections;
  d.gt = &gt;
  d.scene_gts = &scene_gts;
  d.eval_config = eval_config;
  if (!camera.empty()) d.camera = &camera;
  return d;
}

SweepInputs load_sweep_inputs(const SweepInputRequest& r) {
  SweepInputs in;
  if (!r.eval_config.empty()) in.eval_config = eval::load_eval_config(r.eval_config);
  in.gt = eval::load_ground_truth_cached(
      {.dataroot = r.dataroot, .version = r.version, .split = r.split, .scenes = r.scenes}, r.gt_cache);
  in.scene_gts = split_by_scene(in.gt);
  if (r.on_ground_truth) r.on_ground_truth(in.gt);
  in.detections = DetectionStore(r.detections, frames_of(in.gt));
  if (!r.camera.empty()) {
    fusion::SecondSourceFile camera(r.camera, in.detections.frames(), false, ClassSet::tracking());
    in.camera.resize(in.detections.size());
    for (std::size_t f = 0; f < in.camera.size(); ++f) camera.load(f, in.camera[f]);
  }
  return in;
}

void check_sweep_inputs(const SweepInputs& inputs, const SweepInputRequest& request,
                        bool ignore_extra_samples) {
  const auto& ds = inputs.detections.stats();
  const std::string detections = request.detections.string();
  if (ds.frames_without_detections) {
    spdlog::warn("{} of {} frames have no detections in {}; tracked as empty frames",
                 ds.frames_without_detections, inputs.detections.size(), detections);
  }
  if (ds.extra_samples && !ignore_extra_samples) {
    throw InputError(detections, "results",
                     std::to_string(ds.extra_samples) + " samples are not in split " +
                         excerpt(request.split) + " (--ignore-extra-samples skips them)");
  }
  if (ds.extra_samples) {
    spdlog::warn("{} samples of {} are not in split {}; skipped", ds.extra_samples, detections,
                 request.split);
  }
  if (ds.boxes == 0) {
    throw InputError(detections, "results",
                     "no detections for any sample of split " + excerpt(request.split));
  }
}

}  // namespace scoretrack::sweep
