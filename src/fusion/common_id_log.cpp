#include "scoretrack/fusion/common_id_log.hpp"

namespace scoretrack::fusion {

void CommonIdLog::reset() {
  for (auto& log : logs_) {
    log.clear();
    log.emplace(-1, IdLogEntry{-1, -1});  // the rows of np.zeros(shape=(2, 3)) - 1
  }
  counter_ = 1;
  frame_ = 0;
}

std::optional<IdLogEntry> CommonIdLog::find(Source s, std::int64_t id) const {
  const auto& log = logs_[static_cast<int>(s)];
  const auto it = log.find(id);
  if (it == log.end()) return std::nullopt;
  return it->second;
}

void CommonIdLog::add(Source s, std::int64_t id, IdLogEntry entry) {
  logs_[static_cast<int>(s)].emplace(id, entry);
}

IdLogEntry CommonIdLog::fresh() {
  return {counter_++, frame_};
}

std::int64_t CommonIdLog::matched(std::int64_t first_id, std::int64_t second_id) {
  const auto known1 = find(Source::first, first_id);
  const auto known2 = find(Source::second, second_id);
  if (!known1 && !known2) {
    const IdLogEntry e = fresh();
    add(Source::first, first_id, e);
    add(Source::second, second_id, e);
  } else if (known1 && !known2) {
    add(Source::second, second_id, *known1);
  } else if (!known1 && known2) {
    add(Source::first, first_id, *known2);
  }
  // Both known: no change (see the header).
  return find(Source::first, first_id)->common;
}

std::int64_t CommonIdLog::unmatched(Source s, std::int64_t id) {
  if (const auto known = find(s, id)) return known->common;
  const IdLogEntry e = fresh();
  add(s, id, e);
  return e.common;
}

}  // namespace scoretrack::fusion
