#include "scoretrack/sim/detector.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "scoretrack/sim/bev_overlap.hpp"
#include "scoretrack/sim/portable_math.hpp"

namespace scoretrack::sim {
namespace {

using pmath::kPi;

Category typical_category(ObjectClass c) {
  switch (c) {
    case ObjectClass::car:
      return Category::car;
    case ObjectClass::truck:
      return Category::truck;
    case ObjectClass::bus:
      return Category::bus_rigid;
    case ObjectClass::trailer:
      return Category::trailer;
    case ObjectClass::construction_vehicle:
      return Category::construction;
    case ObjectClass::pedestrian:
      return Category::pedestrian_adult;
    case ObjectClass::motorcycle:
      return Category::motorcycle;
    case ObjectClass::bicycle:
      return Category::bicycle;
    case ObjectClass::barrier:
      return Category::barrier;
    case ObjectClass::traffic_cone:
      return Category::trafficcone;
  }
  return Category::car;
}

bool is_vehicle(ObjectClass c) {
  return c == ObjectClass::car || c == ObjectClass::truck || c == ObjectClass::bus ||
         c == ObjectClass::trailer || c == ObjectClass::construction_vehicle;
}

// Sizes are stored as float (CenterPoint's are float32). A double->float->double round trip in place was
// not reliable: GCC 12 at -O2/-O3 dropped the rounding for some lanes, making build types disagree.
void set_size(Detection& det, const Vec3& size) {
  for (int j = 0; j < 3; ++j) det.size[j] = static_cast<float>(size[j]);
}

// Position of a global point in the LIDAR_TOP frame of key frame k (xy only).
Vec2 to_lidar_frame(const SceneWorld& world, std::size_t k, double x, double y) {
  const Vec2 origin = lidar_position(world, k);
  const double yaw = world.ego[k].yaw + world.lidar_yaw;
  const double c = pmath::cos(yaw), s = pmath::sin(yaw);
  const double dx = x - origin[0], dy = y - origin[1];
  return {c * dx + s * dy, -s * dx + c * dy};
}

Vec2 from_lidar_frame(const SceneWorld& world, std::size_t k, double lx, double ly) {
  const Vec2 origin = lidar_position(world, k);
  const double yaw = world.ego[k].yaw + world.lidar_yaw;
  const double c = pmath::cos(yaw), s = pmath::sin(yaw);
  return {origin[0] + c * lx - s * ly, origin[1] + s * lx + c * ly};
}

}  // namespace

DetectorModel::DetectorModel(const DetectorParams& params, const SceneWorld& world, Rng rng)
    : p_(params), world_(world), rng_(rng) {
  tracks_.reserve(world.agents.size());
  for (std::size_t i = 0; i < world.agents.size(); ++i) tracks_.push_back(Track{rng.fork(i + 1)});
  for (auto& t : tracks_) {
    for (auto& v : t.centre_noise) v = t.rng.normal();
    for (auto& v : t.size_noise) v = t.rng.normal();
    t.yaw_noise = t.rng.normal();
    t.vx_noise = t.rng.normal();
    t.vy_noise = t.rng.normal();
    t.score_noise = t.rng.normal();
    t.detect_noise = t.rng.normal();
  }
  Rng ph = rng.fork(0xFA4705);
  const auto n = ph.poisson(p_.phantoms_per_scene);
  for (std::uint64_t i = 0; i < n; ++i) {
    const std::size_t k = ph.below(world.ego.size());
    const double r = ph.uniform(8.0, 45.0), a = ph.uniform(-kPi, kPi);
    const double u = ph.uniform();
    const ObjectClass cls = u < 0.5   ? ObjectClass::car
                            : u < 0.7 ? ObjectClass::barrier
                            : u < 0.9 ? ObjectClass::pedestrian
                                      : ObjectClass::traffic_cone;
    const SizeModel m = category_size(typical_category(cls));
    const double x = world.ego[k].x + r * pmath::cos(a), y = world.ego[k].y + r * pmath::sin(a);
    phantoms_.push_back({{x, y, m.mean[2] / 2},
                         m.mean,
                         ph.uniform(-kPi, kPi),
                         cls,
                         ph.normal(p_.phantom_score_logit_mean, 0.8)});
  }
}

double DetectorModel::ar1(double previous, double rho, Rng& rng) {
  return rho * previous + std::sqrt(1.0 - rho * rho) * rng.normal();
}

void DetectorModel::detect_object(std::size_t i, std::size_t k, std::vector<Detection>& out) {
  const Agent& agent = world_.agents[i];
  const AgentFrame& f = agent.frames[k];
  Track& t = tracks_[i];
  // The per-object memory advances every frame, seen or not, so a burst can span frames out of range.
  t.bad = t.bad ? !t.rng.bernoulli(p_.burst_exit) : t.rng.bernoulli(p_.burst_enter);
  for (auto& v : t.centre_noise) v = ar1(v, p_.noise_correlation, t.rng);
  for (auto& v : t.size_noise) v = ar1(v, p_.noise_correlation, t.rng);
  t.yaw_noise = ar1(t.yaw_noise, p_.noise_correlation, t.rng);
  t.vx_noise = ar1(t.vx_noise, p_.noise_correlation, t.rng);
  t.vy_noise = ar1(t.vy_noise, p_.noise_correlation, t.rng);
  t.score_noise = ar1(t.score_noise, p_.score_correlation, t.rng);
  t.detect_noise = ar1(t.detect_noise, p_.detection_correlation, t.rng);
  const double draw = pmath::sigmoid(1.702 * t.detect_noise);

  const DetectorView view = detector_view(agent.category);
  if (!view.seen_as) return;
  const Vec2 local = to_lidar_frame(world_, k, f.x, f.y);
  if (std::fabs(local[0]) > p_.range_half_width || std::fabs(local[1]) > p_.range_half_width) return;
  ObjectClass cls = *view.seen_as;
  const DetectorClassParams& cp = p_.per_class[class_index(cls)];
  const double d = f.distance;
  const double distance_factor = 1.0 / (1.0 + pmath::exp((d - cp.range50) / cp.range_width));
  const double occlusion_factor =
      f.visible_fraction > 0.0 ? pmath::exp(p_.occlusion_exponent * pmath::log(f.visible_fraction)) : 0.0;
  const std::uint32_t pts = f.lidar_pts;
  const double points_factor =
      pts == 0 ? p_.zero_points_recall : 1.0 - pmath::exp(-static_cast<double>(pts) / p_.points_scale);
  const double p = cp.max_recall * view.recall_factor * distance_factor * occlusion_factor * points_factor;
  if (draw >= (t.bad ? p * p_.burst_recall : p)) return;

  const double z = pmath::logit(std::clamp(p, 0.02, 0.98));
  const double score =
      pmath::sigmoid(p_.score_bias + p_.score_slope * z + cp.score_offset + p_.score_sigma * t.score_noise);
  if (score < p_.score_threshold) return;

  const double s = p_.noise_scale;
  const double sigma_c = (cp.centre_sigma0 + cp.centre_sigma_per_m * d) * s * p_.position_error_scale;
  const bool vehicle = is_vehicle(cls);
  const double along = t.centre_noise[0] * sigma_c * (vehicle ? 1.3 : 1.0);
  const double across = t.centre_noise[1] * sigma_c * (vehicle ? 0.8 : 1.0);
  const double cy = pmath::cos(f.yaw), sy = pmath::sin(f.yaw);
  Detection det;
  det.agent = static_cast<std::int32_t>(i);
  det.translation = {
      f.x + along * cy - across * sy, f.y + along * sy + across * cy,
      f.z + t.centre_noise[2] * (p_.z_sigma0 + p_.z_sigma_per_m * d) * s * p_.position_error_scale};
  if (p_.depth_sigma_per_m > 0.0) {
    // Along the ray from the sensor: a camera's depth error grows with the range.
    t.depth_noise = ar1(t.depth_noise, p_.noise_correlation, t.rng);
    const double r = pmath::hypot(local[0], local[1]);
    if (r > 0.0) {
      const Vec2 ray = from_lidar_frame(world_, k, local[0] / r, local[1] / r);
      const Vec2 origin = from_lidar_frame(world_, k, 0.0, 0.0);
      const double shift = t.depth_noise * p_.depth_sigma_per_m * d;
      det.translation[0] += (ray[0] - origin[0]) * shift;
      det.translation[1] += (ray[1] - origin[1]) * shift;
    }
  }
  const double sigma_size = (p_.size_sigma0 + p_.size_sigma_per_m * d) * s;
  Vec3 size{};
  for (int j = 0; j < 3; ++j) size[j] = agent.size[j] * pmath::exp(t.size_noise[j] * sigma_size);
  set_size(det, size);
  double yaw = f.yaw + t.yaw_noise * (cp.yaw_sigma0 + cp.yaw_sigma_per_m * d) * s;
  if (t.rng.bernoulli(cp.flip_probability)) yaw += kPi;
  det.yaw = pmath::wrap_angle(yaw);
  const double speed = pmath::hypot(f.vx, f.vy);
  const double sigma_v =
      (p_.velocity_sigma0 + p_.velocity_sigma_per_m * d + p_.velocity_sigma_per_speed * speed) * s *
      p_.velocity_error_scale;
  det.velocity = {f.vx + t.vx_noise * sigma_v, f.vy + t.vy_noise * sigma_v};
  if (p_.velocity_missing_probability > 0.0 && t.rng.bernoulli(p_.velocity_missing_probability))
    det.velocity = {0.0, 0.0};
  det.score = static_cast<float>(score);

  const bool confused = cp.confused_with && t.rng.bernoulli(cp.confusion_probability);
  if (confused) cls = *cp.confused_with;
  det.name = cls;
  out.push_back(det);
  if (!confused && cp.confused_with && t.rng.bernoulli(p_.double_label_probability)) {
    Detection other = det;
    other.name = *cp.confused_with;
    other.score = static_cast<float>(score * t.rng.uniform(0.2, 0.6));
    if (other.score >= p_.score_threshold) out.push_back(other);
  }
  if (t.rng.bernoulli(p_.duplicate_probability)) {
    Detection dup = det;
    dup.translation[0] += t.rng.normal(0.0, 0.5);
    dup.translation[1] += t.rng.normal(0.0, 0.5);
    dup.score = static_cast<float>(score * t.rng.uniform(0.2, 0.5));
    if (dup.score >= p_.score_threshold) out.push_back(dup);
  }
}

void DetectorModel::add_false_positives(std::size_t k, Rng& rng, std::vector<Detection>& out) {
  // Anchors for the false positives that cluster around real objects (heatmap side lobes, split boxes).
  std::vector<std::size_t> near;
  for (std::size_t i = 0; i < world_.agents.size(); ++i) {
    const AgentFrame& f = world_.agents[i].frames[k];
    const Vec2 local = to_lidar_frame(world_, k, f.x, f.y);
    if (std::fabs(local[0]) <= p_.range_half_width && std::fabs(local[1]) <= p_.range_half_width)
      near.push_back(i);
  }
  // Arguments are drawn into named locals first: the evaluation order of call arguments is unspecified.
  const auto make = [&](ObjectClass cls, const Vec3& at, const Vec2& velocity, double score) {
    const SizeModel m = category_size(typical_category(cls));
    Detection det;
    det.name = cls;
    det.translation = at;
    Vec3 size{};
    for (int j = 0; j < 3; ++j) size[j] = m.mean[j] * pmath::exp(0.1 * rng.normal());
    set_size(det, size);
    det.yaw = rng.uniform(-kPi, kPi);
    det.velocity = velocity;
    det.score = static_cast<float>(std::min(score, 0.999));
    out.push_back(det);
  };
  const auto uniform_point = [&] {
    const double w = p_.range_half_width;
    const double lx = rng.uniform(-w, w);
    const double ly = rng.uniform(-w, w);
    return from_lidar_frame(world_, k, lx, ly);
  };
  std::array<std::vector<ObjectClass>, kNumHeads> head_classes;
  for (std::size_t c = 0; c < kNumDetectionClasses; ++c) {
    head_classes[centerpoint_head(static_cast<ObjectClass>(c))].push_back(static_cast<ObjectClass>(c));
  }
  const auto pick_class = [&](const std::vector<ObjectClass>& classes) {
    double total = 0.0;
    for (const auto c : classes) total += p_.per_class[class_index(c)].fp_class_weight;
    double u = rng.uniform() * total;
    for (const auto c : classes) {
      u -= p_.per_class[class_index(c)].fp_class_weight;
      if (u < 0.0) return c;
    }
    return classes.back();
  };
  for (std::size_t h = 0; h < kNumHeads; ++h) {
    const auto n = rng.poisson(p_.false_positives_per_head);
    for (std::uint64_t i = 0; i < n; ++i) {
      const ObjectClass cls = pick_class(head_classes[h]);
      const double score = p_.score_threshold + rng.exponential(p_.fp_score_tail_mean);
      if (!near.empty() && rng.bernoulli(p_.fp_near_object_fraction)) {
        const AgentFrame& f = world_.agents[near[rng.below(near.size())]].frames[k];
        const Vec3 at{f.x + rng.normal(0.0, 1.5), f.y + rng.normal(0.0, 1.5), f.z + rng.normal(0.0, 0.3)};
        const Vec2 velocity{f.vx + rng.normal(0.0, 0.5), f.vy + rng.normal(0.0, 0.5)};
        make(cls, at, velocity, score);
      } else {
        const Vec2 at = uniform_point();
        const Vec3 centre{at[0], at[1],
                          category_size(typical_category(cls)).mean[2] / 2 + rng.normal(0.0, 0.3)};
        const Vec2 velocity{rng.normal(0.0, 0.3), rng.normal(0.0, 0.3)};
        make(cls, centre, velocity, score);
      }
    }
  }
  std::vector<ObjectClass> all;
  for (std::size_t c = 0; c < kNumDetectionClasses; ++c) all.push_back(static_cast<ObjectClass>(c));
  const auto confident = rng.poisson(p_.confident_false_positives);
  for (std::uint64_t i = 0; i < confident; ++i) {
    const ObjectClass cls = pick_class(all);
    const Vec2 at = uniform_point();
    const Vec3 centre{at[0], at[1], category_size(typical_category(cls)).mean[2] / 2 + rng.normal(0.0, 0.2)};
    const Vec2 velocity{rng.normal(0.0, 0.5), rng.normal(0.0, 0.5)};
    const double score = rng.uniform(0.3, 0.8);
    make(cls, centre, velocity, score);
  }
  for (const Phantom& ph : phantoms_) {
    const Vec2 local = to_lidar_frame(world_, k, ph.translation[0], ph.translation[1]);
    if (std::fabs(local[0]) > p_.range_half_width || std::fabs(local[1]) > p_.range_half_width) continue;
    if (!rng.bernoulli(p_.phantom_recall)) continue;
    const double score = pmath::sigmoid(ph.score_logit + 0.5 * rng.normal());
    if (score < p_.score_threshold) continue;
    Detection det;
    det.name = ph.name;
    det.translation = {ph.translation[0] + rng.normal(0.0, 0.15), ph.translation[1] + rng.normal(0.0, 0.15),
                       ph.translation[2]};
    set_size(det, ph.size);
    det.yaw = pmath::wrap_angle(ph.yaw + rng.normal(0.0, 0.05));
    det.velocity = {rng.normal(0.0, 0.2), rng.normal(0.0, 0.2)};
    det.score = static_cast<float>(score);
    out.push_back(det);
  }
}

std::vector<Detection> DetectorModel::detect(std::size_t k, std::size_t max_boxes) {
  std::vector<Detection> candidates;
  candidates.reserve(700);
  for (std::size_t i = 0; i < world_.agents.size(); ++i) detect_object(i, k, candidates);
  Rng frame_rng = rng_.fork(0x5A3B1E00 + k);
  add_false_positives(k, frame_rng, candidates);

  // Within a head: descending score; ties by generation order, which makes the order a strict total
  // order (any sort algorithm gives the same result on every platform).
  std::array<std::vector<std::uint32_t>, kNumHeads> heads;
  for (std::uint32_t i = 0; i < candidates.size(); ++i)
    heads[centerpoint_head(candidates[i].name)].push_back(i);
  const auto by_score = [&](std::uint32_t a, std::uint32_t b) {
    return candidates[a].score > candidates[b].score || (candidates[a].score == candidates[b].score && a < b);
  };
  const auto rect = [&](std::uint32_t i) {
    const Detection& d = candidates[i];
    return BevRect{{d.translation[0], d.translation[1]}, d.size[0], d.size[1], d.yaw};
  };
  std::size_t total = 0;
  for (auto& h : heads) {
    std::sort(h.begin(), h.end(), by_score);
    // CenterPoint's post-processing: rotated BEV NMS inside a head (across its classes), then the
    // per-head box limit. Side lobes and duplicates overlapping a better box are suppressed.
    std::vector<std::uint32_t> kept;
    std::vector<BevRect> kept_rects;
    for (const auto i : h) {
      if (kept.size() == p_.max_per_head) break;
      const BevRect r = rect(i);
      bool suppressed = false;
      for (const auto& k : kept_rects) {
        if (bev_iou(r, k) > p_.nms_iou_threshold) {
          suppressed = true;
          break;
        }
      }
      if (suppressed) continue;
      kept.push_back(i);
      kept_rects.push_back(r);
    }
    h = std::move(kept);
    total += h.size();
  }
  std::vector<char> keep(candidates.size(), 1);
  if (total > max_boxes) {
    std::vector<std::uint32_t> kept;
    for (const auto& h : heads) kept.insert(kept.end(), h.begin(), h.end());
    std::sort(kept.begin(), kept.end(), by_score);
    for (std::size_t i = max_boxes; i < kept.size(); ++i) keep[kept[i]] = 0;
  }
  std::vector<Detection> out;
  out.reserve(std::min(total, max_boxes));
  for (const auto& h : heads) {
    for (const auto i : h) {
      if (keep[i] && candidates[i].score >= p_.min_output_score) out.push_back(candidates[i]);
    }
  }
  return out;
}

}  // namespace scoretrack::sim

namespace scoretrack::sim {

std::string_view centerpoint_attribute(ObjectClass c, Vec2 velocity) {
  const double speed = std::sqrt(velocity[0] * velocity[0] + velocity[1] * velocity[1]);
  using C = ObjectClass;
  if (speed > 0.2) {
    if (c == C::car || c == C::construction_vehicle || c == C::bus || c == C::truck || c == C::trailer) {
      return "vehicle.moving";
    }
    if (c == C::bicycle || c == C::motorcycle) return "cycle.with_rider";
  } else {
    if (c == C::pedestrian) return "pedestrian.standing";
    if (c == C::bus) return "vehicle.stopped";
  }
  // The most frequent attribute of the class in CenterPoint's hard-coded histogram; barrier and cone
  // have all-zero counts there, so the first key (cycle.with_rider) wins.
  switch (c) {
    case C::car:
    case C::truck:
    case C::trailer:
    case C::construction_vehicle:
      return "vehicle.parked";
    case C::bus:
      return "vehicle.moving";
    case C::bicycle:
    case C::motorcycle:
      return "cycle.without_rider";
    case C::pedestrian:
      return "pedestrian.moving";
    case C::barrier:
    case C::traffic_cone:
      return "cycle.with_rider";
  }
  return "";
}

}  // namespace scoretrack::sim
