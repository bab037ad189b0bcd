#pragma once
// Byte-level helpers for scanning JSON text without parsing it: used to cut a gigabyte submission into
// per-sample slices that simdjson then parses one at a time.
#include <cstddef>
#include <cstdint>

namespace scoretrack::io {

// Incremental matcher for the end of one JSON array or object. Feed consecutive chunks of text that start
// at the opening bracket; feed() returns the index just past the matching closing bracket within the
// chunk, or npos if the value continues in the next chunk. Brackets inside strings are ignored; whether
// the brackets are of matching kinds is left to the parser that later reads the slice.
class ValueEndFinder {
 public:
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);
  std::size_t feed(const char* data, std::size_t size);
  bool in_progress() const { return depth_ != 0 || in_string_; }

 private:
  std::int64_t depth_ = 0;
  bool in_string_ = false;
  bool escaped_ = false;
};

}  // namespace scoretrack::io
