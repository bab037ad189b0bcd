#include "scoretrack/persist/object_map.hpp"

#include <algorithm>
#include <utility>

#include "scoretrack/persist/box_overlap_3d.hpp"
#include "scoretrack/persist/object_integrity_score.hpp"
#include "scoretrack/persist/object_merging.hpp"
#include "scoretrack/persist/second_chance_gate.hpp"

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

std::vector<ObjectRecord> ObjectMap::live_objects() const {
  std::vector<ObjectRecord> out;
  for (const auto& o : objects_)
    if (!o.merged_into) out.push_back(o);
  return out;
}

std::vector<std::uint32_t> ObjectMap::live_ids() const {
  std::vector<std::uint32_t> out;
  for (const auto& o : objects_)
    if (!o.merged_into) out.push_back(o.id);
  return out;
}

std::uint32_t ObjectMap::resolve(std::uint32_t id) const {
  while (objects_[id].merged_into) id = *objects_[id].merged_into;
  return id;
}

std::vector<std::uint32_t> ObjectMap::nearest(const Eigen::Vector3d& position) const {
  if (search_ == NeighbourSearch::hash_grid) return index_.k_nearest(position, config_.k_nearest);
  std::vector<std::pair<double, std::uint32_t>> all;
  all.reserve(objects_.size());
  for (const auto& o : objects_)
    if (!o.merged_into) all.emplace_back((o.world.center - position).squaredNorm(), o.id);
  const std::size_t n = std::min(config_.k_nearest, all.size());
  std::partial_sort(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(n), all.end());
  std::vector<std::uint32_t> ids(n);
  for (std::size_t i = 0; i < n; ++i) ids[i] = all[i].second;
  return ids;
}

std::vector<std::uint32_t> ObjectMap::within(const Eigen::Vector3d& position, double radius) const {
  if (search_ == NeighbourSearch::hash_grid) return index_.within(position, radius);
  std::vector<std::pair<std::uint32_t, Eigen::Vector3d>> points;
  for (const auto& o : objects_)
    if (!o.merged_into) points.emplace_back(o.id, o.world.center);
  return brute_force_within(points, position, radius);
}

bool ObjectMap::restore_box(std::uint32_t id) {
  ObjectRecord& r = objects_[id];
  const WorldBox box = stored_box(config_.position_update, r.best_world, r.all);
  if (box.center == r.world.center && box.extent == r.world.extent) return false;
  r.world = box;
  index_.update(id, box.center);
  max_extent_ = max_extent_.cwiseMax(box.extent);
  return true;
}

void ObjectMap::merge_around(std::uint32_t id, std::size_t frame_index, std::size_t detection,
                             FrameAssociations& out) {
  if (!config_.merge_overlapping) return;
  for (;;) {
    // Two overlapping boxes have centres at most the sum of their half diagonals apart.
    const WorldBox box = with_min_extent(objects_[id].world, config_.overlap_min_extent);
    const double reach =
        half_diagonal(box) +
        half_diagonal(with_min_extent({Eigen::Vector3d::Zero(), max_extent_}, config_.overlap_min_extent));
    const auto near = within(box.center, reach);
    const auto partner =
        merge_partner(objects_, id, near, config_.merge_min_iou, config_.overlap_min_extent, frame_index);
    if (!partner) return;
    const std::uint32_t survivor = merge_survivor(objects_[id], objects_[partner->id]);
    const std::uint32_t absorbed = survivor == id ? partner->id : id;
    absorb_record(objects_[survivor], objects_[absorbed]);
    index_.erase(absorbed);
    out.merges.push_back({detection, absorbed, survivor, partner->iou_3d});
    restore_box(survivor);
    id = survivor;  // its box may have moved: it may now overlap another
  }
}

FrameAssociations ObjectMap::integrate(const OisFrame& frame, std::size_t frame_index) {
  FrameAssociations out{frame_index, frame.timestamp, {}, {}};
  out.associations.reserve(frame.detections.size());
  const Eigen::Isometry3d camera_from_world = frame.world_from_camera.inverse();
  std::vector<GateCandidate> visible;

  for (std::size_t d = 0; d < frame.detections.size(); ++d) {
    const OisDetection& det = frame.detections[d];
    const Eigen::Vector3d position = frame.world_from_camera * det.centroid;
    const WorldBox observed{position, det.extent};
    const double s_obj = object_integrity_score(det.s_poc, det.mean_depth, config_);

    Association a;
    a.detection = d;
    a.s_obj = s_obj;
    const auto candidates = nearest(position);
    a.candidates = candidates.size();
    double best_iou = -1.0;
    std::uint32_t best_id = 0;
    visible.clear();
    for (const std::uint32_t id : candidates) {  // nearest first: among equal IoUs the nearer wins
      const Projection p =
          project_world_box(objects_[id].world, camera_from_world, frame.camera, config_.near_plane);
      if (p.status != ProjectionStatus::visible) continue;
      ++a.projected;
      visible.push_back({id, objects_[id].world});
      const double overlap = iou(p.box, det.box);
      if (overlap > best_iou) best_iou = overlap, best_id = id;
    }
    std::optional<std::uint32_t> match;
    if (best_iou > config_.iou_threshold) {
      match = best_id;
      a.iou = best_iou;
    } else if ((match = second_chance_match(config_, observed, visible))) {
      a.gate_3d = true;
      a.iou = iou(
          project_world_box(objects_[*match].world, camera_from_world, frame.camera, config_.near_plane).box,
          det.box);
    }

    const auto take_observation = [&](ObjectRecord& r) {
      r.label = det.label;
      r.s_obj = s_obj;
      r.s_poc = det.s_poc;
      r.mean_depth = det.mean_depth;
      r.box = det.box;
      r.best_world = observed;
      r.last_update_frame = frame_index;
      r.last_update_timestamp = frame.timestamp;
    };

    std::uint32_t id = 0;
    if (match) {
      id = *match;
      ObjectRecord& r = objects_[id];
      a.object = id;
      if (r.last_seen_frame != frame_index) ++r.frames_seen;
      r.last_seen_frame = frame_index;
      r.latest_label = det.label;
      if (s_obj > r.s_obj) {  // strictly higher: an equal score never overwrites
        take_observation(r);
        a.action = AssociationAction::replaced;
      } else {
        a.action = AssociationAction::kept;
      }
      r.all.add(observed, s_obj);
    } else {
      id = static_cast<std::uint32_t>(objects_.size());
      ObjectRecord r;
      r.id = id;
      take_observation(r);
      r.world = observed;
      r.all.add(observed, s_obj);
      r.frames_seen = 1;
      r.first_seen_frame = r.last_seen_frame = frame_index;
      r.latest_label = det.label;
      objects_.push_back(std::move(r));
      index_.insert(id, position);
      max_extent_ = max_extent_.cwiseMax(observed.extent);
      a.object = id;
      a.action = AssociationAction::created;
    }
    out.associations.push_back(a);
    const bool moved = restore_box(id);
    if (moved || a.action == AssociationAction::created) merge_around(id, frame_index, d, out);
  }
  return out;
}

}  // namespace scoretrack::persist
