#include "scoretrack/tune/tune_report.hpp"

#include <fmt/format.h>
#include <cmath>

#include "scoretrack/core/error.hpp"
#include "scoretrack/io/atomic_file.hpp"

namespace scoretrack::tune {
namespace {

std::string cell(double v) {
  return std::isfinite(v) ? fmt::format("{:.3f}", v) : "n/a";
}

}  // namespace

std::string before_after_table(const TuneOutcome& r, const TuneOptions& o) {
  const std::string metric = o.metric == TuneMetric::amota ? "AMOTA" : "HOTA";
  std::string out = fmt::format(
      "| {} on the tuning data | base ({}) | measured prior | tuned |\n|---|---|---|---|\n", metric, o.base);
  out += fmt::format("| overall | {} | {} | {} |\n", cell(r.before.overall), cell(r.prior.overall),
                     cell(r.after.overall));
  for (std::size_t c = 0; c < kNumTrackingClasses; ++c) {
    out += fmt::format("| {} | {} | {} | {} |\n", kClassNames[c], cell(r.before.classes[c]),
                       cell(r.prior.classes[c]), cell(r.after.classes[c]));
  }
  return out;
}

void check_report_and_out(const std::filesystem::path& report_dir, const std::filesystem::path& out) {
  std::error_code ec;
  const auto report = std::filesystem::weakly_canonical(std::filesystem::absolute(report_dir), ec);
  const auto file = std::filesystem::weakly_canonical(std::filesystem::absolute(out), ec);
  const auto fail = [&](const std::string& why) {
    throw ConfigError(concat("tune: --out ", out.string(), " and --report ", report_dir.string(), ": ", why));
  };
  for (auto p = report; !p.empty(); p = p.parent_path()) {
    if (p == file) fail("--out would be the report folder or contain it");
    if (p == p.parent_path()) break;
  }
  if (file.parent_path() == report) {
    for (const char* name : kTuneReportFiles)
      if (file.filename() == name)
        fail(concat("--out is the report's ", name, ": one would replace the other"));
  }
}

void write_tune_report(const TuneOutcome& r, const TuneOptions& o, const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  io::write_file_atomically(dir / "detector_stats.json", to_json(r.stats).dump(2) + "\n");
  io::write_file_atomically(dir / "tune_report.json", tuned_config_json(r, o)["tuned"].dump(2) + "\n");
  io::write_file_atomically(dir / "tune_report.md", before_after_table(r, o));
}

}  // namespace scoretrack::tune
