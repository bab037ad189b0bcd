// CBMOT's Fusion.fuse, line by line where its code and its comments disagree (fusion.py, main.py).
#include "scoretrack/fusion/common_id_log.hpp"
#include "scoretrack/fusion/fusion_method.hpp"
#include "scoretrack/fusion/pair_matching.hpp"

namespace scoretrack::fusion {
namespace {

class CbmotFusion final : public FusionMethod {
 public:
  explicit CbmotFusion(const FusionConfig& c) : config_(c), matcher_(c) {}

  void reset_scene() override { log_.reset(); }  // main.py 204: fusion.reset_id_log()

  void fuse(const FusionFrame& f, std::vector<FusedBox>& out) override {
    log_.next_frame();  // fusion.py 175
    const auto& match = matcher_.match(f);
    matched_second_.assign(f.second.size(), 0);
    for (std::size_t i = 0; i < f.first.size(); ++i) {
      const FirstTracklet& t1 = f.first[i];
      // fusion.py 205: the output is a copy of the first source's tracklet (its box, class, activity).
      FusedBox o{t1.box, 0, t1.writable};
      const int j = match[i];
      if (j >= 0) {
        const SecondTracklet& t2 = f.second[static_cast<std::size_t>(j)];
        matched_second_[static_cast<std::size_t>(j)] = 1;
        double s1 = t1.box.score, s2 = t2.box.score;
        if (!config_.star) {  // fusion.py 212-214: the decays on matched pairs unless star
          s1 -= config_.decay1;
          s2 -= config_.decay2;
        }
        o.box.score = 1 - (1 - s1) * (1 - s2);  // fusion.py 217, whatever --score_update is
        // fusion.py 222: dropped before the id log sees it (and its partner is not written either).
        if (o.box.score < config_.deletion_threshold) continue;
        o.id = log_.matched(t1.id, t2.id);
      } else {
        o.box.score = t1.box.score - config_.decay1;  // fusion.py 272, not clipped
        if (o.box.score < config_.deletion_threshold) continue;
        o.id = log_.unmatched(Source::first, t1.id);
      }
      out.push_back(o);
    }
    for (std::size_t j = 0; j < f.second.size(); ++j) {
      if (matched_second_[j]) continue;
      const SecondTracklet& t2 = f.second[j];
      // fusion.py 294: the camera tracklet as it is; main.py 249-263 writes its detection_name.
      FusedBox o{t2.box, 0, t2.writable};
      o.box.name = t2.written_class;
      o.box.score = t2.box.score - config_.decay2;
      if (o.box.score < config_.deletion_threshold) continue;
      o.id = log_.unmatched(Source::second, t2.id);
      out.push_back(o);
    }
  }

 private:
  FusionConfig config_;
  PairMatcher matcher_;
  CommonIdLog log_;
  std::vector<unsigned char> matched_second_;
};

}  // namespace

std::unique_ptr<FusionMethod> make_cbmot_fusion(const FusionConfig& config) {
  return std::make_unique<CbmotFusion>(config);
}

std::unique_ptr<FusionMethod> make_fusion_method(const FusionConfig& config) {
  switch (config.method) {
    case FusionMethodKind::cbmot:
      return make_cbmot_fusion(config);
    case FusionMethodKind::union_max:
      return make_union_max_fusion(config);
    case FusionMethodKind::intersection:
      return make_intersection_fusion(config);
  }
  return make_cbmot_fusion(config);
}

}  // namespace scoretrack::fusion
