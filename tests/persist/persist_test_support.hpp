#pragma once
// Small builders shared by the persist tests: a 640x480 camera and detections whose 2-D box is the
// projection of their own 3-D box, as a perfect detector would report it.
#include <Eigen/Geometry>
#include <string>

#include "scoretrack/persist/camera.hpp"
#include "scoretrack/persist/ois_input.hpp"

namespace scoretrack::persist::testing {

inline CameraModel test_camera() {
  CameraModel cam;
  cam.K << 500.0, 0.0, 320.0, 0.0, 500.0, 240.0, 0.0, 0.0, 1.0;
  cam.width = 640.0;
  cam.height = 480.0;
  return cam;
}

inline Eigen::Isometry3d translation_pose(const Eigen::Vector3d& t) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = t;
  return pose;
}

inline OisFrame make_frame(const Eigen::Isometry3d& world_from_camera, double timestamp = 0.0) {
  OisFrame f;
  f.timestamp = timestamp;
  f.world_from_camera = world_from_camera;
  f.camera = test_camera();
  return f;
}

// Adds a detection of a box with the given centre (camera frame) and extent (world axes).
inline OisDetection& add_detection(OisFrame& frame, const Eigen::Vector3d& centroid,
                                   const Eigen::Vector3d& extent, const std::string& label, double s_poc,
                                   double mean_depth) {
  OisDetection d;
  d.centroid = centroid;
  d.extent = extent;
  d.label = label;
  d.s_poc = s_poc;
  d.mean_depth = mean_depth;
  const WorldBox world{frame.world_from_camera * centroid, extent};
  const Projection p = project_world_box(world, frame.world_from_camera.inverse(), frame.camera, 0.05);
  d.box = p.box;
  frame.detections.push_back(d);
  return frame.detections.back();
}

}  // namespace scoretrack::persist::testing
