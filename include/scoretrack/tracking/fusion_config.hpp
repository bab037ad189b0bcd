#pragma once
// Every parameter of the late-fusion stage (CBMOT's fusion.py as main.py runs it): which fusion method,
// how the two sources' tracklets are matched, the velocity-scaled gates, the score decays and deletion
// threshold, and how the camera tracklets' ids are relinked before fusion. Part of a tracker config as
// its "fusion" object, so it stands beside TrackerConfig; the fusion layer (scoretrack/fusion/) above
// runs the stage it describes. The defaults are main.py's argparse defaults.
#include <array>
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json_fwd.hpp>

#include "scoretrack/core/classes.hpp"

namespace scoretrack::tracking {

enum class FusionMethodKind { cbmot, union_max, intersection };
enum class PairMatching { greedy, hungarian };
enum class Relinking { cbmot, none };

// fusion.py's NUSCENE_CLS_VELOCITY_ERROR (= CBMOT's tracker gates), in ObjectClass order.
inline constexpr std::array<double, kNumDetectionClasses> kCbmotFusionGates{2.5, 5.5, 3, 4, 1, 2, 4, 1, 1, 1};
// centerTrack_id_rearrangement.py's table (= CenterPoint's gates).
inline constexpr std::array<double, kNumDetectionClasses> kRelinkGates{3, 5.5, 4, 13, 1, 3, 4, 1, 1, 1};

struct FusionConfig {
  FusionMethodKind method = FusionMethodKind::cbmot;
  PairMatching matching = PairMatching::greedy;  // main.py --hungarian
  double decay1 = 0.2;                           // first source (lidar) score decay, --decay1
  double decay2 = 0.4;                           // second source (camera) score decay, --decay2
  bool star = false;                             // --star: no decay on matched pairs
  double deletion_threshold = 0.0;               // --del_th: boxes scoring below it are dropped
  double v_min = 0.4, v_max = 1.9, v_weight = 0.8;
  std::array<double, kNumDetectionClasses> max_distance = kCbmotFusionGates;
  Relinking relink = Relinking::cbmot;
  PairMatching relink_matching = PairMatching::greedy;
  std::array<double, kNumDetectionClasses> relink_max_distance = kRelinkGates;
};

// Results.sh line 4 (with --star True; the rest main.py's defaults).
FusionConfig cbmot_fusion_preset();

// Overlays the keys of the "fusion" object `j` onto `base`; ConfigError naming `source` and the key.
FusionConfig apply_fusion_json(FusionConfig base, const nlohmann::json& j, const std::string& source);
nlohmann::json to_json(const FusionConfig& config);
void validate(const FusionConfig& config);

std::string_view method_name(FusionMethodKind m);

}  // namespace scoretrack::tracking
