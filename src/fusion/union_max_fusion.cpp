// Baseline: the union of both sources after matching. A matched pair is written once, with the first
// source's box and the higher of the two scores; unmatched tracklets of either source keep their own
// score. No decay, no deletion threshold. Ids through CBMOT's common id log.
#include <algorithm>

#include "scoretrack/fusion/common_id_log.hpp"
#include "scoretrack/fusion/fusion_method.hpp"
#include "scoretrack/fusion/pair_matching.hpp"
#include "union_of_sources.hpp"

namespace scoretrack::fusion {
namespace {

struct MaxScores {
  auto matched(const Box& b1, const Box& b2) const { return std::max(b1.score, b2.score); }
  auto first(const Box& b) const { return b.score; }
  auto second(const Box& b) const { return b.score; }
  bool keep(double) const { return true; }
};

class UnionMaxFusion final : public FusionMethod {
 public:
  explicit UnionMaxFusion(const tracking::FusionConfig& c) : matcher_(c) {}
  void reset_scene() override { log_.reset(); }

  void fuse(const FusionFrame& f, std::vector<FusedBox>& out) override {
    log_.next_frame();
    fuse_union_of_sources(f, matcher_.match(f), MaxScores{}, log_, matched_second_, out);
  }

 private:
  PairMatcher matcher_;
  CommonIdLog log_;
  std::vector<unsigned char> matched_second_;
};

}  // namespace

std::unique_ptr<FusionMethod> make_union_max_fusion(const tracking::FusionConfig& config) {
  return std::make_unique<UnionMaxFusion>(config);
}

}  // namespace scoretrack::fusion
