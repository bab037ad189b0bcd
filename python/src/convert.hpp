#pragma once
// Conversions between Python values and the library's types: JSON-like values, detection and tracking
// submissions held as dicts, frame lists, and tracker output. Every box passes the checks the file
// reader applies, with errors naming the source and the place as for a file.
#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "scoretrack/core/box.hpp"
#include "scoretrack/eval/eval_config.hpp"
#include "scoretrack/eval/tracking_results.hpp"
#include "scoretrack/io/frames.hpp"
#include "scoretrack/tracking/track_runner.hpp"
#include "scoretrack/tracking/tracker_config.hpp"

namespace scoretrack::python {

namespace py = pybind11;

// A str or os.PathLike as a path; nullopt for anything else.
std::optional<std::string> as_path(py::handle value);

// dict (str keys), list/tuple, str, bool, int, float, None as JSON; ConfigError naming `what` otherwise.
nlohmann::ordered_json to_json(py::handle value, const std::string& what);
// JSON text as Python's json.loads reads it (bare NaN / Infinity included).
py::object json_loads(const std::string& text);

// The "results" mapping of a submission dict ({"results": {...}, "meta": {...}}), or the mapping itself
// when it has no "results" key; InputError naming `source` if it is not a dict.
py::dict results_of(py::handle submission, const std::string& source);

// One frame's detection dicts (CenterPoint's keys) as boxes, checked as io::SubmissionReader checks a
// detection file's boxes; `place` prefixes the box index in messages ("sample TOKEN, ").
std::vector<Box> detection_boxes(py::handle boxes, const std::string& source, const std::string& place);
// A detection submission dict in memory.
tracking::DetectionSamples detection_samples(py::handle submission, const std::string& source);
// A tracking submission dict, read as the devkit reads one (eval::read_tracking_submission's rules).
eval::TrackingResults tracking_results(py::handle submission, const std::string& source);

// Frames: a list of {"token", "timestamp", "first"} dicts or {"frames": [...]}, checked as
// io::read_frames_meta checks a file.
std::vector<io::Frame> frames_from(py::handle frames, const std::string& source);

// A tracker config: None (the defaults), a preset name or file path, or a dict in the config file's
// schema (optionally with "preset"); validated.
tracking::TrackerConfig tracker_config(py::handle config);
// An evaluation config: None or "tracking_nips_2019" (built in), a file path, a dict in the devkit's
// TrackingConfig.serialize() layout, or any object with serialize() (the devkit's TrackingConfig) or with
// the ten attributes.
eval::EvalConfig eval_config(py::handle config);

// A written box as the dict a tracking submission holds (the file's keys and order).
py::dict submission_box(const std::string& token, const TrackedBox& box);
// A written box as PubTracker.step_centertrack returns it.
py::dict step_box(const TrackedBox& box);

}  // namespace scoretrack::python
