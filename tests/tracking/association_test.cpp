#include "scoretrack/tracking/association.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <limits>

#include "scoretrack/sim/random.hpp"

namespace scoretrack::tracking {
namespace {

std::vector<std::pair<int, int>> pairs(const std::vector<Match>& m) {
  std::vector<std::pair<int, int>> v;
  for (const auto& x : m) v.emplace_back(x.detection, x.track);
  return v;
}

TEST(GreedyAssociator, ServesDetectionsInOrderEachTakingItsNearestFreeTracklet) {
  // Detection 0 takes tracklet 1 (nearest to it) although tracklet 1 is even nearer to detection 1,
  // which then gets tracklet 0: greedy by detection, not by global distance.
  const std::vector<Point2f> dets{{0.0f, 0.0f}, {1.1f, 0.0f}};
  const std::vector<Point2f> tracks{{-1.5f, 0.0f}, {1.0f, 0.0f}};
  GreedyAssociator g;
  EXPECT_EQ(pairs(g.associate({dets, tracks, 3.0f})), (std::vector<std::pair<int, int>>{{0, 1}, {1, 0}}));
}

TEST(GreedyAssociator, TiesGoToTheLowestTrackletIndex) {
  const std::vector<Point2f> dets{{0.0f, 0.0f}};
  const std::vector<Point2f> tracks{{5.0f, 5.0f}, {1.0f, 0.0f}, {-1.0f, 0.0f}};
  GreedyAssociator g;
  EXPECT_EQ(pairs(g.associate({dets, tracks, 2.0f})), (std::vector<std::pair<int, int>>{{0, 1}}));
}

TEST(GreedyAssociator, PairsBeyondTheGateAreNeverMatched) {
  const std::vector<Point2f> dets{{0.0f, 0.0f}, {10.0f, 0.0f}};
  const std::vector<Point2f> tracks{{2.5f, 0.0f}};
  GreedyAssociator g;
  EXPECT_EQ(pairs(g.associate({dets, tracks, 2.0f})), (std::vector<std::pair<int, int>>{}));
  EXPECT_EQ(pairs(g.associate({dets, tracks, 2.5f})), (std::vector<std::pair<int, int>>{{0, 0}}));
}

TEST(GreedyAssociator, GridSearchGivesExactlyTheFullScanResult) {
  sim::Rng rng(99);
  GreedyAssociator full(std::numeric_limits<std::size_t>::max());
  GreedyAssociator grid(0);
  for (int trial = 0; trial < 500; ++trial) {
    const int n = static_cast<int>(rng.below(60));
    const int m = static_cast<int>(rng.below(80));
    const double span = rng.uniform(1.0, 40.0);
    const double origin = rng.uniform(-2000.0, 2000.0);
    std::vector<Point2f> dets, tracks;
    // Coarse coordinates make exact distance ties and boundary cases common.
    auto coord = [&] { return static_cast<float>(origin + std::round(rng.uniform(0, span) * 4) / 4); };
    for (int i = 0; i < n; ++i) dets.push_back({coord(), coord()});
    for (int j = 0; j < m; ++j) tracks.push_back({coord(), coord()});
    const float gate = static_cast<float>(std::round(rng.uniform(0.0, 5.0) * 4) / 4);
    ASSERT_EQ(pairs(full.associate({dets, tracks, gate})), pairs(grid.associate({dets, tracks, gate})))
        << trial;
  }
}

// Brute force over all partial matchings: most allowed pairs first, then smallest total distance.
std::pair<int, double> brute_force(const std::vector<Point2f>& dets, const std::vector<Point2f>& tracks,
                                   float gate) {
  std::pair<int, double> best{0, 0.0};
  std::vector<int> assign(dets.size(), -1);
  std::vector<char> used(tracks.size(), 0);
  auto rec = [&](auto&& self, std::size_t i, int count, double cost) -> void {
    if (i == dets.size()) {
      if (count > best.first || (count == best.first && cost < best.second - 1e-9)) best = {count, cost};
      return;
    }
    self(self, i + 1, count, cost);
    for (std::size_t j = 0; j < tracks.size(); ++j) {
      if (used[j]) continue;
      const float d = center_distance(tracks[j], dets[i]);
      if (d > gate) continue;
      used[j] = 1;
      self(self, i + 1, count + 1, cost + d);
      used[j] = 0;
    }
  };
  rec(rec, 0, 0, 0.0);
  return best;
}

TEST(HungarianAssociator, EqualsBruteForceOnRandomSmallProblems) {
  sim::Rng rng(12345);
  HungarianAssociator h;
  for (int trial = 0; trial < 3000; ++trial) {
    const int n = static_cast<int>(rng.below(6));
    const int m = static_cast<int>(rng.below(6));
    std::vector<Point2f> dets, tracks;
    for (int i = 0; i < n; ++i) dets.push_back({float(rng.uniform(0, 6)), float(rng.uniform(0, 6))});
    for (int j = 0; j < m; ++j) tracks.push_back({float(rng.uniform(0, 6)), float(rng.uniform(0, 6))});
    const float gate = static_cast<float>(rng.uniform(0.5, 4.0));
    const auto matches = h.associate({dets, tracks, gate});
    int count = 0;
    double cost = 0;
    std::vector<char> det_used(n, 0), track_used(m, 0);
    for (const auto& mt : matches) {
      ASSERT_FALSE(det_used[mt.detection]) << "detection used twice";
      ASSERT_FALSE(track_used[mt.track]) << "tracklet used twice";
      det_used[mt.detection] = track_used[mt.track] = 1;
      const float d = center_distance(tracks[mt.track], dets[mt.detection]);
      ASSERT_LE(d, gate) << "a gated pair was matched";
      ++count;
      cost += d;
    }
    const auto best = brute_force(dets, tracks, gate);
    ASSERT_EQ(count, best.first) << "trial " << trial;
    ASSERT_NEAR(cost, best.second, 1e-5) << "trial " << trial;
    ASSERT_TRUE(std::is_sorted(matches.begin(), matches.end(),
                               [](const Match& a, const Match& b) { return a.detection < b.detection; }));
  }
}

TEST(HungarianAssociator, FindsTheGlobalOptimumWhereGreedyDoesNot) {
  const std::vector<Point2f> dets{{0.0f, 0.0f}, {1.1f, 0.0f}};
  const std::vector<Point2f> tracks{{-1.5f, 0.0f}, {1.0f, 0.0f}};
  HungarianAssociator h;
  // Greedy: 1.0 + 2.6 = 3.6; optimal: 1.5 + 0.1 = 1.6.
  EXPECT_EQ(pairs(h.associate({dets, tracks, 3.0f})), (std::vector<std::pair<int, int>>{{0, 0}, {1, 1}}));
}

TEST(SolveAssignment, HandlesTallAndWideMatrices) {
  const std::vector<double> wide{4, 1, 3, 2, 0, 5};  // 2 x 3
  EXPECT_EQ(solve_assignment(wide, 2, 3), (std::vector<int>{1, 0}));
  const std::vector<double> tall{4, 1, 2, 0, 3, 5};  // 3 x 2
  const auto r = solve_assignment(tall, 3, 2);
  EXPECT_EQ(r, (std::vector<int>{1, 0, -1}));
}

}  // namespace
}  // namespace scoretrack::tracking
