#pragma once
// A lidar detector imitating CenterPoint's output on a simulated scene: per-object recall falling with
// distance, occlusion and few points, bursts of misses, noise growing with distance, scores correlated
// with being a true positive, false positives (a long low-score tail, some confident, persistent
// phantoms), class confusion and duplicates, emitted head by head in descending score.
#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

#include "scoretrack/core/box.hpp"
#include "scoretrack/sim/model_params.hpp"
#include "scoretrack/sim/random.hpp"
#include "scoretrack/sim/world.hpp"

namespace scoretrack::sim {

struct Detection {
  Vec3 translation{};           // global
  std::array<float, 3> size{};  // w, l, h: float32 like CenterPoint's network output
  double yaw = 0.0;             // about +z, global
  Vec2 velocity{};              // global
  ObjectClass name = ObjectClass::car;
  float score = 0.0f;
  std::int32_t agent = -1;  // the simulated object it came from, -1 for a false positive
};

class DetectorModel {
 public:
  DetectorModel(const DetectorParams& params, const SceneWorld& world, Rng rng);

  // Boxes of key frame k in CenterPoint's order: heads in task order, descending score inside a head,
  // at most params.max_per_head per head and max_boxes in total (the lowest scores are dropped).
  // Must be called for k = 0, 1, 2, ... in order (the detector has per-object memory).
  std::vector<Detection> detect(std::size_t k, std::size_t max_boxes);

 private:
  struct Track {
    Rng rng;
    bool bad = false;     // in a miss burst
    Vec3 centre_noise{};  // AR(1) states, in units of sigma
    Vec3 size_noise{};
    double yaw_noise = 0, vx_noise = 0, vy_noise = 0;
    double score_noise = 0;
    double depth_noise = 0;   // AR(1), with DetectorParams::depth_sigma_per_m only
    double detect_noise = 0;  // AR(1) behind the detection draw  // AR(1) in the score logit: an object's
                              // scores are alike from frame to frame
  };
  struct Phantom {
    Vec3 translation;
    Vec3 size;
    double yaw;
    ObjectClass name;
    double score_logit;
  };
  void detect_object(std::size_t agent, std::size_t k, std::vector<Detection>& out);
  void add_false_positives(std::size_t k, Rng& rng, std::vector<Detection>& out);
  static double ar1(double previous, double rho, Rng& rng);

  const DetectorParams& p_;
  const SceneWorld& world_;
  Rng rng_;
  std::vector<Track> tracks_;
  std::vector<Phantom> phantoms_;
};

}  // namespace scoretrack::sim

namespace scoretrack::sim {

// CenterPoint's attribute heuristic from the predicted velocity (formats.md section 2).
std::string_view centerpoint_attribute(ObjectClass c, Vec2 velocity);

}  // namespace scoretrack::sim
