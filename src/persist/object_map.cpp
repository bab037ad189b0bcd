#include "scoretrack/persist/object_map.hpp"

#include <algorithm>
#include <utility>

#include "scoretrack/persist/object_integrity_score.hpp"

namespace scoretrack::persist {

const char* to_string(AssociationAction action) {
  switch (action) {
    case AssociationAction::created:
      return "created";
    case AssociationAction::replaced:
      return "replaced";
    case AssociationAction::kept:
      return "kept";
  }
  return "?";
}

ObjectMap::ObjectMap(OisConfig config, NeighbourSearch search)
    : config_(std::move(config)), search_(search), index_((validate(config_), config_.grid_cell_size)) {}

std::vector<std::uint32_t> ObjectMap::nearest(const Eigen::Vector3d& position) const {
  if (search_ == NeighbourSearch::hash_grid) return index_.k_nearest(position, config_.k_nearest);
  std::vector<std::pair<double, std::uint32_t>> all;
  all.reserve(objects_.size());
  for (const auto& o : objects_) all.emplace_back((o.world.center - position).squaredNorm(), o.id);
  const std::size_t n = std::min(config_.k_nearest, all.size());
  std::partial_sort(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(n), all.end());
  std::vector<std::uint32_t> ids(n);
  for (std::size_t i = 0; i < n; ++i) ids[i] = all[i].second;
  return ids;
}

FrameAssociations ObjectMap::integrate(const OisFrame& frame, std::size_t frame_index) {
  FrameAssociations out{frame_index, frame.timestamp, {}};
  out.associations.reserve(frame.detections.size());
  const Eigen::Isometry3d camera_from_world = frame.world_from_camera.inverse();

  for (std::size_t d = 0; d < frame.detections.size(); ++d) {
    const OisDetection& det = frame.detections[d];
    const Eigen::Vector3d position = frame.world_from_camera * det.centroid;
    const double s_obj = object_integrity_score(det.s_poc, det.mean_depth, config_);

    Association a;
    a.detection = d;
    a.s_obj = s_obj;
    const auto candidates = nearest(position);
    a.candidates = candidates.size();
    double best_iou = -1.0;
    std::uint32_t best_id = 0;
    for (const std::uint32_t id : candidates) {  // nearest first: among equal IoUs the nearer wins
      const Projection p =
          project_world_box(objects_[id].world, camera_from_world, frame.camera, config_.near_plane);
      if (p.status != ProjectionStatus::visible) continue;
      ++a.projected;
      const double overlap = iou(p.box, det.box);
      if (overlap > best_iou) best_iou = overlap, best_id = id;
    }

    const auto take_observation = [&](ObjectRecord& r) {
      r.label = det.label;
      r.s_obj = s_obj;
      r.s_poc = det.s_poc;
      r.mean_depth = det.mean_depth;
      r.box = det.box;
      r.world = {position, det.extent};
      r.last_update_frame = frame_index;
      r.last_update_timestamp = frame.timestamp;
    };

    if (best_iou > config_.iou_threshold) {
      ObjectRecord& r = objects_[best_id];
      a.object = best_id;
      a.iou = best_iou;
      if (r.last_seen_frame != frame_index) ++r.frames_seen;
      r.last_seen_frame = frame_index;
      r.latest_label = det.label;
      if (s_obj > r.s_obj) {  // strictly higher: an equal score never overwrites
        take_observation(r);
        index_.update(best_id, position);
        a.action = AssociationAction::replaced;
      } else {
        a.action = AssociationAction::kept;
      }
    } else {
      const auto id = static_cast<std::uint32_t>(objects_.size());
      ObjectRecord r;
      r.id = id;
      take_observation(r);
      r.frames_seen = 1;
      r.first_seen_frame = r.last_seen_frame = frame_index;
      r.latest_label = det.label;
      objects_.push_back(std::move(r));
      index_.insert(id, position);
      a.object = id;
      a.action = AssociationAction::created;
    }
    out.associations.push_back(a);
  }
  return out;
}

}  // namespace scoretrack::persist
