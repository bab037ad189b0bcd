#pragma once
// Every parameter of the point tracker and its tracklet lifecycle. Loaded from JSON (configs/*.json),
// checked against the schema (unknown keys, wrong types and out-of-range values are ConfigErrors), and
// printable back as JSON (--dump-config).
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "scoretrack/core/classes.hpp"
#include "scoretrack/tracking/fusion_config.hpp"
#include "scoretrack/tracking/kalman/kalman_config.hpp"
#include "scoretrack/tracking/score_model.hpp"
#include "scoretrack/tracking/score_update.hpp"

namespace scoretrack::tracking {

// Which tracker runs: CenterPoint's point tracker (the presets) or the Kalman tracker (kalman/).
enum class TrackerKind { point, kalman };
enum class Lifecycle { count, score };
enum class AssociationMethod { greedy, hungarian };
// Floating-point flavour of the velocity back-projection: CenterPoint adds in float64 and rounds once to
// float32; CBMOT rounds centre and offset to float32 first and adds in float32.
enum class Backprojection { centerpoint, cbmot };

struct ClassTrackerConfig;

struct TrackerConfig {
  TrackerKind tracker = TrackerKind::point;
  kalman::KalmanConfig kalman;  // used by the Kalman tracker only (the "kalman" object)

  ClassSet tracked_classes = ClassSet::tracking();
  ClassSet output_classes = ClassSet::tracking();
  std::array<double, kNumDetectionClasses> max_distance{3, 5.5, 4, 13, 1, 3, 4, 1, 1, 1};

  AssociationMethod association = AssociationMethod::greedy;
  bool sort_by_score = false;  // serve detections by descending score instead of input order
  Backprojection backprojection = Backprojection::centerpoint;

  Lifecycle lifecycle = Lifecycle::count;
  ScoreUpdate score_update = ScoreUpdate::multiplication;
  // The network of score_update "learned": its file (JSON "score_model", as given) and its weights, read
  // when the key is set. Shared between copies of the config: it is never changed after loading.
  std::string score_model;
  std::shared_ptr<const ScoreModel> score_network;
  double decay = 0.0;
  int max_age = 3;
  int min_hits = 1;
  // nullopt disables the test: never activate coasting tracklets / never delete by score / every
  // newborn is active.
  std::optional<double> activation_threshold;
  std::optional<double> deletion_threshold;
  std::optional<double> detection_threshold;

  int max_boxes_per_sample = 500;

  // The late-fusion stage run after the tracker by `track --fuse CAMERA.json` (JSON: a "fusion" object;
  // "fusion.decay1" etc. for --set and grids). Absent in the lidar-only presets.
  std::optional<tracking::FusionConfig> fusion;

  // Classes tracked by a tracker of their own, as if each were the only tracked class, with its own
  // parameters (what `sweep --per-class` selects); the other classes share the parameters above. In JSON:
  // "per_class": {"car": {"decay": 0.1}, ...}, each entry the keys that differ from the shared ones.
  std::vector<ClassTrackerConfig> per_class;
};

struct ClassTrackerConfig {
  ObjectClass cls = ObjectClass::car;
  TrackerConfig config;  // tracked_classes = output_classes = {cls}; per_class empty
};

// `config` as the tracker of `cls` alone: tracked and output classes {cls}, no per_class entries.
TrackerConfig class_only(TrackerConfig config, ObjectClass cls);

// The trackers a config asks for: the shared one (classes with a per_class entry removed; absent when it
// would write nothing) followed by one per per_class entry, in the entries' order.
std::vector<TrackerConfig> split_by_class(const TrackerConfig& config);

// A tracker preset by name: the reference presets built here ("centerpoint", "cbmot-count", "cbmot-score",
// "cbmot-fusion"; equal to their configs/ files), else any other configs/ tracker preset ("scoretrack").
std::optional<TrackerConfig> preset(std::string_view name);

// Overlays the keys present in `j` onto `base`; throws ConfigError naming `source` and the key.
TrackerConfig apply_config_json(TrackerConfig base, const nlohmann::json& j, const std::string& source);
// A config's JSON text; `source` names it in messages (a path, "preset NAME").
TrackerConfig parse_config_text(std::string_view text, const std::string& source, TrackerConfig base = {});
TrackerConfig load_config_file(const std::string& path, TrackerConfig base = {});
// The path of a config file, or else a preset name ("scoretrack"), as --config takes it (core/presets.hpp).
TrackerConfig load_config(const std::string& name_or_path);
nlohmann::json to_json(const TrackerConfig& config);

// Sets one parameter from its textual form, as a grid or a flag gives it ("decay", "max_distance.car",
// "score_update", ...). Throws ConfigError for an unknown name or a bad value. Whether the parameters fit
// together (decay with the count lifecycle) is left to validate, which the caller runs after the last one:
// parameters set one by one may pass through such a state (--lifecycle count --decay 0 over cbmot-score).
void set_parameter(TrackerConfig& config, std::string_view name, std::string_view value);

// Throws ConfigError for a value out of range and for a key the config's own choices make moot: with the
// count lifecycle, a decay other than 0, a score_update other than mul, or a score_model (these act in the
// score lifecycle only), in the shared parameters (when a shared tracker runs) or a per_class entry.
void validate(const TrackerConfig& config);
// A tracker can run the config: validate, and score_update "learned" in the score lifecycle has a model
// (the check is left out of validate so that a preset can be loaded before its model is given).
void validate_runnable(const TrackerConfig& config);

// A matched tracklet's new score in the score lifecycle: `decayed_track` (the tracklet's score after the
// decay, clipped) refined with the detection's score by config.score_update.
inline double refine_score(const TrackerConfig& config, double detection_score, double decayed_track) {
  if (config.score_update == ScoreUpdate::learned)
    return static_cast<double>(config.score_network->score(decayed_track, detection_score));
  return fuse_scores(config.score_update, detection_score, decayed_track);
}

}  // namespace scoretrack::tracking
