#pragma once
// The constant-velocity motion step of the point tracker, with the float rounding of each reference.
#include "scoretrack/core/box.hpp"
#include "scoretrack/tracking/association.hpp"
#include "scoretrack/tracking/tracker_config.hpp"

namespace scoretrack::tracking {

// Offset that moves a detection back to the previous frame's time: -velocity x lag (float64).
inline Vec2 back_offset(const Vec2& velocity, double lag) {
  return {velocity[0] * -1.0 * lag, velocity[1] * -1.0 * lag};
}

// The detection centre moved back, as compared with tracklet centres (float32).
inline Point2f back_projected_centre(const Vec2& ct, const Vec2& back, Backprojection flavour) {
  if (flavour == Backprojection::centerpoint) {
    // float64 centre + float32-rounded offset, rounded once to float32.
    return {static_cast<float>(ct[0] + static_cast<double>(static_cast<float>(back[0]))),
            static_cast<float>(ct[1] + static_cast<double>(static_cast<float>(back[1])))};
  }
  return {static_cast<float>(ct[0]) + static_cast<float>(back[0]),
          static_cast<float>(ct[1]) + static_cast<float>(back[1])};
}

// A coasting tracklet's centre one frame later: moved forward by its last offset (float64).
inline Vec2 coast(const Vec2& ct, const Vec2& back) {
  return {ct[0] - back[0], ct[1] - back[1]};
}

}  // namespace scoretrack::tracking
