#pragma once
// An output file being streamed: an AtomicFile fed by a JsonWriter, counting the bytes written. Not
// movable (the writer's sink points at it); hold it by unique_ptr.
#include <cstdint>
#include <filesystem>

#include "scoretrack/io/atomic_file.hpp"
#include "scoretrack/io/json_writer.hpp"

namespace scoretrack::sim {

class StreamedJsonFile {
 public:
  explicit StreamedJsonFile(const std::filesystem::path& target)
      : file_(target), json_([this](std::string_view bytes) {
          file_.write(bytes);
          bytes_ += bytes.size();
        }) {}
  StreamedJsonFile(const StreamedJsonFile&) = delete;
  StreamedJsonFile& operator=(const StreamedJsonFile&) = delete;

  io::JsonWriter& json() { return json_; }
  // Writes "," before every element but the first of the current sequence.
  io::JsonWriter& element() {
    if (!first_) json_.raw(",\n");
    first_ = false;
    return json_;
  }
  void restart_sequence() { first_ = true; }
  void commit() {
    json_.flush();
    file_.commit();
  }
  std::uint64_t bytes() const { return bytes_; }

 private:
  io::AtomicFile file_;
  io::JsonWriter json_;
  std::uint64_t bytes_ = 0;
  bool first_ = true;
};

}  // namespace scoretrack::sim
