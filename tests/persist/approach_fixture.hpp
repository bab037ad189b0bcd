#pragma once
// An approach scenario written independently of `simulate --ois`, to check the association options on data
// they were not developed on: a low robot camera (0.35 m above the floor, 570 px focal length) drives
// straight at a chair from 3.2 m to 0.45 m along four headings, a table standing to the side; the detector
// confuses the chair at close range, and the centroids carry a few centimetres of noise (1.5 cm + 0.8 cm per
// metre of depth, per axis), as a depth camera gives. No odometry drift.
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <string>
#include <vector>

#include "scoretrack/persist/camera.hpp"
#include "scoretrack/persist/label_consistency.hpp"
#include "scoretrack/persist/ois_input.hpp"
#include "scoretrack/sim/random.hpp"

namespace scoretrack::persist::testing {

struct ApproachFixture {
  std::vector<OisSequence> input;
  std::vector<GroundTruthSequence> truth;
};

inline ApproachFixture make_approach_fixture(std::uint64_t seed) {
  CameraModel cam;
  cam.K << 570.0, 0.0, 320.0, 0.0, 570.0, 240.0, 0.0, 0.0, 1.0;
  cam.width = 640.0;
  cam.height = 480.0;
  struct Thing {
    std::string id, label;
    WorldBox box;
    std::vector<std::string> confusions;
  };
  const std::vector<Thing> things{
      {"chair", "chair", {{0.0, 0.0, 0.425}, {0.45, 0.45, 0.85}}, {"couch", "bench", "toilet"}},
      {"table", "dining table", {{1.25, 0.35, 0.36}, {1.0, 0.6, 0.72}}, {"desk", "bench"}}};
  // Approach directions (unit, ground plane): the robot comes from -direction * distance.
  const std::array<Eigen::Vector2d, 4> headings{
      Eigen::Vector2d(0.0, 1.0), Eigen::Vector2d(0.342020, 0.939693), Eigen::Vector2d(-0.573576, 0.819152),
      Eigen::Vector2d(0.866025, 0.5)};
  const char* names[] = {"approach_0", "approach_20", "approach_-35", "approach_60"};
  sim::Rng root(seed);
  ApproachFixture out;
  for (std::size_t h = 0; h < headings.size(); ++h) {
    sim::Rng rng = root.fork(h + 100);
    const Eigen::Vector2d dir = headings[h];
    OisSequence seq{names[h], {}};
    GroundTruthSequence gt{names[h], {}, {}};
    for (const Thing& t : things) gt.objects.push_back({t.id, t.label, t.box.center});
    int frame = 0;
    for (double dist = 3.2; dist >= 0.45 - 1e-9; dist -= 0.05, ++frame) {
      const Eigen::Vector2d eye2 = -dir * dist;
      Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
      const Eigen::Vector3d z(dir.x(), dir.y(), 0.0);
      const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ()).normalized();
      pose.linear().col(0) = x;
      pose.linear().col(1) = z.cross(x);
      pose.linear().col(2) = z;
      pose.translation() = Eigen::Vector3d(eye2.x(), eye2.y(), 0.35);
      const Eigen::Isometry3d cam_from_world = pose.inverse();
      OisFrame f;
      f.timestamp = 0.2 * frame;
      f.world_from_camera = pose;
      f.camera = cam;
      GroundTruthFrame g;
      for (std::size_t i = 0; i < things.size(); ++i) {
        const Thing& t = things[i];
        const Eigen::Vector3d c = cam_from_world * t.box.center;
        if (c.z() < 0.2) continue;
        const auto bounds = project_box_bounds(t.box, cam_from_world, cam.K, 0.05);
        if (!bounds) continue;
        const auto clipped = clip_to_image(*bounds, cam.width, cam.height);
        if (!clipped || clipped->area() < 150.0) continue;
        const double range = (t.box.center.head<2>() - eye2).norm();
        g.visible.push_back({i, range});
        const double cut = 1.0 - clipped->area() / bounds->area();
        if (rng.uniform() < 0.1 + 0.3 * (cut > 0.4)) continue;  // missed
        const double p_wrong = range < 1.0 ? 0.5 : (range < 1.6 ? 0.2 : 0.02);
        const bool wrong = rng.uniform() < p_wrong;
        OisDetection d;
        d.label = wrong ? t.confusions[rng.below(t.confusions.size())] : t.label;
        d.s_poc =
            wrong ? rng.uniform(0.6, 0.95) : (range < 1.2 ? rng.uniform(0.6, 0.85) : rng.uniform(0.75, 0.95));
        ImageBox b = *clipped;
        b.x1 = std::max(0.0, b.x1 + rng.uniform(-3, 3));
        b.y1 = std::max(0.0, b.y1 + rng.uniform(-3, 3));
        b.x2 = std::min(cam.width, std::max(b.x1 + 2.0, b.x2 + rng.uniform(-3, 3)));
        b.y2 = std::min(cam.height, std::max(b.y1 + 2.0, b.y2 + rng.uniform(-3, 3)));
        d.box = b;
        const double sigma = 0.015 + 0.008 * c.z();
        d.centroid = c + Eigen::Vector3d(rng.normal(0, sigma), rng.normal(0, sigma), rng.normal(0, sigma));
        d.centroid.z() = std::max(d.centroid.z(), 0.1);
        d.extent = t.box.extent.unaryExpr([&](double e) { return e * rng.uniform(0.93, 1.07); });
        d.mean_depth = std::max(0.1, d.centroid.z() - 0.15);
        f.detections.push_back(d);
        g.detection_of.push_back(static_cast<std::ptrdiff_t>(i));
      }
      if (rng.uniform() < 0.03) {  // a false positive somewhere in the image
        OisDetection d;
        const double w = rng.uniform(30, 150), hgt = rng.uniform(30, 150);
        const double px = rng.uniform(0, cam.width - w), py = rng.uniform(0, cam.height - hgt);
        d.box = {px, py, px + w, py + hgt};
        d.label = "person";
        d.s_poc = rng.uniform(0.3, 0.6);
        const double depth = rng.uniform(0.8, 4.0);
        d.centroid = Eigen::Vector3d((px + w / 2 - 320.0) / 570.0 * depth,
                                     (py + hgt / 2 - 240.0) / 570.0 * depth, depth);
        d.extent = Eigen::Vector3d::Constant(0.3);
        d.mean_depth = depth;
        f.detections.push_back(d);
        g.detection_of.push_back(-1);
      }
      seq.frames.push_back(std::move(f));
      gt.frames.push_back(std::move(g));
    }
    out.input.push_back(std::move(seq));
    out.truth.push_back(std::move(gt));
  }
  return out;
}

}  // namespace scoretrack::persist::testing
