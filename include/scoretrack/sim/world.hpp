#pragma once
// The simulated world of one scene: the ego trajectory, the key-frame timestamps and every object's
// state at every key frame, with what the annotators (and the lidar) could see of it.
#include <cstdint>
#include <vector>

#include "scoretrack/core/box.hpp"
#include "scoretrack/sim/categories.hpp"
#include "scoretrack/sim/model_params.hpp"
#include "scoretrack/sim/random.hpp"

namespace scoretrack::sim {

struct EgoPose {
  double x = 0, y = 0, yaw = 0;  // global, ego z is 0 as in nuScenes
};

// An object at one key frame.
struct AgentFrame {
  double x = 0, y = 0, z = 0, yaw = 0;  // true box centre and heading, global
  double vx = 0, vy = 0;                // true velocity, global, m/s
  Attribute attribute = Attribute::none;
  bool annotated = false;       // inside its annotation range at this key frame
  double distance = 0;          // xy distance to LIDAR_TOP
  double visible_fraction = 1;  // line-of-sight fraction not hidden by objects or structure
  std::uint32_t lidar_pts = 0;  // num_lidar_pts
  std::uint32_t radar_pts = 0;  // num_radar_pts
  std::uint8_t visibility = 4;  // visibility bin 1..4
};

struct Agent {
  Category category = Category::car;
  Vec3 size{};  // w, l, h
  bool is_static = false;
  std::vector<AgentFrame> frames;  // one per key frame
};

struct SceneSetup {
  std::int64_t start_timestamp_us = 0;
  std::size_t samples = 40;
  double origin_x = 0, origin_y = 0;  // ego start in the map frame
  bool left_hand_traffic = false;     // Singapore drives on the left, Boston on the right
};

struct SceneWorld {
  std::vector<std::int64_t> timestamps_us;  // key frames, strictly increasing
  std::vector<EgoPose> ego;
  Vec3 lidar_translation{};  // LIDAR_TOP in the ego frame
  double lidar_yaw = 0;      // LIDAR_TOP rotation about +z in the ego frame
  std::vector<Agent> agents;
};

// Generates a scene from its own random stream (the same stream always gives the same scene).
SceneWorld generate_scene(const WorldParams& params, const SceneSetup& setup, Rng rng);

// xy position of LIDAR_TOP at key frame k.
Vec2 lidar_position(const SceneWorld& world, std::size_t k);

}  // namespace scoretrack::sim
