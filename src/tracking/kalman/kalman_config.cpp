#include "scoretrack/tracking/kalman/kalman_config.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "scoretrack/core/error.hpp"
#include "scoretrack/core/excerpt.hpp"
#include "scoretrack/tracking/kalman/assignment_solver.hpp"
#include "scoretrack/tracking/kalman/association_cost.hpp"
#include "scoretrack/tracking/kalman/motion_model_registry.hpp"

namespace scoretrack::tracking::kalman {
namespace {

// A numeric per-class key: its member, and the closed range [lo, hi] it must lie in (lo_open: (lo, hi]).
struct NumberKey {
  const char* name;
  double ClassParams::*member = nullptr;
  double MotionNoise::*noise = nullptr;
  double lo, hi;
  bool lo_open;
};

constexpr double kInf = 1e300;

const NumberKey kNumberKeys[] = {
    {"gate", &ClassParams::gate, nullptr, 0, kInf, false},
    {"search_radius", &ClassParams::search_radius, nullptr, 0, 1000, true},
    {"score_floor", &ClassParams::score_floor, nullptr, 0, 1, false},
    {"nms_iou", &ClassParams::nms_iou, nullptr, 0, 1, true},
    {"high_score", &ClassParams::high_score, nullptr, 0, 1, false},
    {"q_acc", nullptr, &MotionNoise::acceleration, 0, 1000, true},
    {"q_yaw_acc", nullptr, &MotionNoise::yaw_acceleration, 0, 1000, true},
    {"r_pos", nullptr, &MotionNoise::position, 0, 1000, true},
    {"r_vel", nullptr, &MotionNoise::velocity, 0, 1000, true},
    {"r_yaw", nullptr, &MotionNoise::yaw, 0, 1000, true},
    {"p0_yaw_rate", nullptr, &MotionNoise::initial_yaw_rate, 0, 1000, true},
};

struct NameKey {
  const char* name;
  std::string ClassParams::*member;
  std::vector<std::string> (*names)();
};

const NameKey kNameKeys[] = {
    {"motion", &ClassParams::motion, &motion_model_names},
    {"cost", &ClassParams::cost, &cost_names},
};

struct FlagKey {
  const char* name;
  bool KalmanConfig::*member;
};

const FlagKey kFlagKeys[] = {
    {"two_stage", &KalmanConfig::two_stage},
    {"low_births", &KalmanConfig::low_births},
    {"use_velocity", &KalmanConfig::use_velocity},
    {"filtered_output", &KalmanConfig::filtered_output},
};

[[noreturn]] void bad(const std::string& source, const std::string& key, const std::string& what) {
  throw ConfigError(source + ": \"kalman." + excerpt(key) + "\": " + what);
}

double& number_ref(ClassParams& p, const NumberKey& k) {
  return k.member ? p.*(k.member) : p.noise.*(k.noise);
}
double number_value(const ClassParams& p, const NumberKey& k) {
  return k.member ? p.*(k.member) : p.noise.*(k.noise);
}

std::string range_text(const NumberKey& k) {
  const std::string hi = k.hi >= kInf ? "inf)" : fmt::format("{:g}]", k.hi);
  return fmt::format("{}{:g}, {}", k.lo_open ? '(' : '[', k.lo, hi);
}

bool in_range(double v, const NumberKey& k) {
  return std::isfinite(v) && (k.lo_open ? v > k.lo : v >= k.lo) && v <= k.hi;
}

std::string one_of(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

// Applies `set` to the classes a per-class value names: a bare value sets every class.
template <typename Set>
void per_class(const nlohmann::json& v, const std::string& source, const std::string& key, Set set) {
  if (!v.is_object()) {
    for (std::size_t c = 0; c < kNumDetectionClasses; ++c) set(c, v, key);
    return;
  }
  for (const auto& [cls, value] : v.items()) {
    const auto c = parse_class(cls);
    if (!c) bad(source, key, "unknown class \"" + excerpt(cls) + "\"");
    set(class_index(*c), value, key + "." + cls);
  }
}

}  // namespace

std::array<ClassParams, kNumDetectionClasses> default_class_params() {
  std::array<ClassParams, kNumDetectionClasses> c{};
  const double gates[] = {2.5, 5.5, 3, 4, 1, 2, 4, 1, 1, 1};
  for (std::size_t i = 0; i < kNumDetectionClasses; ++i) {
    c[i].gate = gates[i];
    c[i].search_radius = std::max(2.0 * gates[i], 4.0);
    const auto cls = static_cast<ObjectClass>(i);
    const bool vehicle = cls == ObjectClass::car || cls == ObjectClass::bus || cls == ObjectClass::truck ||
                         cls == ObjectClass::trailer || cls == ObjectClass::construction_vehicle;
    c[i].motion = vehicle ? "ctrv" : "cv";
  }
  return c;
}

KalmanConfig apply_kalman_json(KalmanConfig c, const nlohmann::json& j, const std::string& source) {
  if (!j.is_object()) throw ConfigError(source + ": \"kalman\": expected an object {parameter: value}");
  for (const auto& item : j.items()) {
    // Named references, not a structured binding: clang 14 (the fuzz build) cannot capture those.
    const std::string& key = item.key();
    const nlohmann::json& v = item.value();
    if (key == "solver") {
      const auto names = solver_names();
      if (!v.is_string() || std::find(names.begin(), names.end(), v.get<std::string>()) == names.end())
        bad(source, key, "expected one of " + one_of(names));
      c.solver = v.get<std::string>();
      continue;
    }
    if (const auto f = std::find_if(std::begin(kFlagKeys), std::end(kFlagKeys),
                                    [&](const FlagKey& k) { return key == k.name; });
        f != std::end(kFlagKeys)) {
      if (!v.is_boolean()) bad(source, key, "expected true or false");
      c.*(f->member) = v.get<bool>();
      continue;
    }
    if (const auto n = std::find_if(std::begin(kNumberKeys), std::end(kNumberKeys),
                                    [&](const NumberKey& k) { return key == k.name; });
        n != std::end(kNumberKeys)) {
      per_class(v, source, key, [&](std::size_t cls, const nlohmann::json& x, const std::string& place) {
        if (!x.is_number()) bad(source, place, "expected a number");
        const double d = x.get<double>();
        if (!in_range(d, *n)) bad(source, place, "must be in " + range_text(*n));
        number_ref(c.classes[cls], *n) = d;
      });
      continue;
    }
    if (const auto s = std::find_if(std::begin(kNameKeys), std::end(kNameKeys),
                                    [&](const NameKey& k) { return key == k.name; });
        s != std::end(kNameKeys)) {
      const auto names = s->names();
      per_class(v, source, key, [&](std::size_t cls, const nlohmann::json& x, const std::string& place) {
        if (!x.is_string() || std::find(names.begin(), names.end(), x.get<std::string>()) == names.end())
          bad(source, place, "expected one of " + one_of(names));
        c.classes[cls].*(s->member) = x.get<std::string>();
      });
      continue;
    }
    bad(source, key, "unknown parameter");
  }
  return c;
}

nlohmann::json to_json(const KalmanConfig& c, ClassSet classes) {
  nlohmann::json j;
  j["solver"] = c.solver;
  for (const auto& f : kFlagKeys) j[f.name] = c.*(f.member);
  auto table = [&](auto value_of) {
    nlohmann::json t = nlohmann::json::object();
    for (std::size_t i = 0; i < kNumDetectionClasses; ++i) {
      if (classes.contains(static_cast<ObjectClass>(i)))
        t[std::string(kClassNames[i])] = value_of(c.classes[i]);
    }
    return t;
  };
  for (const auto& k : kNameKeys) j[k.name] = table([&](const ClassParams& p) { return p.*(k.member); });
  for (const auto& k : kNumberKeys)
    j[k.name] = table([&](const ClassParams& p) { return number_value(p, k); });
  return j;
}

void validate(const KalmanConfig& c) {
  auto fail = [](const std::string& what) { throw ConfigError("invalid tracker config: kalman." + what); };
  const auto solvers = solver_names();
  if (std::find(solvers.begin(), solvers.end(), c.solver) == solvers.end())
    fail("solver: unknown \"" + excerpt(c.solver) + "\"");
  for (std::size_t i = 0; i < kNumDetectionClasses; ++i) {
    const std::string cls(kClassNames[i]);
    for (const auto& k : kNumberKeys) {
      if (!in_range(number_value(c.classes[i], k), k))
        fail(std::string(k.name) + "." + cls + " must be in " + range_text(k));
    }
    for (const auto& k : kNameKeys) {
      const auto names = k.names();
      if (std::find(names.begin(), names.end(), c.classes[i].*(k.member)) == names.end())
        fail(std::string(k.name) + "." + cls + ": unknown \"" + excerpt(c.classes[i].*(k.member)) + "\"");
    }
  }
}

}  // namespace scoretrack::tracking::kalman
