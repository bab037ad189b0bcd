#include "scoretrack/eval/table_stream.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>

#include "scoretrack/core/error.hpp"
#include "scoretrack/core/excerpt.hpp"
#include "scoretrack/core/interrupt.hpp"

namespace scoretrack::eval {
namespace {

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

bool is_space(char c) {
  return c == ' ' || c == '\n' || c == '\r' || c == '\t';
}

}  // namespace

TableStream::TableStream(std::filesystem::path path, std::size_t batch_bytes)
    : path_(std::move(path)), batch_bytes_(batch_bytes) {
  if (!std::filesystem::is_regular_file(path_)) throw InputError(path_.string(), "", "missing table");
}

void TableStream::parse_batch(const char* data, std::size_t size, std::size_t first_index,
                              const RecordFn& fn) {
  padded_.clear();
  padded_.reserve(size + 2 + simdjson::SIMDJSON_PADDING);
  padded_.push_back('[');
  padded_.append(data, size);
  padded_.push_back(']');
  const std::size_t len = padded_.size();
  padded_.append(simdjson::SIMDJSON_PADDING, ' ');
  std::size_t index = first_index;
  const auto where = [&] { return "record " + std::to_string(index); };
  simdjson::ondemand::document doc;
  if (auto err = parser_.iterate(padded_.data(), len, padded_.size()).get(doc)) {
    throw InputError(path_.string(), where(), std::string("malformed JSON: ") + simdjson::error_message(err));
  }
  simdjson::ondemand::array arr;
  if (auto err = doc.get_array().get(arr)) {
    throw InputError(path_.string(), where(), std::string("malformed JSON: ") + simdjson::error_message(err));
  }
  for (auto item : arr) {
    simdjson::ondemand::object obj;
    if (auto err = item.get_object().get(obj)) {
      throw InputError(path_.string(), where(),
                       std::string("a record must be an object: ") + simdjson::error_message(err));
    }
    fn(obj, index);
    ++index;
  }
}

std::size_t TableStream::for_each(const RecordFn& fn) {
  std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path_.c_str(), "rb"));
  if (!file) throw InputError(path_.string(), "", "cannot open table");
  const std::size_t chunk = std::max<std::size_t>(batch_bytes_, 1 << 16);
  std::string buf;  // unconsumed bytes; buf[0] is at file offset `base`
  std::uint64_t base = 0;
  std::size_t pos = 0;                                         // scan position in buf
  std::size_t batch_start = std::string::npos, batch_end = 0;  // complete records [start, end)
  std::size_t batch_records = 0, records = 0;
  enum class State { before_array, between, in_record, done } state = State::before_array;
  int depth = 0;
  bool in_string = false, escaped = false;
  bool eof = false;

  std::size_t record_start = 0;  // of the record being scanned (state in_record)
  // Parses the complete records and drops every byte before the record being scanned.
  const auto flush = [&] {
    if (batch_records > 0) {
      parse_batch(buf.data() + batch_start, batch_end - batch_start, records - batch_records, fn);
    }
    batch_records = 0;
    batch_start = std::string::npos;
    batch_end = 0;
    const std::size_t drop = state == State::in_record ? record_start : pos;
    buf.erase(0, drop);
    base += drop;
    pos -= drop;
    if (state == State::in_record) record_start -= drop;
  };

  while (state != State::done) {
    if (pos >= buf.size()) {
      if (eof) break;
      throw_if_interrupted();
      // Keep memory bounded: parse what is complete before reading on.
      if (batch_records == 0 || batch_end - batch_start >= batch_bytes_) flush();
      const std::size_t old = buf.size();
      buf.resize(old + chunk);
      const std::size_t got = std::fread(buf.data() + old, 1, chunk, file.get());
      buf.resize(old + got);
      if (got == 0) eof = true;
      continue;
    }
    const char c = buf[pos];
    switch (state) {
      case State::before_array:
        if (c == '[')
          state = State::between;
        else if (!is_space(c)) {
          throw InputError(path_.string(), "byte " + std::to_string(base + pos),
                           "a table must be a JSON array");
        }
        ++pos;
        break;
      case State::between:
        if (c == '{') {
          state = State::in_record;
          record_start = pos;
          depth = 1;
          in_string = escaped = false;
        } else if (c == ']') {
          state = State::done;
        } else if (!is_space(c) && c != ',') {
          throw InputError(path_.string(), "byte " + std::to_string(base + pos),
                           "record " + std::to_string(records) + " is not an object");
        }
        ++pos;
        break;
      case State::in_record:
        if (in_string) {
          if (escaped) {
            escaped = false;
          } else if (c == '\\') {
            escaped = true;
          } else if (c == '"') {
            in_string = false;
          } else {
            // Most of a record is inside strings (tokens, names): jump to the next quote or backslash.
            const char* p = buf.data() + pos;
            const char* end = buf.data() + buf.size();
            const void* q = std::memchr(p, '"', static_cast<std::size_t>(end - p));
            const char* stop = q ? static_cast<const char*>(q) : end;
            const void* b = std::memchr(p, '\\', static_cast<std::size_t>(stop - p));
            pos = static_cast<std::size_t>((b ? static_cast<const char*>(b) : stop) - buf.data());
            break;
          }
        } else if (c == '"') {
          in_string = true;
        } else if (c == '{' || c == '[') {
          ++depth;
        } else if (c == '}' || c == ']') {
          if (--depth == 0) {
            if (batch_start == std::string::npos) batch_start = record_start;
            batch_end = pos + 1;
            ++batch_records;
            ++records;
            state = State::between;
          }
        }
        ++pos;
        break;
      case State::done:
        break;
    }
  }
  if (state != State::done) {
    throw InputError(
        path_.string(), "byte " + std::to_string(base + pos),
        state == State::before_array ? "empty table file" : "truncated table (unterminated array)");
  }
  flush();
  return records;
}

void RecordReader::fail(std::string_view key, std::string_view what) const {
  throw InputError(table_.string(), "record " + std::to_string(index_),
                   "field " + in_quotes(key) + ": " + std::string(what));
}

std::string_view RecordReader::string(std::string_view key) {
  std::string_view v;
  auto field = obj_.find_field_unordered(key);
  if (field.error() == simdjson::NO_SUCH_FIELD) fail(key, "missing");
  if (field.get_string().get(v)) fail(key, "must be a string");
  return v;
}

std::int64_t RecordReader::integer(std::string_view key) {
  auto field = obj_.find_field_unordered(key);
  if (field.error() == simdjson::NO_SUCH_FIELD) fail(key, "missing");
  std::int64_t v = 0;
  if (field.get_int64().get(v)) fail(key, "must be an integer");
  return v;
}

bool RecordReader::boolean(std::string_view key) {
  auto field = obj_.find_field_unordered(key);
  if (field.error() == simdjson::NO_SUCH_FIELD) fail(key, "missing");
  bool v = false;
  if (field.get_bool().get(v)) fail(key, "must be true or false");
  return v;
}

template <std::size_t N>
std::array<double, N> RecordReader::numbers(std::string_view key) {
  auto field = obj_.find_field_unordered(key);
  if (field.error() == simdjson::NO_SUCH_FIELD) fail(key, "missing");
  simdjson::ondemand::array arr;
  if (field.get_array().get(arr)) fail(key, "must be an array of " + std::to_string(N) + " numbers");
  std::array<double, N> out{};
  std::size_t n = 0;
  for (auto item : arr) {
    double v = 0;
    if (item.get_double().get(v) || !std::isfinite(v)) fail(key, "must hold finite numbers");
    if (n < N) out[n] = v;
    ++n;
  }
  if (n != N) fail(key, "must have " + std::to_string(N) + " numbers");
  return out;
}

template std::array<double, 3> RecordReader::numbers<3>(std::string_view);
template std::array<double, 4> RecordReader::numbers<4>(std::string_view);

}  // namespace scoretrack::eval
