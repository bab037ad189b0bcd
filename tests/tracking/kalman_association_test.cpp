// The assignment solvers (Hungarian against brute force) and the two-stage association on constructed frames.
#include <gtest/gtest.h>

#include <functional>

#include "scoretrack/sim/random.hpp"
#include "scoretrack/tracking/kalman/assignment_solver.hpp"
#include "scoretrack/tracking/kalman/two_stage_association.hpp"

namespace scoretrack::tracking::kalman {
namespace {

std::vector<std::pair<int, int>> pairs(const std::vector<Match>& m) {
  std::vector<std::pair<int, int>> v;
  for (const auto& x : m) v.emplace_back(x.detection, x.track);
  return v;
}

// The best matching by brute force: most pairs, then the smallest total cost.
std::pair<int, double> brute_force(const std::vector<Candidate>& allowed, int n) {
  std::pair<int, double> best{0, 0.0};
  std::vector<char> used(16, 0);
  std::function<void(int, int, double)> go = [&](int i, int count, double cost) {
    if (i == n) {
      if (count > best.first || (count == best.first && cost < best.second - 1e-12)) best = {count, cost};
      return;
    }
    go(i + 1, count, cost);
    for (const auto& c : allowed) {
      if (c.detection != i || used[static_cast<std::size_t>(c.track)]) continue;
      used[static_cast<std::size_t>(c.track)] = 1;
      go(i + 1, count + 1, cost + c.cost);
      used[static_cast<std::size_t>(c.track)] = 0;
    }
  };
  go(0, 0, 0.0);
  return best;
}

TEST(HungarianSolver, EqualsBruteForceOnRandomSparseProblems) {
  sim::Rng rng(3);
  const auto solver = make_solver("hungarian");
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 1 + static_cast<int>(rng.below(6)), m = 1 + static_cast<int>(rng.below(6));
    std::vector<Candidate> allowed;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < m; ++j)
        if (rng.bernoulli(0.45)) allowed.push_back({i, j, trial % 3 == 0 ? 1.0 : rng.uniform(0, 3)});
    const auto matches = solver->solve(allowed);
    double cost = 0;
    std::vector<char> det_used(6, 0), track_used(6, 0);
    for (const auto& mt : matches) {
      bool found = false;
      for (const auto& c : allowed) {
        if (c.detection == mt.detection && c.track == mt.track) {
          cost += c.cost;
          found = true;
        }
      }
      ASSERT_TRUE(found) << "a match outside the allowed pairs";
      ASSERT_FALSE(det_used[static_cast<std::size_t>(mt.detection)]++);
      ASSERT_FALSE(track_used[static_cast<std::size_t>(mt.track)]++);
    }
    const auto best = brute_force(allowed, n);
    EXPECT_EQ(static_cast<int>(matches.size()), best.first) << trial;
    EXPECT_NEAR(cost, best.second, 1e-9) << trial;
  }
}

TEST(GreedySolver, TakesTheCheapestPairFirst) {
  // Detection 1 is nearest to tracklet 0, so detection 0 gets tracklet 1 (not the row-order greedy).
  const std::vector<Candidate> allowed{{0, 0, 0.5}, {0, 1, 0.9}, {1, 0, 0.2}};
  EXPECT_EQ(pairs(make_solver("greedy")->solve(allowed)), (std::vector<std::pair<int, int>>{{0, 1}, {1, 0}}));
  // Hungarian finds the same here, and prefers two matches over one cheaper one.
  const std::vector<Candidate> chain{{0, 0, 0.1}, {1, 0, 0.2}, {0, 1, 1.5}};
  EXPECT_EQ(pairs(make_solver("hungarian")->solve(chain)),
            (std::vector<std::pair<int, int>>{{0, 1}, {1, 0}}));
  EXPECT_EQ(pairs(make_solver("greedy")->solve(chain)), (std::vector<std::pair<int, int>>{{0, 0}}));
}

TrackView track_at(double x, double y) {
  return {{{x, y}, 4, 2, 0}, Eigen::Matrix2d::Identity()};
}
DetectionView det_at(double x, double y, double score) {
  return {{{x, y}, 4, 2, 0}, score};
}

TEST(TwoStageAssociation, ConfidentDetectionsFirstThenTheRestAgainstWhatIsLeft) {
  const std::vector<TrackView> tracks{track_at(0, 0), track_at(10, 0)};
  // Det 1 (low score) is closer to tracklet 0 than det 0 (confident); det 2 (low) is near tracklet 1;
  // det 3 (confident) is near nothing.
  const std::vector<DetectionView> dets{det_at(0.3, 0, 0.9), det_at(0.1, 0, 0.2), det_at(10.2, 0, 0.2),
                                        det_at(50, 0, 0.8)};
  const auto cost = make_cost("centre");
  const auto solver = make_solver("hungarian");
  const auto r = associate(tracks, dets, {*cost, *solver, 1.0, 5.0, 0.5});
  EXPECT_EQ(pairs(r.matches), (std::vector<std::pair<int, int>>{{0, 0}, {2, 1}}));
  EXPECT_EQ(r.unmatched_confident, std::vector<int>{3});
  EXPECT_EQ(r.unmatched_rest, std::vector<int>{1});
  EXPECT_TRUE(r.unmatched_tracks.empty());

  // One stage: the low-score detection takes tracklet 0 by distance, the confident one is left over.
  const auto single = associate(tracks, dets, {*cost, *solver, 1.0, 5.0, std::nullopt});
  EXPECT_EQ(pairs(single.matches), (std::vector<std::pair<int, int>>{{1, 0}, {2, 1}}));
  EXPECT_EQ(single.unmatched_confident, (std::vector<int>{0, 3}));
  EXPECT_TRUE(single.unmatched_rest.empty());
}

TEST(TwoStageAssociation, GatesAndSearchRadiusForbidPairs) {
  const std::vector<TrackView> tracks{track_at(0, 0)};
  const std::vector<DetectionView> dets{det_at(1.5, 0, 0.9)};
  const auto cost = make_cost("centre");
  const auto solver = make_solver("greedy");
  EXPECT_TRUE(associate(tracks, dets, {*cost, *solver, 1.0, 5.0, 0.5}).matches.empty());  // beyond the gate
  EXPECT_EQ(associate(tracks, dets, {*cost, *solver, 2.0, 5.0, 0.5}).matches.size(), 1u);
  EXPECT_TRUE(associate(tracks, dets, {*cost, *solver, 2.0, 1.0, 0.5}).matches.empty());  // beyond the radius
  // IoU cost: 1.5 m shift of a 4 m box: IoU = 2.5 * 2 / (16 - 5) = 0.4545; cost 0.5455.
  const auto iou = make_cost("iou");
  EXPECT_NEAR(iou->cost(tracks[0], dets[0]), 1 - 5.0 / 11, 1e-12);
  EXPECT_EQ(associate(tracks, dets, {*iou, *solver, 0.6, 5.0, 0.5}).matches.size(), 1u);
  EXPECT_TRUE(associate(tracks, dets, {*iou, *solver, 0.5, 5.0, 0.5}).matches.empty());
  // Mahalanobis: squared distance under the innovation information.
  TrackView wide = track_at(0, 0);
  wide.innovation_information = Eigen::Matrix2d::Identity() * 0.25;
  EXPECT_NEAR(make_cost("mahalanobis")->cost(wide, dets[0]), 1.5 * 1.5 * 0.25, 1e-12);
}

}  // namespace
}  // namespace scoretrack::tracking::kalman
