#include "scoretrack/eval/hota.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>
#include <vector>

#include "scoretrack/eval/linear_sum_assignment.hpp"
#include "scoretrack/eval/numpy_compat.hpp"

namespace scoretrack::eval {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();  // np.finfo('float').eps

std::uint64_t pair_key(std::uint32_t g, std::uint32_t t, std::uint32_t num_tracker_ids) {
  return static_cast<std::uint64_t>(g) * num_tracker_ids + t;
}

// _compute_final_fields.
void compute_final_fields(HotaResult& r) {
  for (std::size_t a = 0; a < kNumHotaAlphas; ++a) {
    r.det_re[a] = r.tp[a] / std::max(1.0, r.tp[a] + r.fn[a]);
    r.det_pr[a] = r.tp[a] / std::max(1.0, r.tp[a] + r.fp[a]);
    r.det_a[a] = r.tp[a] / std::max(1.0, r.tp[a] + r.fn[a] + r.fp[a]);
    r.hota[a] = std::sqrt(r.det_a[a] * r.ass_a[a]);
    r.owta[a] = std::sqrt(r.det_re[a] * r.ass_a[a]);
  }
}

}  // namespace

const HotaArray& hota_alphas() {
  static const HotaArray alphas = [] {
    HotaArray a{};
    const double start = 0.05;
    const double delta = (start + 0.05) - start;  // numpy's arange fill: start + i * (second - first)
    for (std::size_t i = 0; i < kNumHotaAlphas; ++i) a[i] = start + static_cast<double>(i) * delta;
    return a;
  }();
  return alphas;
}

double alpha_mean(const HotaArray& a) {
  return numpy::mean(a);
}

HotaResult hota_sequence(const Sequence& seq) {
  HotaResult res;
  const auto gt_dets = static_cast<double>(seq.num_gt_dets());
  const auto tracker_dets = static_cast<double>(seq.num_tracker_dets());
  // Empty tracker or GT sequence: TrackEval returns before the final fields (all zero but LocA = 1).
  if (tracker_dets == 0) {
    res.fn.fill(gt_dets);
    res.loc_a.fill(1.0);
    return res;
  }
  if (gt_dets == 0) {
    res.fp.fill(tracker_dets);
    res.loc_a.fill(1.0);
    return res;
  }
  const std::uint32_t nt = seq.num_tracker_ids;
  // potential_matches_count holds a value only where some timestep had a positive similarity; every
  // other pair has a global alignment score of 0, so sparse storage gives the same scores.
  std::unordered_map<std::uint64_t, double> potential;
  std::vector<double> gt_id_count(seq.num_gt_ids, 0.0), tracker_id_count(nt, 0.0);
  std::vector<double> col_sum, row_sum;
  for (const SequenceFrame& f : seq.frames) {
    const std::size_t n = f.gt_ids.size(), m = f.tracker_ids.size();
    col_sum.assign(m, 0.0);
    row_sum.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = 0; j < m; ++j) col_sum[j] += f.similarity[i * m + j];  // sum(0): row by row
      row_sum[i] = numpy::sum(std::span<const double>(f.similarity.data() + i * m, m));
    }
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = 0; j < m; ++j) {
        const double s = f.similarity[i * m + j];
        if (!(s > 0)) continue;
        const double denom = col_sum[j] + row_sum[i] - s;
        if (denom > 0 + kEps) potential[pair_key(f.gt_ids[i], f.tracker_ids[j], nt)] += s / denom;
      }
    }
    for (const auto g : f.gt_ids) gt_id_count[g] += 1;
    for (const auto t : f.tracker_ids) tracker_id_count[t] += 1;
  }
  std::unordered_map<std::uint64_t, double> alignment;
  alignment.reserve(potential.size());
  for (const auto& [key, p] : potential) {
    const auto g = static_cast<std::uint32_t>(key / nt), t = static_cast<std::uint32_t>(key % nt);
    alignment.emplace(key, p / (gt_id_count[g] + tracker_id_count[t] - p));
  }

  const HotaArray& alphas = hota_alphas();
  std::unordered_map<std::uint64_t, HotaArray> matches;  // matches_counts, per alpha
  std::vector<double> cost;
  LinearSumAssignment lsa;
  for (const SequenceFrame& f : seq.frames) {
    const std::size_t n = f.gt_ids.size(), m = f.tracker_ids.size();
    if (n == 0) {
      for (double& v : res.fp) v += static_cast<double>(m);
      continue;
    }
    if (m == 0) {
      for (double& v : res.fn) v += static_cast<double>(n);
      continue;
    }
    cost.assign(n * m, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = 0; j < m; ++j) {
        const double s = f.similarity[i * m + j];
        if (!(s > 0)) continue;
        const auto it = alignment.find(pair_key(f.gt_ids[i], f.tracker_ids[j], nt));
        if (it != alignment.end()) cost[i * m + j] = -(it->second * s);
      }
    }
    const auto& pairs = lsa.solve(cost, static_cast<int>(n), static_cast<int>(m));
    for (std::size_t a = 0; a < kNumHotaAlphas; ++a) {
      double matched = 0, loc = 0;
      for (const auto& [i, j] : pairs) {
        const double s = f.similarity[static_cast<std::size_t>(i) * m + static_cast<std::size_t>(j)];
        if (!(s >= alphas[a] - kEps)) continue;
        matched += 1;
        loc += s;
        matches[pair_key(f.gt_ids[static_cast<std::size_t>(i)], f.tracker_ids[static_cast<std::size_t>(j)],
                         nt)][a] += 1;
      }
      res.tp[a] += matched;
      res.fn[a] += static_cast<double>(n) - matched;
      res.fp[a] += static_cast<double>(m) - matched;
      if (matched > 0) res.loc_a[a] += loc;
    }
  }

  // Association scores; pairs in row-major order as numpy sums the matrix.
  std::vector<std::uint64_t> keys;
  keys.reserve(matches.size());
  for (const auto& kv : matches) keys.push_back(kv.first);
  std::sort(keys.begin(), keys.end());
  for (std::size_t a = 0; a < kNumHotaAlphas; ++a) {
    double sum_a = 0, sum_re = 0, sum_pr = 0;
    for (const std::uint64_t key : keys) {
      const double mc = matches[key][a];
      if (mc == 0) continue;
      const double gc = gt_id_count[key / nt], tc = tracker_id_count[key % nt];
      sum_a += mc * (mc / std::max(1.0, gc + tc - mc));
      sum_re += mc * (mc / std::max(1.0, gc));
      sum_pr += mc * (mc / std::max(1.0, tc));
    }
    const double denom = std::max(1.0, res.tp[a]);
    res.ass_a[a] = sum_a / denom;
    res.ass_re[a] = sum_re / denom;
    res.ass_pr[a] = sum_pr / denom;
    res.loc_a[a] = std::max(1e-10, res.loc_a[a]) / std::max(1e-10, res.tp[a]);
  }
  compute_final_fields(res);
  return res;
}

HotaResult hota_combine_sequences(std::span<const HotaResult> sequences) {
  HotaResult res;
  HotaArray ass_a{}, ass_re{}, ass_pr{}, loc{};
  for (const HotaResult& s : sequences) {
    for (std::size_t a = 0; a < kNumHotaAlphas; ++a) {
      res.tp[a] += s.tp[a];
      res.fn[a] += s.fn[a];
      res.fp[a] += s.fp[a];
      ass_a[a] += s.ass_a[a] * s.tp[a];
      ass_re[a] += s.ass_re[a] * s.tp[a];
      ass_pr[a] += s.ass_pr[a] * s.tp[a];
      loc[a] += s.loc_a[a] * s.tp[a];
    }
  }
  for (std::size_t a = 0; a < kNumHotaAlphas; ++a) {
    res.ass_a[a] = ass_a[a] / std::max(1.0, res.tp[a]);
    res.ass_re[a] = ass_re[a] / std::max(1.0, res.tp[a]);
    res.ass_pr[a] = ass_pr[a] / std::max(1.0, res.tp[a]);
    res.loc_a[a] = std::max(1e-10, loc[a]) / std::max(1e-10, res.tp[a]);
  }
  compute_final_fields(res);
  return res;
}

HotaResult hota_class_average(std::span<const HotaResult> classes) {
  HotaResult res;
  if (classes.empty()) {
    constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
    for (HotaArray* f : {&res.hota, &res.det_a, &res.ass_a, &res.det_re, &res.det_pr, &res.ass_re,
                         &res.ass_pr, &res.loc_a, &res.owta})
      f->fill(kNaN);
    return res;
  }
  const auto n = static_cast<double>(classes.size());
  for (const HotaResult& c : classes) {
    for (std::size_t a = 0; a < kNumHotaAlphas; ++a) {
      res.tp[a] += c.tp[a];
      res.fn[a] += c.fn[a];
      res.fp[a] += c.fp[a];
      res.hota[a] += c.hota[a];
      res.det_a[a] += c.det_a[a];
      res.ass_a[a] += c.ass_a[a];
      res.det_re[a] += c.det_re[a];
      res.det_pr[a] += c.det_pr[a];
      res.ass_re[a] += c.ass_re[a];
      res.ass_pr[a] += c.ass_pr[a];
      res.loc_a[a] += c.loc_a[a];
      res.owta[a] += c.owta[a];
    }
  }
  for (HotaArray* f : {&res.hota, &res.det_a, &res.ass_a, &res.det_re, &res.det_pr, &res.ass_re, &res.ass_pr,
                       &res.loc_a, &res.owta})
    for (double& v : *f) v /= n;
  return res;
}

}  // namespace scoretrack::eval
