#pragma once
// Streams the records of a nuScenes table (a JSON array of objects) without loading the file: fixed-size
// blocks are cut at record boundaries and each batch of records is parsed with simdjson On-Demand in a
// reused padded buffer, so memory stays bounded by the batch size however large the table is.
#include <simdjson.h>

#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>

namespace scoretrack::eval {

class TableStream {
 public:
  using RecordFn = std::function<void(simdjson::ondemand::object& record, std::size_t index)>;

  // Throws InputError if the file cannot be opened.
  explicit TableStream(std::filesystem::path path, std::size_t batch_bytes = 4u << 20);

  // Calls fn for every record in table order; returns the number of records. Throws InputError naming
  // the file and the record index (or byte offset) on malformed JSON.
  std::size_t for_each(const RecordFn& fn);

  const std::filesystem::path& path() const { return path_; }

 private:
  void parse_batch(const char* data, std::size_t size, std::size_t first_index, const RecordFn& fn);
  std::filesystem::path path_;
  std::size_t batch_bytes_;
  std::string padded_;  // "[" + records + "]" + simdjson padding, reused
  simdjson::ondemand::parser parser_;
};

// Typed field access with errors naming the table, record and field.
class RecordReader {
 public:
  RecordReader(simdjson::ondemand::object& obj, const std::filesystem::path& table, std::size_t index)
      : obj_(obj), table_(table), index_(index) {}
  std::string_view string(std::string_view key);
  std::int64_t integer(std::string_view key);
  bool boolean(std::string_view key);
  template <std::size_t N>
  std::array<double, N> numbers(std::string_view key);
  [[noreturn]] void fail(std::string_view key, std::string_view what) const;

 private:
  simdjson::ondemand::object& obj_;
  const std::filesystem::path& table_;
  std::size_t index_;
};

extern template std::array<double, 3> RecordReader::numbers<3>(std::string_view);
extern template std::array<double, 4> RecordReader::numbers<4>(std::string_view);

}  // namespace scoretrack::eval
