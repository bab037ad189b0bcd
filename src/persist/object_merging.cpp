#include "scoretrack/persist/object_merging.hpp"

#include <algorithm>

#include "scoretrack/persist/box_overlap_3d.hpp"

namespace scoretrack::persist {

std::optional<MergePartner> merge_partner(const std::vector<ObjectRecord>& objects, std::uint32_t id,
                                          const std::vector<std::uint32_t>& near, double min_iou,
                                          double min_extent, std::size_t frame) {
  std::optional<MergePartner> best;
  const ObjectRecord& r = objects[id];
  const WorldBox box = with_min_extent(r.world, min_extent);
  for (const std::uint32_t other : near) {
    if (other == id || objects[other].merged_into) continue;
    if (objects[other].last_seen_frame == frame && r.last_seen_frame == frame) continue;
    const double v = iou_3d(box, with_min_extent(objects[other].world, min_extent));
    if (v > min_iou && (!best || v > best->iou_3d)) best = MergePartner{other, v};
  }
  return best;
}

std::uint32_t merge_survivor(const ObjectRecord& a, const ObjectRecord& b) {
  if (a.s_obj != b.s_obj) return a.s_obj > b.s_obj ? a.id : b.id;
  return std::min(a.id, b.id);
}

void absorb_record(ObjectRecord& survivor, ObjectRecord& absorbed) {
  survivor.frames_seen += absorbed.frames_seen;
  survivor.first_seen_frame = std::min(survivor.first_seen_frame, absorbed.first_seen_frame);
  if (absorbed.last_seen_frame > survivor.last_seen_frame) {
    survivor.last_seen_frame = absorbed.last_seen_frame;
    survivor.latest_label = absorbed.latest_label;
  }
  survivor.all.absorb(absorbed.all);
  absorbed.merged_into = survivor.id;
}

}  // namespace scoretrack::persist
