// The map's association must not depend on how the nearest objects are found.
#include <gtest/gtest.h>

#include <filesystem>

#include "scoretrack/persist/object_map.hpp"
#include "scoretrack/persist/ois_input.hpp"
#include "scoretrack/persist/ois_simulation.hpp"

namespace scoretrack::persist {
namespace {

void expect_same_logs(const FrameAssociations& a, const FrameAssociations& b) {
  ASSERT_EQ(a.associations.size(), b.associations.size());
  for (std::size_t i = 0; i < a.associations.size(); ++i) {
    EXPECT_EQ(a.associations[i].object, b.associations[i].object)
        << "frame " << a.frame << " detection " << i;
    EXPECT_EQ(a.associations[i].action, b.associations[i].action);
    EXPECT_EQ(a.associations[i].iou, b.associations[i].iou);
    EXPECT_EQ(a.associations[i].candidates, b.associations[i].candidates);
    EXPECT_EQ(a.associations[i].gate_3d, b.associations[i].gate_3d);
  }
  ASSERT_EQ(a.merges.size(), b.merges.size()) << "frame " << a.frame;
  for (std::size_t i = 0; i < a.merges.size(); ++i) {
    EXPECT_EQ(a.merges[i].absorbed, b.merges[i].absorbed);
    EXPECT_EQ(a.merges[i].into, b.merges[i].into);
  }
}

TEST(NeighbourSearch, HashGridMapEqualsLinearScanMapOnSimulatedScenes) {
  const auto dir = std::filesystem::temp_directory_path() / "persist_neighbour_search_test";
  simulate_ois(dir, 5);
  const auto sequences = read_ois_input(dir / "ois_frames.json");
  std::filesystem::remove_all(dir);
  for (const double cell : {0.1, 1.0, 10.0}) {
    for (const std::size_t k : {1u, 5u, 20u}) {
      OisConfig config;
      config.grid_cell_size = cell;
      config.k_nearest = k;
      for (const auto& seq : sequences) {
        ObjectMap grid(config, NeighbourSearch::hash_grid);
        ObjectMap scan(config, NeighbourSearch::linear_scan);
        for (std::size_t f = 0; f < seq.frames.size(); ++f)
          expect_same_logs(grid.integrate(seq.frames[f], f), scan.integrate(seq.frames[f], f));
        ASSERT_EQ(grid.objects().size(), scan.objects().size());
      }
    }
  }
}

// With every association option on (the merge search is a radius query in the grid), on the noisy variant
// where merges and second chances happen.
TEST(NeighbourSearch, HashGridMapEqualsLinearScanMapWithEveryOption) {
  const auto dir = std::filesystem::temp_directory_path() / "persist_neighbour_search_options_test";
  simulate_ois(dir, 6, {3.0, 0.006});
  const auto sequences = read_ois_input(dir / "ois_frames.json");
  std::filesystem::remove_all(dir);
  std::size_t merges = 0, second_chances = 0;
  for (const Gate3d gate : {Gate3d::iou, Gate3d::centre_distance}) {
    for (const double cell : {0.1, 1.0}) {
      OisConfig config;
      config.grid_cell_size = cell;
      config.gate_3d = gate;
      config.position_update = PositionUpdate::weighted_mean;
      config.merge_overlapping = true;
      config.merge_min_iou = 0.1;
      for (const auto& seq : sequences) {
        ObjectMap grid(config, NeighbourSearch::hash_grid);
        ObjectMap scan(config, NeighbourSearch::linear_scan);
        for (std::size_t f = 0; f < seq.frames.size(); ++f) {
          const FrameAssociations a = grid.integrate(seq.frames[f], f);
          expect_same_logs(a, scan.integrate(seq.frames[f], f));
          merges += a.merges.size();
          for (const auto& x : a.associations) second_chances += x.gate_3d;
        }
        ASSERT_EQ(grid.live_ids(), scan.live_ids());
      }
    }
  }
  EXPECT_GT(merges, 0u);
  EXPECT_GT(second_chances, 0u);
}

}  // namespace
}  // namespace scoretrack::persist
