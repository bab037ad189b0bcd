#pragma once
// A monocular camera tracker imitating CenterTrack's nuScenes output on a simulated scene (what
// `simulate --camera-tracks` writes to camera_tracks.json): surround cameras at the lidar's position,
// depth error along the viewing ray that grows with distance and has a per-object bias, a small lateral
// error, recall below the lidar detector's (falling faster with distance and occlusion, in bursts), noisy
// velocities, id switches and new ids after misses, and false positives. Every number is in
// CameraTrackerParams and documented in docs/camera_tracker.md.
#include <array>
#include <cstdint>
#include <vector>

#include "scoretrack/core/box.hpp"
#include "scoretrack/sim/random.hpp"
#include "scoretrack/sim/world.hpp"

namespace scoretrack::sim {

struct CameraClassParams {
  double max_recall;   // close, unoccluded object
  double range50;      // distance (m) where the distance factor is 0.5
  double range_width;  // logistic width (m)
  double score_offset;
};

struct CameraTrackerParams {
  // The 7 tracking classes (CenterTrack's nuScenes tracking output); other classes are not written.
  std::array<CameraClassParams, kNumTrackingClasses> per_class{{
      {0.55, 35.0, 7.0, 0.0},   // bicycle
      {0.80, 50.0, 8.0, 0.2},   // bus
      {0.85, 45.0, 8.0, 0.3},   // car
      {0.60, 35.0, 7.0, 0.0},   // motorcycle
      {0.70, 32.0, 6.0, -0.1},  // pedestrian
      {0.50, 40.0, 8.0, -0.3},  // trailer
      {0.70, 45.0, 8.0, 0.0},   // truck
  }};
  double max_range = 60.0;          // no detection beyond (m)
  double occlusion_exponent = 0.5;  // recall factor visible^exponent (the lidar model uses 0.3)
  double burst_enter = 0.06, burst_exit = 0.4, burst_recall = 0.1;
  // Depth along the viewing ray: relative bias per object N(0, depth_bias_sigma), plus AR(1) noise with
  // relative sigma depth_sigma0 + depth_sigma_per_m * distance.
  double depth_bias_sigma = 0.04;
  double depth_sigma0 = 0.02, depth_sigma_per_m = 0.0008;
  double lateral_sigma0 = 0.05, lateral_sigma_per_m = 0.004;  // metres, across the ray
  double noise_correlation = 0.7;
  double z_sigma = 0.15;
  double size_sigma = 0.1;  // log-scale
  double yaw_sigma = 0.15, flip_probability = 0.08;
  // Velocity: truth plus N(0, velocity_sigma0 + velocity_sigma_per_m * distance) per axis, independent
  // per frame (CenterTrack's velocity head is noisy).
  double velocity_sigma0 = 0.6, velocity_sigma_per_m = 0.03;
  // Scores: sigmoid(score_bias + score_slope * logit(p) + offset + score_sigma * N(0, 1)).
  double score_bias = -0.6, score_slope = 1.0, score_sigma = 0.8;
  double score_threshold = 0.05;
  double confusion_probability = 0.04;  // car <-> truck, bicycle <-> motorcycle
  // Ids: a tracked object keeps its id from frame to frame except for a switch with this probability; an
  // object missed for one or more frames comes back with a new id with new_id_after_miss.
  double id_switch_probability = 0.03;
  double new_id_after_miss = 0.8;
  // False positives per sample: Poisson(false_positives) boxes within fp_range of the ego, score
  // fp_score_min + Exp(fp_score_tail_mean), each its own one-frame track.
  double false_positives = 6.0;
  double fp_range = 45.0;
  double fp_score_min = 0.05, fp_score_tail_mean = 0.12;
};

struct CameraBox {
  Vec3 translation{};
  Vec3 size{};
  double yaw = 0.0;
  Vec2 velocity{};
  ObjectClass name = ObjectClass::car;
  double score = 0.0;
  std::uint64_t tracking_id = 0;
};

class CameraTrackerModel {
 public:
  CameraTrackerModel(const CameraTrackerParams& params, const SceneWorld& world, Rng rng);
  // Boxes of key frame k by descending score; call for k = 0, 1, 2, ... in order.
  std::vector<CameraBox> track(std::size_t k);

 private:
  struct ObjectState {
    Rng rng;
    double depth_bias = 0;
    double depth_noise = 0, lateral_noise = 0;  // AR(1), in sigmas
    bool bad = false;
    bool seen_last = false;
    std::uint64_t id = 0;
  };
  const CameraTrackerParams& p_;
  const SceneWorld& world_;
  Rng rng_;
  std::vector<ObjectState> objects_;
  std::uint64_t next_id_ = 1;
};

}  // namespace scoretrack::sim
