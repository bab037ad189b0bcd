// The OIS experiment's synthetic data. World frame: z up, metres. Camera: OpenCV axes, 640x480, Kinect-like
// intrinsics, fixed 0.7 m above the floor and looking horizontally along the robot's heading.
//
// Detector model (per in-view object and frame). "closeness" c rises linearly from 0 at 1.5 m to 1 at 0.3 m
// (ground-plane distance); "truncation" is the share of the object's projection outside the image.
//   miss:      p = 0.05 + 0.25 c + 0.3 truncation                  (capped at 0.9)
//   wrong label: p = 0.03 + 0.67 c + 0.2 truncation                (capped at 0.9), drawn uniformly
//              from the class's confusion list
//   S_poc:     right label N(0.92 - 0.25 c, 0.04), wrong label N(0.72 - 0.1 c, 0.10), clipped to [0.05,
//   0.999] box:       the true box's projection (clipped to the image) + N(0, 2 px + 2% of the box size) per
//   side centroid:  the true (amodal) box centre + N(0, 0.01 + 0.0015 z^2) per axis, camera frame mean depth:
//   the centroid's z minus half the box's half-depth along the ray (depth pixels see the
//              front of the object);   extent: the true extent x (1 + N(0, 0.05)) per axis
//   false positives: with p = 0.05 per frame, a random box with a random label, S_poc U(0.3, 0.7)
// Odometry: the reported camera position drifts by a random walk of N(0, 2 mm) per frame in x and y.
// OisSimulationOptions scale the centroid noise and set the drift for a noisier variant.
// Only sqrt-based geometry (no trigonometry), so the output is the same on every platform.
#include "scoretrack/persist/ois_simulation.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "scoretrack/core/error.hpp"
#include "scoretrack/io/atomic_file.hpp"
#include "scoretrack/io/json_writer.hpp"
#include "scoretrack/persist/camera.hpp"
#include "scoretrack/sim/random.hpp"

namespace scoretrack::persist {
namespace {

constexpr double kCameraHeight = 0.7;
constexpr double kFrameInterval = 0.1;  // s (10 Hz)
constexpr double kSpeed = 0.25;         // m/s
constexpr double kNearPlane = 0.05;
constexpr double kMinBoxArea = 100.0;  // px^2; smaller projections count as not in view

struct SimObject {
  std::string id;
  std::string label;
  WorldBox box;
  std::vector<std::string> confusions;
};

struct CameraState {
  Eigen::Vector3d eye;
  Eigen::Vector2d heading;  // unit, ground plane
};

struct Scene {
  std::string name;
  std::vector<SimObject> objects;
  std::vector<CameraState> path;
};

CameraModel kinect_camera() {
  CameraModel cam;
  cam.K << 525.0, 0.0, 319.5, 0.0, 525.0, 239.5, 0.0, 0.0, 1.0;
  cam.width = 640.0;
  cam.height = 480.0;
  return cam;
}

Eigen::Isometry3d world_from_camera(const Eigen::Vector3d& eye, const Eigen::Vector2d& heading) {
  const Eigen::Vector3d z(heading.x(), heading.y(), 0.0);                    // forward
  const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ()).normalized();  // right
  const Eigen::Vector3d y = z.cross(x);                                      // down
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear().col(0) = x;
  t.linear().col(1) = y;
  t.linear().col(2) = z;
  t.translation() = eye;
  return t;
}

SimObject chair(const std::string& id, const Eigen::Vector2d& at) {
  return {
      id, "chair", {{at.x(), at.y(), 0.45}, {0.5, 0.5, 0.9}}, {"couch", "bench", "toilet", "dining table"}};
}

// Drives straight towards the object's centre until stop_distance (ground plane), turning in place first.
void approach(std::vector<CameraState>& path, const Eigen::Vector3d& target, double stop_distance) {
  const Eigen::Vector2d from = path.back().eye.head<2>();
  const Eigen::Vector2d to_target = target.head<2>() - from;
  const Eigen::Vector2d heading = to_target.normalized();
  const Eigen::Vector2d old_heading = path.back().heading;
  if ((heading - old_heading).norm() > 1e-9) {
    // Turn in 10 frames by interpolating directions; an about-turn goes through the perpendicular.
    std::vector<Eigen::Vector2d> keys{old_heading};
    if (old_heading.dot(heading) < -0.9) keys.emplace_back(-old_heading.y(), old_heading.x());
    keys.push_back(heading);
    for (std::size_t k = 0; k + 1 < keys.size(); ++k)
      for (int i = 1; i <= 10; ++i) {
        const double s = i / 10.0;
        path.push_back({path.back().eye, ((1 - s) * keys[k] + s * keys[k + 1]).normalized()});
      }
  }
  const double travel = to_target.norm() - stop_distance;
  const double step = kSpeed * kFrameInterval;
  const auto steps = static_cast<int>(std::floor(travel / step + 1e-9));
  for (int i = 1; i <= steps; ++i) {
    const Eigen::Vector2d p = from + heading * (step * i);
    path.push_back({{p.x(), p.y(), kCameraHeight}, heading});
  }
}

// The paper's set-up: a chair approached from 3 m to 0.3 m; heading is the approach direction relative to the
// chair's front, given by its sine (cosine = sqrt(1 - sine^2)) to keep the geometry free of trigonometry.
Scene chair_scene(const std::string& name, double sine) {
  Scene s;
  s.name = name;
  s.objects.push_back(chair("chair", {0.0, 0.0}));
  const double cosine = std::sqrt(1.0 - sine * sine);
  const Eigen::Vector2d start = Eigen::Vector2d(sine, -cosine) * 3.0;
  s.path.push_back({{start.x(), start.y(), kCameraHeight}, -Eigen::Vector2d(sine, -cosine)});
  approach(s.path, s.objects[0].box.center, 0.3);
  return s;
}

Scene room_scene() {
  Scene s;
  s.name = "room";
  s.objects.push_back(chair("chair", {0.0, 3.0}));
  s.objects.push_back(
      {"table", "dining table", {{2.8, 3.2, 0.375}, {1.2, 0.8, 0.75}}, {"bed", "desk", "bench"}});
  s.objects.push_back(
      {"tv", "tv", {{2.6, -0.8, 0.9}, {0.9, 0.1, 0.55}}, {"laptop", "microwave", "refrigerator"}});
  s.objects.push_back(
      {"plant", "potted plant", {{-1.0, 1.6, 0.4}, {0.4, 0.4, 0.8}}, {"vase", "broccoli", "teddy bear"}});
  s.objects.push_back({"couch", "couch", {{1.2, 4.6, 0.4}, {1.8, 0.8, 0.8}}, {"bed", "chair", "bench"}});
  s.path.push_back({{0.0, 0.0, kCameraHeight}, {0.0, 1.0}});
  approach(s.path, s.objects[0].box.center, 0.4);  // chair
  approach(s.path, s.objects[1].box.center, 0.8);  // table
  approach(s.path, s.objects[4].box.center, 0.6);  // couch
  approach(s.path, s.objects[3].box.center, 0.4);  // plant
  approach(s.path, s.objects[2].box.center, 0.5);  // tv
  return s;
}

double clip(double v, double lo, double hi) {
  return std::clamp(v, lo, hi);
}

struct InView {
  std::size_t object;
  double distance;
  ImageBox box;
  double truncation;
};

std::vector<InView> objects_in_view(const Scene& scene, const Eigen::Isometry3d& pose,
                                    const CameraModel& cam) {
  const Eigen::Isometry3d camera_from_world = pose.inverse();
  std::vector<InView> out;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const WorldBox& b = scene.objects[i].box;
    if ((camera_from_world * b.center).z() <= kNearPlane) continue;
    const auto bounds = project_box_bounds(b, camera_from_world, cam.K, kNearPlane);
    if (!bounds) continue;
    const auto clipped = clip_to_image(*bounds, cam.width, cam.height);
    if (!clipped || clipped->area() < kMinBoxArea) continue;
    const double distance = (b.center.head<2>() - pose.translation().head<2>()).norm();
    out.push_back({i, distance, *clipped, 1.0 - clipped->area() / bounds->area()});
  }
  return out;
}

struct SimDetection {
  ImageBox box;
  std::string label;
  double score;
  Eigen::Vector3d centroid;
  Eigen::Vector3d extent;
  double mean_depth = 0.0;
  std::ptrdiff_t source = -1;  // index of the scene object, -1 for a false positive
};

ImageBox noisy_box(const ImageBox& b, const CameraModel& cam, sim::Rng& rng) {
  const double sx = 2.0 + 0.02 * b.width(), sy = 2.0 + 0.02 * b.height();
  ImageBox n{b.x1 + rng.normal(0, sx), b.y1 + rng.normal(0, sy), b.x2 + rng.normal(0, sx),
             b.y2 + rng.normal(0, sy)};
  n.x1 = clip(n.x1, 0.0, cam.width - 2.0), n.y1 = clip(n.y1, 0.0, cam.height - 2.0);
  n.x2 = clip(n.x2, n.x1 + 1.0, cam.width), n.y2 = clip(n.y2, n.y1 + 1.0, cam.height);
  return n;
}

std::vector<SimDetection> detect(const Scene& scene, const std::vector<InView>& in_view,
                                 const Eigen::Isometry3d& true_pose, const CameraModel& cam,
                                 const OisSimulationOptions& options, sim::Rng& rng) {
  static const std::array<const char*, 6> kFalseLabels{"chair", "person", "cup", "book", "bottle", "couch"};
  const Eigen::Isometry3d camera_from_world = true_pose.inverse();
  std::vector<SimDetection> out;
  for (const InView& v : in_view) {
    const SimObject& obj = scene.objects[v.object];
    const double c = clip((1.5 - v.distance) / (1.5 - 0.3), 0.0, 1.0);
    if (rng.bernoulli(std::min(0.9, 0.05 + 0.25 * c + 0.3 * v.truncation))) continue;
    SimDetection d;
    d.source = static_cast<std::ptrdiff_t>(v.object);
    const bool wrong = rng.bernoulli(std::min(0.9, 0.03 + 0.67 * c + 0.2 * v.truncation));
    d.label = wrong ? obj.confusions[rng.below(obj.confusions.size())] : obj.label;
    d.score = clip(wrong ? rng.normal(0.72 - 0.1 * c, 0.10) : rng.normal(0.92 - 0.25 * c, 0.04), 0.05, 0.999);
    d.box = noisy_box(v.box, cam, rng);
    const Eigen::Vector3d centre = camera_from_world * obj.box.center;
    const Eigen::Vector3d ray = centre.normalized();
    const double half_depth = 0.5 * obj.box.extent.cwiseProduct(camera_from_world.linear().transpose() * ray)
                                        .cwiseAbs()
                                        .sum();  // support of the box along the ray
    Eigen::Vector3d c_cam = centre;
    const double sigma = (0.01 + 0.0015 * centre.z() * centre.z()) * options.centroid_noise_scale;
    c_cam += Eigen::Vector3d(rng.normal(0, sigma), rng.normal(0, sigma), rng.normal(0, sigma));
    c_cam.z() = std::max(c_cam.z(), 0.05);
    d.centroid = c_cam;
    d.mean_depth = std::max(0.05, c_cam.z() - 0.5 * half_depth);
    d.extent =
        obj.box.extent.unaryExpr([&](double e) { return e * std::max(0.2, 1.0 + rng.normal(0, 0.05)); });
    out.push_back(std::move(d));
  }
  if (rng.bernoulli(0.05)) {
    SimDetection d;
    const double w = rng.uniform(40, 200), h = rng.uniform(40, 200);
    const double x = rng.uniform(0, cam.width - w), y = rng.uniform(0, cam.height - h);
    d.box = {x, y, x + w, y + h};
    d.label = kFalseLabels[rng.below(kFalseLabels.size())];
    d.score = rng.uniform(0.3, 0.7);
    const double depth = rng.uniform(0.5, 4.0);
    d.centroid = Eigen::Vector3d((x + w / 2 - cam.K(0, 2)) / cam.K(0, 0) * depth,
                                 (y + h / 2 - cam.K(1, 2)) / cam.K(1, 1) * depth, depth);
    d.extent = Eigen::Vector3d(rng.uniform(0.2, 0.8), rng.uniform(0.2, 0.8), rng.uniform(0.2, 0.8));
    d.mean_depth = depth;
    out.push_back(std::move(d));
  }
  return out;
}

void write_vec(io::JsonWriter& w, const Eigen::Vector3d& v) {
  w.raw('[').number(v.x()).raw(", ").number(v.y()).raw(", ").number(v.z()).raw(']');
}

void write_scene(const Scene& scene, const CameraModel& cam, const OisSimulationOptions& options,
                 sim::Rng rng, io::JsonWriter& frames_out, io::JsonWriter& truth_out) {
  frames_out.raw("{\"name\": ").string(scene.name).raw(", \"frames\": [");
  truth_out.raw("{\"name\": ").string(scene.name).raw(", \"objects\": [");
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const SimObject& o = scene.objects[i];
    truth_out.raw(i ? ", " : "").raw("{\"id\": ").string(o.id).raw(", \"label\": ").string(o.label);
    truth_out.raw(", \"position\": ");
    write_vec(truth_out, o.box.center);
    truth_out.raw(", \"extent\": ");
    write_vec(truth_out, o.box.extent);
    truth_out.raw('}');
  }
  truth_out.raw("], \"frames\": [");
  Eigen::Vector2d drift = Eigen::Vector2d::Zero();
  for (std::size_t f = 0; f < scene.path.size(); ++f) {
    const Eigen::Isometry3d true_pose = world_from_camera(scene.path[f].eye, scene.path[f].heading);
    if (f > 0)
      drift += Eigen::Vector2d(rng.normal(0, options.odometry_drift), rng.normal(0, options.odometry_drift));
    Eigen::Isometry3d reported = true_pose;
    reported.translation().head<2>() += drift;
    const auto in_view = objects_in_view(scene, true_pose, cam);
    const auto dets = detect(scene, in_view, true_pose, cam, options, rng);

    frames_out.raw(f ? ",\n  {" : "\n  {")
        .raw("\"timestamp\": ")
        .number(kFrameInterval * static_cast<double>(f));
    frames_out.raw(", \"world_from_camera\": {\"translation\": ");
    write_vec(frames_out, reported.translation());
    const Eigen::Quaterniond q(reported.linear());
    frames_out.raw(", \"rotation\": [").number(q.w()).raw(", ").number(q.x()).raw(", ").number(q.y());
    frames_out.raw(", ").number(q.z()).raw("]}, \"detections\": [");
    for (std::size_t i = 0; i < dets.size(); ++i) {
      const SimDetection& d = dets[i];
      frames_out.raw(i ? ",\n    {" : "\n    {")
          .raw("\"box\": [")
          .number(d.box.x1)
          .raw(", ")
          .number(d.box.y1);
      frames_out.raw(", ").number(d.box.x2).raw(", ").number(d.box.y2).raw("], \"label\": ").string(d.label);
      frames_out.raw(", \"score\": ").number(d.score).raw(", \"mean_depth\": ").number(d.mean_depth);
      frames_out.raw(", \"centroid\": ");
      write_vec(frames_out, d.centroid);
      frames_out.raw(", \"extent\": ");
      write_vec(frames_out, d.extent);
      frames_out.raw('}');
    }
    frames_out.raw("]}");

    truth_out.raw(f ? ",\n  {" : "\n  {").raw("\"visible\": [");
    for (std::size_t i = 0; i < in_view.size(); ++i) {
      truth_out.raw(i ? ", " : "").raw("{\"object\": ").string(scene.objects[in_view[i].object].id);
      truth_out.raw(", \"distance\": ").number(in_view[i].distance).raw('}');
    }
    truth_out.raw("], \"detections\": [");
    for (std::size_t i = 0; i < dets.size(); ++i) {
      truth_out.raw(i ? ", " : "");
      dets[i].source < 0 ? truth_out.raw("null") : truth_out.string(scene.objects[dets[i].source].id);
    }
    truth_out.raw("]}");
  }
  frames_out.raw("\n ]}");
  truth_out.raw("\n ]}");
}

}  // namespace

void validate(const OisSimulationOptions& o) {
  if (!(o.centroid_noise_scale >= 0.0 && o.centroid_noise_scale <= 100.0))
    throw ConfigError("simulate --ois: --centroid-noise-scale must be in [0, 100]");
  if (!(o.odometry_drift >= 0.0 && o.odometry_drift <= 1.0))
    throw ConfigError("simulate --ois: --odometry-drift must be in [0, 1] m per frame");
}

void simulate_ois(const std::filesystem::path& out_dir, std::uint64_t seed,
                  const OisSimulationOptions& options) {
  validate(options);
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) throw Error(out_dir.string() + ": cannot create directory: " + ec.message());

  const CameraModel cam = kinect_camera();
  const std::vector<Scene> scenes{chair_scene("chair_heading_0", 0.0), chair_scene("chair_heading_+30", 0.5),
                                  chair_scene("chair_heading_-30", -0.5), room_scene()};
  std::string frames, truth;
  io::JsonWriter fw([&](std::string_view s) { frames.append(s); });
  io::JsonWriter tw([&](std::string_view s) { truth.append(s); });
  fw.raw(
      "{\"camera\": {\"K\": [[525, 0, 319.5], [0, 525, 239.5], [0, 0, 1]], \"width\": 640, \"height\": "
      "480},\n");
  fw.raw("\"sequences\": [\n");
  tw.raw("{\"sequences\": [\n");
  const sim::Rng root(seed);
  for (std::size_t s = 0; s < scenes.size(); ++s) {
    fw.raw(s ? ",\n" : "");
    tw.raw(s ? ",\n" : "");
    write_scene(scenes[s], cam, options, root.fork(s + 1), fw, tw);
  }
  fw.raw("\n]}\n");
  tw.raw("\n]}\n");
  fw.flush();
  tw.flush();
  io::write_file_atomically(out_dir / "ois_frames.json", frames);
  io::write_file_atomically(out_dir / "ois_ground_truth.json", truth);
}

}  // namespace scoretrack::persist
