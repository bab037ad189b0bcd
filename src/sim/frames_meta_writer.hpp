#pragma once
// Streams frames_meta.json as CenterPoint's save_first_frame writes it: {"frames": [{token, timestamp
// (DB microseconds * 1e-6, shortest round-trip form), first}]}.
#include <cstdint>
#include <filesystem>
#include <string>

#include "streamed_json_file.hpp"

namespace scoretrack::sim {

class FramesMetaWriter {
 public:
  explicit FramesMetaWriter(const std::filesystem::path& target) : file_(target) {
    file_.json().raw("{\"frames\": [");
  }
  void add(const std::string& token, std::int64_t timestamp_us, bool first) {
    auto& j = file_.json();
    if (!first_) j.raw(", ");
    first_ = false;
    j.raw("{\"token\": ").string(token);
    j.raw(", \"timestamp\": ").number(static_cast<double>(timestamp_us) * 1e-6);
    j.raw(", \"first\": ").boolean(first).raw('}');
  }
  void finish() {
    file_.json().raw("]}");
    file_.commit();
  }
  std::uint64_t bytes_written() const { return file_.bytes(); }

 private:
  StreamedJsonFile file_;
  bool first_ = true;
};

}  // namespace scoretrack::sim
