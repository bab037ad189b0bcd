#pragma once
// A kinematic unicycle driven by a simple plan (cruise, brake to a stop and wait, one turn, heading
// wiggle), integrated in 50 ms steps and sampled at the key-frame times. Used for the ego and every
// moving object.
#include <limits>
#include <vector>

#include "scoretrack/sim/random.hpp"

namespace scoretrack::sim {

struct DrivePlan {
  double cruise_speed = 0.0;
  double initial_speed = 0.0;
  double accel = 1.5, decel = 3.0;                           // m/s^2
  double stop_at = std::numeric_limits<double>::infinity();  // s: brake to 0 from here ...
  double stop_wait = 0.0;                                    // ... and wait this long before going on
  double turn_at = std::numeric_limits<double>::infinity();  // s: start of a turn ...
  double turn_angle = 0.0;                                   // ... by this signed heading change
  double turn_radius = 12.0, turn_speed = 5.0;
  double yaw_wiggle = 0.0;  // heading random walk, rad / sqrt(s), while moving
};

struct KinematicState {
  double x = 0, y = 0, yaw = 0, v = 0;
};

struct PathPoint {
  double x = 0, y = 0, yaw = 0, s = 0;  // s: arc length from the start
};

// States at `times` (seconds from 0, non-decreasing). If `path` is given, every integration step's
// position is appended to it with its arc length.
std::vector<KinematicState> drive(const DrivePlan& plan, KinematicState start,
                                  const std::vector<double>& times, Rng& rng,
                                  std::vector<PathPoint>* path = nullptr);

// Point at arc length s of a path, extrapolated straight beyond either end.
PathPoint path_at(const std::vector<PathPoint>& path, double s);

}  // namespace scoretrack::sim
