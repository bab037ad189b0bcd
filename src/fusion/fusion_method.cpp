// The fusion methods by name (fusion_method.hpp): a new one is a file of its own and one case here.
#include "scoretrack/fusion/fusion_method.hpp"

namespace scoretrack::fusion {

std::unique_ptr<FusionMethod> make_fusion_method(const tracking::FusionConfig& config) {
  switch (config.method) {
    case tracking::FusionMethodKind::cbmot:
      return make_cbmot_fusion(config);
    case tracking::FusionMethodKind::union_max:
      return make_union_max_fusion(config);
    case tracking::FusionMethodKind::intersection:
      return make_intersection_fusion(config);
  }
  return make_cbmot_fusion(config);
}

}  // namespace scoretrack::fusion
