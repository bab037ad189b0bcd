#pragma once
// The evaluation's view of one scene after filtering, track-mean scores and interpolation: per frame
// (sample, chronological) the GT and predicted boxes reduced to what the metrics use.
#include <cstdint>
#include <string>
#include <vector>

#include "scoretrack/core/classes.hpp"
#include "scoretrack/eval/eval_config.hpp"
#include "scoretrack/eval/ground_truth.hpp"
#include "scoretrack/eval/tracking_results.hpp"

namespace scoretrack::eval {

struct TrackPoint {
  double x = 0.0;
  double y = 0.0;
  double score = -1.0;   // track-mean score (predictions), -1 for GT
  std::uint32_t id = 0;  // tracking id interned per scene (GT: instance token; prediction: tracking_id)
  ObjectClass name = ObjectClass::car;
};

// Bird's-eye footprint of a box as the evaluation holds it (for an interpolated box: the devkit's
// interpolation of size and rotation): size[0] (width) and size[1] (length), and the devkit's
// quaternion_yaw of the rotation (the angle of the box's x axis, along its length, from the map's x axis).
struct BoxFootprint {
  double width = 0.0;
  double length = 0.0;
  double yaw = 0.0;
};

struct SceneTracks {
  std::string token;
  std::string name;
  std::vector<std::int64_t> timestamps;       // one per frame
  std::vector<std::vector<TrackPoint>> gt;    // per frame, devkit list order (interpolated boxes last)
  std::vector<std::vector<TrackPoint>> pred;  // per frame
  std::uint32_t num_gt_ids = 0;
  std::uint32_t num_pred_ids = 0;
  // Only filled on request (event_details), for the events file: the id strings by interned id (instance
  // tokens, tracking ids) and the footprints, parallel to `gt` and `pred`.
  std::vector<std::string> gt_id_names, pred_id_names;
  std::vector<std::vector<BoxFootprint>> gt_footprints, pred_footprints;
};

// Box counts along the GT pipeline (the devkit's filter log), summed over the scenes.
struct FilterCounts {
  std::size_t total = 0, after_range = 0, after_points = 0, after_racks = 0, after_interpolation = 0;
};

// Filters (class range, zero points, bicycle racks), averages prediction scores per track and
// interpolates GT and predicted tracks over missing frames, exactly as the devkit's create_tracks.
// `results` must have passed validate_tracking_results for `gt`. Scenes are built in parallel on
// `threads` threads (0 = all cores); the result does not depend on it. `event_details` also keeps the id
// names and the box footprints (the metrics need neither).
std::vector<SceneTracks> build_scene_tracks(const GroundTruth& gt, const TrackingResults& results,
                                            const EvalConfig& cfg, FilterCounts* gt_counts = nullptr,
                                            FilterCounts* pred_counts = nullptr, unsigned threads = 1,
                                            bool event_details = false);

// pyquaternion's Quaternion.slerp(q0, q1, amount) (what the devkit's interpolation does to rotations) and
// the devkit's quaternion_yaw; quaternions as (w, x, y, z).
Quat quaternion_slerp(const Quat& q0, const Quat& q1, double amount);
double quaternion_yaw(const Quat& q);

// The 3-D oriented containment test of the devkit's points_in_box (faces inclusive).
bool point_in_box(const Vec3& point, const Vec3& center, const Vec3& size_wlh, const Quat& rotation);

}  // namespace scoretrack::eval
