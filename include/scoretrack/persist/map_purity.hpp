#pragma once
// Map purity: is every true object one map object? Each map object is attributed to the true object most of
// its associated detections belong to (the ground truth links every detection to its object or to none); a
// map object whose detections are mostly false positives is a false positive. A true object with several
// map objects has duplicates; one with none (all its detections went into objects of others) is missing.
#include <cstddef>
#include <cstdint>
#include <map>
#include <vector>

#include "scoretrack/persist/object_map.hpp"

namespace scoretrack::persist {

struct PurityCounts {
  std::size_t true_objects = 0;     // ground-truth objects detected at least once
  std::size_t map_objects = 0;      // objects in the final map
  std::size_t attributed = 0;       // map objects attributed to a true object
  std::size_t exactly_one = 0;      // true objects with exactly one map object
  std::size_t duplicates = 0;       // map objects beyond the first of their true object
  std::size_t false_positives = 0;  // map objects made mostly of false-positive detections
  std::size_t missing = 0;          // true objects detected but with no map object of their own
  double purity() const { return true_objects ? double(exactly_one) / double(true_objects) : 0.0; }
  double objects_per_true_object() const {
    return true_objects ? double(attributed) / double(true_objects) : 0.0;
  }
  PurityCounts& operator+=(const PurityCounts& o);
};

// Fed with one sequence's associations frame by frame (and the merges the map made), then finished with
// the map; map objects are identified by record id.
class PurityCounter {
 public:
  // detection_of: per detection of the frame, its true object's index or -1 (false positive).
  void add_frame(const FrameAssociations& frame, const std::vector<std::ptrdiff_t>& detection_of);
  // live: the ids of the records in the final map (merged-away records excluded).
  PurityCounts finish(const std::vector<std::uint32_t>& live) const;

 private:
  // Per record: detections per true object (-1 = false positive).
  std::map<std::uint32_t, std::map<std::ptrdiff_t, std::size_t>> votes_;
  std::map<std::ptrdiff_t, bool> detected_;
};

}  // namespace scoretrack::persist
