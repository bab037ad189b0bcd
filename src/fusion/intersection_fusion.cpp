// Baseline: only matched pairs are written (both sources must agree), with the first source's box and
// the higher of the two scores. No decay, no deletion threshold. Ids through CBMOT's common id log.
#include <algorithm>

#include "scoretrack/fusion/common_id_log.hpp"
#include "scoretrack/fusion/fusion_method.hpp"
#include "scoretrack/fusion/pair_matching.hpp"

namespace scoretrack::fusion {
namespace {

class IntersectionFusion final : public FusionMethod {
 public:
  explicit IntersectionFusion(const tracking::FusionConfig& c) : matcher_(c) {}
  void reset_scene() override { log_.reset(); }

  void fuse(const FusionFrame& f, std::vector<FusedBox>& out) override {
    log_.next_frame();
    const auto& match = matcher_.match(f);
    for (std::size_t i = 0; i < f.first.size(); ++i) {
      const int j = match[i];
      if (j < 0) continue;
      const FirstTracklet& t1 = f.first[i];
      const SecondTracklet& t2 = f.second[static_cast<std::size_t>(j)];
      FusedBox o{t1.box, log_.matched(t1.id, t2.id), t1.writable};
      o.box.score = std::max(t1.box.score, t2.box.score);
      out.push_back(o);
    }
  }

 private:
  PairMatcher matcher_;
  CommonIdLog log_;
};

}  // namespace

std::unique_ptr<FusionMethod> make_intersection_fusion(const tracking::FusionConfig& config) {
  return std::make_unique<IntersectionFusion>(config);
}

}  // namespace scoretrack::fusion
