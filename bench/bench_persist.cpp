// One frame of 50 detections associated against a map of N stored objects (target: <= 1 ms at N = 1000),
// with the hash-grid neighbour search and with a linear scan as the baseline, in the same run; and with every
// association option on (configs/ois-clean.json), where every second detection's 2-D box is shifted so that
// its IoU fails and the 3-D second-chance gate decides, every association refines a stored box and is
// followed by a merge search.
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <vector>

#include "scoretrack/persist/camera.hpp"
#include "scoretrack/persist/object_map.hpp"
#include "scoretrack/sim/random.hpp"

namespace {

using namespace scoretrack::persist;

CameraModel camera() {
  CameraModel cam;
  cam.K << 525.0, 0.0, 319.5, 0.0, 525.0, 239.5, 0.0, 0.0, 1.0;
  cam.width = 640.0;
  cam.height = 480.0;
  return cam;
}

// Objects scattered over a floor whose side grows with N (constant density, about 0.6 objects per m^2), the
// camera in the middle looking along +y; the frame re-detects 50 of the objects in view with a little noise
// and lower scores, so every detection is matched and the map does not change between iterations.
struct Scenario {
  ObjectMap map;
  OisFrame frame;
};

Scenario make_scenario(std::size_t n, NeighbourSearch search, const OisConfig& config = OisConfig{},
                       bool shift_boxes = false) {
  scoretrack::sim::Rng rng(2019);
  const double side = std::sqrt(static_cast<double>(n) / 0.6);
  const CameraModel cam = camera();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear().col(0) = Eigen::Vector3d(1, 0, 0);
  pose.linear().col(1) = Eigen::Vector3d(0, 0, -1);
  pose.linear().col(2) = Eigen::Vector3d(0, 1, 0);
  pose.translation() = Eigen::Vector3d(0, 0, 0.7);
  const Eigen::Isometry3d camera_from_world = pose.inverse();

  // Objects placed on a jittered lattice (no two overlap) and seen once, from straight above.
  std::vector<WorldBox> boxes;
  const auto per_row = static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(n))));
  const double spacing = side / static_cast<double>(per_row);
  for (std::size_t i = 0; boxes.size() < n; ++i) {
    const double x = -side / 2 + spacing * (static_cast<double>(i % per_row) + rng.uniform(0.3, 0.7));
    const double y = -side / 2 + spacing * (static_cast<double>(i / per_row) + rng.uniform(0.3, 0.7));
    const Eigen::Vector3d extent(rng.uniform(0.2, 0.5), rng.uniform(0.2, 0.5), rng.uniform(0.3, 1.0));
    boxes.push_back({{x, y, extent.z() / 2}, extent});
  }
  ObjectMap map(config, search);
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    // A synthetic top-down camera 3 m above each object makes the first observation (S_obj high).
    Eigen::Isometry3d above = Eigen::Isometry3d::Identity();
    above.linear().col(0) = Eigen::Vector3d(1, 0, 0);
    above.linear().col(1) = Eigen::Vector3d(0, -1, 0);
    above.linear().col(2) = Eigen::Vector3d(0, 0, -1);
    above.translation() = boxes[i].center + Eigen::Vector3d(0, 0, 3.0);
    OisFrame f;
    f.timestamp = static_cast<double>(i);
    f.world_from_camera = above;
    f.camera = cam;
    OisDetection d;
    d.centroid = above.inverse() * boxes[i].center;
    d.extent = boxes[i].extent;
    d.box = project_world_box(boxes[i], above.inverse(), cam, 0.05).box;
    d.label = "object";
    d.s_poc = 0.95;
    d.mean_depth = 3.0;
    f.detections.push_back(d);
    map.integrate(f, i);
  }

  OisFrame frame;
  frame.timestamp = 1e6;
  frame.world_from_camera = pose;
  frame.camera = cam;
  for (std::size_t i = 0; i < boxes.size() && frame.detections.size() < 50; ++i) {
    const Projection p = project_world_box(boxes[i], camera_from_world, cam, 0.05);
    if (p.status != ProjectionStatus::visible || p.box.area() < 400.0) continue;
    OisDetection d;
    d.box = p.box;
    d.centroid =
        camera_from_world * boxes[i].center + Eigen::Vector3d(rng.normal(0, 0.01), rng.normal(0, 0.01), 0);
    d.extent = boxes[i].extent;
    if (shift_boxes && frame.detections.size() % 2 == 1) {
      const double dx = 0.4 * d.box.width();  // 2-D IoU about 0.43
      d.box.x1 = std::max(0.0, d.box.x1 - dx);
      d.box.x2 -= dx;
    }
    d.label = "other";
    d.s_poc = 0.5;
    d.mean_depth = d.centroid.z();
    frame.detections.push_back(d);
  }
  return {std::move(map), std::move(frame)};
}

void run(benchmark::State& state, NeighbourSearch search, const OisConfig& config = OisConfig{},
         bool shift_boxes = false) {
  Scenario s = make_scenario(static_cast<std::size_t>(state.range(0)), search, config, shift_boxes);
  std::size_t matched = 0, second_chances = 0;
  std::size_t frame_index = 1u << 30;
  for (auto _ : state) {
    const FrameAssociations log = s.map.integrate(s.frame, frame_index++);
    matched = 0;
    second_chances = 0;
    for (const auto& a : log.associations) {
      matched += a.action != AssociationAction::created;
      second_chances += a.gate_3d;
    }
    benchmark::DoNotOptimize(matched);
  }
  state.counters["gate_3d"] = static_cast<double>(second_chances);
  state.counters["detections"] = static_cast<double>(s.frame.detections.size());
  state.counters["matched"] = static_cast<double>(matched);
  state.counters["objects"] = static_cast<double>(s.map.live_ids().size());
}

void BM_PersistFrame_HashGrid(benchmark::State& state) {
  run(state, NeighbourSearch::hash_grid);
}
void BM_PersistFrame_LinearScan(benchmark::State& state) {
  run(state, NeighbourSearch::linear_scan);
}
void BM_PersistFrame_EveryOption(benchmark::State& state) {
  run(state, NeighbourSearch::hash_grid, *ois_preset("ois-clean"), true);
}

// The linear-scan map is built by linear scans too (quadratic), hence no 100k case for it.
BENCHMARK(BM_PersistFrame_HashGrid)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PersistFrame_LinearScan)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PersistFrame_EveryOption)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
