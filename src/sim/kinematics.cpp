#include "kinematics.hpp"

#include <algorithm>
#include <cmath>

#include "scoretrack/sim/portable_math.hpp"

namespace scoretrack::sim {

std::vector<KinematicState> drive(const DrivePlan& plan, KinematicState state,
                                  const std::vector<double>& times, Rng& rng, std::vector<PathPoint>* path) {
  constexpr double kStep = 0.05;
  std::vector<KinematicState> out;
  out.reserve(times.size());
  double t = 0.0, arc = 0.0, turned = 0.0, halt_time = 0.0;
  bool halted = false, stop_done = false, turn_done = false;
  if (path) path->push_back({state.x, state.y, state.yaw, 0.0});
  for (const double target : times) {
    while (t < target - 1e-9) {
      const double dt = std::min(kStep, target - t);
      double desired = plan.cruise_speed;
      if (!stop_done && t >= plan.stop_at) {
        desired = 0.0;
        if (!halted && state.v <= 0.0) {
          halted = true;
          halt_time = t;
        }
        if (halted && t - halt_time >= plan.stop_wait) stop_done = true;
      }
      if (!turn_done && t >= plan.turn_at) {
        desired = std::min(desired, plan.turn_speed);
        double dpsi = state.v * dt / plan.turn_radius;
        if (turned + dpsi >= std::fabs(plan.turn_angle)) {
          dpsi = std::fabs(plan.turn_angle) - turned;
          turn_done = true;
        }
        turned += dpsi;
        state.yaw += plan.turn_angle < 0 ? -dpsi : dpsi;
      }
      if (plan.yaw_wiggle > 0.0 && state.v > 0.05)
        state.yaw += plan.yaw_wiggle * std::sqrt(dt) * rng.normal();
      state.v = desired > state.v ? std::min(desired, state.v + plan.accel * dt)
                                  : std::max(desired, state.v - plan.decel * dt);
      const double ds = state.v * dt;
      state.x += ds * pmath::cos(state.yaw);
      state.y += ds * pmath::sin(state.yaw);
      arc += ds;
      t += dt;
      if (path && ds > 0.0) path->push_back({state.x, state.y, state.yaw, arc});
    }
    out.push_back(state);
  }
  return out;
}

PathPoint path_at(const std::vector<PathPoint>& path, double s) {
  const auto extrapolate = [](const PathPoint& p, double ds) {
    return PathPoint{p.x + ds * pmath::cos(p.yaw), p.y + ds * pmath::sin(p.yaw), p.yaw, p.s + ds};
  };
  if (s <= path.front().s) return extrapolate(path.front(), s - path.front().s);
  if (s >= path.back().s) return extrapolate(path.back(), s - path.back().s);
  const auto it =
      std::lower_bound(path.begin(), path.end(), s, [](const PathPoint& p, double v) { return p.s < v; });
  const PathPoint& b = *it;
  const PathPoint& a = *(it - 1);
  const double f = (s - a.s) / (b.s - a.s);
  return {a.x + f * (b.x - a.x), a.y + f * (b.y - a.y), b.yaw, s};
}

}  // namespace scoretrack::sim
