// scoretrack compare: a regression gate between two evaluations (metrics_summary.json files).
#include <iostream>
#include <memory>
#include <utility>
#include <vector>

#include "commands.hpp"
#include "scoretrack/core/error.hpp"
#include "scoretrack/eval/summary_compare.hpp"
#include "scoretrack/io/atomic_file.hpp"
#include "scoretrack/io/run_paths.hpp"

namespace scoretrack::app {
namespace {

struct CompareArgs {
  std::string fresh, baseline, tolerance = "amota=0.005,mota=0.005,ids=5%", junit;
  bool allow_nan = false;
};

void run_compare(const CompareArgs& a) {
  const auto tolerances = eval::parse_tolerances(a.tolerance);
  if (!a.junit.empty()) {
    // The report must not replace what it compares: either summary, or the per-scene file read beside it.
    std::vector<io::RunPath> paths{{"--junit", a.junit, io::PathRole::output}};
    for (const auto& [flag, given] : {std::pair{"NEW", a.fresh}, std::pair{"BASELINE", a.baseline}}) {
      const auto summary = eval::summary_file(given);
      paths.push_back({flag, summary, io::PathRole::input});
      paths.push_back({flag, summary.parent_path() / "metrics_per_scene.json", io::PathRole::input});
    }
    io::check_run_paths("compare", paths);
  }
  const auto fresh = eval::read_summary_figures(a.fresh);
  const auto baseline = eval::read_summary_figures(a.baseline);
  const auto checks = eval::check_tolerances(fresh, baseline, tolerances, a.allow_nan);
  std::cout << eval::format_comparison(fresh, baseline, checks) << std::flush;
  if (!a.junit.empty()) io::write_file_atomically(a.junit, eval::junit_xml(checks, a.fresh, a.baseline));
  std::string failed;
  for (const auto& c : checks)
    if (!c.passed) failed += (failed.empty() ? "" : "; ") + c.message;
  // Exit status 1 (main's status for a plain Error): a regression beyond tolerance.
  if (!failed.empty()) throw Error("compare: worse than the baseline: " + failed);
}

}  // namespace

void add_compare_command(CLI::App& app) {
  auto args = std::make_shared<CompareArgs>();
  auto* cmd = app.add_subcommand(
      "compare", "Compare two eval outputs (metrics_summary.json); exit 1 when worse than the tolerance");
  cmd->add_option("NEW", args->fresh, "metrics_summary.json of the new run, or its eval output folder")
      ->required();
  cmd->add_option("BASELINE", args->baseline,
                  "metrics_summary.json of the baseline, or its eval output folder")
      ->required();
  cmd->add_option("--tolerance", args->tolerance,
                  "Checked metrics and how much worse each may get: absolute, or % of the baseline")
      ->capture_default_str();
  cmd->add_flag("--allow-nan", args->allow_nan,
                "Pass a checked metric that is NaN in either summary (by default it fails the check)");
  cmd->add_option("--junit", args->junit, "Write a JUnit XML report (one test case per checked metric)");
  cmd->callback([args] { run_compare(*args); });
}

}  // namespace scoretrack::app
