#pragma once
// A 3-D box as the nuScenes submissions carry it (global frame, metres; size is w, l, h; rotation is a
// unit quaternion w, x, y, z; velocity vx, vy in m/s).
#include <array>
#include <cstdint>

#include "scoretrack/core/attributes.hpp"
#include "scoretrack/core/classes.hpp"

namespace scoretrack {

using Vec2 = std::array<double, 2>;
using Vec3 = std::array<double, 3>;
using Quat = std::array<double, 4>;

struct Box {
  Vec3 translation{};
  Vec3 size{};
  Quat rotation{1.0, 0.0, 0.0, 0.0};
  Vec2 velocity{};
  ObjectClass name = ObjectClass::car;
  BoxAttribute attribute = BoxAttribute::none;  // read only when asked for (the fusion stage)
  double score = 0.0;
};

// A box written by a tracker: the box (box.score is the tracking score), its track's id, and the
// tracklet's age (1 = matched this frame) and activity counter, as the reference trackers report them.
struct TrackedBox {
  Box box;
  std::uint64_t id = 0;
  int age = 1;
  int active = 0;
};

}  // namespace scoretrack
