#pragma once
// Tracker output as the evaluation consumes it: per sample token, the tracking boxes. The tracker (or
// the sweep) can fill it directly; load_tracking_results reads a submission file.
#include <filesystem>
#include <string>
#include <unordered_map>
#include <vector>

#include "scoretrack/core/box.hpp"
#include "scoretrack/eval/eval_config.hpp"
#include "scoretrack/eval/ground_truth.hpp"

namespace scoretrack::eval {

// What the metrics read of a submitted box. Sizes, rotations and velocities are checked when read but not
// kept: no tracking metric uses them, and a submission holds millions of boxes (BoxShape: on request).
struct TrackBox {
  Vec3 translation{};
  std::string tracking_id;
  double score = -1.0;  // the devkit's default for a missing tracking_score
  int num_pts = -1;     // -1 = not given; 0 removes the box (zero-point filter)
  ObjectClass name = ObjectClass::car;
};

// A box's footprint, for the events file and the scene pictures.
struct BoxShape {
  Vec3 size{};
  Quat rotation{1.0, 0.0, 0.0, 0.0};
};

struct TrackingResults {
  std::unordered_map<std::string, std::vector<TrackBox>> samples;
  // Per sample, the shapes of its boxes in the same order; only when read with shapes.
  std::unordered_map<std::string, std::vector<BoxShape>> shapes;
  std::string meta_json = "{}";  // the submission's "meta" object, raw JSON text, copied to the summary
};

// The submission checks of the devkit (TrackingEval.__init__, load_prediction, TrackingBox): at most
// max_boxes_per_sample boxes per sample, tracking class names, no NaN/inf except in velocity, sample
// tokens equal to the split's (a superset for a custom split), at least one box. Throws InputError
// naming `source` and the sample token / box index.
void validate_tracking_results(const TrackingResults& results, const GroundTruth& gt, const EvalConfig& cfg,
                               const std::string& source);

// Reads a tracking submission with io::SubmissionReader (streaming, per sample) and validates it.
TrackingResults load_tracking_results(const std::filesystem::path& path, const GroundTruth& gt,
                                      const EvalConfig& cfg, bool with_shapes = false);

// Reads every sample of a submission without the split checks (so that it can run while the ground
// truth loads); validate_tracking_results must follow. Checks the per-box fields and "meta". One
// sequential read of the file; the samples are parsed on `threads` threads (0 = all cores) besides the
// reading one. `with_shapes` also keeps the boxes' sizes and rotations (TrackingResults::shapes).
TrackingResults read_tracking_submission(const std::filesystem::path& path, unsigned threads = 0,
                                         bool with_shapes = false);

}  // namespace scoretrack::eval
