#include "scoretrack/eval/mot_accumulator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace scoretrack::eval {

MotAccumulator::MotAccumulator(std::uint32_t num_gt_ids, MotmetricsCompat compat)
    : compat_(compat), paired_(num_gt_ids, -1), last_match_(num_gt_ids, -1) {}

void MotAccumulator::update(std::span<const std::uint32_t> oids, std::span<const std::uint32_t> hids,
                            std::vector<double>& d, FrameEvents& out) {
  const std::size_t n = oids.size();
  const std::size_t m = hids.size();
  const std::int64_t f = frame_;
  const std::int64_t previous = f - 1;  // frame ids count update calls, so the previous update is f-1
  out.gt.assign(n, GtEvent::miss);
  out.gt_distance.assign(n, std::numeric_limits<double>::quiet_NaN());
  out.gt_partner.assign(n, -1);
  out.hyp_event.assign(m, 0);
  out.noraw_distances.clear();
  std::vector<char> om(n, 0), hm(m, 0);

  if (n > 0 && m > 0) {
    // 1. Carry forward established correspondences that are still within the gate.
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint32_t o = oids[i];
      if (paired_[o] < 0) continue;
      if (compat_ == MotmetricsCompat::v1_4 && last_match_[o] != previous) continue;
      std::size_t j = 0;
      while (j < m && (hm[j] || hids[j] != paired_[o])) ++j;
      if (j == m) continue;
      const double dist = d[i * m + j];
      if (std::isfinite(dist)) {
        om[i] = hm[j] = 1;
        out.gt[i] = GtEvent::match;
        out.gt_distance[i] = dist;
        out.gt_partner[i] = static_cast<std::int32_t>(j);
        out.hyp_event[j] = 1;
        out.noraw_distances.push_back(dist);
        last_match_[o] = f;
      }
    }
    // 2. Min-cost assignment of the rest; forbidden entries get a large finite cost.
    bool any_finite = false;
    double max_abs = 0.0, max_val = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = 0; j < m; ++j) {
        double& v = d[i * m + j];
        if (om[i] || hm[j]) v = std::numeric_limits<double>::quiet_NaN();
        if (std::isfinite(v)) {
          any_finite = true;
          max_abs = std::max(max_abs, std::fabs(v));
          max_val = std::max(max_val, v);
        }
      }
    }
    if (any_finite) {
      double forbidden;
      if (compat_ == MotmetricsCompat::v1_4) {
        const double r = static_cast<double>(std::min(n, m));
        const double c = max_abs + 1.0;
        forbidden = 2.0 * r * c + 1.0;
      } else {
        forbidden = 2.0 * max_val + 1.0;
      }
      cost_.resize(n * m);
      for (std::size_t k = 0; k < n * m; ++k) cost_[k] = std::isfinite(d[k]) ? d[k] : forbidden;
      const auto& pairs = lsa_.solve(cost_, static_cast<int>(n), static_cast<int>(m));
      for (const auto& [ri, ci] : pairs) {
        const auto i = static_cast<std::size_t>(ri);
        const auto j = static_cast<std::size_t>(ci);
        const double dist = d[i * m + j];
        if (!std::isfinite(dist)) continue;
        const std::uint32_t o = oids[i];
        const std::int64_t h = hids[j];
        const bool is_switch = paired_[o] >= 0 && paired_[o] != h;
        out.gt[i] = is_switch ? GtEvent::switch_ : GtEvent::match;
        out.gt_distance[i] = dist;
        out.gt_partner[i] = ci;
        out.hyp_event[j] = is_switch ? 2 : 1;
        out.noraw_distances.push_back(dist);
        last_match_[o] = f;
        paired_[o] = h;
        om[i] = hm[j] = 1;
      }
    }
  }
  // 3./4. Misses and false positives (their D is NaN; 0 in a NaN-skipping sum).
  for (std::size_t i = 0; i < n; ++i)
    if (!om[i]) out.noraw_distances.push_back(0.0);
  for (std::size_t j = 0; j < m; ++j)
    if (!hm[j]) out.noraw_distances.push_back(0.0);
  ++frame_;
}

}  // namespace scoretrack::eval
