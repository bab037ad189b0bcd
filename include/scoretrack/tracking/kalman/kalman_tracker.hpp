#pragma once
// The Kalman tracker ("tracker": "kalman"): per-class motion filters predict each tracklet to the frame's
// time; the detections left by pre-processing (score floor, BEV NMS) are associated per class in two
// stages with the class's cost, gate and the chosen solver; matched filters are updated with the
// detection's centre, velocity and heading; the score lifecycle (score_lifecycle.hpp) decides which
// tracklets live and which are written. Coasting tracklets are written at their predicted box while active.
#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "scoretrack/tracking/kalman/assignment_solver.hpp"
#include "scoretrack/tracking/kalman/association_cost.hpp"
#include "scoretrack/tracking/kalman/motion_model.hpp"
#include "scoretrack/tracking/kalman/score_lifecycle.hpp"
#include "scoretrack/tracking/tracker.hpp"

namespace scoretrack::tracking::kalman {

struct KalmanTracklet {
  std::unique_ptr<MotionFilter> filter;
  Box box;                      // the last matched detection (size, height, heading, class); box.score unused
  double heading_at_match = 0;  // the filter's heading right after that match
  LifeState life;
  std::uint64_t id = 0;
  bool matched = false;  // in the current frame

  // The box as predicted now: the filter's centre, the detection's heading turned as the model turned.
  BevBox predicted_bev() const;
};

class KalmanTracker final : public Tracker {
 public:
  explicit KalmanTracker(TrackerConfig config);
  void reset() override { tracks_.clear(); }
  std::uint64_t ids_issued() const override { return next_id_; }
  const std::vector<TrackOutput>& step(std::span<const Box> detections, double lag) override;
  const std::vector<KalmanTracklet>& tracklets() const { return tracks_; }

 private:
  KalmanTracklet birth(const Box& det, bool without_tracklets);
  void emit();

  TrackerConfig config_;
  std::array<std::unique_ptr<MotionModel>, kNumDetectionClasses> models_;
  std::array<std::unique_ptr<AssociationCost>, kNumDetectionClasses> costs_;
  std::unique_ptr<AssignmentSolver> solver_;
  std::uint64_t next_id_ = 0;
  std::vector<KalmanTracklet> tracks_;
  std::vector<TrackOutput> out_;
};

}  // namespace scoretrack::tracking::kalman
