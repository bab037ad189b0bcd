#pragma once
// The fusion stage's flags, shared by `track --fuse` and `fuse`: each sets a "fusion.*" config key.
#include <CLI/CLI.hpp>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "scoretrack/core/error.hpp"
#include "scoretrack/core/excerpt.hpp"
#include "scoretrack/tracking/tracker_config.hpp"

namespace scoretrack::app {

struct FusionFlags {
  std::vector<std::pair<std::string, std::string>> values;  // (config key, flag value) in flag order
  std::vector<std::string> max_distance, relink_max_distance;
  std::string method, association, relink, relink_association, decay1, decay2, star, deletion, v_min, v_max,
      v_weight;

  void add_to(CLI::App* cmd) {
    cmd->add_option("--fusion-method", method, "Fusion method: cbmot | union-max | intersection");
    cmd->add_option("--fusion-association", association, "Matching of the two sources: greedy | hungarian");
    cmd->add_option("--relink", relink, "Second-source id relinking: cbmot | none");
    cmd->add_option("--relink-association", relink_association, "Relinking matcher: greedy | hungarian");
    cmd->add_option("--decay1", decay1, "Score decay of unmatched first-source (lidar) tracklets");
    cmd->add_option("--decay2", decay2, "Score decay of unmatched second-source (camera) tracklets");
    cmd->add_option("--star", star, "true: no decay on matched pairs (CBMOT --star)");
    cmd->add_option("--fusion-deletion-threshold", deletion, "Fused boxes scoring below it are dropped");
    cmd->add_option("--v-min", v_min, "Lower clip of the velocity gate factor");
    cmd->add_option("--v-max", v_max, "Upper clip of the velocity gate factor");
    cmd->add_option("--v-weight", v_weight, "Exponent of speed / median speed in the gate factor");
    cmd->add_option("--fusion-max-distance", max_distance, "Fusion gate, CLASS=METRES (repeatable)");
    cmd->add_option("--relink-max-distance", relink_max_distance,
                    "Relinking gate, CLASS=METRES (repeatable)");
  }

  bool any() const {
    return !method.empty() || !association.empty() || !relink.empty() || !relink_association.empty() ||
           !decay1.empty() || !decay2.empty() || !star.empty() || !deletion.empty() || !v_min.empty() ||
           !v_max.empty() || !v_weight.empty() || !max_distance.empty() || !relink_max_distance.empty();
  }

  void apply(tracking::TrackerConfig& c) const {
    const std::pair<const char*, const std::string*> flags[] = {
        {"method", &method},    {"association", &association},
        {"relink", &relink},    {"relink_association", &relink_association},
        {"decay1", &decay1},    {"decay2", &decay2},
        {"star", &star},        {"deletion_threshold", &deletion},
        {"v_min", &v_min},      {"v_max", &v_max},
        {"v_weight", &v_weight}};
    for (const auto& [name, value] : flags) {
      if (!value->empty()) tracking::set_parameter(c, std::string("fusion.") + name, *value);
    }
    auto gates = [&](const std::vector<std::string>& list, const char* key, const char* flag) {
      for (const auto& kv : list) {
        const auto eq = kv.find('=');
        if (eq == std::string::npos || eq == 0)
          throw ConfigError(std::string(flag) + " expects CLASS=METRES, got " + in_quotes(kv));
        tracking::set_parameter(c, std::string("fusion.") + key + "." + kv.substr(0, eq), kv.substr(eq + 1));
      }
    };
    gates(max_distance, "max_distance", "--fusion-max-distance");
    gates(relink_max_distance, "relink_max_distance", "--relink-max-distance");
  }
};

}  // namespace scoretrack::app
