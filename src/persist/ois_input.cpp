#include "scoretrack/persist/ois_input.hpp"
#include "scoretrack/core/excerpt.hpp"
#include "scoretrack/core/input_file.hpp"

#include <fstream>
#include <optional>
#include <set>
#include <sstream>

#include "json_fields.hpp"

namespace scoretrack::persist {
namespace {

using detail::FieldReader;
using nlohmann::json;

constexpr double kMaxCoordinate = 1e6;  // m; keeps the spatial grid's integer cells far from overflow

CameraModel read_camera(const json& value, const FieldReader& at) {
  CameraModel cam;
  const auto& k = at.array(at.field(value, "K"), "K", 3);
  for (int r = 0; r < 3; ++r) {
    const auto& row = at.array(k[r], "K row", 3);
    for (int c = 0; c < 3; ++c) cam.K(r, c) = at.number(row[c], "K");
  }
  if (cam.K(2, 0) != 0.0 || cam.K(2, 1) != 0.0 || cam.K(2, 2) != 1.0)
    at.fail("K: last row must be [0, 0, 1]");
  if (!(cam.K(0, 0) > 0.0) || !(cam.K(1, 1) > 0.0)) at.fail("K: focal lengths fx, fy must be > 0");
  if (cam.K(1, 0) != 0.0) at.fail("K: element [1][0] must be 0");
  cam.width = at.number(at.field(value, "width"), "width");
  cam.height = at.number(at.field(value, "height"), "height");
  if (!(cam.width >= 1.0 && cam.width <= 1e5) || !(cam.height >= 1.0 && cam.height <= 1e5))
    at.fail("image width and height must be in [1, 100000] pixels");
  return cam;
}

Eigen::Isometry3d read_pose(const json& value, const FieldReader& at) {
  Eigen::Matrix3d rotation;
  Eigen::Vector3d translation;
  if (value.is_array()) {
    const auto& m = at.array(value, "world_from_camera", 4);
    Eigen::Matrix4d t;
    for (int r = 0; r < 4; ++r) {
      const auto& row = at.array(m[r], "world_from_camera row", 4);
      for (int c = 0; c < 4; ++c) t(r, c) = at.number(row[c], "world_from_camera");
    }
    if ((t.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() > 1e-9)
      at.fail("world_from_camera: last row must be [0, 0, 0, 1]");
    rotation = t.topLeftCorner<3, 3>();
    translation = t.topRightCorner<3, 1>();
    const double orthogonality =
        (rotation.transpose() * rotation - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
    if (orthogonality > 1e-4 || rotation.determinant() <= 0.0)
      at.fail("world_from_camera: the rotation part is not a rotation (orthonormal, determinant +1)");
    rotation = Eigen::Quaterniond(rotation).normalized().toRotationMatrix();  // remove rounding drift
  } else if (value.is_object()) {
    translation = at.vector3(at.field(value, "translation"), "translation");
    const auto& q = at.array(at.field(value, "rotation"), "rotation", 4);
    Eigen::Quaterniond quat(at.number(q[0], "rotation"), at.number(q[1], "rotation"),
                            at.number(q[2], "rotation"), at.number(q[3], "rotation"));
    const double norm = quat.norm();
    if (std::abs(norm - 1.0) > 1e-2)
      at.fail("rotation: quaternion norm " + std::to_string(norm) + " is far from 1");
    rotation = quat.normalized().toRotationMatrix();
  } else {
    at.fail("world_from_camera: expected a 4x4 array or {\"translation\", \"rotation\"}");
  }
  if (translation.cwiseAbs().maxCoeff() > kMaxCoordinate)
    at.fail("world_from_camera: translation beyond 1e6 m");
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = rotation;
  pose.translation() = translation;
  return pose;
}

OisDetection read_detection(const json& value, const FieldReader& at, const CameraModel& cam) {
  OisDetection d;
  const auto& box = at.array(at.field(value, "box"), "box", 4);
  d.box = {at.number(box[0], "box"), at.number(box[1], "box"), at.number(box[2], "box"),
           at.number(box[3], "box")};
  if (!(d.box.x2 > d.box.x1) || !(d.box.y2 > d.box.y1)) at.fail("box: expected x1 < x2 and y1 < y2");
  constexpr double tolerance = 1.0;  // pixels
  if (d.box.x1 < -tolerance || d.box.y1 < -tolerance || d.box.x2 > cam.width + tolerance ||
      d.box.y2 > cam.height + tolerance)
    at.fail("box: outside the image");
  d.label = at.string(at.field(value, "label"), "label");
  if (d.label.empty()) at.fail("label: empty");
  d.s_poc = at.number(at.field(value, "score"), "score");
  if (d.s_poc < 0.0 || d.s_poc > 1.0) at.fail("score: must be in [0, 1]");
  d.mean_depth = at.number(at.field(value, "mean_depth"), "mean_depth");
  if (!(d.mean_depth > 0.0) || d.mean_depth > kMaxCoordinate) at.fail("mean_depth: must be > 0 m");
  d.centroid = at.vector3(at.field(value, "centroid"), "centroid");
  if (!(d.centroid.z() > 0.0)) at.fail("centroid: must be in front of the camera (z > 0)");
  if (d.centroid.cwiseAbs().maxCoeff() > kMaxCoordinate) at.fail("centroid: beyond 1e6 m");
  d.extent = at.vector3(at.field(value, "extent"), "extent");
  if (!(d.extent.minCoeff() > 0.0) || d.extent.maxCoeff() > kMaxCoordinate)
    at.fail("extent: every edge length must be > 0 m");
  return d;
}

OisSequence read_sequence(const json& frames, const std::string& name,
                          const std::optional<CameraModel>& top_camera, const FieldReader& seq_at) {
  OisSequence seq;
  seq.name = name;
  seq_at.array(frames, "frames", 0);
  seq.frames.reserve(frames.size());
  for (std::size_t f = 0; f < frames.size(); ++f) {
    const FieldReader at = seq_at.at("frame " + std::to_string(f));
    const json& fr = frames[f];
    OisFrame frame;
    frame.timestamp = at.number(at.field(fr, "timestamp"), "timestamp");
    if (f > 0 && !(frame.timestamp > seq.frames.back().timestamp))
      at.fail("timestamp: not after the previous frame's");
    frame.world_from_camera = read_pose(at.field(fr, "world_from_camera"), at);
    if (const json* cam = at.optional_field(fr, "camera")) {
      frame.camera = read_camera(*cam, at.at("camera:"));
    } else if (top_camera) {
      frame.camera = *top_camera;
    } else {
      at.fail("no 'camera' in the frame and none at the top level");
    }
    const json& dets = at.array(at.field(fr, "detections"), "detections", 0);
    frame.detections.reserve(dets.size());
    for (std::size_t d = 0; d < dets.size(); ++d)
      frame.detections.push_back(
          read_detection(dets[d], at.at("detection " + std::to_string(d)), frame.camera));
    seq.frames.push_back(std::move(frame));
  }
  return seq;
}

}  // namespace

std::vector<OisSequence> parse_ois_input(const std::string& text, const std::string& file) {
  const json doc = detail::parse_json_text(text, file);
  const FieldReader top(file, "");
  if (!doc.is_object()) top.fail("the top level must be a JSON object");
  std::optional<CameraModel> top_camera;
  if (const json* cam = top.optional_field(doc, "camera")) top_camera = read_camera(*cam, top.at("camera:"));

  std::vector<OisSequence> out;
  const json* sequences = top.optional_field(doc, "sequences");
  const json* frames = top.optional_field(doc, "frames");
  if ((sequences == nullptr) == (frames == nullptr))
    top.fail("expected exactly one of 'sequences' or 'frames'");
  if (frames) {
    out.push_back(read_sequence(*frames, "default", top_camera, top));
    return out;
  }
  top.array(*sequences, "sequences", 0);
  if (sequences->empty()) top.fail("sequences: empty");
  std::set<std::string> names;
  for (std::size_t s = 0; s < sequences->size(); ++s) {
    const FieldReader at = top.at("sequence " + std::to_string(s));
    const json& sq = (*sequences)[s];
    const std::string name = at.string(at.field(sq, "name"), "name");
    if (name.empty()) at.fail("name: empty");
    if (!names.insert(name).second) at.fail("name: duplicate sequence name '" + excerpt(name) + "'");
    out.push_back(
        read_sequence(at.field(sq, "frames"), name, top_camera, top.at("sequence " + in_quotes(name))));
  }
  return out;
}

std::vector<OisSequence> read_ois_input(const std::filesystem::path& path) {
  return parse_ois_input(read_input_file(path), path.string());
}

}  // namespace scoretrack::persist
