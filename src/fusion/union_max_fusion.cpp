// Baseline: the union of both sources after matching. A matched pair is written once, with the first
// source's box and the higher of the two scores; unmatched tracklets of either source keep their own
// score. No decay, no deletion threshold. Ids through CBMOT's common id log.
#include <algorithm>

#include "scoretrack/fusion/common_id_log.hpp"
#include "scoretrack/fusion/fusion_method.hpp"
#include "scoretrack/fusion/pair_matching.hpp"

namespace scoretrack::fusion {
namespace {

class UnionMaxFusion final : public FusionMethod {
 public:
  explicit UnionMaxFusion(const FusionConfig& c) : matcher_(c) {}
  void reset_scene() override { log_.reset(); }

  void fuse(const FusionFrame& f, std::vector<FusedBox>& out) override {
    log_.next_frame();
    const auto& match = matcher_.match(f);
    matched_second_.assign(f.second.size(), 0);
    for (std::size_t i = 0; i < f.first.size(); ++i) {
      const FirstTracklet& t1 = f.first[i];
      FusedBox o{t1.box, 0, t1.writable};
      if (const int j = match[i]; j >= 0) {
        const SecondTracklet& t2 = f.second[static_cast<std::size_t>(j)];
        matched_second_[static_cast<std::size_t>(j)] = 1;
        o.box.score = std::max(t1.box.score, t2.box.score);
        o.id = log_.matched(t1.id, t2.id);
      } else {
        o.id = log_.unmatched(Source::first, t1.id);
      }
      out.push_back(o);
    }
    for (std::size_t j = 0; j < f.second.size(); ++j) {
      if (matched_second_[j]) continue;
      const SecondTracklet& t2 = f.second[j];
      FusedBox o{t2.box, 0, t2.writable};
      o.box.name = t2.written_class;
      o.id = log_.unmatched(Source::second, t2.id);
      out.push_back(o);
    }
  }

 private:
  PairMatcher matcher_;
  CommonIdLog log_;
  std::vector<unsigned char> matched_second_;
};

}  // namespace

std::unique_ptr<FusionMethod> make_union_max_fusion(const FusionConfig& config) {
  return std::make_unique<UnionMaxFusion>(config);
}

}  // namespace scoretrack::fusion
