#include "scoretrack/persist/spatial_hash_grid.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "scoretrack/sim/random.hpp"

namespace scoretrack::persist {
namespace {

using Points = std::vector<std::pair<std::uint32_t, Eigen::Vector3d>>;

void expect_same_as_brute_force(const SpatialHashGrid& grid, const Points& points, sim::Rng& rng,
                                double spread) {
  for (int q = 0; q < 200; ++q) {
    const Eigen::Vector3d query(rng.uniform(-spread, spread), rng.uniform(-spread, spread),
                                rng.uniform(-2, 2));
    for (const std::size_t k : {1u, 5u, 17u}) {
      ASSERT_EQ(grid.k_nearest(query, k), brute_force_k_nearest(points, query, k))
          << "query " << query.transpose() << " k " << k;
    }
  }
}

TEST(SpatialHashGrid, NearestNeighboursEqualBruteForceOnRandomMaps) {
  sim::Rng rng(7);
  for (const double cell : {0.25, 1.0, 4.0}) {
    for (const std::size_t n : {0u, 1u, 3u, 40u, 1000u}) {
      SpatialHashGrid grid(cell);
      Points points;
      for (std::uint32_t i = 0; i < n; ++i) {
        const Eigen::Vector3d p(rng.uniform(-20, 20), rng.uniform(-20, 20), rng.uniform(0, 2));
        grid.insert(i, p);
        points.emplace_back(i, p);
      }
      ASSERT_EQ(grid.size(), n);
      expect_same_as_brute_force(grid, points, rng, 25.0);
    }
  }
}

TEST(SpatialHashGrid, NearestNeighboursEqualBruteForceOnClusteredAndFarApartPoints) {
  sim::Rng rng(11);
  SpatialHashGrid grid(0.5);
  Points points;
  std::uint32_t id = 0;
  for (const double centre : {-500.0, 0.0, 3.0, 800.0}) {
    for (int i = 0; i < 30; ++i) {
      const Eigen::Vector3d p(centre + rng.normal(0, 0.3), rng.normal(0, 0.3), rng.normal(0, 0.3));
      grid.insert(id, p);
      points.emplace_back(id++, p);
    }
  }
  expect_same_as_brute_force(grid, points, rng, 900.0);
}

TEST(SpatialHashGrid, MovedPointsAreFoundAtTheirNewPosition) {
  sim::Rng rng(3);
  SpatialHashGrid grid(1.0);
  Points points;
  for (std::uint32_t i = 0; i < 300; ++i) {
    const Eigen::Vector3d p(rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(0, 2));
    grid.insert(i, p);
    points.emplace_back(i, p);
  }
  for (int m = 0; m < 500; ++m) {
    auto& [i, p] = points[rng.below(points.size())];
    p += Eigen::Vector3d(rng.normal(0, 2), rng.normal(0, 2), rng.normal(0, 0.2));
    grid.update(i, p);
  }
  ASSERT_EQ(grid.size(), points.size());
  expect_same_as_brute_force(grid, points, rng, 12.0);
}

TEST(SpatialHashGrid, TiesAreBrokenByTheSmallerId) {
  SpatialHashGrid grid(1.0);
  grid.insert(9, {1, 0, 0});
  grid.insert(4, {-1, 0, 0});
  grid.insert(6, {0, 1, 0});
  EXPECT_EQ(grid.k_nearest({0, 0, 0}, 2), (std::vector<std::uint32_t>{4, 6}));
}

// The radius query the merge search uses, against a linear scan: random maps with erased and moved points,
// radii from nothing to more than the map.
TEST(SpatialHashGrid, WithinRadiusEqualsBruteForceAfterErasesAndMoves) {
  sim::Rng rng(17);
  for (const double cell : {0.2, 1.0, 5.0}) {
    SpatialHashGrid grid(cell);
    Points points;
    for (std::uint32_t i = 0; i < 400; ++i) {
      const Eigen::Vector3d p(rng.uniform(-15, 15), rng.uniform(-15, 15), rng.uniform(0, 2));
      grid.insert(i, p);
      points.emplace_back(i, p);
    }
    for (int m = 0; m < 150; ++m) {
      const std::size_t j = rng.below(points.size());
      if (m % 2) {
        grid.erase(points[j].first);
        points.erase(points.begin() + static_cast<std::ptrdiff_t>(j));
      } else {
        points[j].second += Eigen::Vector3d(rng.normal(0, 1), rng.normal(0, 1), 0);
        grid.update(points[j].first, points[j].second);
      }
    }
    ASSERT_EQ(grid.size(), points.size());
    for (int q = 0; q < 200; ++q) {
      const Eigen::Vector3d query(rng.uniform(-18, 18), rng.uniform(-18, 18), rng.uniform(-1, 3));
      for (const double radius : {0.0, 0.3, 1.7, 6.0, 100.0}) {
        ASSERT_EQ(grid.within(query, radius), brute_force_within(points, query, radius))
            << "cell " << cell << " radius " << radius;
      }
      // A radius reaching just to a point finds it.
      const auto& [id, p] = points[rng.below(points.size())];
      const auto found = grid.within(query, (p - query).norm() * (1 + 1e-12));
      EXPECT_NE(std::find(found.begin(), found.end(), id), found.end());
      // Erased ids are gone from the nearest-neighbour query too.
      ASSERT_EQ(grid.k_nearest(query, 7), brute_force_k_nearest(points, query, 7));
    }
  }
}

TEST(SpatialHashGrid, EraseOfAnUnknownIdThrows) {
  SpatialHashGrid grid(1.0);
  grid.insert(1, {0, 0, 0});
  grid.erase(1);
  EXPECT_EQ(grid.size(), 0u);
  EXPECT_THROW(grid.erase(1), std::invalid_argument);
}

}  // namespace
}  // namespace scoretrack::persist
