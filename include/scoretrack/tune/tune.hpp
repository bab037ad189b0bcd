#pragma once
// `scoretrack tune`: fits the Kalman tracker to the detector in front of it, from annotated scenes.
// 1. measures the detector against the ground truth (detector_stats.hpp);
// 2. sets what follows from the measurements (stats_prior.hpp);
// 3. searches the rest with the sweep engine until the budget is spent (coordinate_search.hpp);
// 4. writes a config `track --config` takes, with a record of how it was made, and optionally a report.
// Every evaluation is appended to a state file beside the output, so an interrupted tune resumes: the
// search is deterministic, and the evaluations it repeats are read back instead of run.
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "scoretrack/sweep/sweep_inputs.hpp"
#include "scoretrack/tracking/tracker_config.hpp"
#include "scoretrack/tune/coordinate_search.hpp"
#include "scoretrack/tune/detector_stats.hpp"

namespace scoretrack::tune {

enum class TuneMetric { amota, hota };

struct TuneOutcome;

struct TuneOptions {
  sweep::SweepInputRequest inputs;
  std::string base = "scoretrack";                     // a Kalman tracker preset or config file
  std::optional<tracking::TrackerConfig> base_config;  // `base` loaded (load_tune_base); else read here
  double minutes = 10.0;                               // search budget, wall clock, summed over resumed runs
  TuneMetric metric = TuneMetric::amota;
  unsigned threads = 2;               // configs evaluated at once
  bool ignore_extra_samples = false;  // detections outside the split or scenes: skipped, not an error
  std::size_t max_rounds = 12;        // of the coordinate search
  // The search of stage 3, by name (search_method.hpp).
  std::string search = "coordinate";
  std::filesystem::path out;         // TUNED.json
  std::filesystem::path report_dir;  // optional: detector_stats.json, tune_report.{json,md}
  // Called with the outcome before OUT is written and the state file removed (the report is drawn
  // here): when it throws, OUT keeps its old content and a rerun resumes from the state file.
  std::function<void(const TuneOutcome&)> before_output = nullptr;
};

struct TuneOutcome {
  tracking::TrackerConfig config;
  DetectorStats stats;
  Score before, prior, after;  // the base, the base with the measured prior, the tuned config
  std::size_t evaluations = 0, evaluations_resumed = 0, rounds = 0;
  bool budget_spent = false;
  double search_seconds = 0.0;  // this run's and the resumed runs'
};

// The state file of `out`: OUT.tune-state.jsonl (removed when the tune finishes).
std::filesystem::path state_file(const std::filesystem::path& out);

// The config `base` names, refused (ConfigError) unless it is a Kalman tracker config without per_class
// entries or a fusion stage.
tracking::TrackerConfig load_tune_base(const std::string& base);

TuneOutcome run_tune(const TuneOptions& options);

// The tuned config as written to OUT: the config's JSON with "description" and the "tuned" record.
nlohmann::ordered_json tuned_config_json(const TuneOutcome& outcome, const TuneOptions& options);

}  // namespace scoretrack::tune
