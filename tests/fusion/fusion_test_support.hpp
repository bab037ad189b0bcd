#pragma once
// Hand-made tracklets for the fusion tests.
#include <cstdint>

#include "scoretrack/fusion/fusion_frame.hpp"

namespace scoretrack::fusion::testing {

inline FirstTracklet lidar(double x, double y, double score, std::int64_t id,
                           ObjectClass c = ObjectClass::car, Vec2 velocity = {0, 0},
                           BoxAttribute a = BoxAttribute::vehicle_parked) {
  FirstTracklet t;
  t.box.translation = {x, y, 1};
  t.box.size = {2, 4, 1.5};
  t.box.velocity = velocity;
  t.box.name = c;
  t.box.attribute = a;
  t.box.score = score;
  t.ct = {x, y};
  t.id = id;
  return t;
}

inline SecondTracklet camera(double x, double y, double score, std::int64_t id,
                             ObjectClass c = ObjectClass::car) {
  SecondTracklet t;
  t.box.translation = {x, y, 0.5};
  t.box.size = {1.9, 4.2, 1.4};
  t.box.velocity = {9, 9};
  t.box.name = c;
  t.box.score = score;
  t.written_class = c;
  t.id = id;
  return t;
}

}  // namespace scoretrack::fusion::testing
