#include "scoretrack/sweep/config_evaluation.hpp"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <ctime>
#include <numeric>
#include <optional>

#include "scoretrack/core/error.hpp"
#include "scoretrack/fusion/first_source.hpp"
#include "scoretrack/fusion/fusion_runner.hpp"

namespace scoretrack::sweep {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The evaluation's box of a tracker output box; ids as decimal text after `id_prefix`.
void append_track_box(std::vector<eval::TrackBox>& out, const TrackedBox& t, const std::string& id_prefix) {
  eval::TrackBox& b = out.emplace_back();
  b.translation = t.box.translation;
  char digits[24];
  const auto end = std::to_chars(digits, digits + sizeof digits, t.id).ptr;
  b.tracking_id.reserve(id_prefix.size() + static_cast<std::size_t>(end - digits));
  b.tracking_id.append(id_prefix).append(digits, end);
  b.name = t.box.name;
  b.score = t.box.score;
}

double thread_cpu_seconds() {
  timespec ts{};
  ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// eval --extra-metrics on the tracks the devkit's pass just scored (same default distance rounding).
eval::ExtraMetrics extra_metrics_of(const std::vector<eval::SceneTracks>& scenes,
                                    const eval::EvalResult& result, const SweepData& data,
                                    unsigned eval_threads) {
  return eval::compute_extra_metrics(scenes, result, data.eval_config, false, eval_threads,
                                     eval::EvalOptions{}.distance_rounding);
}

}  // namespace

eval::TrackingResults track_in_memory(const DetectionStore& detections, const tracking::TrackerConfig& config,
                                      tracking::TrackRunStats* stats, const std::string& id_prefix) {
  if (config.fusion) throw ConfigError("sweep --per-class does not support configs with a fusion stage");
  eval::TrackingResults results;
  results.samples.reserve(detections.size());
  auto sink = [&](const io::Frame& frame, std::span<const tracking::TrackOutput> boxes) {
    auto& out = results.samples[frame.token];
    out.reserve(boxes.size());
    for (const auto& t : boxes) append_track_box(out, t, id_prefix);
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

Evaluation evaluate_results(const SweepData& data, eval::TrackingResults&& results, unsigned eval_threads) {
  results.meta_json = data.meta_json;
  eval::validate_tracking_results(results, *data.gt, data.eval_config, "tracker output");
  std::vector<eval::SceneTracks> scenes = eval::build_scene_tracks(*data.gt, results, data.eval_config);
  decltype(results.samples)().swap(results.samples);  // free the boxes before the metric runs
  eval::EvalOptions options;
  options.threads = eval_threads;
  Evaluation out;
  out.result = eval::evaluate_tracks(scenes, data.eval_config, options);
  out.result.meta_json = data.meta_json;
  if (data.extra_metrics) out.extra = extra_metrics_of(scenes, out.result, data, eval_threads);
  return out;
}

std::vector<eval::GroundTruth> split_by_scene(const eval::GroundTruth& gt) {
  std::vector<eval::GroundTruth> out(gt.scenes.size());
  for (std::size_t i = 0; i < gt.scenes.size(); ++i) {
    out[i].split = gt.split;
    out[i].custom_split = gt.custom_split;
    out[i].scenes = {gt.scenes[i]};
    out[i].build_index();
  }
  return out;
}

ConfigEvaluation evaluate_config(const SweepData& data, const tracking::TrackerConfig& config,
                                 unsigned eval_threads) {
  if (!data.detections || !data.gt || !data.scene_gts) throw Error("evaluate_config: sweep data not loaded");
  const DetectionStore& dets = *data.detections;
  const auto& scene_gts = *data.scene_gts;
  if (static_cast<std::size_t>(config.max_boxes_per_sample) > data.eval_config.max_boxes_per_sample) {
    throw ConfigError("max_boxes_per_sample " + std::to_string(config.max_boxes_per_sample) +
                      " exceeds the evaluation's limit of " +
                      std::to_string(data.eval_config.max_boxes_per_sample));
  }
  ConfigEvaluation out;
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = thread_cpu_seconds();
  double track_wall = 0, track_cpu = 0;

  eval::TrackingResults scene_results;
  auto sink = [&](const io::Frame& frame, std::span<const tracking::TrackOutput> boxes) {
    auto& v = scene_results.samples[frame.token];
    v.reserve(boxes.size());
    for (const auto& t : boxes) append_track_box(v, t, "");
  };
  // The tracker alone, or the tracker and the fusion stage (flushed at the end of every scene).
  std::optional<tracking::FrameLoop> loop;
  std::unique_ptr<fusion::FirstSource> source;
  std::optional<fusion::SceneFusion> stage;
  if (config.fusion) {
    if (!data.camera)
      throw ConfigError("the config has a fusion stage: give the camera tracklets (sweep --fuse)");
    source = fusion::make_first_source(config);
    stage.emplace(
        *config.fusion, static_cast<std::size_t>(config.max_boxes_per_sample), dets.frames(),
        [&](std::size_t i, std::vector<fusion::SecondTracklet>& out) {
          out = (*data.camera)[i];
          for (auto& t : out) t.writable = config.output_classes.contains(t.written_class);
        },
        sink);
  } else {
    loop.emplace(config, sink);
  }
  std::vector<Box> input;
  std::vector<eval::SceneTracks> scenes;
  scenes.reserve(scene_gts.size());
  std::size_t frame = 0;
  std::uint64_t total_boxes = 0;
  for (const auto& scene_gt : scene_gts) {
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = thread_cpu_seconds();
    scene_results.samples.clear();
    std::size_t boxes = 0;
    for (const auto& sample : scene_gt.scenes.front().samples) {
      if (frame >= dets.size() || dets.frames()[frame].token != sample.token) {
        throw Error("evaluate_config: detection frames are not in the ground truth's sample order");
      }
      dets.expand(frame, input);
      if (stage) {
        fusion::FirstSourceFrame first = source->step(dets.frames()[frame], input);
        stage->add_frame(frame, std::move(first.tracklets), first.speed_boxes);
      } else {
        loop->process(dets.frames()[frame], input, dets.found(frame));
      }
      ++frame;
    }
    if (stage) stage->finish();
    for (const auto& sample : scene_gt.scenes.front().samples)
      boxes += scene_results.samples[sample.token].size();
    track_wall += seconds_since(t0);
    track_cpu += thread_cpu_seconds() - c0;
    total_boxes += boxes;
    if (boxes > 0)
      eval::validate_tracking_results(scene_results, scene_gt, data.eval_config, "tracker output");
    auto built = eval::build_scene_tracks(scene_gt, scene_results, data.eval_config);
    scenes.push_back(std::move(built.front()));
  }
  if (total_boxes == 0) throw InputError("tracker output", "results", "the results contain no box at all");
  eval::EvalOptions options;
  options.threads = eval_threads;
  out.result = eval::evaluate_tracks(scenes, data.eval_config, options);
  out.result.meta_json = data.meta_json;
  if (data.extra_metrics) out.extra = extra_metrics_of(scenes, out.result, data, eval_threads);
  if (loop) {
    out.stats = loop->stats();
  } else {
    out.stats.frames = stage->stats().frames;
    out.stats.boxes_written = stage->stats().boxes_written;
    out.stats.tracks = stage->stats().tracks;
    out.stats.boxes_dropped_over_limit = stage->stats().boxes_dropped_over_limit;
    out.stats.samples_over_limit = stage->stats().samples_over_limit;
  }
  out.track_seconds = track_wall;
  out.track_cpu_seconds = track_cpu;
  out.eval_seconds = seconds_since(start) - track_wall;
  out.eval_cpu_seconds = thread_cpu_seconds() - cpu_start - track_cpu;
  return out;
}

}  // namespace scoretrack::sweep
