#include "scoretrack/tracking/point_tracker.hpp"

#include <algorithm>

namespace scoretrack::tracking {

PointTracker::PointTracker(TrackerConfig config)
    : config_(std::move(config)), associator_(make_associator(config_.association)) {
  validate_runnable(config_);
}

Tracklet PointTracker::birth(const Box& det, double lag) const {
  Tracklet t;
  t.box = det;
  t.ct = {det.translation[0], det.translation[1]};
  t.back = back_offset(det.velocity, lag);
  return t;
}

void PointTracker::associate_all() {
  matches_.clear();
  // Pairs of different classes are never allowed, so each class is an independent problem.
  for (std::size_t c = 0; c < kNumDetectionClasses; ++c) {
    const auto cls = static_cast<ObjectClass>(c);
    if (!config_.tracked_classes.contains(cls)) continue;
    class_dets_.clear();
    class_tracks_.clear();
    det_points_.clear();
    track_points_.clear();
    for (std::size_t i = 0; i < candidates_.size(); ++i) {
      if (candidates_[i].box.name == cls) {
        class_dets_.push_back(static_cast<int>(i));
        det_points_.push_back(
            back_projected_centre(candidates_[i].ct, candidates_[i].back, config_.backprojection));
      }
    }
    if (class_dets_.empty()) continue;
    for (std::size_t j = 0; j < tracks_.size(); ++j) {
      if (tracks_[j].box.name == cls) {
        class_tracks_.push_back(static_cast<int>(j));
        track_points_.push_back({static_cast<float>(tracks_[j].ct[0]), static_cast<float>(tracks_[j].ct[1])});
      }
    }
    if (class_tracks_.empty()) continue;
    const AssociationProblem problem{det_points_, track_points_, static_cast<float>(config_.max_distance[c])};
    for (const Match& m : associator_->associate(problem)) {
      matches_.push_back({class_dets_[static_cast<std::size_t>(m.detection)],
                          class_tracks_[static_cast<std::size_t>(m.track)]});
    }
  }
  std::sort(matches_.begin(), matches_.end(),
            [](const Match& a, const Match& b) { return a.detection < b.detection; });
}

const std::vector<TrackOutput>& PointTracker::step(std::span<const Box> detections, double lag) {
  out_.clear();
  records_.clear();
  // An empty frame ends every tracklet (both references do this before filtering classes).
  if (detections.empty()) {
    tracks_.clear();
    return out_;
  }
  candidates_.clear();
  for (const Box& d : detections) {
    if (config_.tracked_classes.contains(d.name)) candidates_.push_back(birth(d, lag));
  }
  if (config_.sort_by_score) {
    std::stable_sort(candidates_.begin(), candidates_.end(),
                     [](const Tracklet& a, const Tracklet& b) { return a.box.score > b.box.score; });
  }

  next_.clear();
  if (tracks_.empty()) {
    // CBMOT's first-frame branch: every detection starts an active tracklet, no detection threshold.
    for (Tracklet& t : candidates_) {
      t.id = ++next_id_;
      t.age = 1;
      t.active = config_.min_hits;
      next_.push_back(t);
    }
    tracks_.swap(next_);
    emit();
    return out_;
  }

  associate_all();
  det_matched_.assign(candidates_.size(), 0);
  track_matched_.assign(tracks_.size(), 0);
  const bool refine = config_.lifecycle == Lifecycle::score;
  for (const Match& m : matches_) {
    Tracklet t = candidates_[static_cast<std::size_t>(m.detection)];
    const Tracklet& old = tracks_[static_cast<std::size_t>(m.track)];
    det_matched_[static_cast<std::size_t>(m.detection)] = 1;
    track_matched_[static_cast<std::size_t>(m.track)] = 1;
    t.id = old.id;
    t.age = 1;
    t.active = old.active + 1;
    const Point2f p = back_projected_centre(t.ct, t.back, config_.backprojection);
    records_.push_back({p.x, p.y, t.box.name, t.box.score, old.box.score});
    if (refine) {
      // The decay is applied to the tracklet's score before fusing, clipped to [0, 1] here only.
      const double b = std::clamp(old.box.score - config_.decay, 0.0, 1.0);
      t.box.score = refine_score(config_, t.box.score, b);
    }
    next_.push_back(t);
  }
  for (std::size_t i = 0; i < candidates_.size(); ++i) {
    if (det_matched_[i]) continue;
    Tracklet t = candidates_[i];
    t.id = ++next_id_;
    t.age = 1;
    t.active = (!config_.detection_threshold || t.box.score > *config_.detection_threshold) ? 1 : 0;
    next_.push_back(t);
  }
  for (std::size_t j = 0; j < tracks_.size(); ++j) {
    if (track_matched_[j]) continue;
    Tracklet t = tracks_[j];
    if (refine) t.box.score -= config_.decay;  // not clipped on a miss, as in CBMOT
    const bool alive =
        t.age < config_.max_age && (!config_.deletion_threshold || t.box.score > *config_.deletion_threshold);
    if (!alive) continue;
    t.age += 1;
    t.active =
        (config_.activation_threshold && t.box.score > *config_.activation_threshold) ? t.active + 1 : 0;
    t.ct = coast(t.ct, t.back);
    next_.push_back(t);
  }
  tracks_.swap(next_);
  emit();
  return out_;
}

void PointTracker::emit() {
  for (const Tracklet& t : tracks_) {
    if (t.active >= config_.min_hits && config_.output_classes.contains(t.box.name))
      out_.push_back({t.box, t.id, t.age, t.active});
  }
}

}  // namespace scoretrack::tracking
