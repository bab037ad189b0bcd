#include "scoretrack/fusion/pair_matching.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "scoretrack/tracking/association.hpp"

namespace scoretrack::fusion {

double velocity_gate_factor(double speed, double median, const tracking::FusionConfig& c) {
  if (median == 0) return speed == 0 ? 1.0 : c.v_max;
  // np.clip(a, a_min, a_max) is minimum(maximum(a, a_min), a_max).
  return std::min(std::max(std::pow(speed / median, c.v_weight), c.v_min), c.v_max);
}

void PairMatcher::collect_allowed(const FusionFrame& f) {
  const std::size_t n = f.first.size();
  const std::size_t m = f.second.size();
  allowed_.resize(n);
  for (auto& a : allowed_) a.clear();
  order_.resize(m);
  std::iota(order_.begin(), order_.end(), 0);
  auto cls = [&](int j) { return f.second[static_cast<std::size_t>(j)].box.name; };
  auto x = [&](int j) { return f.second[static_cast<std::size_t>(j)].box.translation[0]; };
  std::sort(order_.begin(), order_.end(), [&](int a, int b) {
    if (cls(a) != cls(b)) return cls(a) < cls(b);
    if (x(a) != x(b)) return x(a) < x(b);
    return a < b;
  });
  const double widest = std::max(1.0, config_.v_max);
  for (std::size_t i = 0; i < n; ++i) {
    const FirstTracklet& t = f.first[i];
    const ObjectClass c = t.box.name;
    const double base_gate = config_.max_distance[class_index(c)];
    // Every allowed pair lies within base_gate * max(1, v_max) in x (plus a rounding margin).
    const double reach = base_gate * widest * (1 + 1e-12) + 1e-9;
    auto lo = std::lower_bound(order_.begin(), order_.end(), 0, [&](int j, int) {
      return cls(j) < c || (cls(j) == c && x(j) < t.ct[0] - reach);
    });
    if (lo == order_.end() || cls(*lo) != c) continue;
    const double speed = speed_of(t.box.velocity);
    // fusion.py 87: a KeyError in CBMOT if the scene had no detection of this class and attribute (the
    // first source's own detections make that impossible in `track --fuse`).
    const auto median = f.medians ? f.medians->median(c, t.box.attribute) : std::nullopt;
    const double gate = base_gate * velocity_gate_factor(speed, median.value_or(0.0), config_);
    auto& out = allowed_[i];
    for (auto it = lo; it != order_.end() && cls(*it) == c && x(*it) <= t.ct[0] + reach; ++it) {
      const auto& s = f.second[static_cast<std::size_t>(*it)].box.translation;
      const double dx = t.ct[0] - s[0];
      const double dy = t.ct[1] - s[1];
      const double d = std::sqrt(dx * dx + dy * dy);  // eucl2D in float64
      if (d <= gate) out.push_back({*it, d});
    }
    std::sort(out.begin(), out.end(),
              [](const Candidate& a, const Candidate& b) { return a.second < b.second; });
  }
}

void PairMatcher::greedy() {
  // fusion.py greedy_assignment: row i takes argmin of its row (first index on ties) if below 1e16;
  // taken and forbidden columns hold 1e18, so this is the nearest free allowed column.
  for (std::size_t i = 0; i < allowed_.size(); ++i) {
    int best = -1;
    double best_d = 0;
    for (const Candidate& cand : allowed_[i]) {
      if (taken_[static_cast<std::size_t>(cand.second)]) continue;
      if (best < 0 || cand.distance < best_d) {
        best = cand.second;
        best_d = cand.distance;
      }
    }
    if (best >= 0) {
      taken_[static_cast<std::size_t>(best)] = 1;
      first_to_second_[i] = best;
    }
  }
}

void PairMatcher::hungarian() {
  // The optimum decomposes over connected components of the allowed-pair graph; each is solved densely.
  const std::size_t n = allowed_.size();
  const std::size_t m = taken_.size();
  std::vector<int> parent(n + m);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int a) {
    while (parent[static_cast<std::size_t>(a)] != a) {
      parent[static_cast<std::size_t>(a)] =
          parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(a)])];
      a = parent[static_cast<std::size_t>(a)];
    }
    return a;
  };
  for (std::size_t i = 0; i < n; ++i) {
    for (const Candidate& c : allowed_[i]) {
      const int a = find(static_cast<int>(i)), b = find(static_cast<int>(n) + c.second);
      if (a != b) parent[static_cast<std::size_t>(a)] = b;
    }
  }
  std::vector<std::vector<int>> rows(n + m), cols(n + m);
  for (std::size_t i = 0; i < n; ++i) {
    if (!allowed_[i].empty())
      rows[static_cast<std::size_t>(find(static_cast<int>(i)))].push_back(static_cast<int>(i));
  }
  for (std::size_t j = 0; j < m; ++j)
    cols[static_cast<std::size_t>(find(static_cast<int>(n + j)))].push_back(static_cast<int>(j));
  std::vector<double> cost;
  for (std::size_t root = 0; root < n + m; ++root) {
    const auto& r = rows[root];
    const auto& c = cols[root];
    if (r.empty() || c.empty()) continue;
    const int R = static_cast<int>(r.size()), C = static_cast<int>(c.size());
    cost.assign(static_cast<std::size_t>(R) * C, -1.0);
    double sum = 0;
    for (int a = 0; a < R; ++a) {
      for (const Candidate& cand : allowed_[static_cast<std::size_t>(r[static_cast<std::size_t>(a)])]) {
        const auto b = std::lower_bound(c.begin(), c.end(), cand.second) - c.begin();
        cost[static_cast<std::size_t>(a) * C + static_cast<std::size_t>(b)] = cand.distance;
        sum += cand.distance;
      }
    }
    // A forbidden pair costs more than all allowed ones together: most matches first, then least distance.
    const double forbidden = 2.0 * sum + 1.0;
    for (double& v : cost) {
      if (v < 0) v = forbidden;
    }
    const auto row_to_col = tracking::solve_assignment(cost, R, C);
    for (int a = 0; a < R; ++a) {
      const int b = row_to_col[static_cast<std::size_t>(a)];
      if (b >= 0 && cost[static_cast<std::size_t>(a) * C + static_cast<std::size_t>(b)] < forbidden)
        first_to_second_[static_cast<std::size_t>(r[static_cast<std::size_t>(a)])] =
            c[static_cast<std::size_t>(b)];
    }
  }
}

const std::vector<int>& PairMatcher::match(const FusionFrame& frame) {
  first_to_second_.assign(frame.first.size(), -1);
  taken_.assign(frame.second.size(), 0);
  if (frame.first.empty() || frame.second.empty()) return first_to_second_;
  collect_allowed(frame);
  if (config_.matching == tracking::PairMatching::greedy)
    greedy();
  else
    hungarian();
  return first_to_second_;
}

}  // namespace scoretrack::fusion
