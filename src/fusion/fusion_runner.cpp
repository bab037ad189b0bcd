#include "scoretrack/fusion/fusion_runner.hpp"

#include <nlohmann/json.hpp>
#include <optional>
#include <unordered_set>

#include "scoretrack/core/error.hpp"
#include "scoretrack/core/excerpt.hpp"
#include "scoretrack/fusion/first_source.hpp"
#include "scoretrack/fusion/second_source_file.hpp"
#include "scoretrack/io/tracking_writer.hpp"

namespace scoretrack::fusion {
namespace {

std::string meta_text(const nlohmann::json& meta) {
  std::string text = "{";  // json.dump's separators
  bool first = true;
  for (const auto& [key, value] : meta.items()) {
    if (!first) text += ", ";
    first = false;
    text += nlohmann::json(key).dump() + ": " + value.dump();
  }
  return text + "}";
}

}  // namespace

std::string fused_meta_json(const std::map<std::string, bool>& overrides) {
  nlohmann::json meta = {{"use_camera", true},
                         {"use_lidar", true},
                         {"use_radar", false},
                         {"use_map", false},
                         {"use_external", false}};
  for (const auto& [key, value] : overrides) meta[key] = value;
  return meta_text(meta);
}

FusionRunStats track_and_fuse_file(const tracking::TrackerConfig& tracker,
                                   const tracking::FusionConfig& fusion,
                                   const std::filesystem::path& detections,
                                   const std::filesystem::path& camera, const std::vector<io::Frame>& frames,
                                   const std::filesystem::path& output, const FusionRunOptions& options) {
  validate(fusion);
  std::optional<io::TrackingWriter> writer;
  writer.emplace(output);
  SecondSourceFile second(camera, frames, options.ignore_extra_samples, tracker.output_classes);
  SceneFusion stage(
      fusion, static_cast<std::size_t>(tracker.max_boxes_per_sample), frames,
      [&](std::size_t index, std::vector<SecondTracklet>& out) { second.load(index, out); },
      [&](const io::Frame& frame, std::span<const TrackedBox> boxes) {
        writer->write_sample(frame.token, boxes);
      });
  const std::unique_ptr<FirstSource> source = make_first_source(tracker);
  FusionRunStats stats;
  tracking::FrameReadOptions read_options;
  read_options.ignore_extra_samples = options.ignore_extra_samples;
  read_options.progress = options.progress;
  read_options.reader =
      io::SubmissionReaderOptions{.kind = io::SubmissionKind::detection, .read_detection_fields = true};
  const tracking::FrameReadResult read = tracking::read_frames_in_order(
      detections, frames, read_options, [&](std::size_t index, std::span<const Box> boxes, bool found) {
        const io::Frame& frame = frames[index];
        if (frame.first) ++stats.tracking.scenes;
        if (!found) ++stats.tracking.frames_without_detections;
        stats.tracking.detections_read += boxes.size();
        ++stats.tracking.frames;
        FirstSourceFrame first = source->step(frame, boxes);
        stage.add_frame(index, std::move(first.tracklets), first.speed_boxes);
      });
  stage.finish();
  stats.fusion = stage.stats();
  stats.extra_samples = read.extra_samples;
  stats.second_extra_samples = second.extra_samples();
  writer->finish(fused_meta_json(options.meta_overrides));
  return stats;
}

FusionRunStats fuse_files(const tracking::FusionConfig& fusion, const std::filesystem::path& first_path,
                          const std::filesystem::path& second_path, const std::vector<io::Frame>& frames,
                          const std::filesystem::path& output, const FusionRunOptions& options) {
  validate(fusion);
  std::optional<io::TrackingWriter> writer;
  writer.emplace(output);
  SecondSourceFile second(second_path, frames, options.ignore_extra_samples, options.output_classes);
  SceneFusion stage(
      fusion, options.max_boxes_per_sample, frames,
      [&](std::size_t index, std::vector<SecondTracklet>& out) { second.load(index, out); },
      [&](const io::Frame& frame, std::span<const TrackedBox> boxes) {
        writer->write_sample(frame.token, boxes);
      });

  io::SubmissionReader first(first_path, io::SubmissionReaderOptions{.kind = io::SubmissionKind::tracking,
                                                                     .read_detection_fields = true});
  FusionRunStats stats;
  std::unordered_set<std::string_view> tokens;
  for (const auto& f : frames) tokens.insert(f.token);
  for (const auto& s : first.samples()) {
    if (tokens.count(s.token)) continue;
    if (!options.ignore_extra_samples) {
      throw InputError(first_path.string(), sample_place(s.token),
                       "not in the frame list (use --ignore-extra-samples to skip such samples)");
    }
    ++stats.extra_samples;
  }
  SceneIdMap ids;
  std::vector<Box> boxes;
  for (std::size_t index = 0; index < frames.size(); ++index) {
    const io::Frame& frame = frames[index];
    if (frame.first) ids.reset();
    std::vector<FirstTracklet> tracklets;
    boxes.clear();
    if (const auto* slice = first.find(frame.token)) {
      const auto read = first.read(*slice);
      for (std::size_t i = 0; i < read.size(); ++i) {
        const io::SubmissionBox& b = read[i];
        check_fusion_box(b, first_path.string(), frame.token, i);
        FirstTracklet t;
        t.box = b;
        t.ct = {b.translation[0], b.translation[1]};
        t.id = ids.id(b.tracking_id);
        t.writable = options.output_classes.contains(b.name);
        tracklets.push_back(t);
        boxes.push_back(b);
      }
    } else {
      ++stats.first_missing_samples;  // a tracker may leave out samples without boxes
    }
    stage.add_frame(index, std::move(tracklets), boxes);
    if (options.progress) options.progress(index + 1, frames.size());
  }
  stage.finish();
  stats.fusion = stage.stats();
  stats.second_extra_samples = second.extra_samples();
  writer->finish(fused_meta_json(options.meta_overrides));
  return stats;
}

}  // namespace scoretrack::fusion
