// scoretrack.track and scoretrack.Tracker.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>
#include <sstream>

#include "bindings.hpp"
#include "convert.hpp"
#include "log_sink.hpp"
#include "progress_log.hpp"
#include "scoretrack/core/error.hpp"
#include "scoretrack/core/excerpt.hpp"
#include "scoretrack/fusion/fusion_runner.hpp"
#include "scoretrack/io/frames.hpp"
#include "scoretrack/tracking/track_runner.hpp"

namespace scoretrack::python {
namespace {

struct TrackedFrame {
  std::string token;
  std::vector<TrackedBox> boxes;
};

std::vector<io::Frame> frames_of_request(py::handle frames, py::handle dataroot, const std::string& version,
                                         py::handle split, py::handle scenes) {
  io::FrameSource source;
  source.version = version;
  if (!dataroot.is_none()) source.dataroot = as_path(dataroot).value_or("");
  if (!split.is_none()) source.split = split.cast<std::string>();
  if (!scenes.is_none()) source.scenes = scenes.cast<std::vector<std::string>>();
  if (!frames.is_none()) {
    if (const auto path = as_path(frames)) {
      source.frames = *path;
    } else {
      if (!source.dataroot.empty() || !source.split.empty() || !source.scenes.empty())
        throw ConfigError("give either frames or dataroot, not both");
      return frames_from(frames, "frames");
    }
  }
  py::gil_scoped_release release;
  return io::resolve_frames(source);
}

// A scratch file removed when it goes out of scope (the fusion stage writes its submission to a file).
class ScratchFile {
 public:
  ScratchFile() {
    const auto dir = std::filesystem::temp_directory_path();
    std::random_device rd;
    for (int attempt = 0; attempt < 100 && path_.empty(); ++attempt) {
      auto p = dir / ("scoretrack-fused-" + std::to_string(rd()) + ".json");
      if (!std::filesystem::exists(p)) path_ = std::move(p);
    }
    if (path_.empty()) throw Error("cannot create a scratch file in " + dir.string());
  }
  ScratchFile(const ScratchFile&) = delete;
  ScratchFile& operator=(const ScratchFile&) = delete;
  ~ScratchFile() {
    std::error_code ec;
    std::filesystem::remove(path_, ec);
  }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// The tracker followed by the fusion stage (`scoretrack track --fuse`): file inputs only, as the stage
// streams both submissions.
py::dict track_and_fuse(tracking::TrackerConfig cfg, py::handle detections, py::handle camera,
                        const std::vector<io::Frame>& frames,
                        const tracking::TrackRunOptions& track_options) {
  const auto detections_path = as_path(detections);
  const auto camera_path = as_path(camera);
  if (!detections_path || !camera_path)
    throw ConfigError(
        "with camera=, give detections and camera as file paths (the fusion stage reads files)");
  if (!cfg.fusion) cfg.fusion = tracking::FusionConfig{};  // main.py's defaults, as `track --fuse` does
  fusion::FusionRunOptions options;
  options.ignore_extra_samples = track_options.ignore_extra_samples;
  options.meta_overrides = track_options.meta_overrides;
  options.progress = track_options.progress;
  const ScratchFile output;
  {
    py::gil_scoped_release release;
    fusion::track_and_fuse_file(cfg, *cfg.fusion, *detections_path, *camera_path, frames, output.path(),
                                options);
  }
  std::ifstream in(output.path(), std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return json_loads(text.str()).cast<py::dict>();
}

py::dict track(py::handle detections, py::handle frames, py::handle config, py::handle dataroot,
               const std::string& version, py::handle split, py::handle scenes, bool ignore_extra_samples,
               py::handle meta, py::handle camera) {
  sync_log_level();
  const tracking::TrackerConfig cfg = tracker_config(config);
  if (cfg.fusion && camera.is_none())
    throw ConfigError("the config has a \"fusion\" stage: give the camera tracklets with camera=PATH");
  tracking::TrackRunOptions options;
  options.ignore_extra_samples = ignore_extra_samples;
  if (!meta.is_none()) {
    for (auto [key, value] : meta.cast<py::dict>()) {
      const std::string k = key.cast<std::string>();
      tracking::check_meta_key(k, "meta ");
      if (!PyBool_Check(value.ptr())) throw ConfigError("meta " + excerpt(k) + " expects True or False");
      options.meta_overrides[k] = value.ptr() == Py_True;
    }
  }
  const auto frame_list = frames_of_request(frames, dataroot, version, split, scenes);
  if (!camera.is_none()) {
    ProgressLog progress("tracking and fusing frames");
    options.progress = [&](std::size_t done, std::size_t total) { progress.update(done, total); };
    return track_and_fuse(cfg, detections, camera, frame_list, options);
  }
  std::vector<TrackedFrame> out;
  out.reserve(frame_list.size());
  auto sink = [&](const io::Frame& frame, std::span<const tracking::TrackOutput> boxes) {
    out.push_back({frame.token, {boxes.begin(), boxes.end()}});
  };
  std::string meta_json;
  tracking::TrackRunStats stats;
  std::string source;
  ProgressLog progress("tracking frames");
  options.progress = [&](std::size_t done, std::size_t total) { progress.update(done, total); };
  if (const auto path = as_path(detections)) {
    source = *path;
    py::gil_scoped_release release;
    stats = tracking::track_detections(cfg, *path, frame_list, sink, options, meta_json);
  } else {
    source = "detections";
    const auto samples = detection_samples(detections, source);
    py::gil_scoped_release release;
    stats = tracking::track_detection_samples(cfg, samples, source, frame_list, sink, options, meta_json);
  }
  tracking::report_track_stats(stats, cfg, source);
  py::dict results;
  for (const auto& f : out) {
    py::list boxes(f.boxes.size());
    for (std::size_t i = 0; i < f.boxes.size(); ++i)
      PyList_SET_ITEM(boxes.ptr(), static_cast<Py_ssize_t>(i),
                      submission_box(f.token, f.boxes[i]).release().ptr());
    results[py::str(f.token)] = boxes;
  }
  py::dict submission;
  submission["results"] = results;
  submission["meta"] = json_loads(meta_json);
  return submission;
}

// The incremental tracker: one FrameTracker stepped by the caller.
class Tracker {
 public:
  explicit Tracker(py::handle config) : config_(checked(tracker_config(config))), tracker_(config_) {}

  void reset() { tracker_.reset(); }

  py::list step(py::handle detections, double time_lag) {
    if (!std::isfinite(time_lag) || time_lag < 0)
      throw ConfigError("time_lag must be a finite number of seconds >= 0");
    const std::vector<Box> boxes = detection_boxes(detections, "detections", "");
    const auto out = tracker_.step(boxes, time_lag);
    py::list result(out.size());
    for (std::size_t i = 0; i < out.size(); ++i)
      PyList_SET_ITEM(result.ptr(), static_cast<Py_ssize_t>(i), step_box(out[i]).release().ptr());
    return result;
  }

  py::object config() const { return json_loads(tracking::to_json(config_).dump()); }

 private:
  // The fusion stage needs the camera tracklets of whole scenes; step() has only the lidar frame.
  static tracking::TrackerConfig checked(tracking::TrackerConfig config) {
    if (config.fusion)
      throw ConfigError(
          "the config has a \"fusion\" stage, which Tracker.step cannot run: use scoretrack.track(..., "
          "camera=PATH)");
    return config;
  }

  tracking::TrackerConfig config_;
  tracking::FrameTracker tracker_;
};

}  // namespace

void bind_track(py::module_& m) {
  m.def("track", &track, py::arg("detections"), py::kw_only(), py::arg("frames") = py::none(),
        py::arg("config") = py::none(), py::arg("dataroot") = py::none(),
        py::arg("version") = "v1.0-trainval", py::arg("split") = py::none(), py::arg("scenes") = py::none(),
        py::arg("ignore_extra_samples") = false, py::arg("meta") = py::none(), py::arg("camera") = py::none(),
        R"doc(Track detections into a nuScenes tracking submission, as `scoretrack track` does.

detections: a detection submission (CenterPoint format) as a path, or as a dict
    {"results": {sample_token: [box, ...]}, "meta": {...}} (or the "results" mapping alone).
frames: the frame order as a frames_meta.json path, a list of {"token", "timestamp", "first"} dicts
    or {"frames": [...]}; or instead dataroot (+ version) with split or scenes (a list of scene names).
config: None (the defaults), a preset name ("centerpoint", "cbmot-count", "cbmot-score", "cbmot-fusion"
    with camera), a config file (e.g. configs/scoretrack.json, the Kalman tracker)
    path, or a dict in the config file schema (e.g. {"preset": "cbmot-score", "decay": 0.15}; the learned
    score update: {"preset": "cbmot-score", "score_update": "learned", "score_model": "model.json"},
    docs/learned_update.md).
ignore_extra_samples: skip detections of samples outside the frame list instead of raising.
meta: overrides of the output's meta flags, e.g. {"use_camera": True}.
camera: camera tracklets (a tracking submission path) to fuse with the tracks, as `track --fuse`; required
    by configs with a "fusion" stage (e.g. "cbmot-fusion"). detections must then be a path too.

Returns the submission dict {"results": {token: [box, ...]}, "meta": {...}} equal to json.load of the
file `scoretrack track` writes. Raises ValueError for bad parameters, scoretrack.InputError for bad data.
The GIL is released while tracking.)doc");

  py::class_<Tracker>(m, "Tracker", R"doc(Incremental tracker with the interface of CenterPoint's PubTracker.

Tracker(config) takes the config forms of scoretrack.track. Call reset() at the start of every scene and
step(detections, time_lag) once per frame; the boxes returned are those `scoretrack track` writes for the
frame.)doc")
      .def(py::init<py::handle>(), py::arg("config") = py::none())
      .def("reset", &Tracker::reset, "Forget all tracklets (start of a scene). Ids keep counting.")
      .def("step", &Tracker::step, py::arg("detections"), py::arg("time_lag"),
           R"doc(Process one frame, like PubTracker.step_centertrack(results, time_lag).

detections: a list of detection dicts with "translation", "size", "rotation", "velocity",
    "detection_name" and "detection_score" (other keys are ignored); an empty list ends every tracklet.
time_lag: seconds since the previous frame of the scene (0 on a scene's first frame).

Returns the boxes written for this frame, each a dict with "translation", "size", "rotation",
"velocity", "detection_name", "detection_score" (the tracking score: refined in the score lifecycle),
"label_preds" (class index), "tracking_id" (int, unique across resets), "age" and "active". Unlike
PubTracker, coasting tracklets that are not written are not returned.)doc")
      .def_property_readonly("config", &Tracker::config, "The effective tracker config as a dict.");
}

}  // namespace scoretrack::python
