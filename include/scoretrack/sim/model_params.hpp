#pragma once
// Every number of the world and detector models, grouped by what it controls. The values of each
// difficulty preset are set in src/sim/model_params.cpp and documented in docs/simulator.md; they were
// chosen a priori to look like nuScenes / CenterPoint, never fitted to make a tracker score well.
#include <array>
#include <optional>
#include <string_view>

#include "scoretrack/core/box.hpp"
#include "scoretrack/core/classes.hpp"
#include "scoretrack/sim/categories.hpp"

namespace scoretrack::sim {

enum class Difficulty { easy, nuscenes, hard };
std::optional<Difficulty> parse_difficulty(std::string_view name);

// Size distribution of a category: mean and standard deviation of w, l, h in metres.
struct SizeModel {
  Vec3 mean;
  Vec3 sigma;
};
SizeModel category_size(Category c);

struct WorldParams {
  // Timing: key frames every 0.5 s plus Gaussian jitter; sometimes the key frame falls one lidar sweep
  // (50 ms) early or late, as in the real logs.
  double keyframe_interval_us = 500000.0;
  double timestamp_jitter_us = 3000.0;
  double sweep_slip_probability = 0.03;
  // Ego: probability of a scene where the ego waits (not moving), cruise speed range, stop and turn events.
  double ego_stationary_probability = 0.15;
  double ego_speed_min = 4.0, ego_speed_max = 13.0;
  double ego_stop_probability = 0.35;
  double ego_turn_probability = 0.4;
  // Mean object counts per scene (Poisson), all multiplied by `density`.
  double density = 1.0;
  double driving_vehicles = 9.0;
  double queued_vehicles = 3.0;
  double parked_vehicles = 10.0;
  double truck_trailer_combos = 0.5;
  double pedestrian_groups = 6.0;
  double group_extra_members = 1.0;  // Poisson mean of members beyond the first
  double standing_group_probability = 0.35;
  double riding_cycles = 1.5;
  double parked_cycles = 1.0;
  double bicycle_racks = 0.3;
  double construction_zone_probability = 0.45;
  double zone_barriers = 8.0, zone_cones = 5.0, zone_workers = 1.0;
  double scattered_barriers = 2.0, scattered_cones = 2.0;
  double pushable_pullable = 2.0, debris = 0.3;
  double emergency_vehicle_probability = 0.1, animal_probability = 0.05;
  // Vehicle behaviour: probability that a driving vehicle brakes to a stop / turns during the scene.
  double vehicle_stop_probability = 0.3;
  double vehicle_turn_probability = 0.2;
  // Annotation: objects are annotated while their distance to the lidar is below a per-object range.
  double annotation_range_min = 60.0, annotation_range_max = 80.0;
  // Lidar points: expected count = lidar_points_scale * h * projected width * visible / d^2, cut by the
  // 32-beam vertical resolution (beam spacing in rad) for small far objects.
  double lidar_points_scale = 12000.0;
  double lidar_beam_spacing = 0.0232;
  // Occlusion by unannotated structure (buildings, walls, vegetation): an AR(1) process per object.
  double structure_occlusion_probability = 0.3;
  double structure_occlusion_correlation = 0.8;
  double structure_occlusion_sigma = 0.12;
  double annotation_jitter = 0.01;  // metres, on every annotated centre
};

struct DetectorClassParams {
  double max_recall;     // recall of a close, unoccluded object
  double range50;        // distance (m) where the distance factor is 0.5
  double range_width;    // logistic width (m) of the distance factor
  double centre_sigma0;  // centre noise (m) at distance 0 ...
  double centre_sigma_per_m;
  double yaw_sigma0;  // yaw noise (rad) ...
  double yaw_sigma_per_m;
  double flip_probability;  // heading reversed by pi
  double score_offset;      // added to the score logit of true positives
  double confusion_probability;
  std::optional<ObjectClass> confused_with;
  double fp_class_weight;  // share of the head's false positives
};

struct DetectorParams {
  std::array<DetectorClassParams, kNumDetectionClasses> per_class{};
  // Recall factors: (1 - occlusion)^occlusion_exponent and 1 - exp(-points / points_scale).
  double occlusion_exponent = 0.2;
  double points_scale = 2.0;
  double zero_points_recall = 0.01;
  // Miss bursts: a two-state Markov chain per object; in the bad state recall is multiplied by burst_recall.
  double burst_enter = 0.015, burst_exit = 0.35, burst_recall = 0.25;
  // The detection draw is sigmoid(1.702 z) (about uniform) with z an AR(1) process per object with this
  // coefficient: a detector that misses an object tends to miss it again (and the reverse).
  double detection_correlation = 0.85;
  // Noise (one sigma); temporally correlated per object with this AR(1) coefficient.
  double noise_correlation = 0.6;
  double size_sigma0 = 0.04, size_sigma_per_m = 0.001;  // log-scale, per dimension
  double z_sigma0 = 0.05, z_sigma_per_m = 0.002;
  double velocity_sigma0 = 0.07, velocity_sigma_per_m = 0.0045, velocity_sigma_per_speed = 0.022;
  double noise_scale = 1.0;  // multiplies every sigma above and in per_class
  // True-positive score: sigmoid(score_bias + score_slope * logit(p) + offset + score_sigma * N(0,1)),
  // p = the object's detection probability (clipped to [0.02, 0.98]); N(0,1) is an AR(1) process per
  // object with coefficient score_correlation.
  double score_bias = 0.5, score_slope = 1.0, score_sigma = 0.6;
  double score_correlation = 0.9;
  double score_threshold = 0.1;  // CenterPoint's nuScenes test config
  // Extra boxes of a detected object.
  double duplicate_probability = 0.04;
  double double_label_probability = 0.05;  // the confused class emitted in addition
  // False positives: per head Poisson(false_positives_per_head) low-score boxes (score = threshold +
  // Exp(fp_score_tail_mean)), near objects with probability fp_near_object_fraction; plus per sample
  // Poisson(confident_false_positives) with score U(0.3, 0.8); plus per scene Poisson(phantoms_per_scene)
  // persistent unannotated static objects detected with probability phantom_recall.
  double false_positives_per_head = 100.0;
  double fp_near_object_fraction = 0.6;
  double fp_score_tail_mean = 0.03;
  double confident_false_positives = 0.5;
  double phantoms_per_scene = 1.0;
  double phantom_recall = 0.6;
  double phantom_score_logit_mean = -0.8;  // per phantom: N(mean, 0.8) plus N(0, 0.5) per frame
  // Detection range (square, lidar frame), CenterPoint's rotated-NMS IoU threshold inside a head
  // (nms_iou_threshold of its nuScenes configs) and its per-head box limit (nms_post_max_size).
  double range_half_width = 54.0;
  double nms_iou_threshold = 0.2;
  std::size_t max_per_head = 83;
  // Other detectors (detector_profile.hpp); the defaults change nothing and draw no random numbers.
  double position_error_scale = 1.0;  // multiplies the centre noise (x, y, z)
  double velocity_error_scale = 1.0;  // multiplies the velocity noise
  // Range error of a camera detector: the centre moves along the sensor's ray by N(0, (this x d)^2),
  // an AR(1) process per object with noise_correlation.
  double depth_sigma_per_m = 0.0;
  double velocity_missing_probability = 0.0;  // the box's velocity is written as (0, 0)
  double min_output_score = 0.0;              // an export that keeps only boxes scoring at least this
};

struct ModelParams {
  WorldParams world;
  DetectorParams detector;
};
ModelParams model_params(Difficulty difficulty);

// What a lidar detector sees an annotated category as (ignored categories like police cars are seen as
// their look-alike class, producing false positives against the GT), and a recall factor for it.
struct DetectorView {
  std::optional<ObjectClass> seen_as;
  double recall_factor = 1.0;
};
DetectorView detector_view(Category c);

// CenterPoint's head ("task") of a detection class: car | truck, construction_vehicle | bus, trailer |
// barrier | motorcycle, bicycle | pedestrian, traffic_cone.
inline constexpr std::size_t kNumHeads = 6;
std::size_t centerpoint_head(ObjectClass c);

}  // namespace scoretrack::sim
