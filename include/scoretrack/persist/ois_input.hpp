#pragma once
// The persist command's input: sequences of RGB-D frames with camera poses and 2-D instance detections
// (format: docs/persist.md).
#include <Eigen/Geometry>
#include <filesystem>
#include <string>
#include <vector>

#include "scoretrack/persist/camera.hpp"
#include "scoretrack/persist/image_box.hpp"

namespace scoretrack::persist {

struct OisDetection {
  ImageBox box;                                        // pixels
  std::string label;                                   // the detector's winning class
  double s_poc = 0.0;                                  // the winning class's probability
  double mean_depth = 0.0;                             // m, mean of the in-box depth pixels
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  // m, camera frame
  Eigen::Vector3d extent = Eigen::Vector3d::Zero();    // m, edge lengths along the world axes
};

struct OisFrame {
  double timestamp = 0.0;  // s
  Eigen::Isometry3d world_from_camera = Eigen::Isometry3d::Identity();
  CameraModel camera;
  std::vector<OisDetection> detections;
};

struct OisSequence {
  std::string name;
  std::vector<OisFrame> frames;
};

// Reads and validates the whole file; throws InputError naming the file, sequence, frame and detection.
std::vector<OisSequence> read_ois_input(const std::filesystem::path& path);

// The same from JSON text already in memory (file is used in messages only).
std::vector<OisSequence> parse_ois_input(const std::string& text, const std::string& file);

}  // namespace scoretrack::persist
