#pragma once
// Pinhole camera (OpenCV convention: x right, y down, z forward) and the projection of a stored
// object's 3-D box into the current image, x ~ K [R | t] X with [R | t] the world-to-camera transform.
#include <Eigen/Geometry>
#include <optional>

#include "scoretrack/persist/image_box.hpp"

namespace scoretrack::persist {

struct CameraModel {
  Eigen::Matrix3d K = Eigen::Matrix3d::Identity();
  double width = 0.0;  // image size in pixels
  double height = 0.0;
};

// A box whose faces are parallel to the world axes, as stored in the object map.
struct WorldBox {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Vector3d extent = Eigen::Vector3d::Zero();  // full edge lengths along world x, y, z
};

enum class ProjectionStatus { visible, behind_camera, outside_image };

struct Projection {
  ProjectionStatus status = ProjectionStatus::behind_camera;
  ImageBox box;  // meaningful only when visible: the bounding box of the projection, clipped to the image
};

// The bounding box of the projection of the part of the box in front of the near plane, not clipped to
// the image; nullopt when no part is in front of it.
std::optional<ImageBox> project_box_bounds(const WorldBox& box, const Eigen::Isometry3d& camera_from_world,
                                           const Eigen::Matrix3d& K, double near_plane);

// Projects the 8 corners (after clipping the box's edges at z = near_plane in the camera frame, so that a
// box the camera is partly inside still projects to what is visible) and takes their bounding box.
// behind_camera: no part of the box is in front of the near plane; outside_image: the projection does not
// overlap the image.
Projection project_world_box(const WorldBox& box, const Eigen::Isometry3d& camera_from_world,
                             const CameraModel& camera, double near_plane);

}  // namespace scoretrack::persist
