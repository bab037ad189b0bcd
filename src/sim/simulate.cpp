#include "scoretrack/sim/simulate.hpp"

#include "scoretrack/sim/detector_profile.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstdio>
#include <optional>
#include <string>
#include <unordered_set>
#include <vector>

#include "camera_tracks_file_writer.hpp"
#include "database_writer.hpp"
#include "detection_file_writer.hpp"
#include "frames_meta_writer.hpp"
#include "scoretrack/core/error.hpp"
#include "scoretrack/core/excerpt.hpp"
#include "scoretrack/core/interrupt.hpp"
#include "scoretrack/io/splits.hpp"
#include "scoretrack/sim/camera_tracker.hpp"
#include "scoretrack/sim/detector.hpp"
#include "scoretrack/sim/tokens.hpp"
#include "scoretrack/sim/world.hpp"
#include "trainval.hpp"

namespace scoretrack::sim {
namespace {

constexpr std::int64_t kMicro = 1000000;
constexpr std::int64_t kFirstLogStart = 1531883530LL * kMicro;  // 2018-07-18 03:12:10 UTC

// Proleptic Gregorian date of a day count since 1970-01-01 (H. Hinnant's civil_from_days).
void civil_from_days(std::int64_t z, int& year, unsigned& month, unsigned& day) {
  z += 719468;
  const std::int64_t era = (z >= 0 ? z : z - 146096) / 146097;
  const auto doe = static_cast<unsigned>(z - era * 146097);
  const unsigned yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
  const unsigned doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
  const unsigned mp = (5 * doy + 2) / 153;
  day = doy - (153 * mp + 2) / 5 + 1;
  month = mp < 10 ? mp + 3 : mp - 9;
  year = static_cast<int>(yoe + era * 400 + (month <= 2));
}

// nuScenes log names: vehicle-YYYY-MM-DD-HH-MM-SS+ZZZZ in local time.
LogInfo make_log(const TokenFactory& tokens, std::size_t index, std::size_t location, std::int64_t start_us) {
  const bool boston = location == 3;
  const int offset_hours = boston ? -4 : 8;
  const std::int64_t local = start_us / kMicro + offset_hours * 3600;
  const std::int64_t days = local / 86400, secs = local % 86400;
  int year = 0;
  unsigned month = 0, day = 0;
  civil_from_days(days, year, month, day);
  char date[32], name[96];
  std::snprintf(date, sizeof date, "%04d-%02u-%02u", year, month, day);
  LogInfo log;
  log.token = tokens.make(TokenKind::log, 0, index);
  log.vehicle = boston ? "n008" : "n015";
  std::snprintf(name, sizeof name, "%s-%s-%02d-%02d-%02d%s", log.vehicle.c_str(), date,
                static_cast<int>(secs / 3600), static_cast<int>(secs / 60 % 60), static_cast<int>(secs % 60),
                boston ? "-0400" : "+0800");
  log.logfile = name;
  log.date_captured = date;
  log.location = location;
  return log;
}

std::string describe(const SceneWorld& world) {
  std::size_t vehicles = 0, pedestrians = 0, cycles = 0, barriers = 0, cones = 0;
  bool rack = false;
  for (const auto& a : world.agents) {
    const auto cls = category_info(a.category).detection_class;
    if (a.category == Category::bicycle_rack) rack = true;
    if (!cls) continue;
    switch (*cls) {
      case ObjectClass::pedestrian:
        ++pedestrians;
        break;
      case ObjectClass::bicycle:
      case ObjectClass::motorcycle:
        ++cycles;
        break;
      case ObjectClass::barrier:
        ++barriers;
        break;
      case ObjectClass::traffic_cone:
        ++cones;
        break;
      default:
        ++vehicles;
    }
  }
  double travelled = 0.0;
  for (std::size_t k = 1; k < world.ego.size(); ++k) {
    travelled += pmath::hypot(world.ego[k].x - world.ego[k - 1].x, world.ego[k].y - world.ego[k - 1].y);
  }
  std::string s = "Simulated: ego " + std::string(travelled < 1.0 ? "waiting" : "driving");
  s += ", " + std::to_string(vehicles) + " vehicles, " + std::to_string(pedestrians) + " peds, " +
       std::to_string(cycles) + " cycles, " + std::to_string(barriers) + " barriers, " +
       std::to_string(cones) + " cones";
  if (rack) s += ", bicycle rack";
  return s;
}

void validate(const SimulateOptions& o, const std::vector<std::string>& names) {
  if (o.scenes == 0) throw ConfigError("simulate: --scenes must be at least 1");
  if (o.scenes > names.size()) {
    throw ConfigError("simulate: split '" + excerpt(o.split) + "' has only " + std::to_string(names.size()) +
                      " scenes, --scenes " + std::to_string(o.scenes) + " asked for");
  }
  if (o.samples_per_scene < 2) throw ConfigError("simulate: --samples-per-scene must be at least 2");
  if (o.boxes_per_sample == 0) throw ConfigError("simulate: --boxes-per-sample must be at least 1");
  const auto suffix = io::split_version_suffix(o.split);
  if (suffix && !o.version.ends_with(*suffix)) {
    throw ConfigError("simulate: split '" + excerpt(o.split) + "' belongs to a version ending in '" +
                      std::string(*suffix) + "', not '" + o.version + "'");
  }
}

}  // namespace

SimulateSummary simulate(const SimulateOptions& options) {
  SimulateOptions o = options;
  std::optional<std::vector<std::string>> names;
  std::unordered_set<std::string> detected;  // trainval: scenes that get detections
  ModelParams params = model_params(o.difficulty);
  params.detector = apply_detector_profile(params.detector, o.detector);
  if (!o.detector_model.empty())
    params.detector = apply_detector_model_file(params.detector, o.detector_model);
  ScenesPerLog per_log;
  if (o.trainval) {
    names = trainval_scenes();
    const auto val = io::official_split_scenes("val");
    detected.insert(val->begin(), val->end());
    if (o.scenes == 0) o.scenes = names->size();
    o.split = "train";  // only for the version check: any trainval split
    params.world = trainval_world(params.world);
    per_log = trainval_scenes_per_log();
  } else {
    names = io::official_split_scenes(o.split);
  }
  if (!names) throw ConfigError("simulate: '" + excerpt(o.split) + "' is not an official nuScenes split");
  validate(o, *names);
  const TokenFactory tokens(o.seed);
  const Rng root(o.seed);

  std::filesystem::create_directories(o.out_dir);
  DatabaseWriter db(o.out_dir, o.version, tokens, o.trainval);
  DetectionFileWriter detections(o.out_dir / "detections.json");
  FramesMetaWriter frames(o.out_dir / "frames_meta.json");
  std::optional<CameraTracksFileWriter> camera;
  const CameraTrackerParams camera_params;
  if (o.camera_tracks) camera.emplace(o.out_dir / "camera_tracks.json");

  SimulateSummary summary;
  std::vector<LogInfo> logs;
  Rng log_rng = root.fork(0x106);
  std::size_t log_capacity = 0, scenes_in_log = 0;
  std::int64_t log_start = kFirstLogStart, next_scene_start = 0;
  for (std::size_t s = 0; s < o.scenes; ++s) {
    if (scenes_in_log == log_capacity) {  // a new log (drive)
      if (!logs.empty()) log_start += static_cast<std::int64_t>(log_rng.uniform(0.3, 3.0) * 86400.0) * kMicro;
      logs.push_back(make_log(tokens, logs.size(), log_rng.below(kLocations.size()), log_start));
      log_capacity = per_log.min + log_rng.below(per_log.max - per_log.min + 1);
      scenes_in_log = 0;
      next_scene_start = log_start + static_cast<std::int64_t>(log_rng.uniform(10.0, 120.0) * kMicro);
    }
    const LogInfo& log = logs.back();
    Rng scene_rng = root.fork(s + 1);
    SceneSetup setup;
    setup.start_timestamp_us = next_scene_start;
    setup.samples = o.samples_per_scene;
    setup.origin_x = scene_rng.uniform(300.0, 2500.0);
    setup.origin_y = scene_rng.uniform(300.0, 2500.0);
    setup.left_hand_traffic = log.location != 3;
    const SceneWorld world = generate_scene(params.world, setup, scene_rng.fork(1));
    next_scene_start =
        world.timestamps_us.back() + static_cast<std::int64_t>(log_rng.uniform(5.0, 120.0) * kMicro);
    ++scenes_in_log;

    SceneInfo info{s, (*names)[s], describe(world), logs.size() - 1};
    Rng sensor_rng = scene_rng.fork(3);
    db.add_scene(info, log.token, log.logfile, world, &sensor_rng);
    if (o.trainval && !detected.count(info.name)) {  // train scenes: tables only, as users have them
      summary.samples += world.timestamps_us.size();
      ++summary.scenes;
      continue;
    }

    DetectorModel detector(params.detector, world, scene_rng.fork(2));
    std::optional<CameraTrackerModel> camera_tracker;
    if (camera) camera_tracker.emplace(camera_params, world, scene_rng.fork(3));
    for (std::size_t k = 0; k < world.timestamps_us.size(); ++k) {
      throw_if_interrupted();
      const std::string sample = tokens.make(TokenKind::sample, s, k);
      const auto boxes = detector.detect(k, o.boxes_per_sample);
      detections.add_sample(sample, boxes);
      if (camera) {
        const auto tracked = camera_tracker->track(k);
        camera->add_sample(sample, tracked);
        summary.camera_boxes += tracked.size();
      }
      frames.add(sample, world.timestamps_us[k], k == 0);
      summary.detections += boxes.size();
    }
    summary.samples += world.timestamps_us.size();
    ++summary.scenes;
    ++summary.detected_scenes;
    spdlog::debug("simulate: {} ({} objects)", info.name, world.agents.size());
  }
  db.finish(logs);
  detections.finish();
  frames.finish();
  if (camera) camera->finish();
  summary.instances = db.instances();
  summary.annotations = db.annotations();
  summary.bytes_written = db.bytes_written() + detections.bytes_written() + frames.bytes_written() +
                          (camera ? camera->bytes_written() : 0);
  return summary;
}

}  // namespace scoretrack::sim
