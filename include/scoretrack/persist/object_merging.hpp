#pragma once
// The merge_overlapping option: two stored objects whose boxes come to overlap (3-D IoU above
// merge_min_iou) are one object seen twice, e.g. a duplicate created when an association failed at close
// range. The record with the higher S_obj is kept (the paper's rule decides which observation the map
// holds); the other's book-keeping and observations are folded into it. Two records seen in the same frame
// (by different detections) are never merged: the detector saw two objects.
#include <cstdint>
#include <optional>
#include <vector>

#include "scoretrack/persist/object_map.hpp"

namespace scoretrack::persist {

struct MergePartner {
  std::uint32_t id = 0;
  double iou_3d = 0.0;
};

// Among `near` (ids of live records, nearest first), the one whose stored box overlaps objects[id]'s most
// (3-D IoU strictly above min_iou, edges taken at least min_extent long; the nearer on ties), other than id
// itself and not seen in `frame`.
std::optional<MergePartner> merge_partner(const std::vector<ObjectRecord>& objects, std::uint32_t id,
                                          const std::vector<std::uint32_t>& near, double min_iou,
                                          double min_extent, std::size_t frame);

// Which of two records survives a merge: the higher S_obj, the smaller id on ties.
std::uint32_t merge_survivor(const ObjectRecord& a, const ObjectRecord& b);

// Folds `absorbed` into `survivor` (frames_seen summed, first/last seen widened, latest_label of the more
// recently seen, observations pooled) and marks it merged. The survivor's stored box is left to the caller.
void absorb_record(ObjectRecord& survivor, ObjectRecord& absorbed);

}  // namespace scoretrack::persist
