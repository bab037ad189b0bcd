#pragma once
// `scoretrack compare`: two metrics_summary.json files (and their metrics_per_scene.json when both
// have one) side by side, with a regression verdict per checked metric against a tolerance.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace scoretrack::eval {

// The figures of one evaluation: overall, per class and (if present) per scene, by metric name. NaN
// where the file has NaN. Extra metrics (hota, idf1, ...) are included when the file has them.
struct SummaryFigures {
  std::map<std::string, double> overall;
  std::map<std::string, std::map<std::string, double>> per_class;  // class -> metric -> value
  std::map<std::string, std::map<std::string, double>> per_scene;  // scene -> metric -> value (means)
};

// The metrics_summary.json that `given` names: the file itself, or the one inside an eval output folder.
// Throws ConfigError for a folder without one.
std::filesystem::path summary_file(const std::filesystem::path& given);

// Reads metrics_summary.json (or the one in the eval output folder `summary`), and metrics_per_scene.json
// beside it if it exists. Throws ConfigError naming the file and the place (compare reports every bad
// input with exit status 2).
SummaryFigures read_summary_figures(const std::filesystem::path& summary);

// +1 when higher is better (amota, mota, hota, idf1, ...), -1 when lower is (amotp, ids, faf, ...),
// 0 for gt.
int metric_direction(const std::string& metric);

struct Tolerance {
  std::string metric;
  double value = 0;
  bool relative = false;  // value is a percentage of the baseline
};
// "amota=0.005,mota=0.005,ids=5%". Throws ConfigError on syntax errors or unknown metrics.
std::vector<Tolerance> parse_tolerances(const std::string& text);

struct Check {
  std::string metric;
  double new_value = 0, baseline = 0;
  double allowed = 0;  // absolute slack
  bool passed = true;
  std::string message;
};

// One check per tolerance on the overall figures: worse than the baseline by more than its slack fails;
// NaN on either side fails unless `allow_nan` (a NaN baseline must not disable the check); a metric
// absent from either file is a ConfigError.
std::vector<Check> check_tolerances(const SummaryFigures& fresh, const SummaryFigures& baseline,
                                    const std::vector<Tolerance>& tolerances, bool allow_nan = false);

// The side-by-side table: overall, per class and per scene (when both have scenes), better / worse marked.
std::string format_comparison(const SummaryFigures& fresh, const SummaryFigures& baseline,
                              const std::vector<Check>& checks);

// JUnit XML, one test case per check.
std::string junit_xml(const std::vector<Check>& checks, const std::string& new_name,
                      const std::string& baseline_name);

}  // namespace scoretrack::eval
