#include "scoretrack/io/submission_reader.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <simdjson.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <deque>
#include <limits>
#include <string>
#include <unordered_map>

#include "box_fields.hpp"
#include "sample_fast_path.hpp"
#include "scoretrack/core/error.hpp"
#include "scoretrack/core/excerpt.hpp"
#include "scoretrack/core/input_file.hpp"
#include "scoretrack/core/interrupt.hpp"
#include "scoretrack/io/json_scan.hpp"

namespace scoretrack::io {
// Named, not anonymous: SubmissionReader::Impl holds them (its linkage is external).
namespace submission_reader_parts {

struct StringHash {
  using is_transparent = void;
  std::size_t operator()(std::string_view s) const { return std::hash<std::string_view>{}(s); }
};

class FileDescriptor {
 public:
  explicit FileDescriptor(const std::filesystem::path& path)
      : fd_(::open(path.c_str(), O_RDONLY | O_CLOEXEC)) {
    if (fd_ < 0) throw InputError(path.string(), "", std::string("cannot open: ") + std::strerror(errno));
    if (const auto why = not_a_file_reason(fd_); !why.empty()) {
      ::close(fd_);
      throw InputError(path.string(), "", why);
    }
  }
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;
  ~FileDescriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  int get() const { return fd_; }

 private:
  int fd_;
};

}  // namespace submission_reader_parts

using submission_reader_parts::FileDescriptor;
using submission_reader_parts::StringHash;

namespace {

// Reads `size` bytes at `offset`; fails loudly on a short read (the file changed under us).
void read_exact(int fd, char* out, std::uint64_t offset, std::size_t size, const std::string& file) {
  while (size > 0) {
    const ssize_t n = ::pread(fd, out, size, static_cast<off_t>(offset));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw InputError(file, "byte " + std::to_string(offset), "read failed or file truncated");
    out += n;
    offset += static_cast<std::uint64_t>(n);
    size -= static_cast<std::size_t>(n);
  }
}

void append_utf8(std::string& out, std::uint32_t cp) {
  if (cp < 0x80) {
    out.push_back(static_cast<char>(cp));
  } else if (cp < 0x800) {
    out.push_back(static_cast<char>(0xC0 | (cp >> 6)));
    out.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
  } else if (cp < 0x10000) {
    out.push_back(static_cast<char>(0xE0 | (cp >> 12)));
    out.push_back(static_cast<char>(0x80 | ((cp >> 6) & 0x3F)));
    out.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
  } else {
    out.push_back(static_cast<char>(0xF0 | (cp >> 18)));
    out.push_back(static_cast<char>(0x80 | ((cp >> 12) & 0x3F)));
    out.push_back(static_cast<char>(0x80 | ((cp >> 6) & 0x3F)));
    out.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
  }
}

// Sequential reader of the top-level structure in fixed-size blocks.
class BlockScanner {
 public:
  BlockScanner(int fd, std::size_t block, std::string file)
      : fd_(fd), buf_(block + simdjson::SIMDJSON_PADDING), file_(std::move(file)) {}

  // While a mark is set, refills keep the bytes from the mark on, so that a whole value can be parsed in
  // place from the buffer (which always has simdjson's padding after its data).
  void set_mark() {
    mark_ = pos_;
    marked_ = true;
  }
  void clear_mark() { marked_ = false; }
  const char* marked_data() const { return buf_.data() + mark_; }
  std::size_t marked_size() const { return pos_ - mark_; }
  std::size_t capacity_after_mark() const { return buf_.size() - mark_; }

  std::uint64_t offset() const { return base_ + pos_; }
  std::string where() const { return "byte " + std::to_string(offset()); }

  [[noreturn]] void fail(const std::string& what) const { throw InputError(file_, where(), what); }

  // -1 at end of file.
  int peek() {
    if (pos_ == end_ && !refill()) return -1;
    return static_cast<unsigned char>(buf_[pos_]);
  }
  char next() {
    const int c = peek();
    if (c < 0) fail("unexpected end of file");
    ++pos_;
    return static_cast<char>(c);
  }
  void skip_ws() {
    for (int c = peek(); c == ' ' || c == '\n' || c == '\r' || c == '\t'; c = peek()) ++pos_;
  }
  void expect(char c, const char* what) {
    skip_ws();
    if (peek() != static_cast<unsigned char>(c)) fail(std::string("expected ") + what);
    ++pos_;
  }

  // One JSON string (RFC 8259): escapes decoded, \uXXXX (and surrogate pairs) to UTF-8. If `raw`, its
  // text as in the file is appended to it. Fails on what no JSON parser accepts: control characters,
  // bad escapes, lone surrogates, invalid UTF-8.
  std::string read_string(std::string* raw = nullptr) {
    skip_ws();
    if (peek() != '"') fail("expected a string");
    ++pos_;
    if (raw) raw->push_back('"');
    const auto take = [&] {
      const char c = next();
      if (raw) raw->push_back(c);
      return c;
    };
    const auto hex4 = [&] {
      unsigned v = 0;
      for (int k = 0; k < 4; ++k) {
        const char h = take();
        v <<= 4;
        if (h >= '0' && h <= '9')
          v |= static_cast<unsigned>(h - '0');
        else if (h >= 'a' && h <= 'f')
          v |= static_cast<unsigned>(h - 'a' + 10);
        else if (h >= 'A' && h <= 'F')
          v |= static_cast<unsigned>(h - 'A' + 10);
        else
          fail("bad \\u escape in a string");
      }
      return v;
    };
    std::string s;
    for (;;) {
      const char c = take();
      if (c == '"') break;
      if (static_cast<unsigned char>(c) < 0x20) fail("control character in a string");
      if (c != '\\') {
        s.push_back(c);
        continue;
      }
      const char e = take();
      switch (e) {
        case '"':
        case '\\':
        case '/':
          s.push_back(e);
          break;
        case 'b':
          s.push_back('\b');
          break;
        case 'f':
          s.push_back('\f');
          break;
        case 'n':
          s.push_back('\n');
          break;
        case 'r':
          s.push_back('\r');
          break;
        case 't':
          s.push_back('\t');
          break;
        case 'u': {
          std::uint32_t v = hex4();
          if (v >= 0xDC00 && v <= 0xDFFF) fail("lone low surrogate \\u escape in a string");
          if (v >= 0xD800 && v <= 0xDBFF) {
            if (take() != '\\' || take() != 'u') fail("lone high surrogate \\u escape in a string");
            const std::uint32_t low = hex4();
            if (low < 0xDC00 || low > 0xDFFF) fail("lone high surrogate \\u escape in a string");
            v = 0x10000 + ((v - 0xD800) << 10) + (low - 0xDC00);
          }
          append_utf8(s, v);
          break;
        }
        default:
          fail("bad escape in a string");
      }
    }
    if (!simdjson::validate_utf8(s.data(), s.size())) fail("invalid UTF-8 in a string");
    return s;
  }

  // Skips one value; if `capture`, appends its text. Returns the value's start offset.
  std::uint64_t skip_value(std::string* capture = nullptr) {
    skip_ws();
    const std::uint64_t start = offset();
    const int c = peek();
    if (c < 0) fail("unexpected end of file, expected a value");
    if (c == '[' || c == '{') {
      ValueEndFinder finder;
      for (;;) {
        if (pos_ == end_ && !refill())
          fail("unexpected end of file inside a value that starts at byte " + std::to_string(start));
        const std::size_t n = finder.feed(buf_.data() + pos_, end_ - pos_);
        const std::size_t used = n == ValueEndFinder::npos ? end_ - pos_ : n;
        if (capture) capture->append(buf_.data() + pos_, used);
        pos_ += used;
        if (n != ValueEndFinder::npos) return start;
      }
    }
    if (c == '"') {
      read_string(capture);
      return start;
    }
    if (c == ']' || c == '}' || c == ',' || c == ':') fail("expected a value");
    for (int d = peek();
         d >= 0 && d != ',' && d != '}' && d != ']' && d != ' ' && d != '\n' && d != '\r' && d != '\t';
         d = peek()) {
      if (capture) capture->push_back(static_cast<char>(d));
      ++pos_;
    }
    return start;
  }

 private:
  bool refill() {
    throw_if_interrupted();  // once per block: a gigabyte scan stops within a millisecond or so
    std::size_t keep_from = end_;
    if (marked_) keep_from = mark_;
    const std::size_t kept = end_ - keep_from;
    if (kept > 0) std::memmove(buf_.data(), buf_.data() + keep_from, kept);
    base_ += keep_from;
    pos_ -= keep_from;
    mark_ -= marked_ ? keep_from : 0;
    end_ = kept;
    const std::size_t data_capacity = buf_.size() - simdjson::SIMDJSON_PADDING;
    if (end_ >= data_capacity / 2) buf_.resize(2 * buf_.size());  // one value larger than the block
    for (;;) {
      const std::size_t room = buf_.size() - simdjson::SIMDJSON_PADDING - end_;
      const ssize_t n = ::read(fd_, buf_.data() + end_, room);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) throw InputError(file_, where(), std::string("read failed: ") + std::strerror(errno));
      end_ += static_cast<std::size_t>(n);
      return n > 0;
    }
  }

  int fd_;
  std::vector<char> buf_;
  std::string file_;
  std::uint64_t base_ = 0;
  std::size_t pos_ = 0;
  std::size_t end_ = 0;
  std::size_t mark_ = 0;
  bool marked_ = false;
};

}  // namespace

struct SampleParser::State {
  simdjson::ondemand::parser fast;  // the common case (sample_fast_path.hpp)
  simdjson::dom::parser parser;     // everything else, and every error
  std::size_t fast_samples = 0;
  std::vector<SubmissionBox> boxes;
  std::string rewritten;                   // a slice with Python's NaN/Infinity tokens turned into null
  std::deque<std::string> non_string_ids;  // tracking ids given as numbers, as their JSON text
};

SampleParser::SampleParser(std::string file, SubmissionReaderOptions options)
    : file_(std::move(file)), options_(options), state_(std::make_unique<State>()) {}
SampleParser::SampleParser(SampleParser&&) noexcept = default;
SampleParser& SampleParser::operator=(SampleParser&&) noexcept = default;
SampleParser::~SampleParser() = default;
std::size_t SampleParser::padding() {
  return simdjson::SIMDJSON_PADDING;
}
std::size_t SampleParser::fast_path_samples() const {
  return state_->fast_samples;
}

struct SubmissionReader::Impl {
  Impl(const std::filesystem::path& path, const SubmissionReaderOptions& options)
      : fd(path), parser(path.string(), options) {}
  FileDescriptor fd;
  std::unordered_map<std::string, std::size_t, StringHash, std::equal_to<>> index;
  std::vector<char> slice;  // reused, with simdjson's padding
  SampleParser parser;
};

SubmissionReader::SubmissionReader(std::filesystem::path path, SubmissionReaderOptions options)
    : path_(std::move(path)), options_(options), impl_(std::make_unique<Impl>(path_, options_)) {
  scan(nullptr);
}

SubmissionReader::SubmissionReader(std::filesystem::path path, SubmissionReaderOptions options,
                                   const ScanVisitor& visitor)
    : path_(std::move(path)), options_(options), impl_(std::make_unique<Impl>(path_, options_)) {
  scan(&visitor);
}

void SubmissionReader::scan(const ScanVisitor* visitor) {
  struct stat st {};
  if (::fstat(impl_->fd.get(), &st) != 0) throw InputError(path_.string(), "", "cannot stat");
  file_size_ = static_cast<std::uint64_t>(st.st_size);
  if (file_size_ == 0) throw InputError(path_.string(), "", "empty file");

  BlockScanner scan(impl_->fd.get(), options_.block_size, path_.string());
  scan.skip_ws();
  if (scan.peek() < 0) throw InputError(path_.string(), "", "empty file (only whitespace)");
  scan.expect('{', "'{' at the start of a submission");
  bool have_results = false;
  scan.skip_ws();
  if (scan.peek() == '}') {
    scan.next();
  } else {
    for (;;) {
      const std::string key = scan.read_string();
      scan.expect(':', "':' after a key");
      scan.skip_ws();
      if (key == "results") {
        if (have_results) scan.fail("duplicate key \"results\"");
        have_results = true;
        scan.expect('{', "an object as the value of \"results\"");
        scan.skip_ws();
        if (scan.peek() == '}') {
          scan.next();
        } else {
          for (;;) {
            const std::uint64_t key_offset = scan.offset();
            std::string token = scan.read_string();
            scan.expect(':', "':' after a sample token");
            scan.skip_ws();
            if (scan.peek() != '[') {
              scan.fail(concat(sample_place(token), ": expected an array of boxes"));
            }
            if (impl_->index.count(token)) {
              throw InputError(path_.string(), "byte " + std::to_string(key_offset),
                               concat("duplicate sample token ", excerpt(token)));
            }
            const bool now = visitor && visitor->parse_now(token);
            if (now) scan.set_mark();
            const std::uint64_t start = scan.skip_value();
            impl_->index.emplace(token, samples_.size());
            samples_.push_back({std::move(token), start, scan.offset() - start});
            if (now) {
              if (visitor->on_text) {
                visitor->on_text(samples_.back(), std::string_view(scan.marked_data(), scan.marked_size()));
              } else {
                visitor->on_parsed(samples_.back(), impl_->parser.parse(scan.marked_data(),
                                                                        scan.marked_size(), samples_.back()));
              }
              scan.clear_mark();
            }
            scan.skip_ws();
            const char sep = scan.next();
            if (sep == '}') break;
            if (sep != ',') scan.fail("expected ',' or '}' in \"results\"");
          }
        }
      } else if (key == "meta") {
        std::string text;
        scan.skip_value(&text);
        meta_json_ = std::move(text);
      } else {
        scan.skip_value();
      }
      scan.skip_ws();
      const char sep = scan.next();
      if (sep == '}') break;
      if (sep != ',') scan.fail("expected ',' or '}' at the top level");
    }
  }
  scan.skip_ws();
  if (scan.peek() >= 0) scan.fail("unexpected data after the top-level object");
  if (!have_results) throw InputError(path_.string(), "", "no \"results\" object");
}

SubmissionReader::SubmissionReader(SubmissionReader&&) noexcept = default;
SubmissionReader& SubmissionReader::operator=(SubmissionReader&&) noexcept = default;
SubmissionReader::~SubmissionReader() = default;

const SampleSlice* SubmissionReader::find(std::string_view token) const {
  const auto it = impl_->index.find(token);
  return it == impl_->index.end() ? nullptr : &samples_[it->second];
}

namespace {

using simdjson::dom::element;

// Python's json.dump writes the non-standard tokens NaN, Infinity and -Infinity, which simdjson rejects.
// Copies `data` with each of them (outside strings) replaced by null, plus simdjson's padding; false if
// there were none.
bool rewrite_non_finite_tokens(const char* data, std::size_t len, std::string& out) {
  out.clear();
  bool found = false;
  bool in_string = false;
  for (std::size_t i = 0; i < len; ++i) {
    const char c = data[i];
    if (in_string) {
      out.push_back(c);
      if (c == '\\' && i + 1 < len) {
        out.push_back(data[++i]);
      } else if (c == '"') {
        in_string = false;
      }
      continue;
    }
    const std::string_view rest(data + i, len - i);
    std::size_t token = 0;
    if (rest.starts_with("NaN")) {
      token = 3;
    } else if (rest.starts_with("Infinity")) {
      token = 8;
    } else if (rest.starts_with("-Infinity")) {
      token = 9;
    }
    if (token) {
      out += "null";
      i += token - 1;
      found = true;
      continue;
    }
    if (c == '"') in_string = true;
    out.push_back(c);
  }
  out.append(simdjson::SIMDJSON_PADDING, '\0');
  return found;
}

std::string to_shortest(double x) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

template <std::size_t N, typename Fail>
void read_numbers(element v, std::array<double, N>& out, const char* field, const Fail& fail,
                  bool allow_non_finite = false) {
  simdjson::dom::array arr;
  if (v.get_array().get(arr)) {
    fail(std::string("\"") + field + "\" must be an array of " + std::to_string(N) + " numbers");
  }
  if (arr.size() != N) {
    fail(std::string("\"") + field + "\" must have " + std::to_string(N) + " elements, has " +
         std::to_string(arr.size()));
  }
  std::size_t n = 0;
  for (element e : arr) {
    double x;
    if (allow_non_finite && e.is_null()) {
      x = std::numeric_limits<double>::quiet_NaN();  // NaN, Infinity or null in the file
    } else if (e.get_double().get(x)) {              // get_double() also accepts integers
      fail(std::string("\"") + field + "\" must hold finite numbers" +
           (e.is_null() ? " (found NaN, Infinity or null)" : ""));
    }
    if (!allow_non_finite && !std::isfinite(x))
      fail(std::string("\"") + field + "\" holds a non-finite number");
    out[n++] = x;
  }
}

}  // namespace

std::string check_box_values(SubmissionBox& box, const SubmissionReaderOptions& options) {
  // A detector's confidence; the score lifecycle assumes [0, 1]. (The devkit accepts any tracking_score,
  // so tracking files are not checked.)
  if (options.kind == SubmissionKind::detection && !(box.score >= 0.0 && box.score <= 1.0)) {
    return "\"detection_score\" must be in [0, 1], is " + std::to_string(box.score);
  }
  if (options.reject_beyond_float32) {
    for (const auto& [values, field] : {std::pair{std::span<const double>(box.translation), "translation"},
                                        std::pair{std::span<const double>(box.size), "size"},
                                        std::pair{std::span<const double>(box.velocity), "velocity"}}) {
      for (const double x : values) {
        if (std::isinf(static_cast<float>(x)))
          return concat("\"", field, "\" holds ", to_shortest(x), ", beyond the float32 range (3.4e38)");
      }
    }
  }
  if (options.reject_negative_sizes) {
    for (double s : box.size) {
      if (s < 0) return "negative size";
    }
  }
  if (options.rotation_norm_tolerance >= 0) {
    const auto& q = box.rotation;
    const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (!(std::abs(norm - 1.0) <= options.rotation_norm_tolerance)) {
      return "rotation quaternion has norm " + std::to_string(norm) + ", far from 1";
    }
  }
  return {};
}

std::string numeric_tracking_id(std::string json_text, bool is_integer, double value) {
  if (!is_integer && value == std::trunc(value) && std::abs(value) < 9e15)
    json_text = std::to_string(static_cast<std::int64_t>(value));
  return "\x01" + json_text;
}

std::string_view SubmissionReader::read_text(const SampleSlice& sample) {
  auto& impl = *impl_;
  const std::size_t len = static_cast<std::size_t>(sample.length);
  if (impl.slice.size() < len + simdjson::SIMDJSON_PADDING)
    impl.slice.resize(len + simdjson::SIMDJSON_PADDING);
  read_exact(impl.fd.get(), impl.slice.data(), sample.offset, len, path_.string());
  return {impl.slice.data(), len};
}

std::span<const SubmissionBox> SubmissionReader::read(const SampleSlice& sample) {
  const std::string_view text = read_text(sample);
  return impl_->parser.parse(text.data(), text.size(), sample);
}

std::span<const SubmissionBox> SampleParser::parse(const char* data, std::size_t len,
                                                   const SampleSlice& sample) {
  auto& impl = *state_;
  if (options_.fast_path && parse_sample_fast(impl.fast, data, len, options_, impl.boxes)) {
    ++impl.fast_samples;
    return impl.boxes;
  }
  impl.boxes.clear();
  impl.non_string_ids.clear();

  const bool tracking = options_.kind == SubmissionKind::tracking;
  std::size_t box_index = 0;
  auto fail_box = [&](const std::string& what) {
    throw InputError(file_, concat(sample_place(sample.token), ", box ", std::to_string(box_index)), what);
  };

  // The DOM of one sample (a few hundred kB at most); simdjson picks the best kernel at run time.
  simdjson::dom::element doc;
  auto err = impl.parser.parse(data, len, false).get(doc);
  if (err && (std::memchr(data, 'N', len) || std::memchr(data, 'I', len))) {
    if (rewrite_non_finite_tokens(data, len, impl.rewritten)) {
      err =
          impl.parser.parse(impl.rewritten.data(), impl.rewritten.size() - simdjson::SIMDJSON_PADDING, false)
              .get(doc);
    }
  }
  if (err) {
    throw InputError(
        file_, concat(sample_place(sample.token), " (array at byte ", std::to_string(sample.offset), ")"),
        std::string("malformed JSON: ") + simdjson::error_message(err));
  }
  simdjson::dom::array arr;
  if (doc.get_array().get(arr)) fail_box("expected an array of boxes");
  impl.boxes.reserve(arr.size());
  const std::string_view name_key = tracking ? "tracking_name" : "detection_name";
  const std::string_view score_key = tracking ? "tracking_score" : "detection_score";
  for (element e : arr) {
    simdjson::dom::object obj;
    if (e.get_object().get(obj)) fail_box("a box must be a JSON object");
    SubmissionBox box;
    BoxFieldsSeen seen;
    box.score = -1.0;  // the devkit's default for a missing tracking_score
    for (const auto field : obj) {
      const std::string_view key = field.key;
      const element v = field.value;
      if (key == "translation") {
        read_numbers(v, box.translation, "translation", fail_box);
        seen.translation = true;
      } else if (key == "size") {
        read_numbers(v, box.size, "size", fail_box);
        seen.size = true;
      } else if (key == "rotation") {
        read_numbers(v, box.rotation, "rotation", fail_box);
        seen.rotation = true;
      } else if (key == "velocity") {
        read_numbers(v, box.velocity, "velocity", fail_box, options_.allow_non_finite_velocity);
        seen.velocity = true;
      } else if (key == name_key) {
        std::string_view name;
        if (v.get_string().get(name)) fail_box(concat("\"", key, "\" must be a string"));
        const auto cls = parse_class(name);
        if (!cls || (tracking && !is_tracking_class(*cls)))
          fail_box(concat("unknown class name \"", excerpt(name), "\""));
        box.name = *cls;
        seen.name = true;
      } else if (key == score_key) {
        if (v.get_double().get(box.score) || !std::isfinite(box.score)) {
          fail_box(concat("\"", key, "\" must be a finite number"));
        }
        seen.score = true;
      } else if (tracking && key == "tracking_id") {
        if (v.get_string().get(box.tracking_id)) {
          // The devkit takes any JSON value as an id; a number stays distinct from the string of its digits.
          if (!v.is_number()) fail_box("\"tracking_id\" must be a string or a number");
          // Python's dicts equate 7 with 7.0 (and 0 with -0.0): integral values get one spelling.
          double d = 0;
          const bool integer = v.is_int64() || v.is_uint64() || v.get_double().get(d) != simdjson::SUCCESS;
          impl.non_string_ids.push_back(numeric_tracking_id(simdjson::minify(v), integer, d));
          box.tracking_id = impl.non_string_ids.back();
        }
        seen.tracking_id = true;
      } else if (tracking && key == "num_pts") {
        // The devkit takes int(content["num_pts"]): any finite number, truncated.
        double n = 0;
        if (v.get_double().get(n) || !std::isfinite(n) || std::abs(n) > 2e9) {
          fail_box("\"num_pts\" must be a finite number");
        }
        box.num_pts = static_cast<int>(n);
      } else if (options_.read_detection_fields && key == "attribute_name") {
        std::string_view name;
        if (v.get_string().get(name)) fail_box("\"attribute_name\" must be a string");
        const auto a = parse_attribute(name);
        if (!a) fail_box(concat("unknown attribute name \"", excerpt(name), "\""));
        box.attribute = *a;
      } else if (options_.read_detection_fields && tracking && key == "detection_name") {
        std::string_view name;
        if (v.get_string().get(name)) fail_box("\"detection_name\" must be a string");
        const auto cls = parse_class(name);
        if (!cls) fail_box(concat("unknown class name \"", excerpt(name), "\""));
        box.detection_name = *cls;
      } else if (key == "sample_token") {
        std::string_view tok;
        if (v.get_string().get(tok)) fail_box("\"sample_token\" must be a string");
        seen.sample_token = true;
      }
      // Other fields (attribute_name, ego_translation, ...) are not needed here.
    }
    const char* missing = seen.first_missing(tracking);
    if (missing) fail_box(std::string("missing field \"") + missing + "\"");
    box.has_score = seen.score;
    if (const std::string error = check_box_values(box, options_); !error.empty()) fail_box(error);
    impl.boxes.push_back(box);
    ++box_index;
  }
  return impl.boxes;
}

}  // namespace scoretrack::io
