#pragma once
// `tune --report DIR`: detector_stats.json (the measurements), tune_report.json and tune_report.md (the
// score per class of the base, the measured prior and the tuned config). The plots are drawn from
// detector_stats.json by scripts/plot_detector_stats.py.
#include <filesystem>
#include <string>

#include "scoretrack/tune/tune.hpp"

namespace scoretrack::tune {

// The Markdown table of before / prior / after per class.
std::string before_after_table(const TuneOutcome& outcome, const TuneOptions& options);

void write_tune_report(const TuneOutcome& outcome, const TuneOptions& options,
                       const std::filesystem::path& dir);

}  // namespace scoretrack::tune
