#include "scoretrack/sim/camera_tracker.hpp"

#include <algorithm>
#include <cmath>

#include "scoretrack/sim/model_params.hpp"
#include "scoretrack/sim/portable_math.hpp"

namespace scoretrack::sim {
namespace {

std::optional<ObjectClass> confused(ObjectClass c) {
  switch (c) {
    case ObjectClass::car:
      return ObjectClass::truck;
    case ObjectClass::truck:
      return ObjectClass::car;
    case ObjectClass::bicycle:
      return ObjectClass::motorcycle;
    case ObjectClass::motorcycle:
      return ObjectClass::bicycle;
    default:
      return std::nullopt;
  }
}

Category typical(ObjectClass c) {
  switch (c) {
    case ObjectClass::bus:
      return Category::bus_rigid;
    case ObjectClass::pedestrian:
      return Category::pedestrian_adult;
    case ObjectClass::bicycle:
      return Category::bicycle;
    case ObjectClass::motorcycle:
      return Category::motorcycle;
    case ObjectClass::trailer:
      return Category::trailer;
    case ObjectClass::truck:
      return Category::truck;
    default:
      return Category::car;
  }
}

}  // namespace

CameraTrackerModel::CameraTrackerModel(const CameraTrackerParams& params, const SceneWorld& world, Rng rng)
    : p_(params), world_(world), rng_(rng) {
  objects_.reserve(world.agents.size());
  for (std::size_t i = 0; i < world.agents.size(); ++i) {
    ObjectState s{rng.fork(i + 1)};
    s.depth_bias = s.rng.normal(0.0, p_.depth_bias_sigma);
    s.depth_noise = s.rng.normal();
    s.lateral_noise = s.rng.normal();
    objects_.push_back(s);
  }
}

std::vector<CameraBox> CameraTrackerModel::track(std::size_t k) {
  std::vector<CameraBox> out;
  const Vec2 cam = lidar_position(world_, k);
  const double rho = p_.noise_correlation, innovation = std::sqrt(1.0 - rho * rho);
  for (std::size_t i = 0; i < world_.agents.size(); ++i) {
    const Agent& agent = world_.agents[i];
    const AgentFrame& f = agent.frames[k];
    ObjectState& s = objects_[i];
    // The per-object memory advances every frame, seen or not.
    s.bad = s.bad ? !s.rng.bernoulli(p_.burst_exit) : s.rng.bernoulli(p_.burst_enter);
    s.depth_noise = rho * s.depth_noise + innovation * s.rng.normal();
    s.lateral_noise = rho * s.lateral_noise + innovation * s.rng.normal();
    const double draw = s.rng.uniform();
    const bool was_seen = s.seen_last;
    s.seen_last = false;

    const DetectorView view = detector_view(agent.category);
    if (!view.seen_as || !is_tracking_class(*view.seen_as)) continue;
    const double dx = f.x - cam[0], dy = f.y - cam[1];
    const double d = pmath::hypot(dx, dy);
    if (d > p_.max_range || d < 0.5) continue;
    ObjectClass cls = *view.seen_as;
    const CameraClassParams& cp = p_.per_class[class_index(cls)];
    const double distance_factor = 1.0 / (1.0 + pmath::exp((d - cp.range50) / cp.range_width));
    const double occlusion_factor =
        f.visible_fraction > 0.0 ? pmath::exp(p_.occlusion_exponent * pmath::log(f.visible_fraction)) : 0.0;
    const double p = cp.max_recall * view.recall_factor * distance_factor * occlusion_factor;
    if (draw >= (s.bad ? p * p_.burst_recall : p)) continue;
    const double z = pmath::logit(std::clamp(p, 0.02, 0.98));
    const double noise = s.rng.normal();
    const double score =
        pmath::sigmoid(p_.score_bias + p_.score_slope * z + cp.score_offset + p_.score_sigma * noise);
    if (score < p_.score_threshold) continue;

    // Monocular geometry: the estimate lies on the viewing ray, at a depth off by a per-object bias plus
    // noise that grows with distance; the bearing is accurate (small lateral error).
    const double ux = dx / d, uy = dy / d;
    const double depth =
        d * (1.0 + s.depth_bias + (p_.depth_sigma0 + p_.depth_sigma_per_m * d) * s.depth_noise);
    const double lateral = (p_.lateral_sigma0 + p_.lateral_sigma_per_m * d) * s.lateral_noise;
    CameraBox b;
    b.translation = {cam[0] + ux * depth - uy * lateral, cam[1] + uy * depth + ux * lateral,
                     f.z + p_.z_sigma * s.rng.normal()};
    for (int j = 0; j < 3; ++j) b.size[j] = agent.size[j] * pmath::exp(p_.size_sigma * s.rng.normal());
    double yaw = f.yaw + p_.yaw_sigma * s.rng.normal();
    if (s.rng.bernoulli(p_.flip_probability)) yaw += pmath::kPi;
    b.yaw = pmath::wrap_angle(yaw);
    const double sigma_v = p_.velocity_sigma0 + p_.velocity_sigma_per_m * d;
    const double nvx = s.rng.normal(), nvy = s.rng.normal();
    b.velocity = {f.vx + sigma_v * nvx, f.vy + sigma_v * nvy};
    if (const auto other = confused(cls); other && s.rng.bernoulli(p_.confusion_probability)) cls = *other;
    b.name = cls;
    b.score = score;
    // Ids: kept while tracked (except a switch), mostly new after a miss.
    const double id_draw = s.rng.uniform();
    const bool new_id =
        s.id == 0 || (was_seen ? id_draw < p_.id_switch_probability : id_draw < p_.new_id_after_miss);
    if (new_id) s.id = next_id_++;
    b.tracking_id = s.id;
    s.seen_last = true;
    out.push_back(b);
  }
  Rng fr = rng_.fork(0xCA3E0000 + k);
  const auto n = fr.poisson(p_.false_positives);
  for (std::uint64_t i = 0; i < n; ++i) {
    const double r = p_.fp_range * std::sqrt(fr.uniform());
    const double a = fr.uniform(-pmath::kPi, pmath::kPi);
    const double u = fr.uniform();
    const ObjectClass cls = u < 0.55  ? ObjectClass::car
                            : u < 0.8 ? ObjectClass::pedestrian
                            : u < 0.9 ? ObjectClass::truck
                                      : ObjectClass::bicycle;
    const SizeModel m = category_size(typical(cls));
    CameraBox b;
    const double x = cam[0] + r * pmath::cos(a);
    const double y = cam[1] + r * pmath::sin(a);
    b.translation = {x, y, m.mean[2] / 2};
    for (int j = 0; j < 3; ++j) b.size[j] = m.mean[j] * pmath::exp(0.1 * fr.normal());
    b.yaw = fr.uniform(-pmath::kPi, pmath::kPi);
    const double vx = fr.normal(0.0, 1.0), vy = fr.normal(0.0, 1.0);
    b.velocity = {vx, vy};
    b.name = cls;
    b.score = std::min(p_.fp_score_min + fr.exponential(p_.fp_score_tail_mean), 0.95);
    b.tracking_id = next_id_++;
    out.push_back(b);
  }
  // Descending score; ties by generation order (a strict total order, the same on every platform).
  std::vector<std::size_t> order(out.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return out[a].score > out[b].score || (out[a].score == out[b].score && a < b);
  });
  std::vector<CameraBox> sorted;
  sorted.reserve(out.size());
  for (std::size_t i : order) sorted.push_back(out[i]);
  return sorted;
}

}  // namespace scoretrack::sim
