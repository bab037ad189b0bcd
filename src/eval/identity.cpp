#include "scoretrack/eval/identity.hpp"

#include <algorithm>
#include <limits>
#include <map>
#include <vector>

#include "scoretrack/eval/linear_sum_assignment.hpp"

namespace scoretrack::eval {
namespace {

void compute_final_fields(IdentityResult& r) {
  r.idr = r.idtp / std::max(1.0, r.idtp + r.idfn);
  r.idp = r.idtp / std::max(1.0, r.idtp + r.idfp);
  r.idf1 = r.idtp / std::max(1.0, r.idtp + 0.5 * r.idfp + 0.5 * r.idfn);
}

// The largest total count of a one-to-one pairing of GT and tracker ids (a maximum-weight bipartite
// matching), by a min-cost assignment of the negated counts on the ids that have any count.
double max_matched_count(const std::map<std::pair<std::uint32_t, std::uint32_t>, double>& counts) {
  if (counts.empty()) return 0;
  std::vector<std::uint32_t> rows, cols;
  for (const auto& kv : counts) {
    rows.push_back(kv.first.first);
    cols.push_back(kv.first.second);
  }
  std::sort(rows.begin(), rows.end());
  rows.erase(std::unique(rows.begin(), rows.end()), rows.end());
  std::sort(cols.begin(), cols.end());
  cols.erase(std::unique(cols.begin(), cols.end()), cols.end());
  const std::size_t nr = rows.size(), nc = cols.size();
  std::vector<double> cost(nr * nc, 0.0);
  for (const auto& [key, c] : counts) {
    const auto r =
        static_cast<std::size_t>(std::lower_bound(rows.begin(), rows.end(), key.first) - rows.begin());
    const auto k =
        static_cast<std::size_t>(std::lower_bound(cols.begin(), cols.end(), key.second) - cols.begin());
    cost[r * nc + k] = -c;
  }
  LinearSumAssignment lsa;
  double total = 0;
  for (const auto& [r, k] : lsa.solve(cost, static_cast<int>(nr), static_cast<int>(nc)))
    total -= cost[static_cast<std::size_t>(r) * nc + static_cast<std::size_t>(k)];
  return total;
}

}  // namespace

IdentityResult identity_sequence(const Sequence& seq, double threshold) {
  IdentityResult res;
  const auto gt_dets = static_cast<double>(seq.num_gt_dets());
  const auto tracker_dets = static_cast<double>(seq.num_tracker_dets());
  if (tracker_dets == 0) {
    res.idfn = gt_dets;
    return res;
  }
  if (gt_dets == 0) {
    res.idfp = tracker_dets;
    return res;
  }
  std::map<std::pair<std::uint32_t, std::uint32_t>, double> potential;
  for (const SequenceFrame& f : seq.frames) {
    const std::size_t m = f.tracker_ids.size();
    for (std::size_t i = 0; i < f.gt_ids.size(); ++i)
      for (std::size_t j = 0; j < m; ++j)
        if (f.similarity[i * m + j] >= threshold) potential[{f.gt_ids[i], f.tracker_ids[j]}] += 1;
  }
  const double matched = max_matched_count(potential);
  res.idfn = gt_dets - matched;
  res.idfp = tracker_dets - matched;
  res.idtp = gt_dets - res.idfn;
  compute_final_fields(res);
  return res;
}

IdentityResult identity_combine_sequences(std::span<const IdentityResult> sequences) {
  IdentityResult res;
  for (const IdentityResult& s : sequences) {
    res.idtp += s.idtp;
    res.idfn += s.idfn;
    res.idfp += s.idfp;
  }
  compute_final_fields(res);
  return res;
}

IdentityResult identity_class_average(std::span<const IdentityResult> classes) {
  IdentityResult res;
  if (classes.empty()) {
    res.idf1 = res.idr = res.idp = std::numeric_limits<double>::quiet_NaN();
    return res;
  }
  for (const IdentityResult& c : classes) {
    res.idtp += c.idtp;
    res.idfn += c.idfn;
    res.idfp += c.idfp;
    res.idf1 += c.idf1;
    res.idr += c.idr;
    res.idp += c.idp;
  }
  const auto n = static_cast<double>(classes.size());
  res.idf1 /= n;
  res.idr /= n;
  res.idp /= n;
  return res;
}

}  // namespace scoretrack::eval
