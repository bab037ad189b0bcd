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

// The files of a report folder: what write_tune_report writes and the plots of plot_detector_stats.py.
inline constexpr const char* kTuneReportFiles[] = {"detector_stats.json", "tune_report.json",
                                                   "tune_report.md",      "errors_vs_range.png",
                                                   "recall_vs_range.png", "precision_vs_score.png"};

// Refuses (ConfigError, before any work) an --out that the report would replace or that would replace a
// report file: --out naming one of the report's files, the report folder itself, or a folder it lies in.
void check_report_and_out(const std::filesystem::path& report_dir, const std::filesystem::path& out);

void write_tune_report(const TuneOutcome& outcome, const TuneOptions& options,
                       const std::filesystem::path& dir);

}  // namespace scoretrack::tune
