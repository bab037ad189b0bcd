#pragma once
// CBMOT's id log (fusion.py 124-127, 227-309): per source, a table from the source's tracking id to a
// common output id and the frame that id was born in. It is reset at every scene start with the initial
// rows of np.zeros((2, 3)) - 1, so a source id of -1 is already known (common id -1).
#include <cstdint>
#include <optional>
#include <unordered_map>

namespace scoretrack::fusion {

enum class Source { first, second };

struct IdLogEntry {
  std::int64_t common = 0;
  std::int64_t birth = 0;  // frame number within the scene (1 = the scene's first frame)
};

class CommonIdLog {
 public:
  CommonIdLog() { reset(); }
  void reset();
  void next_frame() { ++frame_; }
  std::int64_t frame() const { return frame_; }

  std::optional<IdLogEntry> find(Source s, std::int64_t id) const;
  void add(Source s, std::int64_t id, IdLogEntry entry);  // only for ids not yet in the log
  // A new common id, born in the current frame (id_counter, then id_counter += 1).
  IdLogEntry fresh();
  std::int64_t largest_common() const { return counter_ - 1; }

  // The id log rules for a matched pair (fusion.py 227-264); returns the output id, the first source's
  // common id. When both ids are known with different common ids, CBMOT's "take the older id" writes
  // into the copy that boolean-mask indexing returns (fusion.py 257-261), so nothing changes.
  std::int64_t matched(std::int64_t first_id, std::int64_t second_id);
  // An unmatched tracklet of one source (fusion.py 279-284 and 304-309): a new common id if unknown.
  std::int64_t unmatched(Source s, std::int64_t id);

 private:
  std::unordered_map<std::int64_t, IdLogEntry> logs_[2];
  std::int64_t counter_ = 1;
  std::int64_t frame_ = 0;
};

}  // namespace scoretrack::fusion
