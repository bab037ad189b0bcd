#pragma once
// The persistent object map of Choi et al. 2019: each detection is matched to one of the k nearest stored
// objects by the 2-D IoU of the stored 3-D box projected into the current image; a matched record is
// replaced only by an observation with a higher Object Integrity Score, so a label seen well from afar
// survives the detector's close-range confusions.
#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "scoretrack/persist/camera.hpp"
#include "scoretrack/persist/ois_config.hpp"
#include "scoretrack/persist/ois_input.hpp"
#include "scoretrack/persist/position_estimate.hpp"
#include "scoretrack/persist/spatial_hash_grid.hpp"

namespace scoretrack::persist {

struct ObjectRecord {
  std::uint32_t id = 0;
  // The best observation so far (highest S_obj):
  std::string label;
  double s_obj = 0.0;
  double s_poc = 0.0;
  double mean_depth = 0.0;
  ImageBox box;          // in the image of the frame it was observed in
  WorldBox best_world;   // the best observation's box: centre in world coordinates, extent along world axes
  WorldBox world;        // the stored box: best_world, or the weighted mean with position_update
  PositionEstimate all;  // every associated observation (for position_update = weighted_mean)
  // Book-keeping:
  std::size_t frames_seen = 0;  // frames with at least one detection associated
  std::size_t first_seen_frame = 0;
  std::size_t last_seen_frame = 0;
  std::size_t last_update_frame = 0;  // frame of the observation the record holds
  double last_update_timestamp = 0.0;
  // The baseline the paper compares against: the label of the latest associated detection.
  std::string latest_label;
  // Set when merge_overlapping merged this record into another: it is no longer in the map.
  std::optional<std::uint32_t> merged_into;
};

enum class AssociationAction {
  created,   // no candidate above the IoU threshold: a new object
  replaced,  // matched, and the new S_obj was higher: the record now holds this observation
  kept,      // matched, the stored S_obj was higher or equal: only the book-keeping changed
};

const char* to_string(AssociationAction action);

struct Association {
  std::size_t detection = 0;  // index in the frame
  std::uint32_t object = 0;
  AssociationAction action = AssociationAction::created;
  double iou = 0.0;  // with the matched object's projection (0 when created)
  double s_obj = 0.0;
  std::size_t candidates = 0;  // nearest objects considered
  std::size_t projected = 0;   // of those, visible in the image
  bool gate_3d = false;        // matched by the 3-D second-chance gate (the 2-D IoU failed)
};

// merge_overlapping: the record `absorbed` was merged into `into` (after the detection's association).
struct Merge {
  std::size_t detection = 0;  // the association that led to it
  std::uint32_t absorbed = 0;
  std::uint32_t into = 0;
  double iou_3d = 0.0;
};

struct FrameAssociations {
  std::size_t frame = 0;
  double timestamp = 0.0;
  std::vector<Association> associations;
  std::vector<Merge> merges;  // in the order they were made
};

// How the k nearest stored objects are found: the hash grid, or a linear scan (the reference for tests and
// the benchmark's baseline). Both give the same candidates in the same order.
enum class NeighbourSearch { hash_grid, linear_scan };

class ObjectMap {
 public:
  explicit ObjectMap(OisConfig config, NeighbourSearch search = NeighbourSearch::hash_grid);

  // Associates every detection of the frame in input order; objects created or replaced by an earlier
  // detection of the same frame are candidates for the later ones.
  FrameAssociations integrate(const OisFrame& frame, std::size_t frame_index);

  // Every record ever created, index == id, merged ones included (see merged_into).
  const std::vector<ObjectRecord>& objects() const { return objects_; }
  // The records still in the map.
  std::vector<ObjectRecord> live_objects() const;
  std::vector<std::uint32_t> live_ids() const;
  // The record an id now lives in (itself unless merged).
  std::uint32_t resolve(std::uint32_t id) const;
  const OisConfig& config() const { return config_; }

 private:
  std::vector<std::uint32_t> nearest(const Eigen::Vector3d& position) const;
  std::vector<std::uint32_t> within(const Eigen::Vector3d& position, double radius) const;
  // Moves the record's stored box (and its index entry) to what position_update says; true if it moved.
  bool restore_box(std::uint32_t id);
  // merge_overlapping: merges the record with overlapping ones until none is left.
  void merge_around(std::uint32_t id, std::size_t frame_index, std::size_t detection, FrameAssociations& out);

  OisConfig config_;
  NeighbourSearch search_;
  std::vector<ObjectRecord> objects_;  // index == id
  SpatialHashGrid index_;              // live records only
  // Per axis, the longest edge of any box stored so far: bounds the reach of an overlap search.
  Eigen::Vector3d max_extent_ = Eigen::Vector3d::Zero();
};

}  // namespace scoretrack::persist
