#pragma once
// A small streaming JSON writer: numbers with std::to_chars (shortest round-trip), strings escaped,
// output flushed to a sink in large blocks. The caller is responsible for
// commas and nesting.
#include <charconv>
#include <cmath>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>

namespace scoretrack::io {

class JsonWriter {
 public:
  // Receives each full block. A sink may take the bytes by swapping the string with an empty one (as
  // BackgroundWriter does); callables taking std::string_view work too.
  using Sink = std::function<void(std::string&)>;

  explicit JsonWriter(Sink sink, std::size_t block = 1 << 20) : JsonWriter(std::move(sink), block, {}) {}
  // Writing into `buffer` (cleared; its memory reused: fresh memory is costly to touch).
  JsonWriter(Sink sink, std::size_t block, std::string buffer)
      : sink_(std::move(sink)), block_(block), buf_(std::move(buffer)) {
    buf_.clear();
    buf_.reserve(block_ + 4096);
  }
  JsonWriter(const JsonWriter&) = delete;
  JsonWriter& operator=(const JsonWriter&) = delete;
  ~JsonWriter() = default;  // no flush here: a writer abandoned by an exception must not emit a tail

  JsonWriter& raw(std::string_view s) {
    buf_.append(s);
    maybe_flush();
    return *this;
  }
  JsonWriter& raw(char c) {
    buf_.push_back(c);
    return *this;
  }

  JsonWriter& string(std::string_view s);

  // Python's json module writes non-finite floats as bare NaN / Infinity tokens; so do we.
  JsonWriter& number(double v) {
    if (!std::isfinite(v)) return raw(std::isnan(v) ? "NaN" : (v > 0 ? "Infinity" : "-Infinity"));
    char tmp[32];
    const auto r = std::to_chars(tmp, tmp + sizeof tmp, v);
    buf_.append(tmp, r.ptr);
    maybe_flush();
    return *this;
  }
  JsonWriter& integer(std::int64_t v) {
    char tmp[24];
    const auto r = std::to_chars(tmp, tmp + sizeof tmp, v);
    buf_.append(tmp, r.ptr);
    maybe_flush();
    return *this;
  }
  JsonWriter& boolean(bool v) { return raw(v ? "true" : "false"); }

  void flush() {
    if (!buf_.empty()) sink_(buf_);
    buf_.clear();
    if (buf_.capacity() < block_) buf_.reserve(block_ + 4096);
  }

 private:
  void maybe_flush() {
    if (buf_.size() >= block_) flush();
  }
  Sink sink_;
  std::size_t block_;
  std::string buf_;
};

}  // namespace scoretrack::io
