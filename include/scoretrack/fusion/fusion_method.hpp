#pragma once
// A late-fusion method: per frame, the two sources' tracklets in, the fused boxes out (in CBMOT's order:
// the first source's tracklets in list order, then the unmatched second-source ones). Methods keep
// per-scene state (the common id log) and are reset at each scene start.
#include <memory>
#include <vector>

#include "scoretrack/fusion/fusion_frame.hpp"
#include "scoretrack/tracking/fusion_config.hpp"

namespace scoretrack::fusion {

class FusionMethod {
 public:
  virtual ~FusionMethod() = default;
  virtual void reset_scene() = 0;
  // Appends the frame's fused boxes to `out`.
  virtual void fuse(const FusionFrame& frame, std::vector<FusedBox>& out) = 0;
};

// CBMOT's Fusion.fuse (fusion.py 174-314) with main.py's parameters.
std::unique_ptr<FusionMethod> make_cbmot_fusion(const tracking::FusionConfig& config);
// Baseline: every tracklet of both sources after matching; a matched pair is one box with the higher
// score; no decay, no deletion.
std::unique_ptr<FusionMethod> make_union_max_fusion(const tracking::FusionConfig& config);
// Baseline: only matched pairs, with the higher score; no decay, no deletion.
std::unique_ptr<FusionMethod> make_intersection_fusion(const tracking::FusionConfig& config);

std::unique_ptr<FusionMethod> make_fusion_method(const tracking::FusionConfig& config);

}  // namespace scoretrack::fusion
