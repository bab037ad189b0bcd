#pragma once
// The sensor set of the nuScenes car for `simulate --trainval`: six cameras (~12 Hz), LIDAR_TOP (20 Hz)
// and five radars (~13 Hz), their nominal mounting, and each sensor's sample_data timeline over a scene
// (key frames and the records in between, at the sensor's own rate).
#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

#include "scoretrack/core/box.hpp"
#include "scoretrack/sim/random.hpp"
#include "scoretrack/sim/world.hpp"

namespace scoretrack::sim {

enum class Modality : std::uint8_t { camera, lidar, radar };

struct SensorMount {
  Modality modality;
  double rate_hz;    // nominal sample rate
  Vec3 translation;  // in the ego frame, metres
  double yaw;        // viewing direction about +z in the ego frame (0 = forward, +left)
};

// Indexed like kSensors (categories.hpp).
const std::array<SensorMount, 12>& sensor_mounts();

struct SensorRecord {
  std::int64_t timestamp_us = 0;
  std::uint32_t sample = 0;  // the key frame (sample index in the scene) this record belongs to
  bool key_frame = false;
};

// The records of sensor `sensor` over a scene with key frames at `sample_ts` (strictly increasing), in
// time order. LIDAR_TOP: its key frames are the sample timestamps and its sweeps are spread evenly
// between them at ~20 Hz. Cameras and radars run on their own clocks (random phase, small period
// jitter) from one period before the first key frame to one after the last; the record nearest each
// sample timestamp is that sample's key frame. Non-key records belong to the nearest key frame.
std::vector<SensorRecord> sensor_timeline(std::size_t sensor, const std::vector<std::int64_t>& sample_ts,
                                          Rng& rng);

// The ego pose at time `t_us`: the key-frame poses of `world` interpolated linearly (yaw along the
// shorter arc), held constant beyond the first and last key frame.
EgoPose ego_pose_at(const SceneWorld& world, std::int64_t t_us);

}  // namespace scoretrack::sim
