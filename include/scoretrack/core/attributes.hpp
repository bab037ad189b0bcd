#pragma once
// The nuScenes box attributes (attribute_name of a detection). The fusion stage groups detection speeds
// by class and attribute; the empty name (barriers, cones, or an absent field) is a group of its own.
#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

namespace scoretrack {

enum class BoxAttribute : std::uint8_t {
  none,  // "" or absent
  vehicle_moving,
  vehicle_parked,
  vehicle_stopped,
  cycle_with_rider,
  cycle_without_rider,
  pedestrian_moving,
  pedestrian_standing,
  pedestrian_sitting_lying_down,
};

inline constexpr std::size_t kNumBoxAttributes = 9;

inline constexpr std::array<std::string_view, kNumBoxAttributes> kAttributeNames = {
    "",
    "vehicle.moving",
    "vehicle.parked",
    "vehicle.stopped",
    "cycle.with_rider",
    "cycle.without_rider",
    "pedestrian.moving",
    "pedestrian.standing",
    "pedestrian.sitting_lying_down"};

constexpr std::optional<BoxAttribute> parse_attribute(std::string_view name) {
  for (std::size_t i = 0; i < kNumBoxAttributes; ++i) {
    if (kAttributeNames[i] == name) return static_cast<BoxAttribute>(i);
  }
  return std::nullopt;
}

constexpr std::string_view attribute_name(BoxAttribute a) {
  return kAttributeNames[static_cast<std::size_t>(a)];
}

}  // namespace scoretrack
