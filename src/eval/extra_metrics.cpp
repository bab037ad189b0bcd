#include "scoretrack/eval/extra_metrics.hpp"

#include <algorithm>
#include <cmath>

#include "parallel_for.hpp"
#include "scoretrack/core/error.hpp"
#include "scoretrack/eval/center_distance.hpp"

namespace scoretrack::eval {
namespace {

// Ids relabelled 0..n-1 in order of first appearance, as TrackEval relabels after preprocessing.
class Relabel {
 public:
  explicit Relabel(std::uint32_t num_ids) : map_(num_ids, kNone) {}
  std::uint32_t operator()(std::uint32_t id) {
    if (map_[id] == kNone) map_[id] = next_++;
    return map_[id];
  }
  std::uint32_t count() const { return next_; }

 private:
  static constexpr std::uint32_t kNone = 0xffffffffu;
  std::vector<std::uint32_t> map_;
  std::uint32_t next_ = 0;
};

void class_means(const std::array<ExtraClassMetrics, kNumTrackingClasses>& classes, HotaResult& hota,
                 IdentityResult& identity) {
  std::vector<HotaResult> h;
  std::vector<IdentityResult> id;
  for (const auto& c : classes) {
    if (!c.evaluated) continue;
    h.push_back(c.hota);
    id.push_back(c.identity);
  }
  hota = hota_class_average(h);
  identity = identity_class_average(id);
}

}  // namespace

std::optional<double> mota_threshold(const ClassMetricData& md) {
  const auto& mota = md[Metric::mota];
  std::ptrdiff_t best = -1;
  for (std::size_t t = 0; t < mota.size(); ++t) {
    if (std::isnan(mota[t])) continue;
    if (best < 0 || mota[t] > mota[static_cast<std::size_t>(best)]) best = static_cast<std::ptrdiff_t>(t);
  }
  if (best < 0) throw Error("extra metrics: a class without GT has no MOTA threshold");
  const double th = md.confidence[static_cast<std::size_t>(best)];
  if (std::isnan(th)) return std::nullopt;
  return th;
}

Sequence build_sequence(const SceneTracks& scene, ObjectClass cls, std::optional<double> threshold,
                        double dist_th_tp, DistanceRounding rounding) {
  Sequence seq;
  Relabel gt_ids(scene.num_gt_ids), tracker_ids(scene.num_pred_ids);
  std::vector<double> gx, gy, gg, px, py, pp;
  seq.frames.resize(scene.gt.size());
  for (std::size_t f = 0; f < scene.gt.size(); ++f) {
    SequenceFrame& out = seq.frames[f];
    gx.clear();
    gy.clear();
    gg.clear();
    px.clear();
    py.clear();
    pp.clear();
    for (const TrackPoint& b : scene.gt[f]) {
      if (b.name != cls) continue;
      out.gt_ids.push_back(gt_ids(b.id));
      gx.push_back(b.x);
      gy.push_back(b.y);
      gg.push_back(squared_norm(b.x, b.y));
    }
    for (const TrackPoint& b : scene.pred[f]) {
      if (b.name != cls || (threshold && !(b.score >= *threshold))) continue;
      out.tracker_ids.push_back(tracker_ids(b.id));
      px.push_back(b.x);
      py.push_back(b.y);
      pp.push_back(squared_norm(b.x, b.y));
    }
    const std::size_t n = gx.size(), m = px.size();
    out.similarity.resize(n * m);
    // The distance exactly as the devkit's pass computes it for this frame, so that its gate and ours agree.
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < m; ++j)
        out.similarity[i * m + j] =
            std::max(0.0, 1.0 - center_distance(gx[i], gy[i], gg[i], px[j], py[j], pp[j],
                                                product_rounding(rounding, n, m, i, j)) /
                                    dist_th_tp);
  }
  seq.num_gt_ids = gt_ids.count();
  seq.num_tracker_ids = tracker_ids.count();
  return seq;
}

ExtraMetrics compute_extra_metrics(const std::vector<SceneTracks>& scenes, const EvalResult& result,
                                   const EvalConfig& cfg, bool per_scene, unsigned threads,
                                   DistanceRounding rounding) {
  ExtraMetrics out;
  std::array<std::optional<double>, kNumTrackingClasses> thresholds{};
  std::vector<std::size_t> classes;
  for (std::size_t c = 0; c < kNumTrackingClasses; ++c) {
    const auto& mota = result.details[c][Metric::mota];
    if (std::all_of(mota.begin(), mota.end(), [](double v) { return std::isnan(v); })) continue;
    thresholds[c] = mota_threshold(result.details[c]);
    out.classes[c].evaluated = true;
    out.classes[c].threshold = thresholds[c];
    classes.push_back(c);
  }
  const std::size_t ns = scenes.size();
  // One job per (scene, evaluated class).
  std::vector<HotaResult> hota(ns * classes.size());
  std::vector<IdentityResult> identity(ns * classes.size());
  std::vector<char> has_gt(ns * classes.size(), 0);
  parallel_for(hota.size(), resolve_threads(threads), [&](std::size_t job) {
    const std::size_t s = job / classes.size();
    const auto cls = static_cast<ObjectClass>(classes[job % classes.size()]);
    const Sequence seq =
        build_sequence(scenes[s], cls, thresholds[class_index(cls)], cfg.dist_th_tp, rounding);
    hota[job] = hota_sequence(seq);
    identity[job] = identity_sequence(seq);
    has_gt[job] = seq.num_gt_ids > 0;
  });
  for (std::size_t k = 0; k < classes.size(); ++k) {
    std::vector<HotaResult> h(ns);
    std::vector<IdentityResult> id(ns);
    for (std::size_t s = 0; s < ns; ++s) {
      h[s] = hota[s * classes.size() + k];
      id[s] = identity[s * classes.size() + k];
    }
    out.classes[classes[k]].hota = hota_combine_sequences(h);
    out.classes[classes[k]].identity = identity_combine_sequences(id);
  }
  class_means(out.classes, out.hota_mean, out.identity_mean);
  if (per_scene) {
    out.scenes.resize(ns);
    for (std::size_t s = 0; s < ns; ++s) {
      ExtraSceneMetrics& sc = out.scenes[s];
      sc.name = scenes[s].name;
      for (std::size_t k = 0; k < classes.size(); ++k) {
        const std::size_t job = s * classes.size() + k;
        ExtraClassMetrics& c = sc.classes[classes[k]];
        c.evaluated = has_gt[job] != 0;
        c.threshold = thresholds[classes[k]];
        c.hota = hota[job];
        c.identity = identity[job];
      }
      class_means(sc.classes, sc.hota_mean, sc.identity_mean);
    }
  }
  return out;
}

}  // namespace scoretrack::eval
