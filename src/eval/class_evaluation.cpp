#include "scoretrack/eval/class_evaluation.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <span>
#include <unordered_set>

#include "scoretrack/core/error.hpp"
#include "scoretrack/core/nan.hpp"
#include "scoretrack/eval/center_distance.hpp"
#include "scoretrack/eval/numpy_compat.hpp"

namespace scoretrack::eval {
namespace {

// Event history of one GT id, folded as the events arrive (frame ids increase).
struct IdHistory {
  std::int64_t total = 0, nonmiss = 0;
  std::int64_t first_event = -1, last_event = -1, first_nonmiss = -1, last_nonmiss = -1;
  std::int64_t longest_gap = 0;  // between non-miss frames, inside the span
  bool previous_nonmiss = false;
  std::int64_t pending_fragment = 0;
  std::int64_t fragments = 0;

  void add(std::int64_t frame, bool hit) {
    if (first_event < 0) first_event = frame;
    last_event = frame;
    ++total;
    if (hit) {
      ++nonmiss;
      if (first_nonmiss < 0) {
        first_nonmiss = frame;
        longest_gap = frame - first_event;
      } else {
        longest_gap = std::max(longest_gap, frame - last_nonmiss - 1);
      }
      last_nonmiss = frame;
      fragments += pending_fragment;  // a tracked->missed transition followed by a later hit
      pending_fragment = 0;
    } else if (previous_nonmiss) {
      pending_fragment = 1;
    }
    previous_nonmiss = hit;
  }
};

}  // namespace

ClassEvaluation::ClassEvaluation(const std::vector<SceneTracks>& scenes, ObjectClass cls,
                                 const EvalConfig& cfg, MotmetricsCompat compat, DistanceRounding rounding)
    : cfg_(&cfg), compat_(compat), rounding_(rounding) {
  scenes_.reserve(scenes.size());
  for (const auto& s : scenes) {
    Scene out;
    out.num_gt_ids = s.num_gt_ids;
    std::vector<char> seen(s.num_gt_ids, 0);
    for (std::size_t f = 0; f < s.gt.size(); ++f) {
      Frame fr{static_cast<std::uint32_t>(gt_.size()), 0, static_cast<std::uint32_t>(pred_.size()), 0};
      for (const auto& b : s.gt[f]) {
        if (b.name != cls) continue;
        gt_ids_.push_back(b.id);
        gt_.push_back({b.x, b.y, squared_norm(b.x, b.y)});
        ++fr.gt_count;
        ++gt_box_count_;
        if (!seen[b.id]) {
          seen[b.id] = 1;
          ++gt_track_count_;
        }
      }
      for (const auto& b : s.pred[f]) {
        if (b.name != cls) continue;
        pred_ids_.push_back(b.id);
        pred_.push_back({b.x, b.y, squared_norm(b.x, b.y), b.score});
        ++fr.pred_count;
      }
      // Frames without any box of the class are skipped by every run (no update call).
      if (fr.gt_count > 0 || fr.pred_count > 0) out.frames.push_back(fr);
    }
    scenes_.push_back(std::move(out));
  }
}

ThresholdMetrics ClassEvaluation::run(std::optional<double> threshold, std::vector<double>* tp_scores) const {
  std::int64_t tp = 0, ids = 0, fn = 0, fp = 0, num_frames = 0;
  std::int64_t mt = 0, ml = 0, frag = 0, matched_tracks = 0;
  double tid_sum = 0.0, lgd_sum = 0.0;
  std::vector<double> d_column;
  FrameEvents ev;
  std::vector<std::uint32_t> hids;
  std::vector<double> hx, hy, hp, hs, dist;
  std::vector<IdHistory> hist;
  std::vector<std::uint32_t> match_ids;
  const double gate = cfg_->dist_th_tp;

  for (const Scene& scene : scenes_) {
    MotAccumulator acc(scene.num_gt_ids, compat_);
    hist.assign(scene.num_gt_ids, IdHistory{});
    std::int64_t frame_id = 0;
    for (const Frame& fr : scene.frames) {
      const std::span<const std::uint32_t> gt_ids(gt_ids_.data() + fr.gt_begin, fr.gt_count);
      const GtPoint* gt = gt_.data() + fr.gt_begin;
      const PredPoint* pred = pred_.data() + fr.pred_begin;
      const std::uint32_t* pred_ids = pred_ids_.data() + fr.pred_begin;
      // The kept predictions, compacted without a branch: scores fall on either side of a threshold at
      // random, and a branch on them was mispredicted half of the time.
      hids.resize(fr.pred_count);
      hx.resize(fr.pred_count);
      hy.resize(fr.pred_count);
      hp.resize(fr.pred_count);
      hs.resize(fr.pred_count);
      const bool keep_all = !threshold;
      const double floor = threshold.value_or(0.0);
      std::size_t m = 0;
      for (std::size_t j = 0; j < fr.pred_count; ++j) {
        hids[m] = pred_ids[j];
        hx[m] = pred[j].x;
        hy[m] = pred[j].y;
        hp[m] = pred[j].pp;
        hs[m] = pred[j].score;
        m += (keep_all || pred[j].score >= floor) ? 1 : 0;
      }
      hids.resize(m);
      const std::size_t n = gt_ids.size();
      if (n == 0 && m == 0) continue;
      dist.resize(n * m);
      for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t j = 0; j < m; ++j) {
          const double dd = center_distance(gt[i].x, gt[i].y, gt[i].gg, hx[j], hy[j], hp[j],
                                            product_rounding(rounding_, n, m, i, j));
          dist[i * m + j] = dd >= gate ? kNaN : dd;
        }
      }
      acc.update(gt_ids, hids, dist, ev);
      for (std::size_t i = 0; i < n; ++i) {
        const bool hit = ev.gt[i] != GtEvent::miss;
        if (ev.gt[i] == GtEvent::match)
          ++tp;
        else if (ev.gt[i] == GtEvent::switch_)
          ++ids;
        else
          ++fn;
        hist[gt_ids[i]].add(frame_id, hit);
      }
      for (std::size_t j = 0; j < m; ++j) fp += ev.hyp_event[j] == 0 ? 1 : 0;
      d_column.insert(d_column.end(), ev.noraw_distances.begin(), ev.noraw_distances.end());
      if (tp_scores) {
        // Scores of all predictions whose id had a MATCH (not SWITCH) event in this frame.
        match_ids.clear();
        for (std::size_t j = 0; j < m; ++j)
          if (ev.hyp_event[j] == 1) match_ids.push_back(hids[j]);
        for (std::size_t j = 0; j < m; ++j) {
          if (std::find(match_ids.begin(), match_ids.end(), hids[j]) != match_ids.end())
            tp_scores->push_back(hs[j]);
        }
      }
      ++frame_id;
    }
    num_frames += frame_id;
    for (const IdHistory& h : hist) {
      if (h.total == 0) continue;
      const double ratio = static_cast<double>(h.nonmiss) / static_cast<double>(h.total);
      if (ratio >= 0.8) ++mt;
      if (ratio < 0.2) ++ml;
      if (h.nonmiss == 0) continue;
      ++matched_tracks;
      frag += h.fragments;
      tid_sum += static_cast<double>(h.first_nonmiss - h.first_event) * 0.5;
      const std::int64_t gap = std::max(h.longest_gap, h.last_event - h.last_nonmiss);
      lgd_sum += static_cast<double>(gap) * 0.5;
    }
  }

  ThresholdMetrics r;
  r.fill(kNaN);
  const std::int64_t gt = tp + ids + fn;
  const double gtd = static_cast<double>(gt);
  const std::int64_t detections = tp + ids;
  r[metric_index(Metric::gt)] = gtd;
  r[metric_index(Metric::tp)] = static_cast<double>(tp);
  r[metric_index(Metric::fp)] = static_cast<double>(fp);
  r[metric_index(Metric::fn)] = static_cast<double>(fn);
  r[metric_index(Metric::ids)] = static_cast<double>(ids);
  r[metric_index(Metric::frag)] = static_cast<double>(frag);
  r[metric_index(Metric::mt)] = static_cast<double>(mt);
  r[metric_index(Metric::ml)] = static_cast<double>(ml);
  r[metric_index(Metric::recall)] = gt > 0 ? static_cast<double>(detections) / gtd : kNaN;
  {
    // The devkit's motar(), literally (alpha = 1).
    const double recall = static_cast<double>(tp) / gtd;
    const double nominator = static_cast<double>(fn + ids + fp) - (1 - recall) * gtd;
    const double denominator = recall * gtd;
    r[metric_index(Metric::motar)] =
        denominator == 0 ? kNaN : std::max(0.0, 1 - 1.0 * nominator / denominator);
  }
  r[metric_index(Metric::mota)] = std::max(0.0, 1. - static_cast<double>(fn + ids + fp) / gtd);
  r[metric_index(Metric::motp)] =
      detections == 0 ? kNaN : numpy::sum(d_column) / static_cast<double>(detections);
  r[metric_index(Metric::faf)] = static_cast<double>(fp) / static_cast<double>(num_frames) * 100;
  r[metric_index(Metric::tid)] = matched_tracks == 0 ? kNaN : tid_sum / static_cast<double>(matched_tracks);
  r[metric_index(Metric::lgd)] = matched_tracks == 0 ? kNaN : lgd_sum / static_cast<double>(matched_tracks);
  return r;
}

void ClassEvaluation::compute_thresholds() {
  const std::size_t nt = cfg_->num_thresholds;
  tp_scores_.clear();
  if (gt_box_count_ == 0) {
    thresholds_.assign(nt, kNaN);
    recall_hypo_.assign(nt, kNaN);
    return;
  }
  run(std::nullopt, &tp_scores_);
  if (tp_scores_.empty()) {
    thresholds_.assign(nt, kNaN);
    recall_hypo_.assign(nt, kNaN);
    return;
  }
  std::vector<double> scores = tp_scores_;
  std::sort(scores.begin(), scores.end(), std::greater<>());
  const std::size_t n = scores.size();
  if (n > gt_box_count_) throw Error("tracking evaluation: more matched predictions than GT boxes");
  std::vector<double> rec(n);
  for (std::size_t k = 0; k < n; ++k)
    rec[k] = static_cast<double>(k + 1) / static_cast<double>(gt_box_count_);
  const double max_recall = rec.back();
  std::vector<double> grid = numpy::linspace(cfg_->min_recall, 1.0, nt);
  for (double& x : grid) x = numpy::round(x, 12);
  thresholds_.resize(nt);
  for (std::size_t i = 0; i < nt; ++i) {
    thresholds_[i] = grid[i] > max_recall ? kNaN : numpy::interp(grid[i], rec, scores, 0.0);
  }
  std::reverse(thresholds_.begin(), thresholds_.end());
  std::reverse(grid.begin(), grid.end());
  recall_hypo_ = std::move(grid);
}

std::vector<double> ClassEvaluation::distinct_thresholds() const {
  std::vector<double> out;
  for (std::size_t t = 0; t < thresholds_.size(); ++t) {
    const double th = thresholds_[t];
    if (std::isnan(th)) continue;
    if (std::find(thresholds_.begin(), thresholds_.begin() + static_cast<std::ptrdiff_t>(t), th) !=
        thresholds_.begin() + static_cast<std::ptrdiff_t>(t)) {
      continue;
    }
    out.push_back(th);
  }
  return out;
}

ClassMetricData ClassEvaluation::assemble(const std::vector<ThresholdMetrics>& runs) const {
  const std::size_t nt = cfg_->num_thresholds;
  ClassMetricData md;
  md.confidence = thresholds_;
  md.recall_hypo = recall_hypo_;
  if (md.confidence.empty()) md.confidence.assign(nt, kNaN);
  if (md.recall_hypo.empty()) md.recall_hypo.assign(nt, kNaN);
  const std::vector<double> distinct = distinct_thresholds();
  if (distinct.size() != runs.size())
    throw Error("tracking evaluation: one run per distinct threshold expected");
  for (std::size_t k = 0; k < kNumMetrics; ++k) {
    const auto metric = static_cast<Metric>(k);
    if (metric == Metric::amota || metric == Metric::amotp) continue;
    auto& values = md.metrics[k];
    if (gt_box_count_ == 0) {
      values.assign(nt, kNaN);
    } else if (runs.empty()) {
      double worst = cfg_->metric_worst[k];
      md.integral[k] = cfg_->metric_worst_is_integer[k];
      if (worst == -1) {
        if (metric == Metric::ml)
          worst = static_cast<double>(gt_track_count_);
        else if (metric == Metric::gt || metric == Metric::fn)
          worst = static_cast<double>(gt_box_count_);
        else if (metric == Metric::fp || metric == Metric::ids || metric == Metric::frag)
          worst = kNaN;
        else
          throw ConfigError("metric_worst." + std::string(metric_name(metric)) +
                            " = -1 has no special meaning");
      }
      if (cfg_->metric_worst[k] == -1) md.integral[k] = !std::isnan(worst);  // len() and counts are ints
      values.assign(nt, worst);
    } else {
      // motmetrics' counts are int64 columns; NaN padding for unreached recall targets makes them float.
      const bool count = metric == Metric::gt || metric == Metric::mt || metric == Metric::ml ||
                         metric == Metric::tp || metric == Metric::fp || metric == Metric::fn ||
                         metric == Metric::ids || metric == Metric::frag;
      md.integral[k] = count && std::none_of(thresholds_.begin(), thresholds_.end(),
                                             [](double th) { return std::isnan(th); });
      values.assign(nt, kNaN);
      for (std::size_t t = 0; t < nt; ++t) {
        if (std::isnan(thresholds_[t])) continue;
        const auto it = std::find(distinct.begin(), distinct.end(), thresholds_[t]);
        values[t] = runs[static_cast<std::size_t>(it - distinct.begin())][k];
      }
    }
  }
  return md;
}

}  // namespace scoretrack::eval
