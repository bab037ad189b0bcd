#include "scoretrack/tracking/kalman/kalman_tracker.hpp"

#include <Eigen/LU>
#include <algorithm>

#include "scoretrack/tracking/kalman/bev_box.hpp"
#include "scoretrack/tracking/kalman/motion_model_registry.hpp"
#include "scoretrack/tracking/kalman/preprocess.hpp"
#include "scoretrack/tracking/kalman/two_stage_association.hpp"

namespace scoretrack::tracking::kalman {
namespace {

Measurement measurement_of(const Box& d) {
  return {{d.translation[0], d.translation[1]}, {d.velocity[0], d.velocity[1]}, yaw_of(d.rotation)};
}

}  // namespace

BevBox KalmanTracklet::predicted_bev() const {
  BevBox b = bev_of(box);
  b.centre = filter->position();
  b.yaw += filter->heading() - heading_at_match;
  return b;
}

KalmanTracker::KalmanTracker(TrackerConfig config) : config_(std::move(config)) {
  validate_runnable(config_);
  const KalmanConfig& k = config_.kalman;
  for (std::size_t c = 0; c < kNumDetectionClasses; ++c) {
    models_[c] = make_motion_model(k.classes[c].motion, k.classes[c].noise, k.use_velocity);
    costs_[c] = make_cost(k.classes[c].cost);
  }
  solver_ = make_solver(k.solver);
}

KalmanTracklet KalmanTracker::birth(const Box& det, bool without_tracklets) {
  KalmanTracklet t;
  t.filter = models_[class_index(det.name)]->start(measurement_of(det));
  t.box = det;
  t.heading_at_match = t.filter->heading();
  t.life = born(config_, det.score, without_tracklets);
  t.id = ++next_id_;
  t.matched = true;
  return t;
}

const std::vector<TrackOutput>& KalmanTracker::step(std::span<const Box> detections, double lag) {
  out_.clear();
  // An empty frame ends every tracklet, as in the point tracker and both references.
  if (detections.empty()) {
    tracks_.clear();
    return out_;
  }
  const KalmanConfig& k = config_.kalman;
  const std::vector<Box> dets = preprocess(detections, k, config_.tracked_classes);
  if (lag > 0) {
    for (auto& t : tracks_) t.filter->predict(lag);
  }
  const bool without_tracklets = tracks_.empty();

  std::vector<KalmanTracklet> matched, newborn, coasting;
  std::vector<int> class_dets, class_tracks;
  std::vector<TrackView> track_views;
  std::vector<DetectionView> det_views;
  for (std::size_t c = 0; c < kNumDetectionClasses; ++c) {
    const auto cls = static_cast<ObjectClass>(c);
    if (!config_.tracked_classes.contains(cls)) continue;
    const ClassParams& p = k.classes[c];
    class_dets.clear();
    class_tracks.clear();
    det_views.clear();
    track_views.clear();
    for (std::size_t i = 0; i < dets.size(); ++i) {
      if (dets[i].name != cls) continue;
      class_dets.push_back(static_cast<int>(i));
      det_views.push_back({bev_of(dets[i]), dets[i].score});
    }
    for (std::size_t j = 0; j < tracks_.size(); ++j) {
      if (tracks_[j].box.name != cls) continue;
      class_tracks.push_back(static_cast<int>(j));
      track_views.push_back(
          {tracks_[j].predicted_bev(), tracks_[j].filter->position_innovation_covariance().inverse()});
    }
    if (class_dets.empty() && class_tracks.empty()) continue;
    const AssociationSettings settings{*costs_[c], *solver_, p.gate, p.search_radius,
                                       k.two_stage ? std::optional<double>(p.high_score) : std::nullopt};
    const AssociationResult r = associate(track_views, det_views, settings);

    for (const Match& m : r.matches) {
      KalmanTracklet& t = tracks_[static_cast<std::size_t>(class_tracks[static_cast<std::size_t>(m.track)])];
      const Box& d = dets[static_cast<std::size_t>(class_dets[static_cast<std::size_t>(m.detection)])];
      t.filter->update(measurement_of(d));
      t.box = d;
      t.heading_at_match = t.filter->heading();
      t.life = kalman::matched(config_, t.life, d.score);
      t.matched = true;
      matched.push_back(std::move(t));
    }
    for (int i : r.unmatched_confident) {
      newborn.push_back(
          birth(dets[static_cast<std::size_t>(class_dets[static_cast<std::size_t>(i)])], without_tracklets));
    }
    if (k.low_births) {
      for (int i : r.unmatched_rest) {
        newborn.push_back(birth(dets[static_cast<std::size_t>(class_dets[static_cast<std::size_t>(i)])],
                                without_tracklets));
      }
    }
    for (int j : r.unmatched_tracks) {
      KalmanTracklet& t = tracks_[static_cast<std::size_t>(class_tracks[static_cast<std::size_t>(j)])];
      const auto life = missed(config_, t.life);
      if (!life) continue;
      t.life = *life;
      t.matched = false;
      coasting.push_back(std::move(t));
    }
  }
  // Tracklets of classes no longer tracked cannot exist: every tracklet was born from a tracked class.
  tracks_.clear();
  for (auto* group : {&matched, &newborn, &coasting}) {
    for (auto& t : *group) tracks_.push_back(std::move(t));
  }
  emit();
  return out_;
}

void KalmanTracker::emit() {
  for (const KalmanTracklet& t : tracks_) {
    if (!written(config_, t.life) || !config_.output_classes.contains(t.box.name)) continue;
    Box b = t.box;
    b.score = t.life.score;
    if (!t.matched || config_.kalman.filtered_output) {
      const Eigen::Vector2d p = t.filter->position();
      const Eigen::Vector2d v = t.filter->velocity();
      b.translation[0] = p.x();
      b.translation[1] = p.y();
      b.velocity = {v.x(), v.y()};
    }
    // The Kalman mode (no reference to follow) writes unit quaternions: the predicted heading's, or the
    // matched detection's normalised (the reference-tracker modes pass the detection's through).
    b.rotation = t.matched ? unit_quaternion(b.rotation) : quat_of_yaw(t.predicted_bev().yaw);
    out_.push_back({b, t.id, t.life.age, t.life.active});
  }
}

}  // namespace scoretrack::tracking::kalman
