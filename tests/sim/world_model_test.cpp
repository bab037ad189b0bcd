// Properties of the world and detector models, checked on generated scenes (not on fixed numbers).
#include <gtest/gtest.h>

#include <cmath>

#include "scoretrack/sim/detector.hpp"
#include "scoretrack/sim/portable_math.hpp"
#include "scoretrack/sim/world.hpp"

namespace scoretrack::sim {
namespace {

std::vector<SceneWorld> scenes(std::size_t n, std::size_t samples) {
  const auto params = model_params(Difficulty::nuscenes);
  std::vector<SceneWorld> out;
  const Rng root(99);
  for (std::size_t s = 0; s < n; ++s) {
    SceneSetup setup;
    setup.start_timestamp_us = 1531883530000000 + static_cast<std::int64_t>(s) * 100000000;
    setup.samples = samples;
    setup.origin_x = 1000;
    setup.origin_y = 1000;
    out.push_back(generate_scene(params.world, setup, root.fork(s + 1)));
  }
  return out;
}

bool inside(const AgentFrame& box, const Vec3& size, double x, double y) {
  const double c = pmath::cos(box.yaw), s = pmath::sin(box.yaw);
  const double dx = x - box.x, dy = y - box.y;
  const double along = c * dx + s * dy, across = -s * dx + c * dy;
  return std::fabs(along) <= size[1] / 2 && std::fabs(across) <= size[0] / 2;
}

TEST(WorldModel, BicycleRacksHoldParkedBicycles) {
  std::size_t racks = 0, parked_inside = 0;
  for (const auto& w : scenes(25, 2)) {
    for (const auto& rack : w.agents) {
      if (rack.category != Category::bicycle_rack) continue;
      ++racks;
      for (const auto& a : w.agents) {
        if (a.category != Category::bicycle && a.category != Category::motorcycle) continue;
        if (!inside(rack.frames[0], rack.size, a.frames[0].x, a.frames[0].y)) continue;
        ++parked_inside;
        EXPECT_EQ(a.frames[0].attribute, Attribute::cycle_without_rider);
        EXPECT_TRUE(a.is_static);
      }
    }
  }
  EXPECT_GT(racks, 0u);
  EXPECT_GT(parked_inside, racks);
}

TEST(WorldModel, VehiclesDriveStopAndPark) {
  std::size_t moving = 0, stopped = 0, parked = 0;
  for (const auto& w : scenes(6, 40)) {
    for (const auto& a : w.agents) {
      for (const auto& f : a.frames) {
        moving += f.attribute == Attribute::vehicle_moving;
        stopped += f.attribute == Attribute::vehicle_stopped;
        parked += f.attribute == Attribute::vehicle_parked;
        if (f.attribute == Attribute::vehicle_parked) {
          EXPECT_EQ(std::hypot(f.vx, f.vy), 0.0);
        }
      }
    }
  }
  EXPECT_GT(moving, 0u);
  EXPECT_GT(stopped, 0u);
  EXPECT_GT(parked, 0u);
}

TEST(WorldModel, SizesAreClassTypical) {
  for (const auto& w : scenes(4, 2)) {
    for (const auto& a : w.agents) {
      const auto m = category_size(a.category);
      for (int i = 0; i < 3; ++i) {
        EXPECT_GT(a.size[i], 0.0);
        EXPECT_LT(std::fabs(a.size[i] - m.mean[i]), 6 * m.sigma[i] + 1e-9) << category_info(a.category).name;
      }
    }
  }
}

TEST(DetectorModel, RecallFallsWithDistanceAndMissesComeInBursts) {
  const auto params = model_params(Difficulty::nuscenes);
  std::size_t near_seen = 0, near_total = 0, far_seen = 0, far_total = 0, runs = 0, miss_runs_long = 0;
  const auto worlds = scenes(6, 40);
  for (std::size_t s = 0; s < worlds.size(); ++s) {
    const auto& w = worlds[s];
    DetectorModel det(params.detector, w, Rng(500 + s));
    std::vector<std::vector<char>> hit(w.agents.size(), std::vector<char>(w.timestamps_us.size(), 0));
    for (std::size_t k = 0; k < w.timestamps_us.size(); ++k) {
      for (const auto& b : det.detect(k, 500)) {
        if (b.agent >= 0) hit[b.agent][k] = 1;
      }
    }
    for (std::size_t a = 0; a < w.agents.size(); ++a) {
      if (w.agents[a].category != Category::car) continue;
      std::size_t run = 0;
      for (std::size_t k = 0; k < w.timestamps_us.size(); ++k) {
        const auto& f = w.agents[a].frames[k];
        if (f.distance < 20 && f.visible_fraction > 0.8) {
          ++near_total;
          near_seen += hit[a][k];
          // Miss runs of clearly visible cars: bursts, not only isolated misses.
          if (!hit[a][k]) {
            ++run;
          } else if (run > 0) {
            ++runs;
            miss_runs_long += run >= 2;
            run = 0;
          }
        } else if (f.distance > 45 && f.distance < 60) {
          ++far_total;
          far_seen += hit[a][k];
        }
      }
    }
  }
  ASSERT_GT(near_total, 50u);
  ASSERT_GT(far_total, 50u);
  EXPECT_GT(static_cast<double>(near_seen) / near_total, static_cast<double>(far_seen) / far_total + 0.1);
  EXPECT_GT(miss_runs_long, 0u);
  EXPECT_GT(runs, 0u);
}

}  // namespace
}  // namespace scoretrack::sim
