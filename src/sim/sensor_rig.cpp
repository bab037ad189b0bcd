#include "sensor_rig.hpp"

#include <algorithm>
#include <cmath>

#include "scoretrack/sim/categories.hpp"
#include "scoretrack/sim/portable_math.hpp"

namespace scoretrack::sim {
namespace {

constexpr double kDeg = pmath::kPi / 180.0;

// Index of the sample timestamp nearest to t (ties to the earlier one).
std::uint32_t nearest_sample(const std::vector<std::int64_t>& ts, std::int64_t t) {
  const auto it = std::lower_bound(ts.begin(), ts.end(), t);
  if (it == ts.begin()) return 0;
  if (it == ts.end()) return static_cast<std::uint32_t>(ts.size() - 1);
  const auto k = static_cast<std::uint32_t>(it - ts.begin());
  return (*it - t) < (t - *(it - 1)) ? k : k - 1;
}

std::vector<SensorRecord> lidar_timeline(const std::vector<std::int64_t>& ts) {
  std::vector<SensorRecord> out;
  for (std::size_t k = 0; k < ts.size(); ++k) {
    out.push_back({ts[k], static_cast<std::uint32_t>(k), true});
    if (k + 1 == ts.size()) break;
    const double gap = static_cast<double>(ts[k + 1] - ts[k]);
    const auto sweeps = static_cast<int>(std::nearbyint(gap / 50000.0)) - 1;
    for (int j = 1; j <= sweeps; ++j) {
      const std::int64_t t =
          ts[k] + static_cast<std::int64_t>(std::nearbyint(gap * j / static_cast<double>(sweeps + 1)));
      out.push_back({t, nearest_sample(ts, t), false});
    }
  }
  return out;
}

// A free-running sensor clock; the record nearest each key frame becomes its key frame.
std::vector<SensorRecord> clock_timeline(double rate_hz, const std::vector<std::int64_t>& ts, Rng& rng) {
  const double period = 1e6 / rate_hz * (1.0 + 0.002 * rng.normal());
  const double start = static_cast<double>(ts.front()) - period * (1.0 + rng.uniform());
  const double end = static_cast<double>(ts.back()) + period;
  std::vector<SensorRecord> out;
  for (std::size_t i = 0;; ++i) {
    const double t = start + period * static_cast<double>(i) + 500.0 * rng.normal();
    if (t > end) break;
    const auto us = static_cast<std::int64_t>(std::nearbyint(t));
    if (!out.empty() && us <= out.back().timestamp_us) continue;  // keep timestamps strictly increasing
    out.push_back({us, nearest_sample(ts, us), false});
  }
  // Each sample's key frame: the record nearest to it (distinct, since the period is far below 0.5 s).
  std::size_t r = 0;
  for (std::size_t k = 0; k < ts.size(); ++k) {
    while (r + 1 < out.size() &&
           std::llabs(out[r + 1].timestamp_us - ts[k]) <= std::llabs(out[r].timestamp_us - ts[k]))
      ++r;
    out[r].key_frame = true;
    out[r].sample = static_cast<std::uint32_t>(k);
  }
  return out;
}

}  // namespace

const std::array<SensorMount, 12>& sensor_mounts() {
  // Approximately the nuScenes car (x forward, y left, z up from the rear axle on the ground).
  static const std::array<SensorMount, 12> mounts = {{
      {Modality::camera, 12.0, {1.70, 0.02, 1.51}, 0.0},
      {Modality::camera, 12.0, {1.55, -0.49, 1.50}, -55.0 * kDeg},
      {Modality::camera, 12.0, {1.05, -0.48, 1.59}, -110.0 * kDeg},
      {Modality::camera, 12.0, {0.05, -0.01, 1.57}, 180.0 * kDeg},
      {Modality::camera, 12.0, {1.05, 0.48, 1.56}, 110.0 * kDeg},
      {Modality::camera, 12.0, {1.52, 0.49, 1.51}, 55.0 * kDeg},
      {Modality::lidar, 20.0, {0.94, 0.0, 1.84}, -90.0 * kDeg},
      {Modality::radar, 13.0, {3.41, 0.0, 0.50}, 0.0},
      {Modality::radar, 13.0, {2.42, 0.80, 0.48}, 90.0 * kDeg},
      {Modality::radar, 13.0, {2.42, -0.80, 0.48}, -90.0 * kDeg},
      {Modality::radar, 13.0, {-0.56, 0.62, 0.53}, 170.0 * kDeg},
      {Modality::radar, 13.0, {-0.56, -0.62, 0.53}, -170.0 * kDeg},
  }};
  return mounts;
}

std::vector<SensorRecord> sensor_timeline(std::size_t sensor, const std::vector<std::int64_t>& sample_ts,
                                          Rng& rng) {
  if (sensor == kLidarTopSensor) return lidar_timeline(sample_ts);
  return clock_timeline(sensor_mounts()[sensor].rate_hz, sample_ts, rng);
}

EgoPose ego_pose_at(const SceneWorld& world, std::int64_t t_us) {
  const auto& ts = world.timestamps_us;
  const auto it = std::lower_bound(ts.begin(), ts.end(), t_us);
  if (it == ts.begin()) return world.ego.front();
  if (it == ts.end()) return world.ego.back();
  const auto k = static_cast<std::size_t>(it - ts.begin());
  if (*it == t_us) return world.ego[k];
  const EgoPose& a = world.ego[k - 1];
  const EgoPose& b = world.ego[k];
  const double f = static_cast<double>(t_us - ts[k - 1]) / static_cast<double>(ts[k] - ts[k - 1]);
  return {a.x + f * (b.x - a.x), a.y + f * (b.y - a.y),
          pmath::wrap_angle(a.yaw + f * pmath::wrap_angle(b.yaw - a.yaw))};
}

}  // namespace scoretrack::sim
