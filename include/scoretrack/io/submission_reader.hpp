#pragma once
// Streaming reader for nuScenes submission files ({"meta": {...}, "results": {token: [box, ...]}}),
// detection or tracking flavour. Files reach gigabytes, so the reader never builds a DOM of the whole
// file: construction scans it once in fixed-size blocks to index every sample's byte range, and read()
// parses one sample's slice with simdjson in a reused padded buffer.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "scoretrack/core/box.hpp"

namespace scoretrack::io {

enum class SubmissionKind { detection, tracking };

struct SubmissionBox : Box {
  // Tracking submissions only; points into the reader's buffer, valid until the next read().
  std::string_view tracking_id;
  // The optional "num_pts" (tracking submissions); -1 when absent, as the devkit reads it. A box with 0
  // is removed by the evaluation's zero-point filter.
  int num_pts = -1;
  // With SubmissionReaderOptions::read_detection_fields: the "detection_name" of a tracking submission
  // (CenterTrack writes both names), nullopt when absent.
  std::optional<ObjectClass> detection_name;
  bool has_score = true;  // false when a tracking submission's box has no "tracking_score"
};

struct SampleSlice {
  std::string token;
  std::uint64_t offset = 0;  // byte offset of the '[' of the sample's box array
  std::uint64_t length = 0;  // bytes up to and including the matching ']'
};

struct SubmissionReaderOptions {
  SubmissionKind kind = SubmissionKind::detection;
  // Quaternions whose norm differs from 1 by more than this are an error. Smaller deviations (CenterPoint
  // writes norms off by up to ~1e-6) are kept as they are: no tracker computes with the rotation, and the
  // references write it back unchanged. A negative value disables the check.
  double rotation_norm_tolerance = 1e-2;
  bool reject_negative_sizes = true;
  // The trackers compute centres and motion in float32: a translation, size or velocity that is finite
  // as a double but infinite as a float is an error (the eval computes in double and turns this off).
  bool reject_beyond_float32 = true;
  // Python's json.dump writes NaN, Infinity and -Infinity. They are read (as JSON null) wherever a
  // non-finite number is accepted: in "velocity" when this is set (the devkit's rule), nowhere else.
  bool allow_non_finite_velocity = false;
  // Reads "attribute_name" into Box::attribute (an unknown name is an error, as in the devkit); and for
  // tracking submissions also "detection_name". Off by default: the tracker needs neither.
  bool read_detection_fields = false;
  std::size_t block_size = 1u << 20;  // small enough to stay in cache: fresh memory is costly to touch
  // Valid samples whose fields are all known are read with simdjson's On-Demand API, which builds no
  // tape; anything else, and every error, through the DOM. Off: the DOM only (the differential tests).
  bool fast_path = true;
};

// Lets a caller consume samples during the scan itself: samples it wants now are parsed straight from
// the scan buffer, so files whose sample order matches the caller's order are read only once.
struct ScanVisitor {
  std::function<bool(std::string_view token)> parse_now;
  std::function<void(const SampleSlice& sample, std::span<const SubmissionBox> boxes)> on_parsed;
  // If set, receives the raw text of each sample parse_now accepted (its '[' to its ']', valid only during
  // the call) instead of on_parsed, so that a SampleParser can parse it elsewhere, e.g. on another thread.
  std::function<void(const SampleSlice& sample, std::string_view text)> on_text;
};

// The per-sample parsing of SubmissionReader::read(), on its own so that several threads can parse slices
// cut by one scan: one parser per thread. Errors name `file`, the sample token and the box index.
class SampleParser {
 public:
  SampleParser(std::string file, SubmissionReaderOptions options);
  SampleParser(const SampleParser&) = delete;
  SampleParser& operator=(const SampleParser&) = delete;
  SampleParser(SampleParser&&) noexcept;
  SampleParser& operator=(SampleParser&&) noexcept;
  ~SampleParser();

  // `data` must be followed by simdjson::SIMDJSON_PADDING (64) readable bytes. The boxes (and their
  // tracking ids) stay valid until the next call.
  std::span<const SubmissionBox> parse(const char* data, std::size_t size, const SampleSlice& sample);

  // The readable bytes `data` needs after its end.
  static std::size_t padding();

  // How many of the samples parsed so far took the fast path (SubmissionReaderOptions::fast_path).
  std::size_t fast_path_samples() const;

 private:
  struct State;
  std::string file_;
  SubmissionReaderOptions options_;
  std::unique_ptr<State> state_;
};

// The value checks applied to every box once its fields are read (shared with in-memory inputs): a
// detection score in [0, 1], no value beyond float32 and no negative size (if options say so), a rotation
// norm within the tolerance (the rotation is kept as it is). Returns the error message, or an empty string.
std::string check_box_values(SubmissionBox& box, const SubmissionReaderOptions& options);

// The key a tracking id given as a number is compared by (never equal to a string id): its JSON text,
// with integral values in one spelling as Python's dicts equate 7 and 7.0.
std::string numeric_tracking_id(std::string json_text, bool is_integer, double value);

class SubmissionReader {
 public:
  // Scans the file; throws InputError (file, byte offset) for malformed structure, a missing "results"
  // object, duplicate sample tokens or an empty file.
  explicit SubmissionReader(std::filesystem::path path, SubmissionReaderOptions options = {});
  // As above, offering every sample to `visitor` while scanning.
  SubmissionReader(std::filesystem::path path, SubmissionReaderOptions options, const ScanVisitor& visitor);
  SubmissionReader(const SubmissionReader&) = delete;
  SubmissionReader& operator=(const SubmissionReader&) = delete;
  SubmissionReader(SubmissionReader&&) noexcept;
  SubmissionReader& operator=(SubmissionReader&&) noexcept;
  ~SubmissionReader();

  const std::filesystem::path& path() const { return path_; }
  std::uint64_t file_size() const { return file_size_; }

  // Samples in file order.
  const std::vector<SampleSlice>& samples() const { return samples_; }
  const SampleSlice* find(std::string_view token) const;

  // The raw JSON text of "meta", if present.
  const std::optional<std::string>& meta_json() const { return meta_json_; }

  // Parses and validates one sample's boxes (required fields, types, class names, NaN/inf, sizes,
  // rotation norm). Errors name the file, the sample token and the box index. The returned boxes stay
  // valid until the next call.
  std::span<const SubmissionBox> read(const SampleSlice& sample);

  // The raw text of one sample (its '[' to its ']'), followed by SampleParser::padding() readable bytes,
  // for a SampleParser elsewhere; valid until the next read() or read_text().
  std::string_view read_text(const SampleSlice& sample);

 private:
  struct Impl;
  void scan(const ScanVisitor* visitor);
  std::filesystem::path path_;
  SubmissionReaderOptions options_;
  std::uint64_t file_size_ = 0;
  std::vector<SampleSlice> samples_;
  std::optional<std::string> meta_json_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace scoretrack::io
