#pragma once
// The nuScenes object classes. Detection classes are the 10 of the detection benchmark; the tracking
// benchmark evaluates the first 7 of them (in the devkit's alphabetical order).
#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

namespace scoretrack {

enum class ObjectClass : std::uint8_t {
  bicycle,
  bus,
  car,
  motorcycle,
  pedestrian,
  trailer,
  truck,
  construction_vehicle,
  barrier,
  traffic_cone,
};

inline constexpr std::size_t kNumDetectionClasses = 10;
inline constexpr std::size_t kNumTrackingClasses = 7;

inline constexpr std::array<std::string_view, kNumDetectionClasses> kClassNames = {
    "bicycle", "bus",         "car", "motorcycle", "pedestrian", "trailer", "truck", "construction_vehicle",
    "barrier", "traffic_cone"};

constexpr std::string_view class_name(ObjectClass c) {
  return kClassNames[static_cast<std::size_t>(c)];
}
constexpr std::size_t class_index(ObjectClass c) {
  return static_cast<std::size_t>(c);
}
constexpr bool is_tracking_class(ObjectClass c) {
  return class_index(c) < kNumTrackingClasses;
}

constexpr std::optional<ObjectClass> parse_class(std::string_view name) {
  for (std::size_t i = 0; i < kNumDetectionClasses; ++i) {
    if (kClassNames[i] == name) return static_cast<ObjectClass>(i);
  }
  return std::nullopt;
}

// A set of classes as a bit mask: cheap to copy and to test.
class ClassSet {
 public:
  constexpr ClassSet() = default;
  static constexpr ClassSet tracking() { return ClassSet{(1u << kNumTrackingClasses) - 1}; }
  static constexpr ClassSet all() { return ClassSet{(1u << kNumDetectionClasses) - 1}; }
  constexpr bool contains(ObjectClass c) const { return (bits_ >> class_index(c)) & 1u; }
  constexpr void insert(ObjectClass c) { bits_ |= 1u << class_index(c); }
  constexpr bool empty() const { return bits_ == 0; }
  constexpr bool operator==(const ClassSet&) const = default;

 private:
  constexpr explicit ClassSet(std::uint32_t bits) : bits_(bits) {}
  std::uint32_t bits_ = 0;
};

}  // namespace scoretrack
