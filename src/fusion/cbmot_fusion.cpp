// CBMOT's Fusion.fuse, line by line where its code and its comments disagree (fusion.py, main.py).
#include "scoretrack/fusion/common_id_log.hpp"
#include "scoretrack/fusion/fusion_method.hpp"
#include "scoretrack/fusion/pair_matching.hpp"
#include "union_of_sources.hpp"

namespace scoretrack::fusion {
namespace {

// fusion.py 212-222 and 272-294.
struct CbmotScores {
  const tracking::FusionConfig& config;
  double matched(const Box& b1, const Box& b2) const {
    double s1 = b1.score, s2 = b2.score;
    if (!config.star) {  // fusion.py 212-214: the decays on matched pairs unless star
      s1 -= config.decay1;
      s2 -= config.decay2;
    }
    return 1 - (1 - s1) * (1 - s2);  // fusion.py 217, whatever --score_update is
  }
  double first(const Box& b) const { return b.score - config.decay1; }  // fusion.py 272, not clipped
  double second(const Box& b) const { return b.score - config.decay2; }
  // fusion.py 222: dropped before the id log sees it (and a matched pair's partner is not written either).
  bool keep(double score) const { return !(score < config.deletion_threshold); }
};

class CbmotFusion final : public FusionMethod {
 public:
  explicit CbmotFusion(const tracking::FusionConfig& c) : config_(c), matcher_(c) {}

  void reset_scene() override { log_.reset(); }  // main.py 204: fusion.reset_id_log()

  void fuse(const FusionFrame& f, std::vector<FusedBox>& out) override {
    log_.next_frame();  // fusion.py 175
    fuse_union_of_sources(f, matcher_.match(f), CbmotScores{config_}, log_, matched_second_, out);
  }

 private:
  tracking::FusionConfig config_;
  PairMatcher matcher_;
  CommonIdLog log_;
  std::vector<unsigned char> matched_second_;
};

}  // namespace

std::unique_ptr<FusionMethod> make_cbmot_fusion(const tracking::FusionConfig& config) {
  return std::make_unique<CbmotFusion>(config);
}

}  // namespace scoretrack::fusion
