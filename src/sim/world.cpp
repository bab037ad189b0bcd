#include "scoretrack/sim/world.hpp"

#include <algorithm>
#include <cmath>

#include "kinematics.hpp"
#include "scoretrack/sim/portable_math.hpp"
#include "sensor_model.hpp"

namespace scoretrack::sim {
namespace {

using pmath::kPi;

enum class Kind { vehicle, cycle, pedestrian, other };

Kind kind_of(Category c) {
  switch (c) {
    case Category::car:
    case Category::truck:
    case Category::bus_rigid:
    case Category::bus_bendy:
    case Category::trailer:
    case Category::construction:
    case Category::emergency_ambulance:
    case Category::emergency_police:
      return Kind::vehicle;
    case Category::bicycle:
    case Category::motorcycle:
      return Kind::cycle;
    case Category::pedestrian_adult:
    case Category::pedestrian_child:
    case Category::pedestrian_construction_worker:
    case Category::pedestrian_police_officer:
      return Kind::pedestrian;
    default:
      return Kind::other;
  }
}

// The attribute annotators would give an object of this kind moving at `speed`.
Attribute moving_attribute(Kind kind, double speed) {
  switch (kind) {
    case Kind::vehicle:
      return speed > 0.3 ? Attribute::vehicle_moving : Attribute::vehicle_stopped;
    case Kind::cycle:
      return Attribute::cycle_with_rider;
    case Kind::pedestrian:
      return speed > 0.3 ? Attribute::pedestrian_moving : Attribute::pedestrian_standing;
    default:
      return Attribute::none;
  }
}

// Places objects of one scene around the ego's route and moves them.
class SceneBuilder {
 public:
  SceneBuilder(const WorldParams& params, const SceneSetup& setup, const Rng& root, SceneWorld& world)
      : p_(params), setup_(setup), root_(root), world_(world), place_(root.fork(3)) {}

  void build();

 private:
  struct RoadPose {
    double x, y, heading;
  };
  RoadPose on_road(double s, double lateral) const {
    const PathPoint c = path_at(path_, s);
    return {c.x - lateral * pmath::sin(c.yaw), c.y + lateral * pmath::cos(c.yaw), c.yaw};
  }
  double random_s() { return place_.uniform(-40.0, path_length_ + 60.0); }
  // +1: the side of oncoming traffic (left in Boston, right in Singapore), as a sign of the lateral offset.
  double oncoming_side() const { return setup_left_hand_ ? -1.0 : 1.0; }
  double random_side() { return place_.bernoulli(0.5) ? 1.0 : -1.0; }
  std::uint64_t count(double mean) { return place_.poisson(mean * p_.density); }

  Vec3 sample_size(Category c);
  double ground(double x, double y) const {
    return ground0_ + ground_a_ * (x - setup_.origin_x) + ground_b_ * (y - setup_.origin_y);
  }
  Agent& add_agent(Category c, Vec3 size);
  std::size_t add_static(Category c, double x, double y, double yaw, Attribute attribute,
                         const Vec3* size = nullptr);
  std::size_t add_moving(Category c, const DrivePlan& plan, KinematicState start);
  void add_trailer_behind(std::size_t truck);

  void make_ego();
  void add_driving_vehicles();
  void add_queued_vehicles();
  void add_parked_vehicles();
  void add_truck_trailers();
  void add_pedestrian_groups();
  void add_cycles();
  void add_bicycle_racks();
  void add_construction_zone();
  void add_scattered_static();
  Category random_vehicle_category();
  DrivePlan vehicle_plan(double cruise);

  const WorldParams& p_;
  const SceneSetup& setup_;
  const Rng& root_;
  SceneWorld& world_;
  Rng place_;
  bool setup_left_hand_ = false;
  std::vector<double> times_;
  std::vector<PathPoint> path_;
  double path_length_ = 0.0;
  double ego_cruise_ = 0.0;
  double ground0_ = 0.0, ground_a_ = 0.0, ground_b_ = 0.0;
};

Vec3 SceneBuilder::sample_size(Category c) {
  const SizeModel m = category_size(c);
  Vec3 s{};
  for (int i = 0; i < 3; ++i) s[i] = std::max(0.3 * m.mean[i], m.mean[i] + m.sigma[i] * place_.normal());
  return s;
}

Agent& SceneBuilder::add_agent(Category c, Vec3 size) {
  Agent& a = world_.agents.emplace_back();
  a.category = c;
  a.size = size;
  a.frames.resize(times_.size());
  return a;
}

std::size_t SceneBuilder::add_static(Category c, double x, double y, double yaw, Attribute attribute,
                                     const Vec3* size) {
  Agent& a = add_agent(c, size ? *size : sample_size(c));
  a.is_static = true;
  const double z = ground(x, y) + a.size[2] / 2;
  for (auto& f : a.frames) {
    f.x = x;
    f.y = y;
    f.z = z;
    f.yaw = pmath::wrap_angle(yaw);
    f.attribute = attribute;
  }
  return world_.agents.size() - 1;
}

std::size_t SceneBuilder::add_moving(Category c, const DrivePlan& plan, KinematicState start) {
  const std::size_t index = world_.agents.size();
  Rng motion = root_.fork(1000 + index);
  const auto states = drive(plan, start, times_, motion);
  Agent& a = add_agent(c, sample_size(c));
  const Kind kind = kind_of(c);
  for (std::size_t k = 0; k < states.size(); ++k) {
    auto& f = a.frames[k];
    const auto& st = states[k];
    f.x = st.x;
    f.y = st.y;
    f.z = ground(st.x, st.y) + a.size[2] / 2;
    f.yaw = pmath::wrap_angle(st.yaw);
    f.vx = st.v * pmath::cos(st.yaw);
    f.vy = st.v * pmath::sin(st.yaw);
    f.attribute = moving_attribute(kind, st.v);
  }
  return index;
}

// A trailer hitched behind a truck: rigidly attached (the combos are not given turns).
void SceneBuilder::add_trailer_behind(std::size_t truck) {
  const Vec3 size = sample_size(Category::trailer);
  const Agent truck_copy = world_.agents[truck];
  Agent& a = add_agent(Category::trailer, size);
  const double gap = truck_copy.size[1] / 2 + size[1] / 2 + 0.3;
  for (std::size_t k = 0; k < a.frames.size(); ++k) {
    const auto& t = truck_copy.frames[k];
    auto& f = a.frames[k];
    f = t;
    f.x = t.x - gap * pmath::cos(t.yaw);
    f.y = t.y - gap * pmath::sin(t.yaw);
    f.z = ground(f.x, f.y) + size[2] / 2;
  }
}

void SceneBuilder::make_ego() {
  Rng ego = root_.fork(2);
  DrivePlan plan;
  if (!ego.bernoulli(p_.ego_stationary_probability)) {
    plan.cruise_speed = ego.uniform(p_.ego_speed_min, p_.ego_speed_max);
    plan.initial_speed = plan.cruise_speed * ego.uniform(0.3, 1.0);
    if (ego.bernoulli(p_.ego_stop_probability)) {
      plan.stop_at = ego.uniform(3.0, 14.0);
      plan.stop_wait = ego.uniform(2.0, 8.0);
    }
    if (ego.bernoulli(p_.ego_turn_probability)) {
      plan.turn_at = ego.uniform(2.0, 15.0);
      plan.turn_angle = (ego.bernoulli(0.5) ? 1.0 : -1.0) * kPi / 2;
      plan.turn_radius = ego.uniform(10.0, 25.0);
      plan.turn_speed = ego.uniform(4.0, 7.0);
    }
  }
  ego_cruise_ = plan.cruise_speed;
  KinematicState start{setup_.origin_x, setup_.origin_y, ego.uniform(-kPi, kPi), plan.initial_speed};
  const auto states = drive(plan, start, times_, ego, &path_);
  path_length_ = path_.back().s;
  for (const auto& st : states) world_.ego.push_back({st.x, st.y, pmath::wrap_angle(st.yaw)});
}

Category SceneBuilder::random_vehicle_category() {
  const double u = place_.uniform();
  if (u < 0.75) return Category::car;
  if (u < 0.92) return Category::truck;
  if (u < 0.955) return Category::bus_rigid;
  if (u < 0.96) return Category::bus_bendy;
  return Category::construction;
}

DrivePlan SceneBuilder::vehicle_plan(double cruise) {
  DrivePlan plan;
  plan.cruise_speed = cruise;
  plan.initial_speed = cruise * place_.uniform(0.5, 1.0);
  plan.accel = place_.uniform(1.0, 2.5);
  if (place_.bernoulli(p_.vehicle_stop_probability)) {
    plan.stop_at = place_.uniform(0.0, 16.0);
    plan.stop_wait = place_.uniform(1.0, 12.0);
  }
  if (place_.bernoulli(p_.vehicle_turn_probability)) {
    plan.turn_at = place_.uniform(0.0, 15.0);
    plan.turn_angle = (place_.bernoulli(0.5) ? 1.0 : -1.0) * kPi / 2;
    plan.turn_radius = place_.uniform(8.0, 20.0);
    plan.turn_speed = place_.uniform(3.0, 6.0);
  }
  return plan;
}

void SceneBuilder::add_driving_vehicles() {
  const auto n = count(p_.driving_vehicles);
  for (std::uint64_t i = 0; i < n; ++i) {
    const Category c = random_vehicle_category();
    const double u = place_.uniform();
    double s = random_s(), lateral, heading_offset = 0.0;
    double cruise = place_.uniform(4.0, 14.0);
    if (u < 0.25) {  // cross traffic at an intersection along the route
      const RoadPose at = on_road(s, 0.0);
      const double side = random_side();
      const RoadPose start = {at.x - side * place_.uniform(15.0, 40.0) * pmath::sin(at.heading),
                              at.y + side * place_.uniform(15.0, 40.0) * pmath::cos(at.heading), at.heading};
      add_moving(c, vehicle_plan(cruise), {start.x, start.y, start.heading - side * kPi / 2, cruise});
      continue;
    }
    if (u < 0.6) {  // oncoming lanes
      lateral = oncoming_side() * (place_.bernoulli(0.7) ? 3.5 : 7.0);
      lateral += place_.normal(0, 0.3);
      heading_offset = kPi;
    } else if (u < 0.8) {  // the ego's lane, ahead or behind, at a similar speed
      lateral = place_.normal(0, 0.2);
      s = place_.bernoulli(0.7) ? place_.uniform(12.0, path_length_ + 50.0) : place_.uniform(-40.0, -10.0);
      cruise = std::max(2.0, ego_cruise_ * place_.uniform(0.85, 1.2));
    } else {  // the neighbouring lane in the ego's direction
      lateral = -oncoming_side() * 3.5 + place_.normal(0, 0.3);
    }
    const RoadPose at = on_road(s, lateral);
    DrivePlan plan = vehicle_plan(cruise);
    add_moving(c, plan,
               {at.x, at.y, at.heading + heading_offset + place_.normal(0, 0.03), plan.initial_speed});
  }
}

void SceneBuilder::add_queued_vehicles() {
  const auto n = count(p_.queued_vehicles);
  for (std::uint64_t i = 0; i < n; ++i) {
    const Category c = random_vehicle_category();
    const bool oncoming = place_.bernoulli(0.5);
    const double lateral = (oncoming ? oncoming_side() : -oncoming_side()) * 3.5 * place_.uniform(0.0, 1.0);
    const RoadPose at = on_road(place_.uniform(10.0, path_length_ + 50.0), lateral);
    DrivePlan plan;
    plan.cruise_speed = place_.uniform(4.0, 10.0);
    plan.stop_at = 0.0;
    plan.stop_wait = place_.uniform(0.0, 40.0);  // beyond the scene's 20 s: stopped throughout
    add_moving(c, plan, {at.x, at.y, at.heading + (oncoming ? kPi : 0.0) + place_.normal(0, 0.03), 0.0});
  }
}

void SceneBuilder::add_parked_vehicles() {
  const auto n = count(p_.parked_vehicles);
  for (std::uint64_t i = 0; i < n; ++i) {
    const double u = place_.uniform();
    const Category c = u < 0.8 ? Category::car : u < 0.94 ? Category::truck : Category::trailer;
    const double side = random_side();
    if (place_.bernoulli(0.1)) {  // a parking lot: perpendicular rows further off the road
      const double s = random_s();
      const RoadPose at = on_road(s, side * place_.uniform(12.0, 25.0));
      const double flip = place_.bernoulli(0.5) ? kPi : 0.0;
      const double yaw = at.heading + kPi / 2 + flip + place_.normal(0, 0.1);
      add_static(c, at.x, at.y, yaw, Attribute::vehicle_parked);
      continue;
    }
    const double s = random_s();
    const RoadPose at = on_road(s, side * place_.uniform(5.5, 7.5));
    const double flip = place_.bernoulli(0.3) ? kPi : 0.0;
    add_static(c, at.x, at.y, at.heading + flip + place_.normal(0, 0.05), Attribute::vehicle_parked);
  }
  if (place_.bernoulli(p_.emergency_vehicle_probability)) {
    const Category c = place_.bernoulli(0.7) ? Category::emergency_police : Category::emergency_ambulance;
    const double s = random_s(), side = random_side();
    const RoadPose at = on_road(s, side * place_.uniform(3.0, 7.0));
    const double cruise = place_.uniform(0.0, 12.0);
    DrivePlan plan = vehicle_plan(cruise);
    add_moving(c, plan, {at.x, at.y, at.heading, plan.initial_speed});
  }
}

void SceneBuilder::add_truck_trailers() {
  const auto n = count(p_.truck_trailer_combos);
  for (std::uint64_t i = 0; i < n; ++i) {
    const bool oncoming = place_.bernoulli(0.5);
    const RoadPose at = on_road(random_s(), (oncoming ? oncoming_side() : -oncoming_side()) * 3.5);
    DrivePlan plan = vehicle_plan(place_.uniform(3.0, 12.0));
    plan.turn_at = std::numeric_limits<double>::infinity();
    const std::size_t truck = add_moving(
        Category::truck, plan, {at.x, at.y, at.heading + (oncoming ? kPi : 0.0), plan.initial_speed});
    add_trailer_behind(truck);
  }
}

void SceneBuilder::add_pedestrian_groups() {
  const auto n = count(p_.pedestrian_groups);
  for (std::uint64_t g = 0; g < n; ++g) {
    const std::uint64_t members = 1 + std::min<std::uint64_t>(5, place_.poisson(p_.group_extra_members));
    const double side = random_side();
    const bool standing = place_.bernoulli(p_.standing_group_probability);
    const bool crossing = !standing && place_.bernoulli(0.15);
    const double s = random_s();
    const RoadPose at = on_road(s, side * (crossing ? place_.uniform(6.0, 8.0) : place_.uniform(7.5, 11.0)));
    double heading =
        crossing ? at.heading - side * kPi / 2 : at.heading + (place_.bernoulli(0.5) ? kPi : 0.0);
    DrivePlan plan;
    plan.accel = 0.8;
    plan.decel = 1.5;
    plan.yaw_wiggle = 0.05;
    if (!standing) {
      plan.cruise_speed = place_.uniform(0.9, 1.6);
      plan.initial_speed = plan.cruise_speed;
      if (place_.bernoulli(0.2)) {
        plan.stop_at = place_.uniform(0.0, 15.0);
        plan.stop_wait = place_.uniform(2.0, 8.0);
      }
    }
    for (std::uint64_t m = 0; m < members; ++m) {
      const double along = place_.normal(0.0, 0.7), across = place_.normal(0.0, 0.6);
      const double x = at.x + along * pmath::cos(heading) - across * pmath::sin(heading);
      const double y = at.y + along * pmath::sin(heading) + across * pmath::cos(heading);
      const double u = place_.uniform();
      Category c = u < 0.86    ? Category::pedestrian_adult
                   : u < 0.95  ? Category::pedestrian_child
                   : u < 0.96  ? Category::pedestrian_police_officer
                   : u < 0.975 ? Category::pedestrian_stroller
                   : u < 0.99  ? Category::pedestrian_wheelchair
                               : Category::pedestrian_personal_mobility;
      const double yaw = standing ? place_.uniform(-kPi, kPi) : heading;
      const std::size_t id = add_moving(c, plan, {x, y, yaw, plan.initial_speed});
      if (standing && kind_of(c) == Kind::pedestrian && place_.bernoulli(0.1)) {
        Agent& a = world_.agents[id];  // sitting on a bench or lying
        a.size[2] *= 0.7;
        for (auto& f : a.frames) {
          f.attribute = Attribute::pedestrian_sitting_lying_down;
          f.z = ground(f.x, f.y) + a.size[2] / 2;
        }
      }
    }
  }
  if (place_.bernoulli(p_.animal_probability)) {
    const double s = random_s(), side = random_side();
    const RoadPose at = on_road(s, side * place_.uniform(6.0, 12.0));
    DrivePlan plan;
    plan.cruise_speed = place_.uniform(0.0, 1.5);
    plan.initial_speed = plan.cruise_speed;
    plan.yaw_wiggle = 0.3;
    add_moving(Category::animal, plan, {at.x, at.y, place_.uniform(-kPi, kPi), plan.initial_speed});
  }
}

void SceneBuilder::add_cycles() {
  const auto riding = count(p_.riding_cycles);
  for (std::uint64_t i = 0; i < riding; ++i) {
    const bool bicycle = place_.bernoulli(0.6);
    const bool oncoming = place_.bernoulli(0.4);
    const double edge = bicycle ? place_.uniform(2.0, 4.5) : 3.5 * place_.uniform(0.3, 2.0);
    const RoadPose at = on_road(random_s(), (oncoming ? oncoming_side() : -oncoming_side()) * edge);
    DrivePlan plan = vehicle_plan(bicycle ? place_.uniform(2.5, 6.0) : place_.uniform(5.0, 12.0));
    plan.yaw_wiggle = 0.02;
    add_moving(bicycle ? Category::bicycle : Category::motorcycle, plan,
               {at.x, at.y, at.heading + (oncoming ? kPi : 0.0), plan.initial_speed});
  }
  const auto parked = count(p_.parked_cycles);
  for (std::uint64_t i = 0; i < parked; ++i) {
    const double s = random_s(), side = random_side();
    const RoadPose at = on_road(s, side * place_.uniform(7.0, 9.0));
    const Category c = place_.bernoulli(0.5) ? Category::bicycle : Category::motorcycle;
    add_static(c, at.x, at.y, at.heading + kPi / 2 + place_.normal(0, 0.2), Attribute::cycle_without_rider);
  }
}

// Racks along the sidewalk with bicycles (some motorcycles) parked across them, centres inside the rack.
void SceneBuilder::add_bicycle_racks() {
  const auto n = count(p_.bicycle_racks);
  for (std::uint64_t r = 0; r < n; ++r) {
    Vec3 size = sample_size(Category::bicycle_rack);
    size[1] = std::clamp(size[1], 2.5, 9.0);
    size[0] = std::clamp(size[0], 1.2, 2.5);
    const double s = random_s(), side = random_side();
    const RoadPose at = on_road(s, side * place_.uniform(8.0, 11.0));
    const double yaw = at.heading + place_.normal(0, 0.05);
    add_static(Category::bicycle_rack, at.x, at.y, yaw, Attribute::none, &size);
    const int slots = static_cast<int>((size[1] - 0.4) / 0.6);
    const double occupancy = place_.uniform(0.3, 0.9);
    for (int i = 0; i < slots; ++i) {
      if (!place_.bernoulli(occupancy)) continue;
      const double along = -size[1] / 2 + 0.2 + (i + 0.5) * 0.6;
      const double across = (size[0] / 2 - 0.3) * place_.uniform(-0.5, 0.5);
      const double x = at.x + along * pmath::cos(yaw) - across * pmath::sin(yaw);
      const double y = at.y + along * pmath::sin(yaw) + across * pmath::cos(yaw);
      const Category c = place_.bernoulli(0.9) ? Category::bicycle : Category::motorcycle;
      const double flip = place_.bernoulli(0.5) ? kPi : 0.0;
      add_static(c, x, y, yaw + kPi / 2 + flip + place_.normal(0, 0.1), Attribute::cycle_without_rider);
    }
  }
}

void SceneBuilder::add_construction_zone() {
  if (!place_.bernoulli(p_.construction_zone_probability)) return;
  const double s0 = place_.uniform(0.0, path_length_ + 30.0);
  const double side = random_side();
  const double barrier_lateral = side * place_.uniform(3.0, 6.0);
  const auto barriers = count(p_.zone_barriers);
  double s = s0;
  for (std::uint64_t i = 0; i < barriers; ++i) {
    const Vec3 size = sample_size(Category::barrier);
    const RoadPose at = on_road(s + size[0] / 2, barrier_lateral + place_.normal(0, 0.05));
    add_static(Category::barrier, at.x, at.y, at.heading + kPi / 2 + place_.normal(0, 0.03), Attribute::none,
               &size);
    s += size[0] + place_.uniform(0.05, 0.4);
  }
  const auto cones = count(p_.zone_cones);
  const double cone_lateral = barrier_lateral - side * place_.uniform(1.0, 2.5);
  s = s0 - place_.uniform(0.0, 10.0);
  for (std::uint64_t i = 0; i < cones; ++i) {
    const RoadPose at = on_road(s, cone_lateral + place_.normal(0, 0.1));
    add_static(Category::trafficcone, at.x, at.y, place_.uniform(-kPi, kPi), Attribute::none);
    s += place_.uniform(1.5, 3.5);
  }
  const auto workers = count(p_.zone_workers);
  for (std::uint64_t i = 0; i < workers; ++i) {
    const double s = s0 + place_.uniform(0.0, 20.0);
    const RoadPose at = on_road(s, barrier_lateral + side * place_.uniform(1.0, 4.0));
    DrivePlan plan;
    plan.cruise_speed = place_.bernoulli(0.5) ? place_.uniform(0.5, 1.2) : 0.0;
    plan.initial_speed = plan.cruise_speed;
    plan.yaw_wiggle = 0.2;
    add_moving(Category::pedestrian_construction_worker, plan,
               {at.x, at.y, place_.uniform(-kPi, kPi), plan.cruise_speed});
  }
  if (place_.bernoulli(0.5)) {
    const double s = s0 + place_.uniform(0.0, 20.0);
    const RoadPose at = on_road(s, barrier_lateral + side * place_.uniform(2.0, 5.0));
    if (place_.bernoulli(0.6)) {
      add_static(Category::construction, at.x, at.y, at.heading + place_.normal(0, 0.5),
                 Attribute::vehicle_parked);
    } else {
      DrivePlan plan;
      plan.cruise_speed = place_.uniform(0.5, 2.0);
      plan.initial_speed = plan.cruise_speed;
      plan.stop_at = place_.uniform(0.0, 15.0);
      plan.stop_wait = place_.uniform(2.0, 10.0);
      add_moving(Category::construction, plan,
                 {at.x, at.y, at.heading + place_.normal(0, 0.3), plan.initial_speed});
    }
  }
}

void SceneBuilder::add_scattered_static() {
  const auto barrier_groups = count(p_.scattered_barriers / 2.0);
  for (std::uint64_t g = 0; g < barrier_groups; ++g) {
    double s = random_s();
    const double side = random_side();
    const double lateral = side * place_.uniform(4.0, 12.0);
    const std::uint64_t n = 1 + place_.below(3);
    for (std::uint64_t i = 0; i < n; ++i) {
      const Vec3 size = sample_size(Category::barrier);
      const RoadPose at = on_road(s, lateral);
      add_static(Category::barrier, at.x, at.y, at.heading + kPi / 2 + place_.normal(0, 0.1), Attribute::none,
                 &size);
      s += size[0] + 0.2;
    }
  }
  const auto cones = count(p_.scattered_cones);
  for (std::uint64_t i = 0; i < cones; ++i) {
    const double s = random_s(), side = random_side();
    const RoadPose at = on_road(s, side * place_.uniform(2.0, 10.0));
    add_static(Category::trafficcone, at.x, at.y, place_.uniform(-kPi, kPi), Attribute::none);
  }
  const auto bins = count(p_.pushable_pullable);
  for (std::uint64_t i = 0; i < bins; ++i) {
    const double s = random_s(), side = random_side();
    const RoadPose at = on_road(s, side * place_.uniform(8.0, 12.0));
    add_static(Category::pushable_pullable, at.x, at.y, place_.uniform(-kPi, kPi), Attribute::none);
  }
  const auto debris = count(p_.debris);
  for (std::uint64_t i = 0; i < debris; ++i) {
    const double s = random_s();
    const RoadPose at = on_road(s, place_.uniform(-5.0, 5.0));
    add_static(Category::debris, at.x, at.y, place_.uniform(-kPi, kPi), Attribute::none);
  }
}

void SceneBuilder::build() {
  setup_left_hand_ = setup_.left_hand_traffic;
  Rng timing = root_.fork(1);
  std::int64_t t = setup_.start_timestamp_us;
  for (std::size_t k = 0; k < setup_.samples; ++k) {
    world_.timestamps_us.push_back(t);
    double step = p_.keyframe_interval_us + p_.timestamp_jitter_us * timing.normal();
    if (timing.bernoulli(p_.sweep_slip_probability)) step += timing.bernoulli(0.5) ? 50000.0 : -50000.0;
    t += static_cast<std::int64_t>(std::nearbyint(std::max(step, 0.8 * p_.keyframe_interval_us)));
  }
  for (const auto ts : world_.timestamps_us)
    times_.push_back(static_cast<double>(ts - setup_.start_timestamp_us) * 1e-6);
  world_.lidar_translation = {0.94 + 0.005 * timing.normal(), 0.003 * timing.normal(),
                              1.84 + 0.005 * timing.normal()};
  world_.lidar_yaw = -kPi / 2 + 0.002 * timing.normal();
  ground0_ = place_.normal(0.0, 0.05);
  ground_a_ = place_.normal(0.0, 0.005);
  ground_b_ = place_.normal(0.0, 0.005);

  make_ego();
  add_driving_vehicles();
  add_queued_vehicles();
  add_parked_vehicles();
  add_truck_trailers();
  add_pedestrian_groups();
  add_cycles();
  add_bicycle_racks();
  add_construction_zone();
  add_scattered_static();
}

}  // namespace

Vec2 lidar_position(const SceneWorld& world, std::size_t k) {
  const EgoPose& e = world.ego[k];
  const double c = pmath::cos(e.yaw), s = pmath::sin(e.yaw);
  return {e.x + c * world.lidar_translation[0] - s * world.lidar_translation[1],
          e.y + s * world.lidar_translation[0] + c * world.lidar_translation[1]};
}

SceneWorld generate_scene(const WorldParams& params, const SceneSetup& setup, Rng rng) {
  SceneWorld world;
  SceneBuilder(params, setup, rng, world).build();
  observe_scene(params, world, rng.fork(4));
  return world;
}

}  // namespace scoretrack::sim
