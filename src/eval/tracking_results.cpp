#include "scoretrack/eval/tracking_results.hpp"

#include <cmath>

#include "scoretrack/core/error.hpp"
#include "scoretrack/core/excerpt.hpp"
#include "scoretrack/io/submission_reader.hpp"

namespace scoretrack::eval {
namespace {

template <std::size_t N>
bool all_finite(const std::array<double, N>& a) {
  for (const double v : a)
    if (!std::isfinite(v)) return false;
  return true;
}

void check_box(const TrackBox& b, const std::string& source, const std::string& token, std::size_t index) {
  const auto place = [&] { return "sample " + excerpt(token) + ", box " + std::to_string(index); };
  if (!is_tracking_class(b.name)) {
    throw InputError(source, place(),
                     "tracking_name '" + std::string(class_name(b.name)) + "' is not a tracking class");
  }
  if (!all_finite(b.translation)) throw InputError(source, place(), "translation must be 3 finite numbers");
  if (!all_finite(b.size)) throw InputError(source, place(), "size must be 3 finite numbers");
  if (!all_finite(b.rotation)) throw InputError(source, place(), "rotation must be 4 finite numbers");
  if (!std::isfinite(b.score)) throw InputError(source, place(), "tracking_score must be a finite number");
}

}  // namespace

void validate_tracking_results(const TrackingResults& results, const GroundTruth& gt, const EvalConfig& cfg,
                               const std::string& source) {
  std::size_t total = 0;
  for (const auto& [token, boxes] : results.samples) {
    const bool in_split = gt.find(token).has_value();
    if (!in_split && !gt.custom_split) {
      throw InputError(source, "sample " + excerpt(token),
                       "sample token is not in split '" + excerpt(gt.split) + "'");
    }
    if (!in_split) continue;  // custom splits: samples outside the split are not read
    if (boxes.size() > cfg.max_boxes_per_sample) {
      throw InputError(source, "sample " + excerpt(token),
                       std::to_string(boxes.size()) + " boxes; at most " +
                           std::to_string(cfg.max_boxes_per_sample) + " per sample are allowed");
    }
    for (std::size_t i = 0; i < boxes.size(); ++i) check_box(boxes[i], source, token, i);
    total += boxes.size();
  }
  for (const auto& scene : gt.scenes) {
    for (const auto& s : scene.samples) {
      if (!results.samples.count(s.token)) {
        throw InputError(source, "sample " + excerpt(s.token),
                         "sample of split '" + excerpt(gt.split) + "' (scene " + excerpt(scene.name) +
                             ") is missing from the results");
      }
    }
  }
  if (total == 0) throw InputError(source, "results", "the results contain no box at all");
}

TrackingResults read_tracking_submission(const std::filesystem::path& path) {
  io::SubmissionReaderOptions opts;
  opts.kind = io::SubmissionKind::tracking;
  // What the devkit accepts: it never looks at sizes or rotations, and allows a non-finite velocity.
  opts.rotation_norm_tolerance = -1;
  opts.reject_negative_sizes = false;
  opts.reject_beyond_float32 = false;
  opts.allow_non_finite_velocity = true;
  io::SubmissionReader reader(path, opts);
  const std::string source = path.string();
  if (!reader.meta_json()) throw InputError(source, "meta", "missing \"meta\" object");
  TrackingResults results;
  results.meta_json = *reader.meta_json();
  results.samples.reserve(reader.samples().size());
  for (const auto& slice : reader.samples()) {
    const auto boxes = reader.read(slice);
    auto& out = results.samples[slice.token];
    out.resize(boxes.size());
    for (std::size_t i = 0; i < boxes.size(); ++i) {
      const auto& b = boxes[i];
      TrackBox& t = out[i];
      t.translation = b.translation;
      t.size = b.size;
      t.rotation = b.rotation;
      t.velocity = b.velocity;
      t.tracking_id.assign(b.tracking_id);
      t.num_pts = b.num_pts;
      t.name = b.name;
      t.score = b.score;
    }
  }
  return results;
}

TrackingResults load_tracking_results(const std::filesystem::path& path, const GroundTruth& gt,
                                      const EvalConfig& cfg) {
  TrackingResults results = read_tracking_submission(path);
  validate_tracking_results(results, gt, cfg, path.string());
  return results;
}

}  // namespace scoretrack::eval
