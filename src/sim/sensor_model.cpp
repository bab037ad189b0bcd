#include "sensor_model.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "scoretrack/sim/portable_math.hpp"

namespace scoretrack::sim {
namespace {

// Mean radar returns of an unoccluded object at distance 0 (decaying with exp(-d / 35 m)).
double radar_rate(Category c) {
  switch (c) {
    case Category::car:
    case Category::emergency_police:
      return 4.0;
    case Category::truck:
    case Category::bus_rigid:
    case Category::bus_bendy:
    case Category::trailer:
    case Category::construction:
    case Category::emergency_ambulance:
      return 8.0;
    case Category::bicycle:
    case Category::motorcycle:
      return 1.0;
    case Category::barrier:
      return 0.8;
    case Category::bicycle_rack:
      return 0.5;
    default:
      return 0.3;
  }
}

struct Interval {
  double lo, hi;
};

// Fraction of [-half, half] covered by the union of the intervals.
double covered_fraction(std::vector<Interval>& cover, double half) {
  if (cover.empty() || half <= 0.0) return 0.0;
  std::sort(cover.begin(), cover.end(), [](const Interval& a, const Interval& b) {
    return a.lo < b.lo || (a.lo == b.lo && a.hi < b.hi);
  });
  double total = 0.0, lo = cover[0].lo, hi = cover[0].hi;
  for (std::size_t i = 1; i < cover.size(); ++i) {
    if (cover[i].lo > hi) {
      total += hi - lo;
      lo = cover[i].lo;
      hi = cover[i].hi;
    } else {
      hi = std::max(hi, cover[i].hi);
    }
  }
  total += hi - lo;
  return std::min(1.0, total / (2.0 * half));
}

std::uint8_t visibility_bin(double v) {
  if (v < 0.4) return 1;
  if (v < 0.6) return 2;
  if (v < 0.8) return 3;
  return 4;
}

}  // namespace

void observe_scene(const WorldParams& p, SceneWorld& world, Rng rng) {
  const std::size_t n = world.agents.size();
  std::vector<Rng> agent_rng;
  std::vector<double> range(n), structure_mean(n), structure(n);
  agent_rng.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    agent_rng.push_back(rng.fork(i));
    Rng& r = agent_rng.back();
    range[i] = r.uniform(p.annotation_range_min, p.annotation_range_max);
    structure_mean[i] = r.bernoulli(p.structure_occlusion_probability) ? r.uniform(0.1, 0.8) : 0.0;
    structure[i] = structure_mean[i];
  }
  std::vector<double> bearing(n), half_width(n), dist(n), projected(n);
  std::vector<Interval> cover;
  for (std::size_t k = 0; k < world.timestamps_us.size(); ++k) {
    const Vec2 lidar = lidar_position(world, k);
    for (std::size_t i = 0; i < n; ++i) {
      AgentFrame& f = world.agents[i].frames[k];
      Rng& r = agent_rng[i];
      f.x += p.annotation_jitter * r.normal();
      f.y += p.annotation_jitter * r.normal();
      const double dx = f.x - lidar[0], dy = f.y - lidar[1];
      dist[i] = pmath::hypot(dx, dy);
      bearing[i] = pmath::atan2(dy, dx);
      // Half the width the box presents to the lidar, as an angle.
      const Vec3& s = world.agents[i].size;
      const double rel = f.yaw - bearing[i];
      projected[i] = std::fabs(s[1] * pmath::sin(rel)) + std::fabs(s[0] * pmath::cos(rel));
      half_width[i] = pmath::atan(0.5 * projected[i] / std::max(dist[i], 0.5));
      const double innovation = p.structure_occlusion_sigma * r.normal();
      structure[i] = std::clamp(structure_mean[i] +
                                    p.structure_occlusion_correlation * (structure[i] - structure_mean[i]) +
                                    (structure_mean[i] > 0.0 ? innovation : 0.0),
                                0.0, 1.0);
    }
    for (std::size_t i = 0; i < n; ++i) {
      AgentFrame& f = world.agents[i].frames[k];
      Rng& r = agent_rng[i];
      const Agent& agent = world.agents[i];
      f.distance = dist[i];
      // Objects closer to the lidar and at least 0.8 times as tall hide the part of this one's bearing
      // interval they cover.
      cover.clear();
      for (std::size_t j = 0; j < n; ++j) {
        if (j == i || dist[j] >= dist[i] || world.agents[j].size[2] < 0.8 * agent.size[2]) continue;
        if (world.agents[j].category == Category::bicycle_rack) continue;  // racks are see-through
        const double delta = pmath::wrap_angle(bearing[j] - bearing[i]);
        const double lo = std::max(delta - half_width[j], -half_width[i]);
        const double hi = std::min(delta + half_width[j], half_width[i]);
        if (lo < hi) cover.push_back({lo, hi});
      }
      // Gaps (windows, under bodies, between legs) let some beams through even a fully covered bearing.
      const double by_objects = 0.85 * covered_fraction(cover, half_width[i]);
      // Structure needs room between lidar and object: its effect grows with distance up to 30 m.
      const double by_structure = structure[i] * std::min(1.0, dist[i] / 30.0);
      f.visible_fraction = (1.0 - by_objects) * (1.0 - by_structure);
      f.annotated = dist[i] <= range[i];

      const double d = std::max(dist[i], 2.0);
      const double lambda =
          p.lidar_points_scale * agent.size[2] * projected[i] * f.visible_fraction / (d * d);
      const double beams = agent.size[2] / (d * p.lidar_beam_spacing);
      const bool between_beams = beams < 1.0 && !r.bernoulli(beams);
      const auto lidar_pts = r.poisson(lambda);
      f.lidar_pts = between_beams ? 0u : static_cast<std::uint32_t>(lidar_pts);
      f.radar_pts = static_cast<std::uint32_t>(
          r.poisson(radar_rate(agent.category) * f.visible_fraction * pmath::exp(-dist[i] / 35.0)));
      f.visibility = visibility_bin(std::clamp(f.visible_fraction + 0.08 * r.normal(), 0.0, 1.0));
    }
  }
}

}  // namespace scoretrack::sim
