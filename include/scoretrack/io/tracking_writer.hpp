#pragma once
// Streams a nuScenes tracking submission to disk: {"results": {token: [box, ...], ...}, "meta": {...}}.
// The file appears under its final name only after finish().
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

#include "scoretrack/core/box.hpp"
#include "scoretrack/io/background_writer.hpp"
#include "scoretrack/io/json_writer.hpp"

namespace scoretrack::io {

class TrackingWriter {
 public:
  explicit TrackingWriter(const std::filesystem::path& target);

  void begin_sample(std::string_view token);
  void box(const Box& box, std::string_view tracking_id);
  void end_sample();
  void finish(std::string_view meta_json);

 private:
  BackgroundWriter file_;
  JsonWriter json_;
  std::string token_;
  bool first_sample_ = true;
  bool first_box_ = true;
};

}  // namespace scoretrack::io
