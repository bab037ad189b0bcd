#pragma once
// Streams a nuScenes tracking submission to disk: {"meta": {...}, "results": {token: [box, ...], ...}}.
// The file appears under its final name only after finish().
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

#include "scoretrack/core/box.hpp"
#include "scoretrack/io/atomic_file.hpp"
#include "scoretrack/io/json_writer.hpp"

namespace scoretrack::io {

class TrackingWriter {
 public:
  TrackingWriter(const std::filesystem::path& target, std::string_view meta_json);

  void begin_sample(std::string_view token);
  void box(const Box& box, std::string_view tracking_id);
  void end_sample();
  void finish();

 private:
  AtomicFile file_;
  JsonWriter json_;
  std::string token_;
  bool first_sample_ = true;
  bool first_box_ = true;
};

}  // namespace scoretrack::io
