#include "scoretrack/sweep/config_evaluation.hpp"

#include <algorithm>
#include <chrono>
#include <numeric>

#include "scoretrack/core/error.hpp"

namespace scoretrack::sweep {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

eval::TrackBox track_box(const TrackedBox& t, const std::string& id_prefix) {
  eval::TrackBox b;
  b.translation = t.box.translation;
  b.size = t.box.size;
  b.rotation = t.box.rotation;
  b.velocity = t.box.velocity;
  b.tracking_id = id_prefix + std::to_string(t.id);
  b.name = t.box.name;
  b.score = t.box.score;
  return b;
}

}  // namespace

eval::TrackingResults track_in_memory(const DetectionStore& detections, const tracking::TrackerConfig& config,
                                      tracking::TrackRunStats* stats, const std::string& id_prefix) {
  eval::TrackingResults results;
  results.samples.reserve(detections.size());
  auto sink = [&](const io::Frame& frame, std::span<const tracking::TrackOutput> boxes) {
    auto& out = results.samples[frame.token];
    out.reserve(boxes.size());
    for (const auto& t : boxes) out.push_back(track_box(t, id_prefix));
  };
  tracking::FrameLoop loop(config, sink);
  std::vector<Box> input;
  for (std::size_t f = 0; f < detections.size(); ++f) {
    detections.expand(f, input);
    loop.process(detections.frames()[f], input, detections.found(f));
  }
  if (stats) *stats = loop.stats();
  return results;
}

eval::TrackingResults track_classes_separately(const DetectionStore& detections,
                                               const std::map<ObjectClass, tracking::TrackerConfig>& configs,
                                               std::size_t max_boxes_per_sample) {
  eval::TrackingResults merged;
  merged.samples.reserve(detections.size());
  for (const auto& [cls, base] : configs) {
    tracking::TrackerConfig c = base;
    c.tracked_classes = ClassSet{};
    c.tracked_classes.insert(cls);
    c.output_classes = c.tracked_classes;
    tracking::validate(c);
    auto part = track_in_memory(detections, c, nullptr, std::to_string(class_index(cls)) + "_");
    for (auto& [token, boxes] : part.samples) {
      auto& dst = merged.samples[token];
      dst.insert(dst.end(), std::make_move_iterator(boxes.begin()), std::make_move_iterator(boxes.end()));
    }
  }
  std::vector<std::size_t> order;
  for (auto& [token, boxes] : merged.samples) {
    if (boxes.size() <= max_boxes_per_sample) continue;
    order.resize(boxes.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return boxes[a].score > boxes[b].score; });
    order.resize(max_boxes_per_sample);
    std::sort(order.begin(), order.end());
    std::vector<eval::TrackBox> kept;
    kept.reserve(order.size());
    for (std::size_t i : order) kept.push_back(std::move(boxes[i]));
    boxes = std::move(kept);
  }
  return merged;
}

eval::EvalResult evaluate_results(const SweepData& data, eval::TrackingResults&& results,
                                  unsigned eval_threads) {
  results.meta_json = data.meta_json;
  eval::validate_tracking_results(results, *data.gt, data.eval_config, "tracker output");
  std::vector<eval::SceneTracks> scenes = eval::build_scene_tracks(*data.gt, results, data.eval_config);
  decltype(results.samples)().swap(results.samples);  // free the boxes before the metric runs
  eval::EvalOptions options;
  options.threads = eval_threads;
  eval::EvalResult res = eval::evaluate_tracks(scenes, data.eval_config, options);
  res.meta_json = data.meta_json;
  return res;
}

ConfigEvaluation evaluate_config(const SweepData& data, const tracking::TrackerConfig& config,
                                 unsigned eval_threads) {
  if (!data.detections || !data.gt) throw Error("evaluate_config: sweep data not loaded");
  ConfigEvaluation out;
  const auto t0 = std::chrono::steady_clock::now();
  auto results = track_in_memory(*data.detections, config, &out.stats);
  out.track_seconds = seconds_since(t0);
  const auto t1 = std::chrono::steady_clock::now();
  out.result = evaluate_results(data, std::move(results), eval_threads);
  out.eval_seconds = seconds_since(t1);
  return out;
}

}  // namespace scoretrack::sweep
